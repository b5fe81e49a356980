#include "panels/chart_context_menu.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGraphicsView>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSettings>
#include <exception>

#include "error_line.h"
#include "figure_writer.h"
#include "panels/panel.h"

namespace apfm::plotter {

namespace {

/// A right drag shorter than this is a click (the menu); longer, a pan.
constexpr int kClickPixels = 4;
/// Copy image and PNG exports: device pixels a logical pixel.
constexpr double kImageScale = 2.0;

Panel* panelOf(QWidget* widget) {
  for (QWidget* w = widget; w; w = w->parentWidget()) {
    if (auto* panel = qobject_cast<Panel*>(w)) return panel;
  }
  return nullptr;
}

QColor backgroundOf(QGraphicsView* view) {
  if (Panel* panel = panelOf(view)) return panel->theme().plot_background;
  if (view->backgroundBrush().style() != Qt::NoBrush) return view->backgroundBrush().color();
  return view->palette().color(QPalette::Base);
}

/// While alive, the panel of `view` draws for a vector device (markers as paths).
class VectorOutput {
 public:
  VectorOutput(QWidget* view, bool on) : panel_(on ? panelOf(view) : nullptr) {
    if (!panel_) return;
    panel_->setVectorOutput(true);
    QCoreApplication::sendPostedEvents();
  }
  ~VectorOutput() {
    if (panel_) panel_->setVectorOutput(false);
  }
  VectorOutput(const VectorOutput&) = delete;
  VectorOutput& operator=(const VectorOutput&) = delete;

 private:
  Panel* panel_;
};

}  // namespace

ChartContextMenu::ChartContextMenu(QGraphicsView* view)
    : QObject(view),
      view_(view),
      viewport_(view->viewport()),
      export_(new QAction(tr("Export this chart…"), this)),
      copy_(new QAction(tr("Copy image"), this)) {
  setObjectName(QStringLiteral("chartContextMenu"));
  export_->setToolTip(tr("Write this chart as it is drawn now to a PNG, SVG or PDF file"));
  copy_->setToolTip(tr("Put this chart as it is drawn now on the clipboard"));
  connect(export_, &QAction::triggered, this, &ChartContextMenu::chooseExport);
  connect(copy_, &QAction::triggered, this, &ChartContextMenu::copyImage);
  viewport_->installEventFilter(this);
}

ChartContextMenu* ChartContextMenu::of(const QGraphicsView* view) {
  return view->findChild<ChartContextMenu*>(QStringLiteral("chartContextMenu"),
                                            Qt::FindDirectChildrenOnly);
}

QString ChartContextMenu::title() const {
  const Panel* panel = panelOf(view_);
  QString name = panel ? panel->title() : view_->window()->windowTitle();
  if (name.isEmpty()) name = QStringLiteral("chart");
  return name;
}

QImage ChartContextMenu::image() const {
  return FigureWriter::widgetImage(*view_, kImageScale, backgroundOf(view_));
}

void ChartContextMenu::exportTo(const QString& path) const {
  const QString format = QFileInfo(path).suffix().toLower();
  FigureWriter::checkFormats({format}, QStringLiteral("figures"));
  const VectorOutput vector(view_, format != QLatin1String("png"));
  FigureWriter::writeWidget(path, *view_, kImageScale, backgroundOf(view_), title());
}

void ChartContextMenu::copyImage() const { QGuiApplication::clipboard()->setImage(image()); }

void ChartContextMenu::chooseExport() {
  QSettings settings;
  const QString folder =
      settings.value(QStringLiteral("exportFolder"), QDir::homePath()).toString();
  QString name = title().toLower();
  name.replace(QLatin1Char(' '), QLatin1Char('_'));
  QString filter;
  QString path = QFileDialog::getSaveFileName(
      view_, tr("Export this chart"), QDir(folder).filePath(name + QStringLiteral(".png")),
      tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"), &filter);
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) {
    path += filter.startsWith(QLatin1String("SVG"))   ? QStringLiteral(".svg")
            : filter.startsWith(QLatin1String("PDF")) ? QStringLiteral(".pdf")
                                                      : QStringLiteral(".png");
  }
  settings.setValue(QStringLiteral("exportFolder"), QFileInfo(path).absolutePath());
  try {
    exportTo(path);
  } catch (const std::exception& e) {
    QMessageBox::warning(view_, tr("Cannot export the chart"),
                         errorLine(QString::fromStdString(e.what())));
  }
}

void ChartContextMenu::showMenu(const QPoint& viewport_pos) {
  QMenu menu(view_);
  menu.addAction(export_);
  menu.addAction(copy_);
  menu.exec(view_->viewport()->mapToGlobal(viewport_pos));
}

bool ChartContextMenu::eventFilter(QObject* watched, QEvent* event) {
  if (watched != viewport_) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() == Qt::RightButton) {
        press_ = mouse->position().toPoint();
        right_down_ = true;
        pending_ = false;
      }
      return false;
    }
    case QEvent::ContextMenu: {
      auto* menu_event = static_cast<QContextMenuEvent*>(event);
      if (menu_event->reason() == QContextMenuEvent::Mouse && right_down_) {
        // On the platforms that send it at the press, the release tells a click from a pan.
        pending_ = true;
        return true;
      }
      showMenu(menu_event->pos());
      return true;
    }
    case QEvent::MouseButtonRelease: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::RightButton) return false;
      right_down_ = false;
      if (!pending_) return false;
      pending_ = false;
      const QPoint at = mouse->position().toPoint();
      if ((at - press_).manhattanLength() <= kClickPixels) showMenu(at);
      return false;
    }
    default:
      return false;
  }
}

}  // namespace apfm::plotter
