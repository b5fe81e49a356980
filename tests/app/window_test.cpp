#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <exception>
#include <string>

#include "apfm/bag/run_reader.h"
#include "apfm/forces_file.h"
#include "apfm/sim/room_loader.h"
#include "main_window.h"
#include "run_loader.h"
#include "run_model.h"
#include "test_support.h"
#include "timeline_widget.h"

namespace apfm::plotter {

namespace {

const QString kSmall = QStringLiteral(APFM_SAMPLES_DIR "/paper_node/paper_node_small.json");

/// A forces file of `frames` identical frames of three beams each.
QByteArray forcesFile(int frames) {
  QByteArray frame =
      R"({"repulsive":[{"angle":-1,"magnitude":1},{"angle":0,"magnitude":2},{"angle":1,"magnitude":3}],
          "attractive":[{"angle":0,"magnitude":0}],
          "total":[{"angle":-1,"magnitude":4},{"angle":0,"magnitude":2},{"angle":1,"magnitude":5}]})";
  QByteArray out = "{\"forces\": [";
  for (int i = 0; i < frames; ++i) out += (i ? "," : "") + frame;
  return out + "]}";
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& content) {
  const QString path = dir.filePath(name);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return {};
  file.write(content);
  return path;
}

}  // namespace

/// The window as a user drives it: keys on the timeline, a bad file, the saved layout.
class WindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName(QStringLiteral("APFM-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("apfm-plotter-tests"));
  }
  void timelineKeysMoveTheFrame();
  void steppingFramesDoesNotRelayoutTheWindow();
  void playbackStepsByScan();
  void everyClassOfBadInputGivesTheReadersMessage_data();
  void everyClassOfBadInputGivesTheReadersMessage();
  void docksCanBeClosedAndComeBack();
  void cancelledLoadKeepsThePreviousOne();
  void droppedFileOpensAndJoinsRecentFiles();
};

void WindowTest::timelineKeysMoveTheFrame() {
  QTemporaryDir dir;
  const QString path = writeFile(dir, QStringLiteral("thirty.json"), forcesFile(30));
  MainWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowActive(&window));
  QVERIFY(loadAndWait(window, path));
  RunModel* model = window.model();
  QCOMPARE(model->frameCount(), 30);
  QCOMPARE(model->currentIndex(), 0);
  QTest::keyClick(&window, Qt::Key_Right);
  QCOMPARE(model->currentIndex(), 1);
  QTest::keyClick(&window, Qt::Key_PageDown);
  QCOMPARE(model->currentIndex(), 11);
  QTest::keyClick(&window, Qt::Key_Left);
  QCOMPARE(model->currentIndex(), 10);
  QTest::keyClick(&window, Qt::Key_PageUp);
  QCOMPARE(model->currentIndex(), 0);
  QTest::keyClick(&window, Qt::Key_Left);  // stays at the first frame
  QCOMPARE(model->currentIndex(), 0);
  QTest::keyClick(&window, Qt::Key_End);
  QCOMPARE(model->currentIndex(), 29);
  QTest::keyClick(&window, Qt::Key_PageDown);  // stays at the last frame
  QCOMPARE(model->currentIndex(), 29);
  QTest::keyClick(&window, Qt::Key_Home);
  QCOMPARE(model->currentIndex(), 0);
  QTest::keyClick(&window, Qt::Key_Space);
  QVERIFY(window.timeline()->isPlaying());
  QTest::keyClick(&window, Qt::Key_Space);
  QVERIFY(!window.timeline()->isPlaying());
}

namespace {

/// Counts the layout requests that reach the window and its docks: each is a relayout of the
/// whole window (its menu bar, docks and panels).
class LayoutRequestCounter : public QObject {
 public:
  explicit LayoutRequestCounter(QWidget* window) : window_(window) {
    qApp->installEventFilter(this);
  }
  ~LayoutRequestCounter() override { qApp->removeEventFilter(this); }
  int count = 0;
  QStringList names;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::LayoutRequest &&
        (watched == window_ || qobject_cast<QDockWidget*>(watched))) {
      ++count;
      names << watched->objectName();
    }
    return false;
  }

 private:
  QWidget* window_;
};

}  // namespace

