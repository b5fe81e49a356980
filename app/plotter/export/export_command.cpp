#include "export/export_command.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <exception>
#include <memory>

#include "apfm/bag/run_reader.h"
#include "apfm/error.h"
#include "apfm/input_files.h"
#include "apfm/json_file.h"
#include "error_line.h"
#include "export/csv_tables.h"
#include "export/frame_list.h"
#include "export/plot_renderer.h"
#include "export/report_text.h"
#include "export/report_writer.h"
#include "figure_style.h"
#include "figure_writer.h"
#include "panels/series_panel.h"
#include "results/results_window.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {

const QString kExport = QStringLiteral("export");
const QString kReport = QStringLiteral("report");
const QString kFrames = QStringLiteral("frames");
const QString kFormat = QStringLiteral("format");
const QString kSize = QStringLiteral("size");
const QString kPanels = QStringLiteral("panels");
const QString kStyle = QStringLiteral("style");
const QString kDpi = QStringLiteral("dpi");

const QString kSeries = QStringLiteral("series");

QString fileName(int frame, const QString& panel, const QString& format) {
  return QStringLiteral("frame_%1_%2.%3").arg(frame, 4, 10, QLatin1Char('0')).arg(panel, format);
}

/// The current frame of every run of `model` (null where a compared run has no matching frame).
std::vector<const apfm::Frame*> shownFrames(const RunModel& model) {
  std::vector<const apfm::Frame*> frames{model.currentFrame()};
  for (const ComparedRun& run : model.comparisons()) {
    frames.push_back(run.matched < 0 ? nullptr
                                     : &run.run.frames[static_cast<std::size_t>(run.matched)]);
  }
  return frames;
}

/// One plot file; false when that panel has nothing of this kind (the room as CSV, a frame
/// without a scan as scan CSV).
bool writeOne(const RunModel& model, PlotRenderer& renderer, const apfm::Frame& frame,
              const QString& panel, const QString& format, const QSize& size, const QString& path,
              double dpi) {
  if (format == QLatin1String("png")) {
    renderer.writePng(panel, size, path, dpi);
  } else if (format == QLatin1String("svg")) {
    renderer.writeSvg(panel, size, path);
  } else if (format == QLatin1String("pdf")) {
    renderer.writePdf(panel, size, path);
  } else if (panel == QLatin1String("forces") && !model.comparisons().empty()) {
    apfm::writeFileAtomic(path.toStdString(), comparisonForcesCsv(shownFrames(model)));
  } else if (panel == QLatin1String("forces")) {
    apfm::writeFileAtomic(path.toStdString(), forcesCsv(frame));
  } else if (panel == QLatin1String("scan") && frame.scan) {
    apfm::writeFileAtomic(path.toStdString(), scanCsv(*frame.scan));
  } else {
    return false;
  }
  return true;
}

void exportPlots(RunModel& model, PlotRenderer& renderer, const ExportOptions& options,
                 const std::vector<int>& frames, QTextStream& out, QTextStream& err) {
  const QDir dir(options.export_dir);
  QStringList per_frame = options.panels;
  if (per_frame.removeAll(kSeries) > 0) {
    // The series are the whole run over time: one table and one figure per format, not per frame.
    model.setCurrentIndex(frames.empty() ? 0 : frames.front());
    for (const QString& format : options.formats) {
      const QString path = dir.filePath(kSeries + QLatin1Char('.') + format);
      if (format == QLatin1String("csv")) {
        auto* series = qobject_cast<SeriesPanel*>(renderer.panel(kSeries));
        apfm::writeFileAtomic(path.toStdString(), seriesCsv(series->facts().frames));
      } else {
        writeOne(model, renderer, *model.currentFrame(), kSeries, format, options.size, path,
                 options.dpi);
      }
      out << path << Qt::endl;
    }
  }
  const qsizetype total =
      static_cast<qsizetype>(frames.size()) * per_frame.size() * options.formats.size();
  qsizetype done = 0;
  int reported_tenth = 0;
  for (const int index : frames) {
    model.setCurrentIndex(index);
    const apfm::Frame& frame = *model.currentFrame();
    for (const QString& panel : per_frame) {
      for (const QString& format : options.formats) {
        const QString path = dir.filePath(fileName(index, panel, format));
        if (writeOne(model, renderer, frame, panel, format, options.size, path, options.dpi)) {
          out << path << Qt::endl;
        }
        ++done;
        // Long exports (dozens of files and more) say how far they are, every tenth.
        const int tenth = static_cast<int>(done * 10 / total);
        if (total >= 30 && tenth > reported_tenth) {
          reported_tenth = tenth;
          err << "apfm-plotter: export " << tenth * 10 << "% (" << done << "/" << total << " plots)"
              << Qt::endl;
        }
      }
    }
  }
}

