#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

namespace apfm::plotter {

/// What `--export` / `--report` were asked for, as given on the command line (checked by
/// checkExportOptions before anything is read or written).
struct ExportOptions {
  QString input;        ///< the forces file or recording
  QStringList compare;  ///< further runs compared with it (the export overlays them)
  QString export_dir;   ///< --export DIR (empty: no plot export)
  QString report_path;  ///< --report FILE.pdf|FILE.html (empty: no report)
  QString frames;       ///< --frames LIST; empty means all (export) or the paper's (report)
  QStringList formats{QStringLiteral("png")};  ///< png, svg, pdf, csv
  QStringList panels{QStringLiteral("scan"), QStringLiteral("forces"), QStringLiteral("room")};
  QSize size{900, 560};  ///< logical pixels (also PDF and SVG points)
  QString style_path;    ///< --style FILE.json (empty: the screen style)
  /// --size / --format not given: the style's figure size and formats where it has them.
  bool size_from_style = false;
  bool formats_from_style = false;
  /// --dpi: the PNGs' resolution (0: not given; the paper style's default is 600, else the
  /// screen's). The figure keeps its size in points; only its pixels grow.
  double dpi = 0.0;
};

/// "--dpi N": a number from 50 to 2400; throws apfm::Error naming the option.
double parseDpi(const QString& text);
/// The PNG resolution of an export: `dpi` when given, else 600 for the paper style, else 0 (the
/// screen's).
double pngDpi(double dpi, const QString& style_name);

/// Splits "a,b" lists and "WxH" sizes and checks names; throws apfm::Error naming the option
/// ("--format: unknown format 'gif' (png, svg, pdf, csv)").
QStringList parseNameList(const QString& option, const QString& text, const QStringList& known);
QSize parseSize(const QString& text);

}  // namespace apfm::plotter
