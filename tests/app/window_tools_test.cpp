#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QChartView>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <exception>
#include <functional>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "apfm/bag/run_reader.h"
#include "apfm/error.h"
#include "apfm/eval/evaluator.h"
#include "apfm/eval/results_csv.h"
#include "apfm/eval/room_generator.h"
#include "error_line.h"
#include "figure_style.h"
#include "live/live_controller.h"
#include "live/model_folders_dialog.h"
#include "main_window.h"
#include "panels/chart_context_menu.h"
#include "panels/chart_interaction.h"
#include "panels/panel.h"
#include "panels/room_panel.h"
#include "panels/room_read_out.h"
#include "panels/room_view.h"
#include "panels/scan_panel.h"
#include "recent_files.h"
#include "results/results_window.h"
#include "room_editor.h"
#include "shortcuts_dialog.h"
#include "test_support.h"
#include "window_layout.h"

namespace apfm::plotter {

namespace {

const QString kSmall = QStringLiteral(APFM_SAMPLES_DIR "/paper_node/paper_node_small.json");

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& content) {
  const QString path = dir.filePath(name);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return {};
  file.write(content);
  return path;
}

QByteArray readAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

/// Every chart of `root`: its chart views and room views.
QList<QGraphicsView*> chartsOf(const QWidget& root) {
  QList<QGraphicsView*> out;
  for (QGraphicsView* view : root.findChildren<QGraphicsView*>()) {
    if (qobject_cast<QChartView*>(view) || qobject_cast<RoomView*>(view)) out.append(view);
  }
  return out;
}

/// The texts of the popup menu open when the event loop next runs, which is closed then.
QStringList menuTextsAfter(const std::function<void()>& open_menu) {
  QStringList texts;
  bool seen = false;
  QTimer::singleShot(0, [&] {
    if (auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget())) {
      seen = true;
      for (QAction* action : menu->actions()) texts.append(action->text());
      menu->close();
    }
  });
  open_menu();
  QCoreApplication::processEvents();
  if (!seen) return {};
  return texts;
}

/// A right button pressed at `press` and released at `release` (viewport pixels), with the
/// platform's context-menu event at the press, as X11 sends it.
void rightClick(QWidget* viewport, const QPoint& press_at, const QPoint& release_at) {
  QContextMenuEvent event(QContextMenuEvent::Mouse, press_at, viewport->mapToGlobal(press_at));
  QMouseEvent press(QEvent::MouseButtonPress, QPointF(press_at),
                    viewport->mapToGlobal(QPointF(press_at)), Qt::RightButton, Qt::RightButton,
                    Qt::NoModifier);
  QApplication::sendEvent(viewport, &press);
  QApplication::sendEvent(viewport, &event);
  QMouseEvent release(QEvent::MouseButtonRelease, QPointF(release_at),
                      viewport->mapToGlobal(QPointF(release_at)), Qt::RightButton, Qt::NoButton,
                      Qt::NoModifier);
  QApplication::sendEvent(viewport, &release);
}

}  // namespace

/// What users of PlotJuggler and Foxglove expect of the window (issue 28): every chart's
/// context menu, layouts in files, the shortcut list; and the error lines' cap (issue 29).
class WindowToolsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName(QStringLiteral("APFM-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("apfm-plotter-window-tools-tests"));
  }
  void everyChartHasTheMenu();
  void theMenuOpensOnARightClickNotOnADrag();
  void exportWritesTheChartAloneInEachFormat();
  void copyImagePutsTheChartOnTheClipboard();
  void resultsChartsHaveTheMenu();
  void layoutComesBackFromItsFile();
  void badLayoutSaysWhereAndKeepsTheLayout_data();
  void badLayoutSaysWhereAndKeepsTheLayout();
  void shortcutListHasEveryActionWithAShortcut();
  void errorLinesAreCapped();
  void hugeFileNameMakesAShortErrorLine();
  void recentFilesTellSameNamesApart();
  void missingModelOffersTheModelFolders();
  void hoverReadOutsHaveUnitsAndWholeFrames();
  void textFileThatIsNoRunListsTheReaders();
};