void WindowTest::steppingFramesDoesNotRelayoutTheWindow() {
  // A frame's texts change at every frame (its number, time, pose, safe direction, obstacles):
  // they are laid out where they are, not by a relayout of the whole window, which at 40 Hz
  // was a tenth of the GUI thread. A text may outgrow its place once (steady_size.h): the
  // second pass over the same frames relayouts nothing.
  MainWindow window;
  window.resize(1400, 850);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QVERIFY(loadAndWait(window, QStringLiteral(APFM_SAMPLES_DIR "/runs/paper_room.json")));
  RunModel* model = window.model();
  QVERIFY(model->frameCount() > 20);
  raisedSeries(window);
  const auto stepThrough = [model] {
    for (int i = 0; i < 20; ++i) {
      model->setCurrentIndex(i);
      QCoreApplication::processEvents();
    }
    QTest::qWait(100);
  };
  stepThrough();
  LayoutRequestCounter counter(&window);
  stepThrough();
  QVERIFY2(counter.count == 0, qPrintable(counter.names.join(QLatin1Char(','))));
}

void WindowTest::playbackStepsByScan() {
  QTemporaryDir dir;
  const QString path = writeFile(dir, QStringLiteral("five.json"), forcesFile(5));
  MainWindow window;
  QVERIFY(loadAndWait(window, path));
  QList<int> seen;
  connect(window.model(), &RunModel::frameChanged, this, [&seen](int i) { seen.append(i); });
  window.timeline()->setSpeed(16.0);
  window.timeline()->setLoops(false);
  window.timeline()->play();
  QVERIFY(QTest::qWaitFor([&] { return !window.timeline()->isPlaying(); }, 10000));
  // Every scan is shown once, in order, and playback stops at the last one.
  QCOMPARE(seen, (QList<int>{1, 2, 3, 4}));
}

void WindowTest::everyClassOfBadInputGivesTheReadersMessage_data() {
  QTest::addColumn<QByteArray>("content");  // empty with `path` set: open that path as it is
  QTest::addColumn<QString>("path");
  const QByteArray deep = QByteArray(200000, '[') + QByteArray(200000, ']');
  QTest::newRow("empty") << QByteArray() << QString();
  QTest::newRow("missing value")
      << QByteArray("{\"forces\": [{\"repulsive\": [{\"angle\": 1, \"magnitude\": }]}]}")
      << QString();
  QTest::newRow("truncated") << QByteArray("{\"forces\": [{\"repulsive\": [") << QString();
  QTest::newRow("binary garbage") << QByteArray("\x00\x01\xfe\xff\x80garbage", 12) << QString();
  QTest::newRow("non-UTF-8") << QByteArray("{\"forces\": \"caf\xe9\"}") << QString();
  QTest::newRow("wrong top-level type") << QByteArray("[1, 2, 3]") << QString();
  QTest::newRow("NaN token") << QByteArray("{\"forces\": NaN}") << QString();
  QTest::newRow("Infinity token") << QByteArray("{\"forces\": [Infinity]}") << QString();
  QTest::newRow("out of double range") << QByteArray("{\"forces\": [1e400]}") << QString();
  QTest::newRow("nested 200000 deep") << deep << QString();
  QTest::newRow("duplicate keys") << QByteArray("{\"forces\": [], \"forces\": []}") << QString();
  QTest::newRow("missing key") << QByteArray("{\"lidar\": []}") << QString();
  QTest::newRow("string for a number")
      << QByteArray("{\"forces\": [{\"repulsive\": [{\"angle\": \"ten\", \"magnitude\": 1}]}]}")
      << QString();
  // An empty folder of its own: the shared temporary folder may hold other tests' bags.
  QDir::temp().mkpath(QStringLiteral("apfm_window_test_empty_folder"));
  QTest::newRow("a folder") << QByteArray()
                            << QDir::temp().filePath(
                                   QStringLiteral("apfm_window_test_empty_folder"));
  QTest::newRow("missing file") << QByteArray() << QStringLiteral("/no/such/file.json");
  QTest::newRow("start inside an obstacle (room)")
      << QByteArray(
             "{\"start\": {\"x\": 0, \"y\": 0}, \"obstacles\": "
             "[{\"type\": \"cylinder\", \"x\": 0.1, \"y\": 0, \"radius\": 0.3}]}")
      << QString();
  QTest::newRow("zero size (room)")
      << QByteArray(
             "{\"obstacles\": [{\"type\": \"box\", \"x\": 1, \"y\": 1, \"width\": 0, "
             "\"height\": 1}]}")
      << QString();
}

