#include <cstdlib>
#include <nlohmann/json.hpp>

#include "apfm/json_file.h"
#include "axis_span.h"
#include "figure_style.h"
#include "fuzz_input_file.h"

namespace {

using apfm::plotter::FigureStyle;

// Every range the reader accepts is one the panels can draw: finite, within the bound, and a
// span the tick arithmetic advances over (issue 29). Anything else is a finding.
void checkRange(const FigureStyle::Range& range) {
  for (const auto& end : {range.min, range.max}) {
    if (end && !(std::abs(*end) <= apfm::plotter::kMaxAxisValue)) std::abort();
  }
  if (range.min && range.max && !apfm::plotter::usableSpan(*range.min, *range.max)) std::abort();
}

int readStyle(const std::string& path) {
  const FigureStyle style = FigureStyle::fromJson(apfm::readJsonFile(path), path, FigureStyle{});
  for (const FigureStyle::Range* range :
       {&style.forces_angle, &style.forces_magnitude, &style.scan_angle, &style.scan_range,
        &style.room_x, &style.room_y}) {
    checkRange(*range);
  }
  // What a style writes, it reads back (the settings keep it so).
  const nlohmann::json saved = style.toJson();
  (void)FigureStyle::fromJson(saved, "settings", FigureStyle{});
  return 0;
}

}  // namespace

APFM_FUZZ_READER(readStyle)