/// `--export DIR` of a results table (apfm evaluate's results.csv): its charts, in the style.
int runResultsExport(const ExportOptions& options, QTextStream& out, QTextStream& err) {
  std::unique_ptr<apfm::plotter::ResultsWindow> results;
  // The charts are laid out at 96 logical dpi (exportCharts), so a style's figure size in mm
  // becomes pixels at that resolution.
  constexpr double kChartsDpi = 96.0;
  FigureStyle style = FigureStyle::screen();
  QSize size = options.size;
  QStringList formats = options.formats;
  try {
    const std::string input = options.input.toStdString();
    if (!options.report_path.isEmpty()) {
      throw apfm::Error("--report: " + input +
                        " is a results table, which has no report: use --export DIR");
    }
    if (!options.frames.isEmpty()) throw apfm::Error("--frames: " + input + " has no frames");
    if (!options.style_path.isEmpty()) style = FigureStyle::readFile(options.style_path);
    if (options.size_from_style) size = style.figureSizePx(kChartsDpi, options.size);
    if (options.formats_from_style) formats = style.formats;
    if (formats.contains(QLatin1String("csv"))) {
      throw apfm::Error("--format csv: " + input + " is already the table of the runs");
    }
    FigureWriter::checkFormats(formats, QStringLiteral("results charts"));
    results = std::make_unique<apfm::plotter::ResultsWindow>(options.input);
    results->setFigureStyle(style);
  } catch (const std::exception& error) {
    err << errorLine("apfm-plotter: " + QString::fromUtf8(error.what())) << Qt::endl;
    return 2;
  }
  try {
    if (!QDir().mkpath(options.export_dir)) {
      throw apfm::Error(options.export_dir.toStdString() + ": cannot create the folder");
    }
    for (const QString& path : results->exportCharts(options.export_dir, size, formats)) {
      out << path << Qt::endl;
    }
  } catch (const std::exception& error) {
    err << errorLine("apfm-plotter: " + QString::fromUtf8(error.what())) << Qt::endl;
    return 2;
  }
  return 0;
}

}  // namespace

bool isResultsTable(const QString& path) {
  return path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive);
}

void addExportOptions(QCommandLineParser& parser) {
  parser.addOption({kExport, QStringLiteral("Write the plots of FILE to DIR without a window."),
                    QStringLiteral("DIR")});
  parser.addOption({kReport,
                    QStringLiteral("Write the report of FILE (PDF; a name ending in .html gives "
                                   "HTML with PNGs beside it). More FILEs make a comparison: a "
                                   "table of their outcomes and each frame's runs overlaid."),
                    QStringLiteral("REPORT")});
  parser.addOption({kFrames,
                    QStringLiteral("Frames to export: all, N, A-B, comma separated (export "
                                   "default all; report default first, middle, last)."),
                    QStringLiteral("LIST")});
  parser.addOption({kFormat, QStringLiteral("Export formats: png,svg,pdf,csv (default png)."),
                    QStringLiteral("LIST"), QStringLiteral("png")});
  parser.addOption({kSize, QStringLiteral("Plot size in pixels (default 900x560)."),
                    QStringLiteral("WxH"), QStringLiteral("900x560")});
  parser.addOption({kPanels,
                    QStringLiteral("Panels to export: %1 (default scan,forces,room; series is "
                                   "the whole run over time: series.csv and one figure).")
                        .arg(PlotRenderer::panelNames().join(QLatin1Char(','))),
                    QStringLiteral("LIST"), QStringLiteral("scan,forces,room")});
  parser.addOption({QStringList{kStyle, QStringLiteral("figure-style")},
                    QStringLiteral("Figure style of the export and the report (JSON, e.g. "
                                   "samples/styles/paper.json): sizes, fonts, lines, markers, "
                                   "palette, legend, axis ranges, grid; its figure size and "
                                   "formats apply where --size and --format are not given."),
                    QStringLiteral("FILE")});
  parser.addOption({kDpi,
                    QStringLiteral("Resolution of the PNGs (dots per inch; default 600 with the "
                                   "paper style, else the screen's): the figure keeps its size."),
                    QStringLiteral("N")});
}

bool exportRequested(const QCommandLineParser& parser) {
  return parser.isSet(kExport) || parser.isSet(kReport);
}