void WindowToolsTest::everyChartHasTheMenu() {
  MainWindow window;
  window.show();
  QVERIFY(loadAndWait(window, kSmall));
  const QList<QGraphicsView*> charts = chartsOf(window);
  // Scan (cartesian and polar), forces, room and the Series panel's charts.
  QVERIFY2(charts.size() >= 6, qPrintable(QString::number(charts.size())));
  for (QGraphicsView* view : charts) {
    ChartContextMenu* menu = ChartContextMenu::of(view);
    QVERIFY2(menu, qPrintable(view->parentWidget()->objectName()));
    QCOMPARE(menu->exportAction()->text(), QStringLiteral("Export this chart…"));
    QCOMPARE(menu->copyAction()->text(), QStringLiteral("Copy image"));
  }
}

void WindowToolsTest::theMenuOpensOnARightClickNotOnADrag() {
  MainWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QVERIFY(loadAndWait(window, kSmall));
  auto* forces = qobject_cast<QChartView*>(chartsOf(*window.panel(QStringLiteral("forces")))[0]);
  QVERIFY(forces);
  QWidget* viewport = forces->viewport();
  const QPoint middle = viewport->rect().center();
  // The menu key.
  QStringList texts = menuTextsAfter([&] {
    QContextMenuEvent event(QContextMenuEvent::Keyboard, middle, viewport->mapToGlobal(middle));
    QApplication::sendEvent(viewport, &event);
  });
  QCOMPARE(texts,
           (QStringList{QStringLiteral("Export this chart…"), QStringLiteral("Copy image")}));
  // A right click: the platform's context-menu event at the press, the menu at the release.
  texts = menuTextsAfter([&] { rightClick(viewport, middle, middle); });
  QCOMPARE(texts.size(), 2);
  // A right drag (the Series charts pan with it) opens no menu.
  texts = menuTextsAfter([&] { rightClick(viewport, middle, middle + QPoint(40, 0)); });
  QVERIFY(texts.isEmpty());
}

void WindowToolsTest::exportWritesTheChartAloneInEachFormat() {
  MainWindow window;
  window.show();
  QVERIFY(loadAndWait(window, kSmall));
  QTemporaryDir dir;
  dir.setAutoRemove(qEnvironmentVariableIsEmpty("APFM_KEEP_EXPORT"));
  int number = 0;
  for (QGraphicsView* view : chartsOf(window)) {
    if (!view->isVisible()) continue;
    ChartContextMenu* menu = ChartContextMenu::of(view);
    const QString base = dir.filePath(QStringLiteral("chart_%1").arg(number++));
    menu->exportTo(base + QStringLiteral(".png"));
    const QImage image(base + QStringLiteral(".png"));
    // The chart alone: the view's size (twice its pixels), not the panel's with its toolbar.
    QCOMPARE(image.size(), view->size() * 2);
    QVERIFY(inkPixels(image, image.rect(), image.pixel(1, 1)) > 100);
    menu->exportTo(base + QStringLiteral(".svg"));
    QVERIFY(readAll(base + QStringLiteral(".svg")).contains("<svg"));
    menu->exportTo(base + QStringLiteral(".pdf"));
    QVERIFY(readAll(base + QStringLiteral(".pdf")).startsWith("%PDF"));
  }
  // A name of no figure format is refused and nothing is written.
  ChartContextMenu* menu = ChartContextMenu::of(chartsOf(window)[0]);
  try {
    menu->exportTo(dir.filePath(QStringLiteral("chart.bmp")));
    QFAIL("a .bmp export was accepted");
  } catch (const apfm::Error& e) {
    QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("png, svg or pdf")), e.what());
  }
  QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("chart.bmp"))));
  QVERIFY(number >= 3);
  if (!dir.autoRemove()) qInfo("exports in %s", qPrintable(dir.path()));
}

void WindowToolsTest::copyImagePutsTheChartOnTheClipboard() {
  MainWindow window;
  window.show();
  QVERIFY(loadAndWait(window, kSmall));
  QGraphicsView* room = chartsOf(*window.panel(QStringLiteral("room")))[0];
  QGuiApplication::clipboard()->clear();
  ChartContextMenu::of(room)->copyAction()->trigger();
  const QImage copied = QGuiApplication::clipboard()->image();
  QCOMPARE(copied.size(), room->size() * 2);
  QVERIFY(inkPixels(copied, copied.rect(), copied.pixel(1, 1)) > 100);
}

