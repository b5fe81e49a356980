#include "panels/panel.h"

#include <QDockWidget>
#include <QEvent>
#include <QToolBar>
#include <QVBoxLayout>

#include "run_model.h"

namespace apfm::plotter {

Panel::Panel(RunModel* model, const QString& title, QWidget* parent)
    : QWidget(parent), model_(model), title_(title), layout_(new QVBoxLayout(this)) {
  layout_->setContentsMargins(0, 0, 0, 0);
  layout_->setSpacing(0);
  connect(model_, &RunModel::runChanged, this, [this] {
    showRun();
    showComparison();
  });
  connect(model_, &RunModel::comparisonChanged, this, [this] { showComparison(); });
  connect(model_, &RunModel::frameChanged, this, [this] { showFrame(); });
  connect(model_, &RunModel::framesAppended, this, [this] { showAppended(); });
}

void Panel::setTheme(const Theme& theme) {
  theme_ = theme;
  drawn_theme_ = style_.chartTheme(theme_);
  restyle();
  showFrame();
}

void Panel::setFigureStyle(const FigureStyle& style) {
  style_ = style;
  drawn_theme_ = style_.chartTheme(theme_);
  restyle();
  showRun();
  showFrame();
}

QToolBar* Panel::toolBar() {
  if (!toolbar_) {
    toolbar_ = new QToolBar(this);
    toolbar_->setIconSize(QSize(16, 16));
    toolbar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    layout_->insertWidget(0, toolbar_);
  }
  return toolbar_;
}

bool Panel::isOnScreen() const { return isVisible() && !visibleRegion().isEmpty(); }

bool Panel::event(QEvent* event) {
  if (event->type() == QEvent::ParentChange) {
    disconnect(dock_shown_);
    QWidget* above = parentWidget();
    while (above && !qobject_cast<QDockWidget*>(above)) above = above->parentWidget();
    // A dock's tab raised emits visibilityChanged(true) and no show event for its content.
    if (auto* dock = qobject_cast<QDockWidget*>(above)) {
      dock_shown_ = connect(dock, &QDockWidget::visibilityChanged, this, [this](bool shown) {
        if (shown) cameOnScreen();
      });
    }
  }
  return QWidget::event(event);
}

QImage Panel::renderImage(const QSize& size) {
  catchUp();
  if (!isVisible()) {
    resize(size);
    // A hidden widget gets its layout and resize events only when asked; grab() would otherwise
    // draw the children at their old (often zero) sizes.
    if (layout()) layout()->activate();
  }
  return grab().toImage();
}

}  // namespace apfm::plotter
