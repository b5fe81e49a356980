#pragma once

#include <QImage>
#include <QSize>
#include <QWidget>

#include "figure_style.h"
#include "theme.h"

class QToolBar;
class QVBoxLayout;

namespace apfm::plotter {

class RunModel;

/// What every dock of the plotter shares: it observes one RunModel, follows its current frame,
/// takes the program's theme, and can draw itself into an image when it is not on screen (the
/// exporter renders the very widgets the window shows).
class Panel : public QWidget {
  Q_OBJECT

 public:
  Panel(RunModel* model, const QString& title, QWidget* parent = nullptr);

  RunModel* model() const { return model_; }
  QString title() const { return title_; }
  /// The colours drawn with: the program's theme, or the style's black on white when the style
  /// has its own palette.
  const Theme& theme() const { return drawn_theme_; }
  void setTheme(const Theme& theme);
  const FigureStyle& figureStyle() const { return style_; }
  /// Fonts, lines, markers, palette, legend, grid and axis ranges of every figure of the panel.
  void setFigureStyle(const FigureStyle& style);
  /// Points to this panel's logical pixels.
  double px(double pt) const { return FigureStyle::px(pt, logicalDpiX()); }

  /// Whether any of the panel is on screen: shown, and not a dock's tab behind another (Qt moves
  /// such a tab out of the window rather than hiding it, so isVisible() stays true).
  bool isOnScreen() const;
  /// The panel drawn at `size` (logical pixels) whether or not it is shown.
  QImage renderImage(const QSize& size);
  /// The small toolbar above the content (created on first use).
  QToolBar* toolBar();
  /// While on, the panel draws for a vector device (SVG, PDF): everything as paths and text,
  /// no images (PlotRenderer::paint turns it on around its vector pass).
  virtual void setVectorOutput(bool /*on*/) {}
  /// The size a figure of this panel is drawn at when `asked` is asked for: that size, or taller
  /// where the panel needs more height to show everything (the Series panel's stacked charts).
  virtual QSize figureSize(const QSize& asked) const { return asked; }

 protected:
  /// The content goes here, below the toolbar.
  QVBoxLayout* contentLayout() const { return layout_; }
  /// Redraws for the model's current frame.
  virtual void showFrame() = 0;
  /// A new run replaced the old one (before showFrame is called for it).
  virtual void showRun() {}
  /// Frames were added at the end (a live run); the current frame may be unchanged.
  virtual void showAppended() {}
  /// The compared runs changed (RunModel::comparisonChanged), and after a new run; showFrame
  /// follows.
  virtual void showComparison() {}
  /// Colours changed; showFrame is called afterwards.
  virtual void restyle() = 0;
  /// Whatever the panel held back while hidden, brought up to the model before it is drawn.
  virtual void catchUp() {}
  /// The panel's dock came to the front of its tabs (or was shown): what it held back while off
  /// screen is due now.
  virtual void cameOnScreen() {}
  bool event(QEvent* event) override;

 private:
  RunModel* model_;
  QString title_;
  Theme theme_ = Theme::light();
  FigureStyle style_ = FigureStyle::screen();
  Theme drawn_theme_ = Theme::light();
  QVBoxLayout* layout_;
  QToolBar* toolbar_ = nullptr;
  QMetaObject::Connection dock_shown_;  ///< to the enclosing dock's visibilityChanged
};

}  // namespace apfm::plotter
