#include "figure_style.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "apfm/json_file.h"
#include "apfm/json_path.h"
#include "axis_span.h"

namespace apfm::plotter {

namespace {

using nlohmann::json;

const std::vector<std::pair<const char*, Qt::PenStyle>>& dashNames() {
  static const std::vector<std::pair<const char*, Qt::PenStyle>> kNames = {
      {"solid", Qt::SolidLine},
      {"dash", Qt::DashLine},
      {"dot", Qt::DotLine},
      {"dashdot", Qt::DashDotLine}};
  return kNames;
}

const std::vector<std::pair<const char*, FigureStyle::LegendPlace>>& legendNames() {
  static const std::vector<std::pair<const char*, FigureStyle::LegendPlace>> kNames = {
      {"top", FigureStyle::LegendPlace::Top},
      {"bottom", FigureStyle::LegendPlace::Bottom},
      {"left", FigureStyle::LegendPlace::Left},
      {"right", FigureStyle::LegendPlace::Right},
      {"none", FigureStyle::LegendPlace::None}};
  return kNames;
}

/// One of `names` by its text; fails listing them.
template <typename T>
T named(const apfm::JsonPath& where, const json& value,
        const std::vector<std::pair<const char*, T>>& names) {
  const std::string& text = where.string(value);
  std::string known;
  for (const auto& [name, item] : names) {
    if (text == name) return item;
    known += (known.empty() ? "" : ", ") + std::string(name);
  }
  where.fail("'" + text + "' is none of " + known);
}

template <typename T>
std::string nameOf(T item, const std::vector<std::pair<const char*, T>>& names) {
  for (const auto& [name, value] : names) {
    if (value == item) return name;
  }
  return names.front().first;
}

double positive(const apfm::JsonPath& where, const json& value, double max) {
  const double number = where.number(value);
  if (!(number > 0.0) || number > max) {
    where.fail("must be above 0 and at most " + std::to_string(static_cast<int>(max)));
  }
  return number;
}

QColor colorOf(const apfm::JsonPath& where, const json& value) {
  const QColor color(QString::fromStdString(where.string(value)));
  if (!color.isValid()) where.fail("not a colour ('#rrggbb' or a name such as 'black')");
  return color;
}

/// "auto" or [min, max] (either may be null: fitted).
FigureStyle::Range rangeOf(const apfm::JsonPath& where, const json& value) {
  FigureStyle::Range range;
  if (value.is_string() && value.get<std::string>() == "auto") return range;
  if (!value.is_array() || value.size() != 2) where.fail("must be \"auto\" or [min, max]");
  const auto end = [&](std::size_t i) {
    const double number = where.index(i).number(value[i]);
    if (!std::isfinite(number) || std::abs(number) > kMaxAxisValue) {
      where.index(i).fail("must be finite and within +-1e12");
    }
    return number;
  };
  if (!value[0].is_null()) range.min = end(0);
  if (!value[1].is_null()) range.max = end(1);
  if (range.min && range.max && !(*range.min < *range.max)) where.fail("min must be below max");
  if (range.min && range.max && !usableSpan(*range.min, *range.max)) {
    where.fail("the span must be at least 1e-9 of the values' magnitude");
  }
  return range;
}

json rangeJson(const FigureStyle::Range& range) {
  if (range.isAuto()) return "auto";
  return json::array(
      {range.min ? json(*range.min) : json(), range.max ? json(*range.max) : json()});
}

struct NamedLine {
  const char* name;
  FigureStyle::Line FigureStyle::*line;
};

const std::vector<NamedLine>& lineNames() {
  static const std::vector<NamedLine> kLines = {
      {"repulsive", &FigureStyle::repulsive}, {"attractive", &FigureStyle::attractive},
      {"total", &FigureStyle::total},         {"safe", &FigureStyle::safe},
      {"scan", &FigureStyle::scan},           {"threshold", &FigureStyle::threshold},
      {"path", &FigureStyle::path},           {"heading", &FigureStyle::heading}};
  return kLines;
}

std::vector<std::string> lineKeys(std::vector<std::string> extra) {
  for (const NamedLine& line : lineNames()) extra.emplace_back(line.name);
  return extra;
}

void readFont(FigureStyle& style, const apfm::JsonPath& where, const json& font) {
  where.object(font);
  where.rejectUnknownKeys(font,
                          {"family", "title_pt", "label_pt", "tick_pt", "legend_pt", "caption_pt"});
  if (font.contains("family")) {
    style.font_family = QString::fromStdString(where.key("family").string(font["family"]));
  }
  const std::pair<const char*, double FigureStyle::*> sizes[] = {
      {"title_pt", &FigureStyle::title_pt},
      {"label_pt", &FigureStyle::label_pt},
      {"tick_pt", &FigureStyle::tick_pt},
      {"legend_pt", &FigureStyle::legend_pt},
      {"caption_pt", &FigureStyle::caption_pt}};
  for (const auto& [key, member] : sizes) {
    if (font.contains(key)) style.*member = positive(where.key(key), font[key], 72.0);
  }
}

void readLines(FigureStyle& style, const apfm::JsonPath& where, const json& lines) {
  where.object(lines);
  where.rejectUnknownKeys(lines, lineKeys({"grid_pt"}));
  if (lines.contains("grid_pt")) {
    style.grid_width_pt = positive(where.key("grid_pt"), lines["grid_pt"], 20.0);
  }
  for (const NamedLine& named_line : lineNames()) {
    if (!lines.contains(named_line.name)) continue;
    const apfm::JsonPath at = where.key(named_line.name);
    const json& value = lines[named_line.name];
    at.object(value);
    at.rejectUnknownKeys(value, {"width_pt", "dash"});
    FigureStyle::Line& line = style.*named_line.line;
    if (value.contains("width_pt"))
      line.width_pt = positive(at.key("width_pt"), value["width_pt"], 20.0);
    if (value.contains("dash")) line.dash = named(at.key("dash"), value["dash"], dashNames());
  }
}

void readPalette(FigureStyle& style, const apfm::JsonPath& where, const json& palette) {
  if (palette.is_string()) {
    if (palette.get<std::string>() != "theme")
      where.fail("must be \"theme\" or an object of colours");
    style.theme_colors = true;
    return;
  }
  where.object(palette);
  where.rejectUnknownKeys(palette, lineKeys({"obstacles", "grid"}));
  style.theme_colors = false;
  for (const NamedLine& named_line : lineNames()) {
    if (palette.contains(named_line.name)) {
      (style.*named_line.line).color =
          colorOf(where.key(named_line.name), palette[named_line.name]);
    }
  }
  if (palette.contains("obstacles"))
    style.obstacles = colorOf(where.key("obstacles"), palette["obstacles"]);
  if (palette.contains("grid")) style.grid_color = colorOf(where.key("grid"), palette["grid"]);
}

void readAxes(FigureStyle& style, const apfm::JsonPath& where, const json& axes) {
  where.object(axes);
  where.rejectUnknownKeys(axes, {"forces", "scan", "room"});
  const auto panel = [&](const char* name,
                         std::vector<std::pair<const char*, FigureStyle::Range*>> ranges) {
    if (!axes.contains(name)) return;
    const apfm::JsonPath at = where.key(name);
    const json& value = axes[name];
    at.object(value);
    std::vector<std::string> keys;
    for (const auto& range : ranges) keys.emplace_back(range.first);
    at.rejectUnknownKeys(value, keys);
    for (const auto& [key, range] : ranges) {
      if (value.contains(key)) *range = rangeOf(at.key(key), value[key]);
    }
  };
  panel("forces", {{"angle", &style.forces_angle}, {"magnitude", &style.forces_magnitude}});
  panel("scan", {{"angle", &style.scan_angle}, {"range", &style.scan_range}});
  panel("room", {{"x", &style.room_x}, {"y", &style.room_y}});
}

QString colorName(const QColor& color) { return color.name(QColor::HexRgb); }

}  // namespace

FigureStyle FigureStyle::screen() {
  FigureStyle style;
  style.name = QStringLiteral("screen");
  style.theme_colors = true;
  // One pixel (0.75 pt at 96 dpi) lines: the raster engine draws those with its cosmetic
  // stroker, a few times cheaper than outlining and filling a wider pen, which is what keeps a
  // frame switch cheap for noisy scans of thousands of beams (docs/performance.md).
  style.repulsive = {style.repulsive.color, Qt::SolidLine, 0.75};
  style.attractive = {style.attractive.color, Qt::DashLine, 0.75};
  style.total = {style.total.color, Qt::SolidLine, 0.75};
  style.safe = {style.safe.color, Qt::DotLine, 0.75};
  style.scan = {style.scan.color, Qt::SolidLine, 0.75};
  style.threshold = {style.threshold.color, Qt::DashLine, 0.75};
  style.marker_every = 8;
  style.marker_pt = 5.0;
  return style;
}

FigureStyle FigureStyle::readFile(const QString& path) {
  const std::string source = path.toStdString();
  return fromJson(apfm::readJsonFile(source), source, FigureStyle{});
}

FigureStyle FigureStyle::fromJson(const json& doc, const std::string& source,
                                  const FigureStyle& base) {
  FigureStyle style = base;
  const apfm::JsonPath root(source);
  root.object(doc);
  root.rejectUnknownKeys(doc, {"name", "figure", "page", "formats", "font", "titles", "palette",
                               "lines", "markers", "legend", "grid", "axes"});
  if (doc.contains("name"))
    style.name = QString::fromStdString(root.key("name").string(doc["name"]));
  if (doc.contains("figure")) {
    const apfm::JsonPath at = root.key("figure");
    const json& figure = at.object(doc["figure"]);
    at.rejectUnknownKeys(figure, {"width_mm", "height_mm"});
    if (figure.contains("width_mm"))
      style.width_mm = positive(at.key("width_mm"), figure["width_mm"], 2000.0);
    if (figure.contains("height_mm"))
      style.height_mm = positive(at.key("height_mm"), figure["height_mm"], 2000.0);
    if ((style.width_mm > 0.0) != (style.height_mm > 0.0))
      at.fail("give both width_mm and height_mm");
  }
  if (doc.contains("page")) {
    const apfm::JsonPath at = root.key("page");
    const json& page = at.object(doc["page"]);
    at.rejectUnknownKeys(page, {"size", "orientation", "margin_mm"});
    if (page.contains("size")) {
      style.page = named<QPageSize::PageSizeId>(at.key("size"), page["size"],
                                                {{"A4", QPageSize::A4},
                                                 {"A5", QPageSize::A5},
                                                 {"A3", QPageSize::A3},
                                                 {"Letter", QPageSize::Letter},
                                                 {"Legal", QPageSize::Legal}});
    }
    if (page.contains("orientation")) {
      style.orientation = named<QPageLayout::Orientation>(
          at.key("orientation"), page["orientation"],
          {{"portrait", QPageLayout::Portrait}, {"landscape", QPageLayout::Landscape}});
    }
    if (page.contains("margin_mm"))
      style.margin_mm = positive(at.key("margin_mm"), page["margin_mm"], 100.0);
  }
  if (doc.contains("formats")) {
    const apfm::JsonPath at = root.key("formats");
    const json& formats = at.array(doc["formats"]);
    style.formats.clear();
    for (std::size_t i = 0; i < formats.size(); ++i) {
      const QString format = QString::fromStdString(at.index(i).string(formats[i]));
      if (format != QLatin1String("png") && format != QLatin1String("svg") &&
          format != QLatin1String("pdf")) {
        at.index(i).fail("'" + format.toStdString() + "' is none of png, svg, pdf");
      }
      style.formats << format;
    }
    if (style.formats.isEmpty()) at.fail("give at least one format");
  }
  if (doc.contains("font")) readFont(style, root.key("font"), doc["font"]);
  if (doc.contains("titles")) {
    if (!doc["titles"].is_boolean()) root.key("titles").fail("must be true or false");
    style.titles = doc["titles"].get<bool>();
  }
  if (doc.contains("palette")) readPalette(style, root.key("palette"), doc["palette"]);
  if (doc.contains("lines")) readLines(style, root.key("lines"), doc["lines"]);
  if (doc.contains("markers")) {
    const apfm::JsonPath at = root.key("markers");
    const json& markers = doc["markers"];
    if (markers.is_string() && markers.get<std::string>() == "none") {
      style.marker_every = 0;
    } else {
      if (!markers.is_object()) at.fail("must be \"none\" or {\"every\": N, \"size_pt\": S}");
      at.rejectUnknownKeys(markers, {"every", "size_pt"});
      if (markers.contains("every")) {
        style.marker_every = static_cast<int>(at.key("every").integer(markers["every"], 1, 100000));
      }
      if (markers.contains("size_pt"))
        style.marker_pt = positive(at.key("size_pt"), markers["size_pt"], 72.0);
    }
  }
  if (doc.contains("legend"))
    style.legend = named(root.key("legend"), doc["legend"], legendNames());
  if (doc.contains("grid")) {
    if (!doc["grid"].is_boolean()) root.key("grid").fail("must be true or false");
    style.grid = doc["grid"].get<bool>();
  }
  if (doc.contains("axes")) readAxes(style, root.key("axes"), doc["axes"]);
  return style;
}

json FigureStyle::toJson() const {
  json doc;
  doc["name"] = name.toStdString();
  if (width_mm > 0.0) doc["figure"] = {{"width_mm", width_mm}, {"height_mm", height_mm}};
  doc["page"] = {{"size", QPageSize::key(page).toStdString()},
                 {"orientation", orientation == QPageLayout::Portrait ? "portrait" : "landscape"},
                 {"margin_mm", margin_mm}};
  json format_list = json::array();
  for (const QString& format : formats) format_list.push_back(format.toStdString());
  doc["formats"] = format_list;
  doc["font"] = {{"family", font_family.toStdString()},
                 {"title_pt", title_pt},
                 {"label_pt", label_pt},
                 {"tick_pt", tick_pt},
                 {"legend_pt", legend_pt},
                 {"caption_pt", caption_pt}};
  doc["titles"] = titles;
  json palette = json::object();
  json lines = json::object();
  for (const NamedLine& named_line : lineNames()) {
    const Line& line = this->*named_line.line;
    palette[named_line.name] = colorName(line.color).toStdString();
    lines[named_line.name] = {{"width_pt", line.width_pt},
                              {"dash", nameOf(line.dash, dashNames())}};
  }
  palette["obstacles"] = colorName(obstacles).toStdString();
  palette["grid"] = colorName(grid_color).toStdString();
  lines["grid_pt"] = grid_width_pt;
  doc["palette"] = theme_colors ? json("theme") : palette;
  doc["lines"] = lines;
  doc["markers"] =
      marker_every == 0 ? json("none") : json{{"every", marker_every}, {"size_pt", marker_pt}};
  doc["legend"] = nameOf(legend, legendNames());
  doc["grid"] = grid;
  doc["axes"] = {
      {"forces", {{"angle", rangeJson(forces_angle)}, {"magnitude", rangeJson(forces_magnitude)}}},
      {"scan", {{"angle", rangeJson(scan_angle)}, {"range", rangeJson(scan_range)}}},
      {"room", {{"x", rangeJson(room_x)}, {"y", rangeJson(room_y)}}}};
  return doc;
}

QSize FigureStyle::figureSizePx(double dpi, const QSize& fallback) const {
  if (width_mm <= 0.0 || height_mm <= 0.0) return fallback;
  return QSize(static_cast<int>(std::lround(width_mm / 25.4 * dpi)),
               static_cast<int>(std::lround(height_mm / 25.4 * dpi)));
}

QPen FigureStyle::pen(const Line& line, const QColor& theme_color, double dpi) const {
  QPen result(color(line.color, theme_color), px(line.width_pt, dpi), line.dash);
  // Round caps would turn a dotted line into a row of beads at small widths; flat ones keep the
  // dash pattern readable, and mitre joins are cheaper to stroke than round ones.
  result.setCapStyle(Qt::FlatCap);
  if (line.dash == Qt::SolidLine) {
    // Qt Charts strokes a solid series one segment at a time (one SVG element per beam) and any
    // other pen as one path: a single dash longer than any chart is solid and one path.
    result.setDashPattern({1e6, 1e-6});
  }
  return result;
}

Theme FigureStyle::chartTheme(const Theme& theme) const {
  if (theme_colors) return theme;
  Theme paper = Theme::light();
  paper.plot_background = Qt::white;
  paper.plot_area = Qt::white;
  paper.text = Qt::black;
  paper.axis = Qt::black;
  paper.grid = grid_color;
  return paper;
}

}  // namespace apfm::plotter
