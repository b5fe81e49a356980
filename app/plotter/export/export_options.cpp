#include "export/export_options.h"

#include "apfm/error.h"

namespace apfm::plotter {

QStringList parseNameList(const QString& option, const QString& text, const QStringList& known) {
  // "--panels" -> "panel", "--format" -> "format"
  const std::string noun =
      option.mid(2).chopped(option.endsWith(QLatin1Char('s')) ? 1 : 0).toStdString();
  QStringList names;
  for (const QString& item : text.split(QLatin1Char(','))) {
    const QString name = item.trimmed().toLower();
    if (!known.contains(name)) {
      throw apfm::Error(option.toStdString() + ": unknown " + noun + " '" + item.toStdString() +
                        "' (" + known.join(QStringLiteral(", ")).toStdString() + ")");
    }
    if (!names.contains(name)) names << name;
  }
  return names;
}

QSize parseSize(const QString& text) {
  const QStringList parts = text.toLower().split(QLatin1Char('x'));
  bool width_ok = false;
  bool height_ok = false;
  const int width = parts.size() == 2 ? parts[0].toInt(&width_ok) : 0;
  const int height = parts.size() == 2 ? parts[1].toInt(&height_ok) : 0;
  // Above 10000 pixels a side an image is most likely a typo and would take gigabytes.
  if (!width_ok || !height_ok || width < 50 || height < 50 || width > 10000 || height > 10000) {
    throw apfm::Error("--size: not WIDTHxHEIGHT with sides from 50 to 10000: '" +
                      text.toStdString() + "'");
  }
  return {width, height};
}

double parseDpi(const QString& text) {
  bool ok = false;
  const double dpi = text.toDouble(&ok);
  // Past 2400 dpi an 85 mm figure is 8,000 pixels a side: a typo rather than a printer.
  if (!ok || !(dpi >= 50.0 && dpi <= 2400.0)) {
    throw apfm::Error("--dpi: not a resolution from 50 to 2400: '" + text.toStdString() + "'");
  }
  return dpi;
}

double pngDpi(double dpi, const QString& style_name) {
  if (dpi > 0.0) return dpi;
  return style_name == QLatin1String("paper") ? 600.0 : 0.0;
}

}  // namespace apfm::plotter
