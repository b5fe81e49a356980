#include "window_layout.h"

#include <QByteArray>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QList>
#include <QMessageBox>
#include <QRect>
#include <QSettings>
#include <QStatusBar>
#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apfm/json_file.h"
#include "apfm/json_path.h"
#include "error_line.h"
#include "figure_style.h"
#include "main_window.h"
#include "panels/room_panel.h"
#include "panels/scan_panel.h"

namespace apfm::plotter {

namespace {

using nlohmann::json;

constexpr qsizetype kDockSuffix = 4;  // "Dock"

/// The window's docks by layout name ("scan", ..., "parameters"), in the View menu's order.
std::vector<std::pair<std::string, QDockWidget*>> docksOf(const MainWindow& window) {
  std::vector<std::pair<std::string, QDockWidget*>> docks;
  for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
    const QString name = dock->objectName();
    if (!name.endsWith(QLatin1String("Dock"))) continue;
    docks.emplace_back(name.chopped(kDockSuffix).toStdString(), dock);
  }
  return docks;
}

bool boolean(const apfm::JsonPath& at, const json& value) {
  if (!value.is_boolean()) at.fail("must be true or false");
  return value.get<bool>();
}

struct DockPlan {
  std::optional<bool> visible;
  std::optional<bool> floating;
};

/// Everything a layout file says, read and checked before anything is applied.
struct Plan {
  std::optional<QRect> geometry;
  bool maximized = false;
  std::map<QDockWidget*, DockPlan> docks;
  std::optional<QString> theme;
  std::optional<FigureStyle> style;
  std::optional<bool> polar;
  std::optional<bool> returns_map;
  std::optional<QByteArray> qt_state;
};

Plan readPlan(const MainWindow& window, const json& doc, const std::string& source) {
  const apfm::JsonPath root(source);
  root.object(doc);
  root.rejectUnknownKeys(doc, {"apfm_plotter_layout", "window", "docks", "theme", "style",
                               "polar_scan", "returns_map", "qt_state"});
  const long long version =
      root.key("apfm_plotter_layout").integer(root.required(doc, "apfm_plotter_layout"), 1, 1000);
  if (version != WindowLayout::kVersion) {
    root.key("apfm_plotter_layout")
        .fail("version " + std::to_string(version) + " is newer than this program's (" +
              std::to_string(WindowLayout::kVersion) + ")");
  }
  Plan plan;
  if (doc.contains("window")) {
    const apfm::JsonPath at = root.key("window");
    const json& w = at.object(doc["window"]);
    at.rejectUnknownKeys(w, {"x", "y", "width", "height", "maximized"});
    const auto whole = [&](const char* key, long long min, long long max) {
      return static_cast<int>(at.key(key).integer(at.required(w, key), min, max));
    };
    plan.geometry = QRect(whole("x", -100000, 100000), whole("y", -100000, 100000),
                          whole("width", 200, 20000), whole("height", 150, 20000));
    if (w.contains("maximized")) plan.maximized = boolean(at.key("maximized"), w["maximized"]);
  }
  if (doc.contains("docks")) {
    const apfm::JsonPath at = root.key("docks");
    const json& docks = at.object(doc["docks"]);
    const auto known = docksOf(window);
    std::vector<std::string> names;
    for (const auto& [name, dock] : known) names.push_back(name);
    at.rejectUnknownKeys(docks, names);
    for (const auto& [name, dock] : known) {
      if (!docks.contains(name)) continue;
      const apfm::JsonPath where = at.key(name);
      const json& entry = where.object(docks[name]);
      where.rejectUnknownKeys(entry, {"visible", "floating"});
      DockPlan dock_plan;
      if (entry.contains("visible"))
        dock_plan.visible = boolean(where.key("visible"), entry["visible"]);
      if (entry.contains("floating")) {
        dock_plan.floating = boolean(where.key("floating"), entry["floating"]);
      }
      plan.docks[dock] = dock_plan;
    }
  }
  if (doc.contains("theme")) {
    const apfm::JsonPath at = root.key("theme");
    const std::string& name = at.string(doc["theme"]);
    if (name != "light" && name != "dark") at.fail("must be \"light\" or \"dark\"");
    plan.theme = QString::fromStdString(name);
  }
  if (doc.contains("style")) {
    plan.style = FigureStyle::fromJson(doc["style"], source + ": style", FigureStyle::screen());
  }
  if (doc.contains("polar_scan")) plan.polar = boolean(root.key("polar_scan"), doc["polar_scan"]);
  if (doc.contains("returns_map")) {
    plan.returns_map = boolean(root.key("returns_map"), doc["returns_map"]);
  }
  if (doc.contains("qt_state")) {
    const apfm::JsonPath at = root.key("qt_state");
    const QByteArray text = QByteArray::fromStdString(at.string(doc["qt_state"]));
    auto decoded = QByteArray::fromBase64Encoding(text, QByteArray::AbortOnBase64DecodingErrors);
    if (!decoded) at.fail("not base64");
    plan.qt_state = *decoded;
  }
  return plan;
}

QString layoutFolder() {
  return QSettings().value(QStringLiteral("layoutFolder"), QDir::homePath()).toString();
}

void showError(MainWindow& window, const QString& title, const std::exception& e) {
  const QString line = errorLine(QString::fromStdString(e.what()));
  window.statusBar()->showMessage(line, 10000);
  auto* box = new QMessageBox(QMessageBox::Warning, title, line, QMessageBox::Ok, &window);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace

json WindowLayout::capture(const MainWindow& window) {
  const QRect g = window.isMaximized() ? window.normalGeometry() : window.geometry();
  json docks = json::object();
  for (const auto& [name, dock] : docksOf(window)) {
    // isVisible() is false for every dock of a window not shown yet: isHidden() is what the
    // user chose.
    docks[name] = {{"visible", !dock->isHidden()}, {"floating", dock->isFloating()}};
  }
  return {
      {"apfm_plotter_layout", kVersion},
      {"window",
       {{"x", g.x()},
        {"y", g.y()},
        {"width", g.width()},
        {"height", g.height()},
        {"maximized", window.isMaximized()}}},
      {"docks", docks},
      {"theme", window.theme().name().toStdString()},
      {"style", window.figureStyle().toJson()},
      {"polar_scan", window.scanPanel()->isPolar()},
      {"returns_map", window.roomPanel()->returnsMapShown()},
      {"qt_state", window.saveState(MainWindow::kDockStateVersion).toBase64().toStdString()},
  };
}

void WindowLayout::save(const MainWindow& window, const QString& path) {
  apfm::writeFileAtomic(path.toStdString(), capture(window).dump(2) + "\n");
}

void WindowLayout::load(MainWindow& window, const QString& path) {
  const std::string source = path.toStdString();
  const Plan plan = readPlan(window, apfm::readJsonFile(source), source);
  // The one step that can still fail: Qt checks the record and, refusing it, keeps the docks.
  if (plan.qt_state && !window.restoreState(*plan.qt_state, MainWindow::kDockStateVersion)) {
    apfm::JsonPath(source).key("qt_state").fail("not a dock record of this program's docks");
  }
  if (plan.geometry) {
    window.setGeometry(*plan.geometry);
    if (plan.maximized) window.setWindowState(window.windowState() | Qt::WindowMaximized);
  }
  for (const auto& [dock, dock_plan] : plan.docks) {
    if (dock_plan.floating) dock->setFloating(*dock_plan.floating);
    if (dock_plan.visible) dock->setVisible(*dock_plan.visible);
  }
  if (plan.theme) window.setTheme(Theme::byName(*plan.theme));
  if (plan.style) window.setFigureStyle(*plan.style);
  if (plan.polar) window.scanPanel()->setPolar(*plan.polar);
  if (plan.returns_map) window.roomPanel()->setReturnsMapShown(*plan.returns_map);
}

bool WindowLayout::loadShowingErrors(MainWindow& window, const QString& path) {
  try {
    load(window, path);
  } catch (const std::exception& e) {
    showError(window, QObject::tr("Cannot load the layout"), e);
    return false;
  }
  window.statusBar()->showMessage(QObject::tr("Layout %1 loaded").arg(QFileInfo(path).fileName()),
                                  5000);
  return true;
}

void WindowLayout::chooseAndSave(MainWindow& window) {
  QString path =
      QFileDialog::getSaveFileName(&window, QObject::tr("Save the layout"),
                                   QDir(layoutFolder()).filePath(QStringLiteral("layout.json")),
                                   QObject::tr("Plotter layouts (*.json)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
  QSettings().setValue(QStringLiteral("layoutFolder"), QFileInfo(path).absolutePath());
  try {
    save(window, path);
    window.statusBar()->showMessage(
        QObject::tr("Layout saved to %1").arg(QFileInfo(path).fileName()), 5000);
  } catch (const std::exception& e) {
    showError(window, QObject::tr("Cannot save the layout"), e);
  }
}

void WindowLayout::chooseAndLoad(MainWindow& window) {
  const QString path =
      QFileDialog::getOpenFileName(&window, QObject::tr("Load a layout"), layoutFolder(),
                                   QObject::tr("Plotter layouts (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  QSettings().setValue(QStringLiteral("layoutFolder"), QFileInfo(path).absolutePath());
  loadShowingErrors(window, path);
}

}  // namespace apfm::plotter