void WindowToolsTest::resultsChartsHaveTheMenu() {
  QTemporaryDir dir;
  const auto rooms = apfm::eval::RoomGenerator("mixed", 4).generate(0, 2);
  apfm::eval::Evaluator evaluator({"laplace"}, apfm::Parameters{}, 1);
  const QString csv = dir.filePath(QStringLiteral("results.csv"));
  apfm::eval::writeResultsCsv(csv.toStdString(), evaluator.run(rooms));
  ResultsWindow results(csv);
  results.show();
  const QList<QGraphicsView*> charts = chartsOf(results);
  QVERIFY(charts.size() >= 3);
  for (QGraphicsView* view : charts) QVERIFY(ChartContextMenu::of(view));
  ChartContextMenu::of(charts[0])->exportTo(dir.filePath(QStringLiteral("success.png")));
  QCOMPARE(QImage(dir.filePath(QStringLiteral("success.png"))).size(), charts[0]->size() * 2);
}

void WindowToolsTest::layoutComesBackFromItsFile() {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("layout.json"));
  {
    MainWindow window;
    window.show();
    window.resize(1200, 700);
    window.findChild<QDockWidget*>(QStringLiteral("forcesDock"))->hide();
    window.scanPanel()->setPolar(true);
    window.roomPanel()->setReturnsMapShown(true);
    window.setTheme(Theme::byName(QStringLiteral("dark")));
    FigureStyle style = FigureStyle::screen();
    style.name = QStringLiteral("mine");
    style.tick_pt = 11.0;
    window.setFigureStyle(style);
    WindowLayout::save(window, path);
  }
  const nlohmann::json saved = readJson(path);
  QCOMPARE(saved["docks"]["forces"]["visible"].get<bool>(), false);
  QCOMPARE(saved["docks"]["scan"]["visible"].get<bool>(), true);
  // A tab behind another (Series behind Forces by default) is shown, not closed.
  QCOMPARE(saved["docks"]["series"]["visible"].get<bool>(), true);
  QCOMPARE(saved["docks"]["parameters"]["visible"].get<bool>(), true);
  MainWindow window;
  window.show();
  QVERIFY(!window.findChild<QDockWidget*>(QStringLiteral("forcesDock"))->isHidden());
  WindowLayout::load(window, path);
  QVERIFY(window.findChild<QDockWidget*>(QStringLiteral("forcesDock"))->isHidden());
  QVERIFY(window.scanPanel()->isPolar());
  QVERIFY(window.roomPanel()->returnsMapShown());
  QCOMPARE(window.theme().name(), QStringLiteral("dark"));
  QCOMPARE(window.figureStyle().name, QStringLiteral("mine"));
  QCOMPARE(window.figureStyle().tick_pt, 11.0);
  QCOMPARE(window.size(), QSize(1200, 700));
  // A hand-written layout of one key.
  const QString small =
      writeFile(dir, QStringLiteral("small.json"),
                R"({"apfm_plotter_layout": 1, "docks": {"forces": {"visible": true},
                                      "room": {"visible": false}}})");
  WindowLayout::load(window, small);
  QVERIFY(!window.findChild<QDockWidget*>(QStringLiteral("forcesDock"))->isHidden());
  QVERIFY(window.findChild<QDockWidget*>(QStringLiteral("roomDock"))->isHidden());
}

void WindowToolsTest::badLayoutSaysWhereAndKeepsTheLayout_data() {
  QTest::addColumn<QByteArray>("content");
  QTest::addColumn<QString>("place");
  QTest::newRow("not json") << QByteArray("{\"docks\": ") << QStringLiteral("line 1");
  QTest::newRow("no version") << QByteArray(R"({"docks": {}})")
                              << QStringLiteral("apfm_plotter_layout");
  QTest::newRow("newer version") << QByteArray(R"({"apfm_plotter_layout": 7})")
                                 << QStringLiteral("apfm_plotter_layout");
  QTest::newRow("unknown dock")
      << QByteArray(R"({"apfm_plotter_layout": 1, "docks": {"scann": {"visible": false}}})")
      << QStringLiteral("scann");
  QTest::newRow("not a boolean")
      << QByteArray(R"({"apfm_plotter_layout": 1, "docks": {"room": {"visible": "no"}}})")
      << QStringLiteral("docks.room.visible");
  QTest::newRow("window too small")
      << QByteArray(
             R"({"apfm_plotter_layout": 1, "window": {"x": 0, "y": 0, "width": 3, "height": 500}})")
      << QStringLiteral("window.width");
  QTest::newRow("bad style")
      << QByteArray(R"({"apfm_plotter_layout": 1, "docks": {"room": {"visible": false}},
                       "style": {"font": {"tick_pt": -3}}})")
      << QStringLiteral("style: font.tick_pt");
  QTest::newRow("bad theme") << QByteArray(R"({"apfm_plotter_layout": 1, "theme": "pink"})")
                             << QStringLiteral("theme");
  QTest::newRow("not base64")
      << QByteArray(R"({"apfm_plotter_layout": 1, "polar_scan": true, "qt_state": "@@@"})")
      << QStringLiteral("qt_state");
  QTest::newRow("not a dock record")
      << QByteArray(R"({"apfm_plotter_layout": 1, "polar_scan": true, "qt_state": "AAAA"})")
      << QStringLiteral("qt_state");
}

