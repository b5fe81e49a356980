#pragma once

#include <QColor>
#include <QPageLayout>
#include <QPageSize>
#include <QPen>
#include <QString>
#include <QStringList>
#include <nlohmann/json_fwd.hpp>
#include <optional>

#include "theme.h"

namespace apfm::plotter {

/// How the figures look, under the author's control: the panels on screen, `--export` and
/// `--report` all draw with one (samples/styles/*.json, `--style FILE.json`, File → Figure
/// Style). Sizes of text and lines are in typographic points (1/72 inch), so a figure of
/// `width_mm` printed at its size has the fonts and lines the style names. A style file holds any
/// subset of the keys of toJson(); the rest keep the defaults below: the Okabe-Ito palette
/// (distinguishable with the common colour-vision deficiencies), fields that differ by dash as
/// well as colour (grayscale-safe), no markers. The program's own default is screen().
struct FigureStyle {
  /// Pen dash of a series: solid, dash, dot, dashdot.
  struct Line {
    QColor color;
    Qt::PenStyle dash = Qt::SolidLine;
    double width_pt = 1.0;
  };
  /// A fixed axis range; either end unset is fitted to the data ("auto").
  struct Range {
    std::optional<double> min;
    std::optional<double> max;
    bool isAuto() const { return !min && !max; }
  };
  enum class LegendPlace { Top, Bottom, Left, Right, None };

  QString name = QStringLiteral("default");

  // Figure and page. A figure size of 0 leaves it to --size (pixels, default 900x560).
  double width_mm = 0.0;
  double height_mm = 0.0;
  QPageSize::PageSizeId page = QPageSize::A4;
  QPageLayout::Orientation orientation = QPageLayout::Portrait;
  double margin_mm = 15.0;
  /// Formats --export writes when --format is not given (png, svg, pdf).
  QStringList formats{QStringLiteral("png")};

  // Text.
  QString font_family = QStringLiteral("DejaVu Sans");
  double title_pt = 10.5;  ///< chart titles
  double label_pt = 9.0;   ///< axis titles
  double tick_pt = 8.0;    ///< tick labels
  double legend_pt = 8.0;
  double caption_pt = 8.0;  ///< the report's captions and text
  bool titles = true;       ///< chart titles drawn (a paper's captions say it instead)

  // Series. `theme_colors` keeps the program's light/dark colours (the screen style); otherwise
  // the lines' own colours are drawn on white.
  bool theme_colors = false;
  Line repulsive{QColor(0xd5, 0x5e, 0x00), Qt::DashLine, 1.2};
  Line attractive{QColor(0x00, 0x9e, 0x73), Qt::DotLine, 1.2};
  Line total{QColor(0x00, 0x72, 0xb2), Qt::SolidLine, 1.5};
  Line safe{QColor(0xcc, 0x79, 0xa7), Qt::DashDotLine, 0.9};
  Line scan{QColor(0x00, 0x00, 0x00), Qt::SolidLine, 1.0};
  Line threshold{QColor(0x55, 0x55, 0x55), Qt::DashLine, 0.9};
  Line path{QColor(0x00, 0x72, 0xb2), Qt::SolidLine, 1.5};
  Line heading{QColor(0xe6, 0x9f, 0x00), Qt::SolidLine, 1.0};
  QColor obstacles{0xd5, 0x5e, 0x00};  ///< shaded obstacle beams and the obstacle points
  QColor grid_color{0xdd, 0xdd, 0xdd};
  double grid_width_pt = 0.5;

  /// Markers on the fields: none (0, the default) or one every `marker_every` points (circles on
  /// the repulsive field, diamonds on the attractive, triangles on the total).
  int marker_every = 0;
  double marker_pt = 4.0;

  LegendPlace legend = LegendPlace::Bottom;
  bool grid = true;
  Range forces_angle{-180.0, 180.0};
  Range forces_magnitude;  ///< auto: the run's largest value (the panel's fixed axis)
  Range scan_angle{-180.0, 180.0};
  Range scan_range;
  Range room_x;  ///< auto: the room and the path
  Range room_y;

  /// Today's look, the default of the program: the theme's colours, attractive dashed, circles on
  /// the repulsive field and triangles on the total (every 8th point), titles.
  static FigureStyle screen();
  /// Reads a style file over the defaults; throws apfm::Error "<path>: <where>: <what>".
  static FigureStyle readFile(const QString& path);
  /// `json` over `base`; errors name `source` and the key.
  static FigureStyle fromJson(const nlohmann::json& json, const std::string& source,
                              const FigureStyle& base);
  nlohmann::json toJson() const;

  /// Points to logical pixels at `dpi`.
  static double px(double pt, double dpi) { return pt * dpi / 72.0; }
  /// The figure's size in logical pixels at `dpi`; `fallback` when the style has none.
  QSize figureSizePx(double dpi, const QSize& fallback) const;
  /// A series' pen at `dpi`, its colour from `theme_color` when the style keeps the theme's.
  QPen pen(const Line& line, const QColor& theme_color, double dpi) const;
  QColor color(const QColor& own, const QColor& theme_color) const {
    return theme_colors ? theme_color : own;
  }
  /// Background, text, grid and axis colours: the theme's, or black on white.
  Theme chartTheme(const Theme& theme) const;
};

}  // namespace apfm::plotter
