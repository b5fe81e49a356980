#pragma once

#include <QColor>
#include <QPalette>
#include <QString>

namespace apfm::plotter {

/// Colours of the whole program for one look (light or dark): the widget palette and the colours
/// of every plotted thing, chosen so that each series stays readable on its background.
struct Theme {
  enum class Kind { Light, Dark };

  Kind kind = Kind::Light;
  QPalette palette;
  QColor plot_background;
  QColor plot_area;
  QColor text;
  QColor grid;
  QColor axis;
  QColor scan;
  QColor threshold;
  QColor obstacle_fill;
  QColor obstacle_points;
  QColor repulsive;
  QColor attractive;
  QColor total;
  QColor safe;
  QColor wall;
  QColor room_floor;
  QColor shape_fill;
  QColor path;
  QColor heading;
  QColor robot;
  QColor rays;

  bool isDark() const { return kind == Kind::Dark; }
  static Theme light();
  static Theme dark();
  static Theme byName(const QString& name);  ///< "dark" or anything else for light
  QString name() const { return isDark() ? QStringLiteral("dark") : QStringLiteral("light"); }

  /// The colour of run `run` of a comparison (0 the main run), from the Okabe-Ito palette that
  /// stays distinguishable with the common colour-vision deficiencies; it repeats after six.
  static QColor runColour(int run);

  /// Sets the Fusion style and this palette on the application.
  void applyToApplication() const;
};

}  // namespace apfm::plotter