void WindowToolsTest::badLayoutSaysWhereAndKeepsTheLayout() {
  QFETCH(QByteArray, content);
  QFETCH(QString, place);
  QTemporaryDir dir;
  const QString path = writeFile(dir, QStringLiteral("bad.json"), content);
  MainWindow window;
  window.show();
  const QByteArray state = window.saveState();
  const QSize size = window.size();
  try {
    WindowLayout::load(window, path);
    QFAIL("a bad layout was applied");
  } catch (const apfm::Error& e) {
    const QString message = QString::fromUtf8(e.what());
    QVERIFY2(message.startsWith(path + QStringLiteral(": ")), e.what());
    QVERIFY2(message.contains(place), e.what());
    QVERIFY2(!message.contains(QLatin1Char('\n')), e.what());
  }
  QCOMPARE(window.saveState(), state);
  QCOMPARE(window.size(), size);
  QVERIFY(!window.scanPanel()->isPolar());
  QCOMPARE(window.figureStyle().name, FigureStyle::screen().name);
  QVERIFY(!window.findChild<QDockWidget*>(QStringLiteral("roomDock"))->isHidden());
  // Through the menu's path: one line in the status bar, the same in a dialog.
  QVERIFY(!WindowLayout::loadShowingErrors(window, path));
  QVERIFY(window.statusBar()->currentMessage().startsWith(path));
  auto* box = window.findChild<QMessageBox*>();
  QVERIFY(box);
  QCOMPARE(box->text(), window.statusBar()->currentMessage());
  box->close();
}

void WindowToolsTest::shortcutListHasEveryActionWithAShortcut() {
  MainWindow window;
  window.show();
  QVERIFY(loadAndWait(window, kSmall));
  QList<QAction*> with_shortcut;
  for (QAction* action : window.findChildren<QAction*>()) {
    if (!action->shortcuts().isEmpty() && !with_shortcut.contains(action)) {
      with_shortcut.append(action);
    }
  }
  QVERIFY(with_shortcut.size() >= 10);  // open, quit, undo, redo, save room, polar, playback...
  ShortcutsDialog dialog(&window);
  QTableWidget* table = dialog.table();
  QCOMPARE(table->rowCount(), with_shortcut.size());
  QStringList rows;
  for (int row = 0; row < table->rowCount(); ++row) {
    rows.append(table->item(row, 0)->text() + QLatin1Char('|') + table->item(row, 1)->text());
  }
  for (QAction* action : with_shortcut) {
    QString name = action->text().remove(QLatin1Char('&'));
    if (name.endsWith(QStringLiteral("…"))) name.chop(1);
    const QString row = name.trimmed() + QLatin1Char('|') +
                        action->shortcuts().front().toString(QKeySequence::NativeText);
    QVERIFY2(
        std::any_of(rows.begin(), rows.end(), [&](const QString& r) { return r.startsWith(row); }),
        qPrintable(row + QStringLiteral(" not in ") + rows.join(QStringLiteral("; "))));
  }
  // A shortcut added later is listed without anyone editing the list.
  auto* extra = new QAction(QStringLiteral("Brand new"), &window);
  extra->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_J));
  window.addAction(extra);
  QCOMPARE(ShortcutsDialog::entries(&window).size(), with_shortcut.size() + 1);
}

void WindowToolsTest::errorLinesAreCapped() {
  const QString huge = QString(10000, QLatin1Char('x'));
  const QString line = errorLine(QStringLiteral("cannot open ") + huge + QStringLiteral("\nnext"));
  QVERIFY2(line.size() <= kMaxErrorLineChars, qPrintable(QString::number(line.size())));
  QVERIFY(line.startsWith(QStringLiteral("cannot open xxx")));
  QVERIFY(line.contains(QStringLiteral("more characters")));
  QVERIFY(!line.contains(QLatin1Char('\n')));
  QCOMPARE(errorLine(QStringLiteral("short\nline")), QStringLiteral("short line"));
  // Never between the halves of a character outside the BMP.
  QString emoji;
  for (int i = 0; i < 400; ++i) emoji += QString::fromUtf8("\xF0\x9F\x98\x80");
  const QString cut = errorLine(emoji);
  QVERIFY(cut.size() <= kMaxErrorLineChars);
  QVERIFY(!cut.at(cut.indexOf(QStringLiteral("…")) - 1).isHighSurrogate());
}

