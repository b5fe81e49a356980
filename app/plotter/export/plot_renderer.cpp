#include "export/plot_renderer.h"

#include <QCoreApplication>
#include <QLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QPicture>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QToolBar>
#include <algorithm>

#include "apfm/error.h"
#include "panels/forces_panel.h"
#include "panels/room_panel.h"
#include "panels/scan_panel.h"

namespace {

/// The toolbar holds the panel's interactive switches; a figure shows the plot alone.
void hideToolBars(Panel& panel) {
  for (QToolBar* bar : panel.findChildren<QToolBar*>()) bar->hide();
}

void layOut(Panel& panel, const QSize& size) {
  panel.resize(size);
  if (panel.layout()) panel.layout()->activate();
}

[[noreturn]] void fail(const QString& path, const QString& why) {
  throw apfm::Error(path.toStdString() + ": " + why.toStdString());
}

void commit(QSaveFile& file, const QString& path) {
  if (!file.commit()) fail(path, QStringLiteral("cannot write: ") + file.errorString());
}

void openSave(QSaveFile& file, const QString& path) {
  if (!file.open(QIODevice::WriteOnly)) {
    fail(path, QStringLiteral("cannot write: ") + file.errorString());
  }
}

}  // namespace

PlotRenderer::PlotRenderer(RunModel* model)
    : scan_(std::make_unique<ScanPanel>(model)),
      forces_(std::make_unique<ForcesPanel>(model)),
      room_(std::make_unique<RoomPanel>(model)) {
  for (Panel* p : {scan_.get(), forces_.get(), room_.get()}) {
    p->setAttribute(Qt::WA_DontShowOnScreen);
    p->setTheme(Theme::light());
    hideToolBars(*p);
  }
}

PlotRenderer::~PlotRenderer() = default;

QStringList PlotRenderer::panelNames() {
  return {QStringLiteral("scan"), QStringLiteral("forces"), QStringLiteral("room")};
}

Panel* PlotRenderer::panel(const QString& name) const {
  if (name == QLatin1String("scan")) return scan_.get();
  if (name == QLatin1String("forces")) return forces_.get();
  if (name == QLatin1String("room")) return room_.get();
  throw apfm::Error("unknown panel: " + name.toStdString());
}

int PlotRenderer::resolution() const { return scan_->logicalDpiX(); }

QImage PlotRenderer::image(const QString& name, const QSize& size) {
  return panel(name)->renderImage(size);
}

void PlotRenderer::paint(const QString& name, const QSize& size, QPainter& painter,
                         const QRectF& target) {
  Panel* p = panel(name);
  // Charts lay out their legends through posted events after a resize: a raster pass at the
  // size, then the posted events, leave the panel exactly as on screen before the vector pass.
  p->renderImage(size);
  QCoreApplication::sendPostedEvents();
  layOut(*p, size);
  painter.save();
  const double scale = std::min(target.width() / size.width(), target.height() / size.height());
  painter.translate(target.topLeft());
  painter.scale(scale, scale);
  // QWidget::render sends the pending resize events and paints through the painter's device,
  // so the charts and the room stay vector graphics on SVG and PDF.
  // Recorded at the origin first: legends clip in untranslated coordinates and lose entries
  // when drawn straight at an offset.
  QPicture picture;
  {
    QPainter recorder(&picture);
    p->render(&recorder, QPoint(), QRegion(),
              QWidget::DrawChildren | QWidget::DrawWindowBackground);
  }
  painter.drawPicture(0, 0, picture);
  painter.restore();
}

void PlotRenderer::writePng(const QString& name, const QSize& size, const QString& path) {
  const QImage picture = image(name, size);
  QSaveFile file(path);
  openSave(file, path);
  if (!picture.save(&file, "PNG")) fail(path, QStringLiteral("cannot encode the PNG"));
  commit(file, path);
}

void PlotRenderer::writeSvg(const QString& name, const QSize& size, const QString& path) {
  QSaveFile file(path);
  openSave(file, path);
  QSvgGenerator svg;
  svg.setOutputDevice(&file);
  svg.setSize(size);
  svg.setViewBox(QRect(QPoint(0, 0), size));
  svg.setTitle(name);
  svg.setResolution(resolution());
  {
    QPainter painter(&svg);
    paint(name, size, painter, QRectF(QPointF(0, 0), QSizeF(size)));
  }
  commit(file, path);
}

void PlotRenderer::writePdf(const QString& name, const QSize& size, const QString& path) {
  QSaveFile file(path);
  openSave(file, path);
  {
    QPdfWriter pdf(&file);
    // One device pixel per logical pixel: the page is the plot's size, at the screen's dpi.
    pdf.setResolution(resolution());
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    const QSizeF points = QSizeF(size) * 72.0 / resolution();
    pdf.setPageSize(QPageSize(points, QPageSize::Point, QString(), QPageSize::ExactMatch));
    pdf.setTitle(name);
    QPainter painter(&pdf);
    paint(name, size, painter, QRectF(QPointF(0, 0), QSizeF(size)));
  }
  commit(file, path);
}
