#pragma once

#include <QWidget>
#include <cstddef>
#include <vector>

namespace apfm::plotter {

class RunModel;

/// A thin strip under the timeline that marks the frames whose safe direction changes when a
/// recorded run is re-solved with other parameters (what-if). A click moves to the nearest
/// marked frame. Empty (and hidden) when nothing is compared.
class ChangedFramesStrip : public QWidget {
  Q_OBJECT

 public:
  explicit ChangedFramesStrip(RunModel* model, QWidget* parent = nullptr);

  /// `changed` are frame indices of the model's run; an empty list clears the marks.
  void setChangedFrames(std::vector<std::size_t> changed);
  const std::vector<std::size_t>& changedFrames() const { return changed_; }

  QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  double xOf(std::size_t frame) const;

  RunModel* model_;
  std::vector<std::size_t> changed_;
};

}  // namespace apfm::plotter
