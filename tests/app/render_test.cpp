#include <QChart>
#include <QImage>
#include <QTest>

#include "apfm/forces_file.h"
#include "apfm/run.h"
#include "panels/forces_panel.h"
#include "panels/room_panel.h"
#include "panels/scan_panel.h"
#include "run_model.h"
#include "test_support.h"

namespace apfm::plotter {

/// The panels draw when they are not on screen (what the exporter relies on), and their text
/// really renders: fonts are found and the title is not an empty band.
class RenderTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void hiddenPanelsRenderWithText_data();
  void hiddenPanelsRenderWithText();
  void roomPanelDrawsTheScan();
  void roomPanelDrawsARecording();

 private:
  RunModel model_;
};

void RenderTest::initTestCase() {
  model_.setRun(apfm::readForcesFile(APFM_SAMPLES_DIR "/paper_node/paper_node_small.json"),
                QStringLiteral("paper_node_small.json"));
  QCOMPARE(model_.frameCount(), 4);
}

void RenderTest::hiddenPanelsRenderWithText_data() {
  QTest::addColumn<QString>("panel");
  QTest::addColumn<QString>("theme");
  for (const char* theme : {"light", "dark"}) {
    QTest::newRow(qPrintable(QStringLiteral("forces-%1").arg(theme))) << "forces" << theme;
    QTest::newRow(qPrintable(QStringLiteral("scan-%1").arg(theme))) << "scan" << theme;
    QTest::newRow(qPrintable(QStringLiteral("polar-%1").arg(theme))) << "polar" << theme;
  }
}

void RenderTest::hiddenPanelsRenderWithText() {
  QFETCH(QString, panel);
  QFETCH(QString, theme);
  std::unique_ptr<ChartPanel> widget;
  QList<QColor> colours;
  const Theme t = Theme::byName(theme);
  if (panel == QLatin1String("forces")) {
    widget = std::make_unique<ForcesPanel>(&model_);
    colours = {t.repulsive, t.total};
  } else {
    auto scan = std::make_unique<ScanPanel>(&model_);
    scan->setPolar(panel == QLatin1String("polar"));
    colours = {t.scan};
    widget = std::move(scan);
  }
  widget->setTheme(t);
  model_.setCurrentIndex(1);
  QVERIFY(!widget->isVisible());
  const QImage image = widget->renderImage(QSize(800, 500));
  QCOMPARE(image.size(), QSize(800, 500) * image.devicePixelRatio());
  // The title sits centred at the top of the chart, below the panel's toolbar.
  const int toolbar = widget->height() - widget->currentChart()->size().toSize().height();
  const QRect title_area(250, toolbar + 4, 300, 30);
  QVERIFY2(inkPixels(image, title_area, t.plot_background) > 40, "no title text rendered");
  for (const QColor& colour : colours) {
    QVERIFY2(hasColour(image, colour), qPrintable(colour.name()));
  }
  // The same area with the title drawn in the background colour is blank: what was counted
  // above was the title's text, not a series or an axis.
  widget->currentChart()->setTitleBrush(t.plot_background);
  const QImage untitled = widget->renderImage(QSize(800, 500));
  QVERIFY(inkPixels(untitled, title_area, t.plot_background) < 5);
}

void RenderTest::roomPanelDrawsTheScan() {
  RoomPanel room(&model_);
  room.setTheme(Theme::light());
  model_.setCurrentIndex(0);
  const QImage image = room.renderImage(QSize(600, 600));
  QVERIFY(hasColour(image, Theme::light().obstacle_points));
}

void RenderTest::roomPanelDrawsARecording() {
  // A recording of three frames in a 4 x 2 m room with one cylinder.
  apfm::Run run;
  run.meta = apfm::RecordingMeta{};
  run.meta->room =
      nlohmann::json::parse(R"({"room": {"width": 4, "height": 2}, "start": {"x": -1, "y": 0},
      "obstacles": [{"type": "cylinder", "x": 1.0, "y": 0.0, "radius": 0.3}]})");
  for (int i = 0; i < 3; ++i) {
    apfm::Frame frame;
    frame.pose_world = apfm::Pose2D{-1.0 + 0.1 * i, 0.0, 0.0};
    frame.safe_angle_deg = i == 1 ? 20.0 : 0.0;
    frame.total = {{0.0, 1.0}};
    run.frames.push_back(frame);
  }
  RunModel model;
  RoomPanel room(&model);
  const Theme light = Theme::light();
  room.setTheme(light);
  model.setRun(run, QStringLiteral("recording"));
  QCOMPARE(room.pathPointCount(), 1);
  model.setCurrentIndex(2);
  QCOMPARE(room.pathPointCount(), 3);
  const QImage image = room.renderImage(QSize(600, 400));
  QVERIFY2(hasColour(image, light.wall), "no walls");
  QVERIFY2(hasColour(image, light.shape_fill), "no obstacle");
  QVERIFY2(hasColour(image, light.path), "no path");
  QVERIFY2(hasColour(image, light.heading), "no heading vector for the frame that turned");
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::RenderTest)
#include "render_test.moc"
