#include "plotter_command_line.h"

#include <QFileInfo>
#include <QRegularExpression>
#include <string>
#include <vector>

#include "apfm/error.h"
#include "apfm/method_registry.h"
#include "apfm/nearest_name.h"
#include "export/export_command.h"
#include "export/export_options.h"
#include "export/plot_renderer.h"
#include "live/robot_connection.h"

namespace apfm::plotter {

namespace {

const QString kPrefix = QStringLiteral("apfm-plotter: ");

/// Every --name the help lists: the options anyone added, without keeping a second list.
std::vector<std::string> visibleOptionNames(const QCommandLineParser& parser) {
  std::vector<std::string> names;
  static const QRegularExpression option(QStringLiteral("(?:^|[ ,])(--?[A-Za-z][A-Za-z0-9-]*)"));
  for (const QString& line : parser.helpText().split(QLatin1Char('\n'))) {
    if (!line.startsWith(QLatin1Char(' '))) continue;
    // Only the names column, before the description.
    const QString names_part = line.trimmed().section(QStringLiteral("  "), 0, 0);
    auto it = option.globalMatch(names_part);
    while (it.hasNext()) names.push_back(it.next().captured(1).toStdString());
  }
  return names;
}

QString quoted(const QString& word) { return QLatin1Char('\'') + word + QLatin1Char('\''); }

}  // namespace

PlotterCommandLine::PlotterCommandLine()
    : help_({QStringLiteral("h"), QStringLiteral("help")},
            QStringLiteral("Displays help on commandline options.")),
      version_({QStringLiteral("v"), QStringLiteral("version")},
               QStringLiteral("Displays version information.")),
      bench_(QStringLiteral("bench-scrub"),
             QStringLiteral("Time frame switches with repaint over FILE (every frame and back; "
                            "300 frames spread over a longer run)."),
             QStringLiteral("FILE")),
      frame_(QStringLiteral("frame"),
             QStringLiteral("Show frame N of FILE first (frames count from 0)."),
             QStringLiteral("N"), QStringLiteral("0")),
      theme_(QStringLiteral("theme"),
             QStringLiteral("Colours: light or dark (kept for the next start)."),
             QStringLiteral("NAME")),
      method_(QStringLiteral("method"),
              QStringLiteral("The method live sessions run: laplace, gaussian, sech, logistic, "
                             "apf, dwa, vfh, ftg or exec:COMMAND (a planner of yours)."),
              QStringLiteral("WORD")),
      layout_(QStringLiteral("layout"),
              QStringLiteral("Arrange the window as the layout FILE says (View > Save Layout: "
                             "docks, panels shown, figure style, size)."),
              QStringLiteral("FILE")),
      platform_(QStringLiteral("platform"), QStringLiteral("Qt's platform plugin."),
                QStringLiteral("NAME")),
      connect_(QStringLiteral("connect"),
               QStringLiteral("Connect to a running robot's Foxglove WebSocket server "
                              "(foxglove_bridge, ws://HOST:8765) and show its scans live."),
               QStringLiteral("URL")),
      scan_topic_(QStringLiteral("scan-topic"),
                  QStringLiteral("With --connect: the LaserScan topic (else the only one, else "
                                 "/scan)."),
                  QStringLiteral("T")),
      odom_topic_(QStringLiteral("odom-topic"),
                  QStringLiteral("With --connect: the Odometry topic (else the only one, else "
                                 "/odom)."),
                  QStringLiteral("T")),
      record_(QStringLiteral("record"),
              QStringLiteral("With --connect: record every frame received to OUT (.json or "
                             ".mcap)."),
              QStringLiteral("OUT")),
      for_(QStringLiteral("for"),
           QStringLiteral("With --connect: record for S seconds without a window, print a "
                          "JSON summary and exit."),
           QStringLiteral("S")),
      bench_live_(QStringLiteral("bench-live"),
                  QStringLiteral("With --connect: time N frames from their arrival to drawn, "
                                 "the GUI thread's stalls and the memory, offscreen."),
                  QStringLiteral("N")) {
  parser_.setApplicationDescription(QStringLiteral(
      "Replays runs of the Laplace APFM: LiDAR scans, forces and the robot's path.\n"
      "FILE is a forces file (the paper's ROS 2 node format), a recording of `apfm simulate`\n"
      "(JSON or MCAP) or a ROS 2 bag (a bag folder, .db3 or .mcap: its LaserScans are solved);\n"
      "a room file or a Gazebo world (.sdf, .world) opens a live simulation of it."));
  // Qt's own options are single-dash words (-platform offscreen, -reverse).
  parser_.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
  parser_.addOption(help_);
  parser_.addOption(version_);
  parser_.addPositionalArgument(
      QStringLiteral("FILE"),
      QStringLiteral("The file to open; more runs after it are compared with it on one timeline."),
      QStringLiteral("[FILE...]"));
  bench_.setFlags(QCommandLineOption::HiddenFromHelp);
  parser_.addOption(bench_);
  parser_.addOption(frame_);
  parser_.addOption(theme_);
  parser_.addOption(method_);
  parser_.addOption(layout_);
  addExportOptions(parser_);
  for (const QCommandLineOption* option :
       {&connect_, &scan_topic_, &odom_topic_, &record_, &for_}) {
    parser_.addOption(*option);
  }
  bench_live_.setFlags(QCommandLineOption::HiddenFromHelp);
  parser_.addOption(bench_live_);
  // QGuiApplication's options that take a value, then its flags (QGuiApplication's
  // documentation); QApplication removes them from argv itself.
  platform_.setFlags(QCommandLineOption::HiddenFromHelp);
  parser_.addOption(platform_);
  for (const char* name :
       {"platformpluginpath", "platformtheme", "plugin", "qwindowgeometry", "qwindowicon",
        "qwindowtitle", "stylesheet", "session", "display", "geometry", "name", "title"}) {
    QCommandLineOption qt(QString::fromLatin1(name), QString(), QStringLiteral("VALUE"));
    qt.setFlags(QCommandLineOption::HiddenFromHelp);
    parser_.addOption(qt);
  }
  for (const char* name : {"reverse", "widgetcount", "nograb", "dograb", "sync"}) {
    QCommandLineOption qt(QString::fromLatin1(name));
    qt.setFlags(QCommandLineOption::HiddenFromHelp);
    parser_.addOption(qt);
  }
}

QString PlotterCommandLine::parse(const QStringList& arguments) {
  if (!parser_.parse(arguments)) {
    const QStringList unknown = parser_.unknownOptionNames();
    if (!unknown.isEmpty()) {
      const QString name =
          (unknown.front().size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) +
          unknown.front();
      QString line = kPrefix + QStringLiteral("unknown option ") + name;
      if (const auto near = apfm::nearestName(name.toStdString(), visibleOptionNames(parser_))) {
        return line + QStringLiteral(" (did you mean %1?)").arg(QString::fromStdString(*near));
      }
      return line + QStringLiteral(" (apfm-plotter --help lists the options)");
    }
    // "Missing value after '--frame'." and the like: Qt names the option already.
    QString text = parser_.errorText();
    static const QRegularExpression missing(QStringLiteral("^Missing value after '(.*)'\\.?$"));
    if (const auto m = missing.match(text); m.hasMatch()) {
      return kPrefix + m.captured(1) + QStringLiteral(" needs a value");
    }
    if (text.endsWith(QLatin1Char('.'))) text.chop(1);
    if (!text.isEmpty()) text[0] = text[0].toLower();
    return kPrefix + text;
  }
  if (wantsHelp() || wantsVersion()) return {};
  return check();
}

QString PlotterCommandLine::check() const {
  const QStringList positional = parser_.positionalArguments();
  const bool exporting = exportRequested(parser_);
  try {
    bool ok = false;
    const int frame = parser_.value(frame_).toInt(&ok);
    if (!ok || frame < 0) {
      throw apfm::Error("--frame: " + quoted(parser_.value(frame_)).toStdString() +
                        " is not a frame number (0, 1, 2...)");
    }
    if (parser_.isSet(theme_) && parser_.value(theme_) != QLatin1String("light") &&
        parser_.value(theme_) != QLatin1String("dark")) {
      throw apfm::Error("--theme: light or dark, not " +
                        quoted(parser_.value(theme_)).toStdString());
    }
    if (parser_.isSet(method_)) {
      try {
        apfm::methodByName(parser_.value(method_).toStdString());
      } catch (const apfm::Error& e) {
        throw apfm::Error(std::string("--method: ") + e.what());
      }
    }
    if (parser_.isSet(layout_) && isHeadless()) {
      throw apfm::Error("--layout arranges the window: not with --export, --report or --for");
    }
    if (!parser_.isSet(connect_)) {
      for (const char* name : {"scan-topic", "odom-topic", "record", "for", "bench-live"}) {
        if (parser_.isSet(QString::fromLatin1(name))) {
          throw apfm::Error(std::string("--") + name + " applies to --connect URL");
        }
      }
    } else {
      if (!positional.isEmpty() || exporting) {
        throw apfm::Error("--connect shows a robot: give no FILE, --export or --report with it");
      }
      RobotConnection::parseUrl(parser_.value(connect_));
      if (parser_.isSet(for_)) {
        const double seconds = parser_.value(for_).toDouble(&ok);
        if (!ok || !(seconds > 0) || seconds > 1e6) {
          throw apfm::Error("--for: " + quoted(parser_.value(for_)).toStdString() +
                            " is not a number of seconds above 0 (at most 1000000)");
        }
      }
      if (parser_.isSet(bench_live_)) {
        const int frames = parser_.value(bench_live_).toInt(&ok);
        if (!ok || frames < 1) {
          throw apfm::Error("--bench-live: " + quoted(parser_.value(bench_live_)).toStdString() +
                            " is not a number of frames (1, 2, 3...)");
        }
        if (parser_.isSet(for_) || parser_.isSet(record_)) {
          throw apfm::Error("--bench-live times the window: give no --for or --record with it");
        }
      }
      if (parser_.isSet(record_)) {
        const QString suffix = QFileInfo(parser_.value(record_)).suffix().toLower();
        if (suffix != QLatin1String("json") && suffix != QLatin1String("mcap")) {
          throw apfm::Error("--record " + parser_.value(record_).toStdString() +
                            ": a recording is named .json or .mcap");
        }
      }
    }
    for (const char* name : {"frames", "format", "size", "panels", "dpi"}) {
      if (parser_.isSet(QString::fromLatin1(name)) && !exporting) {
        throw apfm::Error(std::string("--") + name +
                          " applies to an export: give --export DIR or --report FILE with it");
      }
    }
    if (exporting) {
      parseNameList(QStringLiteral("--format"), parser_.value(QStringLiteral("format")),
                    {QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("pdf"),
                     QStringLiteral("csv")});
      parseNameList(QStringLiteral("--panels"), parser_.value(QStringLiteral("panels")),
                    PlotRenderer::panelNames());
      parseSize(parser_.value(QStringLiteral("size")));
      if (parser_.isSet(QStringLiteral("dpi"))) parseDpi(parser_.value(QStringLiteral("dpi")));
      if (parser_.isSet(QStringLiteral("frames")) &&
          parser_.value(QStringLiteral("frames")).trimmed().isEmpty()) {
        throw apfm::Error("--frames: empty list (all, N, A-B, comma separated)");
      }
      const QString report = parser_.value(QStringLiteral("report"));
      const QString suffix = QFileInfo(report).suffix().toLower();
      if (!report.isEmpty() && suffix != QLatin1String("pdf") && suffix != QLatin1String("html")) {
        throw apfm::Error("--report " + report.toStdString() +
                          ": a report is PDF or HTML, so its name ends in .pdf or .html" +
                          (suffix.isEmpty() ? std::string() : ", not ." + suffix.toStdString()));
      }
      if (parser_.isSet(QStringLiteral("export")) &&
          parser_.value(QStringLiteral("export")).isEmpty()) {
        throw apfm::Error("--export: give the folder to write into");
      }
      // Several files are a comparison: the first is the main run.
      if (positional.isEmpty()) throw apfm::Error("--export/--report: give the FILE to export");
    }
  } catch (const apfm::Error& error) {
    return kPrefix + QString::fromUtf8(error.what());
  }
  return {};
}

bool PlotterCommandLine::wantsHelp() const { return parser_.isSet(help_); }
bool PlotterCommandLine::wantsVersion() const { return parser_.isSet(version_); }
bool PlotterCommandLine::wantsBench() const { return parser_.isSet(bench_); }
QString PlotterCommandLine::benchFile() const { return parser_.value(bench_); }

bool PlotterCommandLine::isHeadless() const {
  return wantsHelp() || wantsVersion() || wantsBench() || exportRequested(parser_) ||
         (wantsConnect() && (parser_.isSet(for_) || parser_.isSet(bench_live_)));
}

bool PlotterCommandLine::wantsConnect() const { return parser_.isSet(connect_); }
QString PlotterCommandLine::connectUrl() const { return parser_.value(connect_); }
QString PlotterCommandLine::scanTopic() const { return parser_.value(scan_topic_); }
QString PlotterCommandLine::odomTopic() const { return parser_.value(odom_topic_); }
QString PlotterCommandLine::recordPath() const { return parser_.value(record_); }
double PlotterCommandLine::connectSeconds() const {
  return parser_.isSet(for_) ? parser_.value(for_).toDouble() : 0.0;
}

int PlotterCommandLine::liveBenchFrames() const {
  return parser_.isSet(bench_live_) ? parser_.value(bench_live_).toInt() : 0;
}

int PlotterCommandLine::firstFrame() const { return parser_.value(frame_).toInt(); }
QString PlotterCommandLine::theme() const { return parser_.value(theme_); }
QString PlotterCommandLine::method() const { return parser_.value(method_); }
QString PlotterCommandLine::layout() const { return parser_.value(layout_); }
QStringList PlotterCommandLine::files() const { return parser_.positionalArguments(); }

bool PlotterCommandLine::displayAvailable() const {
  QString platform =
      parser_.isSet(platform_) ? parser_.value(platform_) : qEnvironmentVariable("QT_QPA_PLATFORM");
  platform = platform.section(QLatin1Char(':'), 0, 0).section(QLatin1Char(';'), 0, 0).trimmed();
  const bool x11 = !qEnvironmentVariableIsEmpty("DISPLAY");
  const bool wayland = !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
  if (platform.isEmpty()) return x11 || wayland;
  if (platform == QLatin1String("xcb")) return x11;
  if (platform.startsWith(QLatin1String("wayland"))) return wayland;
  // offscreen, minimal, vnc, eglfs, linuxfb...: no display server needed.
  return true;
}

QString PlotterCommandLine::noDisplayLine() {
  return kPrefix + QStringLiteral(
                       "no display to open a window on (DISPLAY and WAYLAND_DISPLAY are unset): "
                       "set DISPLAY, or export without a window with --export DIR or "
                       "--report FILE.pdf");
}

}  // namespace apfm::plotter
