#include "panels/obstacle_table_model.h"

#include "apfm/angles.h"
#include "fixed_text.h"

namespace apfm::plotter {

namespace {

constexpr int kColumns = 5;

}  // namespace

void ObstacleTableModel::setObstacles(const std::vector<apfm::Obstacle>& obstacles) {
  beginResetModel();
  obstacles_ = obstacles;
  endResetModel();
}

int ObstacleTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(obstacles_.size());
}

int ObstacleTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumns;
}

QVariant ObstacleTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount() || index.column() >= kColumns) return {};
  if (role == Qt::TextAlignmentRole) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole) return {};
  const apfm::Obstacle& o = obstacles_[static_cast<std::size_t>(index.row())];
  switch (index.column()) {
    case 0:
      return fixedText(apfm::radToDeg(o.center_rad), 1);
    case 1:
      return QString::number(apfm::radToDeg(o.width_rad), 'f', 1);
    case 2:
      return QString::number(o.distance_m, 'f', 3);
    case 3:
      return QString::number(apfm::radToDeg(o.sigma_rad), 'f', 2);
    default:
      return QString::number(o.amplitude, 'f', 3);
  }
}

QVariant ObstacleTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case 0:
      return tr("centre (°)");
    case 1:
      return tr("width (°)");
    case 2:
      return tr("distance (m)");
    case 3:
      return tr("sigma (°)");
    case 4:
      return tr("amplitude");
    default:
      return {};
  }
}

}  // namespace apfm::plotter
