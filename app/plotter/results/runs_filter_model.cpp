#include "results/runs_filter_model.h"

namespace apfm::plotter {

RunsFilterModel::RunsFilterModel(QObject* parent) : QSortFilterProxyModel(parent) {
  setSortRole(Qt::UserRole);
}

void RunsFilterModel::setRoomFilter(const QString& text) {
  room_ = text.trimmed();
  invalidateFilter();
}

void RunsFilterModel::setMethodFilter(const QString& method) {
  method_ = method;
  invalidateFilter();
}

void RunsFilterModel::setStatusFilter(const QString& status) {
  status_ = status;
  invalidateFilter();
}

bool RunsFilterModel::filterAcceptsRow(int source_row, const QModelIndex& source_parent) const {
  const auto text = [&](int column) {
    return sourceModel()->index(source_row, column, source_parent).data().toString();
  };
  if (!room_.isEmpty() && !text(kRoomColumn).contains(room_, Qt::CaseInsensitive)) return false;
  if (!method_.isEmpty() && text(kMethodColumn) != method_) return false;
  return status_.isEmpty() || text(kStatusColumn) == status_;
}

}  // namespace apfm::plotter
