#pragma once

#include <QString>
#include <nlohmann/json_fwd.hpp>

namespace apfm::plotter {

class MainWindow;

/// A layout of the window in a JSON file (View → Save Layout… / Load Layout…, `apfm-plotter
/// --layout FILE`), as PlotJuggler's and Foxglove's layouts: the window's place and size, which
/// docks are shown and whether they float, the figure style, the theme, the scan's polar view,
/// and Qt's own record of where every dock sits (`qt_state`, so a layout comes back exactly).
/// Every key but `apfm_plotter_layout` may be left out; a hand-written file may hold only
/// "docks". Docks are named as in `--panels` (panelTable()) plus "parameters".
class WindowLayout {
 public:
  /// The layout format's version, the value of the key `apfm_plotter_layout`.
  static constexpr int kVersion = 1;

  /// What `window` shows now.
  static nlohmann::json capture(const MainWindow& window);
  /// capture(window) written to `path` whole or not at all; throws apfm::Error "<path>: <why>".
  static void save(const MainWindow& window, const QString& path);
  /// Reads `path` and applies it to `window`. Everything is checked before anything changes: a
  /// bad file throws apfm::Error "<path>: <place>: <what>" and the window keeps its layout.
  static void load(MainWindow& window, const QString& path);
  /// load(), an error shown in the status bar and a dialog (one line each); whether it loaded.
  static bool loadShowingErrors(MainWindow& window, const QString& path);

  /// View → Save Layout…: asks for a file and saves; an error in a dialog.
  static void chooseAndSave(MainWindow& window);
  /// View → Load Layout…: asks for a file and loads it with loadShowingErrors.
  static void chooseAndLoad(MainWindow& window);
};

}  // namespace apfm::plotter
