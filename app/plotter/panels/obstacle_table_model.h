#pragma once

#include <QAbstractTableModel>
#include <vector>

#include "apfm/obstacle.h"

namespace apfm::plotter {

/// The obstacles of the current frame as a table: centre (°), width (°), distance (m), sigma
/// (°) and amplitude, one row per obstacle in the frame's order. A view asks only for the rows
/// it shows, so a frame switch costs the same with 2 obstacles or 200 (a table of items made
/// five items per obstacle at every switch: a noisy scan's fifty were a millisecond).
class ObstacleTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  using QAbstractTableModel::QAbstractTableModel;

  /// Shows `obstacles` (robot frame: angles in radians, distance in metres).
  void setObstacles(const std::vector<apfm::Obstacle>& obstacles);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  std::vector<apfm::Obstacle> obstacles_;
};

}  // namespace apfm::plotter
