#pragma once

#include <QImage>
#include <QMap>
#include <QRectF>
#include <QSize>
#include <QString>
#include <QStringList>
#include <memory>
class QPainter;

namespace apfm::plotter {

class ForcesPanel;
class Panel;
struct FigureStyle;
class RunModel;

/// Draws the plotter's own panels (the exportable rows of panelTable()) off screen for the exporter
/// and the report, so that an exported plot is the panel the window shows, without its toolbar.
/// Raster output grabs the widget; SVG and PDF paint it on a vector device.
class PlotRenderer {
 public:
  /// The panels follow `model` (its current frame is what they draw).
  explicit PlotRenderer(RunModel* model);
  ~PlotRenderer();
  PlotRenderer(const PlotRenderer&) = delete;
  PlotRenderer& operator=(const PlotRenderer&) = delete;

  /// Every panel draws in `style` from now on (with the light theme's colours where the style
  /// keeps the theme's).
  void setFigureStyle(const FigureStyle& style);

  /// The panel names the exporter accepts, in the order files are written.
  static QStringList panelNames();
  /// The panel drawn for `name`; throws apfm::Error for a name that is not exportable.
  Panel* panel(const QString& name) const;

  /// The forces panel itself (a comparison report overlays other runs on it).
  ForcesPanel* forcesPanel() const;

  /// Dots per inch of the widgets' logical pixels. Vector devices use it so that text measures
  /// as on screen (at 72 dpi the legends' texts are laid out too wide and dropped).
  int resolution() const;

  /// `name` drawn at `size` (logical pixels), or at the taller size the panel needs to show
  /// everything (Panel::figureSize: the Series panel's charts); likewise the writers below.
  QImage image(const QString& name, const QSize& size);
  /// `name` laid out at `size` and painted into `target` of `painter` (scaled to fit).
  void paint(const QString& name, const QSize& size, QPainter& painter, const QRectF& target);

  /// Written through FigureWriter (the one checked-write path); throw apfm::Error "<path>: <why>"
  /// when the file cannot be made.
  void writePng(const QString& name, const QSize& size, const QString& path);
  /// The same at `dpi` (0: the screen's): laid out at `size`, drawn with dpi / resolution()
  /// pixels a logical pixel, so that a print figure has the pixels its size in points needs.
  void writePng(const QString& name, const QSize& size, const QString& path, double dpi);
  /// `name` laid out at `size` and drawn at `dpi` (resolution() or less: image()).
  QImage image(const QString& name, const QSize& size, double dpi);
  void writeSvg(const QString& name, const QSize& size, const QString& path);
  void writePdf(const QString& name, const QSize& size, const QString& path);

 private:
  QMap<QString, std::shared_ptr<Panel>> panels_;
};

}  // namespace apfm::plotter