void WindowTest::everyClassOfBadInputGivesTheReadersMessage() {
  QFETCH(QByteArray, content);
  QFETCH(QString, path);
  QTemporaryDir dir;
  if (path.isEmpty()) path = writeFile(dir, QStringLiteral("bad.json"), content);
  const bool room = content.contains("obstacles");
  // The message the command line prints for the same file (after "apfm: ").
  std::string expected;
  try {
    if (room) {
      apfm::sim::loadRoom(path.toStdString());
    } else {
      apfm::bag::loadRun(path.toStdString());
    }
  } catch (const std::exception& error) {
    expected = error.what();
  }
  QVERIFY2(!expected.empty(), "the reader accepted the file");
  QVERIFY2(QString::fromStdString(expected).startsWith(path), expected.c_str());

  MainWindow window;
  window.show();
  QVERIFY(loadAndWait(window, kSmall));
  window.model()->setCurrentIndex(2);
  QSignalSpy failed(window.loader(), &RunLoader::failed);
  window.openFile(path);
  if (!room) {
    // Forces files load off the GUI thread: the loader's signal carries the same message.
    QVERIFY(failed.wait(30000));
    QCOMPARE(failed.front().value(1).toString(), QString::fromStdString(expected));
  }
  QTRY_COMPARE(window.findChildren<QMessageBox*>().size(), 1);
  QMessageBox* box = window.findChildren<QMessageBox*>().front();
  QCOMPARE(box->text(), QString::fromStdString(expected));
  box->accept();
  QCOMPARE(window.model()->source(), kSmall);
  QCOMPARE(window.model()->frameCount(), 4);
  QCOMPARE(window.model()->currentIndex(), 2);
}

void WindowTest::docksCanBeClosedAndComeBack() {
  QByteArray state;
  {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto* dock = window.findChild<QDockWidget*>(QStringLiteral("roomDock"));
    QVERIFY(dock);
    QVERIFY(dock->isVisible());
    dock->close();
    window.close();  // saves the layout
  }
  MainWindow again;
  again.show();
  QVERIFY(QTest::qWaitForWindowExposed(&again));
  auto* dock = again.findChild<QDockWidget*>(QStringLiteral("roomDock"));
  QVERIFY(!dock->isVisible());
  dock->toggleViewAction()->trigger();
  QVERIFY(dock->isVisible());
  again.close();
}

void WindowTest::cancelledLoadKeepsThePreviousOne() {
  QTemporaryDir dir;
  const QString other = writeFile(dir, QStringLiteral("other.json"), forcesFile(7));
  MainWindow window;
  QVERIFY(loadAndWait(window, kSmall));
  QSignalSpy cancelled(window.loader(), &RunLoader::cancelled);
  QSignalSpy loaded(window.loader(), &RunLoader::loaded);
  QVERIFY(window.loader()->load(other));
  QVERIFY(!window.loader()->load(other));  // one read at a time
  window.loader()->cancel();
  QVERIFY(cancelled.wait(30000));
  QCOMPARE(loaded.size(), 0);
  QCOMPARE(window.model()->source(), kSmall);
  QCOMPARE(window.model()->frameCount(), 4);
  QVERIFY(window.findChildren<QMessageBox*>().isEmpty());
}

void WindowTest::droppedFileOpensAndJoinsRecentFiles() {
  MainWindow window;
  QSignalSpy loaded(window.loader(), &RunLoader::loaded);
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(kSmall)});
  QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &enter);
  QVERIFY(enter.isAccepted());
  QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &drop);
  QVERIFY(loaded.wait(30000));
  QCOMPARE(window.model()->source(), kSmall);
  QCOMPARE(QSettings().value(QStringLiteral("recentFiles")).toStringList().value(0), kSmall);
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::WindowTest)
#include "window_test.moc"