int runExportCommand(const QCommandLineParser& parser, QTextStream& out, QTextStream& err) {
  ExportOptions options;
  try {
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty()) throw apfm::Error("--export/--report: give a FILE");
    options.input = files.front();
    options.compare = files.mid(1);
    options.style_path = parser.value(kStyle);
    options.size_from_style = !parser.isSet(kSize);
    options.formats_from_style = !parser.isSet(kFormat);
    options.export_dir = parser.value(kExport);
    options.report_path = parser.value(kReport);
    options.frames = parser.value(kFrames);
    options.formats = parseNameList(QStringLiteral("--format"), parser.value(kFormat),
                                    {"png", "svg", "pdf", "csv"});
    options.panels = parseNameList(QStringLiteral("--panels"), parser.value(kPanels),
                                   PlotRenderer::panelNames());
    options.size = parseSize(parser.value(kSize));
    if (parser.isSet(kDpi)) options.dpi = parseDpi(parser.value(kDpi));
  } catch (const apfm::Error& error) {
    err << errorLine("apfm-plotter: " + QString::fromUtf8(error.what())) << Qt::endl;
    return 2;
  }
  return runExport(options, out, err);
}

int runExport(const ExportOptions& options, QTextStream& out, QTextStream& err) {
  // An export is one shot: no figure or report may replace the file it was made from.
  apfm::InputFiles::guardOutputs();
  if (isResultsTable(options.input)) return runResultsExport(options, out, err);
  RunModel model;
  // The panels come first so that they see the run arrive (showRun) as in the window.
  PlotRenderer renderer(&model);
  std::vector<int> export_frames;
  std::vector<int> report_frames;
  ExportOptions effective = options;
  FigureStyle style = FigureStyle::screen();
  try {
    if (!options.style_path.isEmpty()) style = FigureStyle::readFile(options.style_path);
    if (options.size_from_style) {
      effective.size = style.figureSizePx(renderer.resolution(), options.size);
    }
    if (options.formats_from_style) effective.formats = style.formats;
    effective.dpi = pngDpi(options.dpi, style.name);
    renderer.setFigureStyle(style);
    apfm::bag::LoadOptions compact;
    compact.compact_scans = true;  // the model reads scans through frameAt
    model.setRun(apfm::bag::loadRun(options.input.toStdString(), compact), options.input);
    if (model.isEmpty())
      throw apfm::Error(options.input.toStdString() + ": the file has no frames");
    if (!options.compare.isEmpty() && isResultsTable(options.compare.front())) {
      throw apfm::Error(options.compare.front().toStdString() +
                        ": a results table cannot be compared with a run");
    }
    for (const QString& other : options.compare) {
      apfm::Run run = apfm::bag::loadRun(other.toStdString());
      if (run.frames.empty()) throw apfm::Error(other.toStdString() + ": the file has no frames");
      model.addComparison(std::move(run), QFileInfo(other).fileName());
    }
    // Legends and tables name the runs short: by kernel, by file where two share one.
    const QStringList names = automaticRunNames(model);
    for (int run = 0; run < model.runCount(); ++run) model.setRunName(run, names.value(run));
    if (!options.export_dir.isEmpty()) {
      export_frames = parseFrameList(
          options.frames.isEmpty() ? QStringLiteral("all") : options.frames, model.frameCount());
    }
    report_frames = options.frames.isEmpty() ? paperFrames(model.frameCount())
                                             : parseFrameList(options.frames, model.frameCount());
  } catch (const std::exception& error) {
    err << errorLine("apfm-plotter: " + QString::fromUtf8(error.what())) << Qt::endl;
    return 2;
  }

  try {
    if (!options.export_dir.isEmpty()) {
      if (!QDir().mkpath(options.export_dir)) {
        throw apfm::Error(options.export_dir.toStdString() + ": cannot create the folder");
      }
      exportPlots(model, renderer, effective, export_frames, out, err);
    }
    if (!options.report_path.isEmpty()) {
      ReportWriter report(&model, &renderer, style);
      if (options.report_path.endsWith(QLatin1String(".html"), Qt::CaseInsensitive)) {
        for (const QString& path : report.writeHtml(options.report_path, report_frames)) {
          out << path << Qt::endl;
        }
      } else {
        report.writePdf(options.report_path, report_frames);
        out << options.report_path << Qt::endl;
      }
    }
  } catch (const std::exception& error) {
    err << errorLine("apfm-plotter: " + QString::fromUtf8(error.what())) << Qt::endl;
    return 2;
  }
  return 0;
}

}  // namespace apfm::plotter
