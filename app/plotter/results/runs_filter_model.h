#pragma once

#include <QSortFilterProxyModel>
#include <QString>

namespace apfm::plotter {

/// The runs of a results table as shown: sorted by any column (numbers as numbers: each item's
/// Qt::UserRole holds the value sorted by) and filtered by world (a part of its name, any case),
/// method and status. The source model's columns 0, 2 and 3 are room, method and status.
class RunsFilterModel : public QSortFilterProxyModel {
  Q_OBJECT

 public:
  static constexpr int kRoomColumn = 0;
  static constexpr int kMethodColumn = 2;
  static constexpr int kStatusColumn = 3;

  explicit RunsFilterModel(QObject* parent = nullptr);

  /// A part of the world's name; "" shows every world.
  void setRoomFilter(const QString& text);
  /// One method (or status) exactly; "" shows all.
  void setMethodFilter(const QString& method);
  void setStatusFilter(const QString& status);

 protected:
  bool filterAcceptsRow(int source_row, const QModelIndex& source_parent) const override;

 private:
  QString room_;
  QString method_;
  QString status_;
};

}  // namespace apfm::plotter