void WindowToolsTest::hugeFileNameMakesAShortErrorLine() {
  MainWindow window;
  window.show();
  QString path = QStringLiteral("/nonexistent");
  while (path.size() < 10000) path += QStringLiteral("/folder_of_a_hostile_name");
  path += QStringLiteral("/run.json");
  window.openFile(path);
  QTRY_VERIFY_WITH_TIMEOUT(window.findChild<QMessageBox*>(), 60000);
  auto* box = window.findChild<QMessageBox*>();
  QVERIFY2(box->text().size() <= kMaxErrorLineChars,
           qPrintable(QString::number(box->text().size())));
  QVERIFY(box->text().contains(QStringLiteral("more characters")));
  QVERIFY(window.statusBar()->currentMessage().size() <= kMaxErrorLineChars);
  box->close();
}

void WindowToolsTest::recentFilesTellSameNamesApart() {
  const QStringList labels =
      RecentFiles::labels({QStringLiteral("/data/x/a/run.json"),
                           QStringLiteral("/data/y/a/run.json"), QStringLiteral("/data/b/run.json"),
                           QStringLiteral("/data/b/other.json"), QStringLiteral("/a/run.json")});
  QCOMPARE(labels,
           (QStringList{QStringLiteral("run.json — …/x/a"), QStringLiteral("run.json — …/y/a"),
                        QStringLiteral("run.json — …/b"), QStringLiteral("other.json"),
                        QStringLiteral("run.json — /a")}));
  // One file of a name: the name alone.
  QCOMPARE(RecentFiles::labels({QStringLiteral("/data/b/run.json")}),
           QStringList{QStringLiteral("run.json")});
}

void WindowToolsTest::missingModelOffersTheModelFolders() {
  qunsetenv("GAZEBO_MODEL_PATH");
  qunsetenv("GZ_SIM_RESOURCE_PATH");
  qunsetenv("IGN_GAZEBO_RESOURCE_PATH");
  qunsetenv("SDF_PATH");
  LiveController::setModelPaths({});
  QTemporaryDir dir;
  QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("world")));
  QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("elsewhere/my_box")));
  const QString world = writeFile(dir, QStringLiteral("world/w.world"),
                                  R"(<?xml version="1.0"?><sdf version="1.6"><world name="w">
           <include><uri>model://my_box</uri><pose>2 0 0.5 0 0 0</pose></include>
           </world></sdf>)");
  writeFile(
      dir, QStringLiteral("elsewhere/my_box/model.config"),
      R"(<?xml version="1.0"?><model><name>my_box</name><sdf version="1.6">model.sdf</sdf></model>)");
  writeFile(dir, QStringLiteral("elsewhere/my_box/model.sdf"),
            R"(<?xml version="1.0"?><sdf version="1.6"><model name="my_box"><static>true</static>
               <link name="l"><collision name="c"><geometry><box><size>0.5 0.5 1</size></box>
               </geometry></collision></link></model></sdf>)");
  MainWindow window;
  window.show();
  window.live()->openRoom(world);
  QTRY_VERIFY_WITH_TIMEOUT(window.findChild<QMessageBox*>(), 20000);
  auto* box = window.findChild<QMessageBox*>();
  QVERIFY2(box->text().contains(QStringLiteral("my_box")), qPrintable(box->text()));
  QAbstractButton* folders = nullptr;
  for (QAbstractButton* button : box->buttons()) {
    if (button->text() == ModelFoldersDialog::buttonText()) folders = button;
  }
  QVERIFY(folders);
  QVERIFY(!window.live()->roomEditor()->hasRoom());
  // The editor opens when the box has closed; a folder typed in opens the world again.
  bool edited = false;
  std::function<void()> answer;
  answer = [&] {
    if (auto* input = qobject_cast<QInputDialog*>(QApplication::activeModalWidget())) {
      input->setTextValue(dir.filePath(QStringLiteral("elsewhere")));
      input->accept();
      edited = true;
    } else {
      QTimer::singleShot(20, answer);
    }
  };
  QTimer::singleShot(0, answer);
  folders->click();
  QTRY_VERIFY_WITH_TIMEOUT(edited, 20000);
  QTRY_VERIFY_WITH_TIMEOUT(window.live()->roomEditor()->hasRoom(), 20000);
  QCOMPARE(LiveController::modelPaths(), QStringList{dir.filePath(QStringLiteral("elsewhere"))});
  LiveController::setModelPaths({});
}

