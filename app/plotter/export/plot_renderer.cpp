#include "export/plot_renderer.h"

#include <QCoreApplication>
#include <QLayout>
#include <QPainter>
#include <QToolBar>
#include <algorithm>
#include <cmath>

#include "apfm/error.h"
#include "figure_writer.h"
#include "panels/forces_panel.h"
#include "panels/panel.h"
#include "panels/panel_table.h"

namespace apfm::plotter {

namespace {

/// The toolbar holds the panel's interactive switches; a figure shows the plot alone.
void hideToolBars(Panel& panel) {
  for (QToolBar* bar : panel.findChildren<QToolBar*>()) bar->hide();
}

void layOut(Panel& panel, const QSize& size) {
  panel.resize(size);
  if (panel.layout()) panel.layout()->activate();
}

}  // namespace

PlotRenderer::PlotRenderer(RunModel* model) {
  for (const PanelSpec& spec : panelTable()) {
    if (!spec.exportable) continue;
    std::shared_ptr<Panel> p(spec.make(model, nullptr));
    p->setAttribute(Qt::WA_DontShowOnScreen);
    p->setTheme(Theme::light());
    hideToolBars(*p);
    panels_.insert(spec.name, p);
  }
}

PlotRenderer::~PlotRenderer() = default;

void PlotRenderer::setFigureStyle(const FigureStyle& style) {
  for (const auto& p : panels_) p->setFigureStyle(style);
}

QStringList PlotRenderer::panelNames() { return exportablePanelNames(); }

Panel* PlotRenderer::panel(const QString& name) const {
  Panel* p = panels_.value(name).get();
  if (!p) throw apfm::Error("unknown panel: " + name.toStdString());
  return p;
}

ForcesPanel* PlotRenderer::forcesPanel() const {
  return static_cast<ForcesPanel*>(panels_.value(QStringLiteral("forces")).get());
}

int PlotRenderer::resolution() const { return panels_.first()->logicalDpiX(); }

QImage PlotRenderer::image(const QString& name, const QSize& asked) {
  Panel* p = panel(name);
  const QSize size = p->figureSize(asked);
  // The charts lay their wrapping legends out through posted events after a resize: drawn at
  // once, a legend overlaps the axis title it has not yet made room for.
  p->renderImage(size);
  QCoreApplication::sendPostedEvents();
  return p->renderImage(size);
}

void PlotRenderer::paint(const QString& name, const QSize& size, QPainter& painter,
                         const QRectF& target) {
  Panel* p = panel(name);
  // Markers as paths, not as one image per point, for the vector devices this draws on.
  p->setVectorOutput(true);
  // Charts lay out their legends through posted events after a resize: a raster pass at the
  // size, then the posted events, leave the panel exactly as on screen before the vector pass.
  p->renderImage(size);
  QCoreApplication::sendPostedEvents();
  layOut(*p, size);
  painter.save();
  const double scale = std::min(target.width() / size.width(), target.height() / size.height());
  painter.translate(target.topLeft());
  painter.scale(scale, scale);
  FigureWriter::paintWidget(*p, painter);
  painter.restore();
  p->setVectorOutput(false);
}

void PlotRenderer::writePng(const QString& name, const QSize& size, const QString& path) {
  FigureWriter::writePng(path, image(name, size));
}

void PlotRenderer::writePng(const QString& name, const QSize& size, const QString& path,
                            double dpi) {
  FigureWriter::writePng(path, image(name, size, dpi));
}

QImage PlotRenderer::image(const QString& name, const QSize& asked, double dpi) {
  if (!(dpi > resolution())) return image(name, asked);
  Panel* p = panel(name);
  const QSize size = p->figureSize(asked);
  // Laid out as on screen first (legends settle through posted events), then drawn through a
  // scaled painter: text and lines are drawn at the finer pixels, not an image blown up.
  p->renderImage(size);
  QCoreApplication::sendPostedEvents();
  layOut(*p, size);
  QImage out = FigureWriter::widgetImage(*p, dpi / resolution(), p->theme().plot_background);
  const int per_metre = static_cast<int>(std::lround(dpi / 0.0254));
  out.setDotsPerMeterX(per_metre);
  out.setDotsPerMeterY(per_metre);
  return out;
}

void PlotRenderer::writeSvg(const QString& name, const QSize& asked, const QString& path) {
  const QSize size = panel(name)->figureSize(asked);
  FigureWriter::writeSvg(path, size, resolution(), name, [&](QPainter& painter) {
    paint(name, size, painter, QRectF(QPointF(0, 0), QSizeF(size)));
  });
}

void PlotRenderer::writePdf(const QString& name, const QSize& asked, const QString& path) {
  const QSize size = panel(name)->figureSize(asked);
  FigureWriter::writePdf(path, size, resolution(), name, [&](QPainter& painter) {
    paint(name, size, painter, QRectF(QPointF(0, 0), QSizeF(size)));
  });
}

}  // namespace apfm::plotter
