#include "apfm/sim/shape.h"

namespace apfm::sim {

std::string_view shapeKindName(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kCylinder:
      return "cylinder";
    case ShapeKind::kBox:
      return "box";
    case ShapeKind::kSegment:
      return "segment";
    case ShapeKind::kPolyline:
      return "polyline";
  }
  return "unknown";
}

}  // namespace apfm::sim