void WindowToolsTest::hoverReadOutsHaveUnitsAndWholeFrames() {
  MainWindow window;
  window.resize(1600, 900);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QVERIFY(loadAndWait(window, kSmall));
  const auto hover = [](QChartView* view) {
    const QPointF at = view->mapFromScene(view->chart()->plotArea().center());
    QMouseEvent move(QEvent::MouseMove, at, view->viewport()->mapToGlobal(at), Qt::NoButton,
                     Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(view->viewport(), &move);
    auto* interaction = view->findChild<ChartInteraction*>();
    return interaction ? interaction->hoverText() : QString();
  };
  QChartView* scan = window.scanPanel()->currentView();
  const QString scan_text = hover(scan);
  QVERIFY2(QRegularExpression(QStringLiteral("^angle: -?[0-9.]+°")).match(scan_text).hasMatch(),
           qPrintable(scan_text));
  QVERIFY2(scan_text.contains(QStringLiteral(" m")), qPrintable(scan_text));
  window.findChild<QDockWidget*>(QStringLiteral("seriesDock"))->show();
  window.findChild<QDockWidget*>(QStringLiteral("seriesDock"))->raise();
  QCoreApplication::processEvents();
  int checked = 0;
  for (QGraphicsView* view : chartsOf(*window.panel(QStringLiteral("series")))) {
    auto* chart = qobject_cast<QChartView*>(view);
    if (!chart || !chart->isVisible()) continue;
    const QString text = hover(chart);
    qInfo("%s", qPrintable(text));
    ++checked;
    QVERIFY2(QRegularExpression(QStringLiteral("^(frame: [0-9]+|time: [0-9.]+ s)(\\n|$)"))
                 .match(text)
                 .hasMatch(),
             qPrintable(text));
  }
  QVERIFY(checked >= 2);
  // The room: the world position under the mouse, in metres.
  auto* room = qobject_cast<RoomView*>(chartsOf(*window.panel(QStringLiteral("room")))[0]);
  const QPoint centre = room->plotRect().center().toPoint();
  QMouseEvent move(QEvent::MouseMove, QPointF(centre),
                   room->viewport()->mapToGlobal(QPointF(centre)), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QApplication::sendEvent(room->viewport(), &move);
  const QString room_text = room->findChild<RoomReadOut*>()->hoverText();
  QVERIFY2(
      QRegularExpression(QStringLiteral("^x: -?[0-9]+\\.[0-9]{2} m\\ny: -?[0-9]+\\.[0-9]{2} m$"))
          .match(room_text)
          .hasMatch(),
      qPrintable(room_text));
}

void WindowToolsTest::textFileThatIsNoRunListsTheReaders() {
  QTemporaryDir dir;
  for (const auto& [name, content] :
       std::vector<std::pair<QString, QByteArray>>{{QStringLiteral("notes.txt"), "hello\n"},
                                                   {QStringLiteral("table.csv"), "a,b\n1,2\n"},
                                                   {QStringLiteral("other.json"), "{\"a\": 1}"},
                                                   {QStringLiteral("list.json"), "[1, 2]"}}) {
    const QString path = writeFile(dir, name, content);
    try {
      apfm::bag::loadRun(path.toStdString());
      QFAIL("no run was read as one");
    } catch (const apfm::Error& e) {
      const std::string what = e.what();
      QVERIFY2(what.find("not a run") != std::string::npos, e.what());
      for (const apfm::bag::RunReader& reader : apfm::bag::runReaders()) {
        QVERIFY2(what.find(reader.name) != std::string::npos, e.what());
      }
      QVERIFY2(QString::fromStdString(what).startsWith(path), e.what());
    }
  }
  // A forces file with a fault inside is a run with a fault: its reader's message alone.
  const QString bad = writeFile(dir, QStringLiteral("bad.json"), "{\"forces\": [1e400]}");
  try {
    apfm::bag::loadRun(bad.toStdString());
    QFAIL("a bad forces file was read");
  } catch (const apfm::Error& e) {
    QVERIFY2(std::string(e.what()).find("not a run") == std::string::npos, e.what());
  }
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::WindowToolsTest)
#include "window_tools_test.moc"
