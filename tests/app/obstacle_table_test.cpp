#include <QAbstractItemModel>
#include <QTableView>
#include <QTest>
#include <cmath>

#include "main_window.h"
#include "panels/frame_details_panel.h"
#include "panels/obstacle_table_model.h"
#include "run_model.h"
#include "test_support.h"

namespace apfm::plotter {

namespace {

apfm::Obstacle obstacle(double centre_deg, double width_deg, double distance_m) {
  apfm::Obstacle o;
  o.center_rad = centre_deg * M_PI / 180.0;
  o.width_rad = width_deg * M_PI / 180.0;
  o.distance_m = distance_m;
  o.sigma_rad = width_deg * M_PI / 360.0;
  o.amplitude = 1.0 / distance_m;
  return o;
}

QString cell(const QAbstractItemModel& model, int row, int column) {
  return model.data(model.index(row, column), Qt::DisplayRole).toString();
}

}  // namespace

/// The frame details' obstacle table: a model the view asks for the rows it shows, so that a
/// frame switch costs the same whatever the number of obstacles.
class ObstacleTableTest : public QObject {
  Q_OBJECT

 private slots:
  void rowsAreTheObstaclesInOrder();
  void aNewFrameReplacesEveryRow();
  void theDetailsPanelShowsTheFramesObstacles();
};

void ObstacleTableTest::rowsAreTheObstaclesInOrder() {
  ObstacleTableModel model;
  QCOMPARE(model.rowCount(), 0);
  QCOMPARE(model.columnCount(), 5);
  model.setObstacles({obstacle(-131.5, 44.0, 0.9364), obstacle(30.0, 37.0, 0.5834)});
  QCOMPARE(model.rowCount(), 2);
  QCOMPARE(cell(model, 0, 0), QStringLiteral("-131.5"));
  QCOMPARE(cell(model, 0, 1), QStringLiteral("44.0"));
  QCOMPARE(cell(model, 0, 2), QStringLiteral("0.936"));
  QCOMPARE(cell(model, 0, 3), QStringLiteral("22.00"));
  QCOMPARE(cell(model, 1, 4), QStringLiteral("1.714"));
  QCOMPARE(model.headerData(2, Qt::Horizontal, Qt::DisplayRole).toString(),
           QStringLiteral("distance (m)"));
  QCOMPARE(model.data(model.index(0, 0), Qt::TextAlignmentRole).toInt(),
           static_cast<int>(Qt::AlignRight | Qt::AlignVCenter));
  QVERIFY(!model.data(model.index(5, 0), Qt::DisplayRole).isValid());
}

void ObstacleTableTest::aNewFrameReplacesEveryRow() {
  ObstacleTableModel model;
  int resets = 0;
  connect(&model, &QAbstractItemModel::modelReset, this, [&resets] { ++resets; });
  std::vector<apfm::Obstacle> many;
  for (int i = 0; i < 200; ++i) many.push_back(obstacle(-179.0 + i * 1.7, 1.0, 0.5 + i * 0.01));
  model.setObstacles(many);
  QCOMPARE(model.rowCount(), 200);
  QCOMPARE(cell(model, 199, 2), QStringLiteral("2.490"));
  model.setObstacles({obstacle(10.0, 5.0, 2.0)});
  QCOMPARE(model.rowCount(), 1);
  QCOMPARE(cell(model, 0, 0), QStringLiteral("10.0"));
  QCOMPARE(resets, 2);
}

void ObstacleTableTest::theDetailsPanelShowsTheFramesObstacles() {
  MainWindow window;
  QVERIFY(loadAndWait(window, QStringLiteral(APFM_SAMPLES_DIR "/runs/paper_room.json")));
  const QAbstractItemModel* table = window.detailsPanel()->obstaclesTable()->model();
  const apfm::Frame* frame = window.model()->currentFrame();
  QVERIFY(frame && frame->obstacles);
  QCOMPARE(table->rowCount(), static_cast<int>(frame->obstacles->size()));
  QCOMPARE(cell(*table, 0, 2), QString::number(frame->obstacles->front().distance_m, 'f', 3));
  window.model()->setCurrentIndex(window.model()->frameCount() - 1);
  const apfm::Frame* last = window.model()->currentFrame();
  QCOMPARE(table->rowCount(), static_cast<int>(last->obstacles->size()));
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::ObstacleTableTest)
#include "obstacle_table_test.moc"
