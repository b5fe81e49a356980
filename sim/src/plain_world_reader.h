#pragma once

#include <string>

#include "sdf_world.h"

namespace apfm::sim {

/// A reader for plain Gazebo worlds, such as BARN's 300 and the TurtleBot3 ones: one `<world>`
/// of models (in place or by `<include>` of `model://` and Fuel URIs, nested too) whose links
/// hold box, cylinder, sphere, plane and mesh collisions, with `<state>` poses and scales and
/// common joints, and nothing that needs SDFormat's machinery (no `<frame>`s, `relative_to` or
/// `frame` names, degrees, quaternions, `file://` URIs). SDFormat takes about 2 s of CPU for one
/// BARN world and 0.7 s for the TurtleBot3 house; this reader takes milliseconds. Mesh cuts need
/// Assimp: they go, after the walk, to the world module (SdfModule::meshCutter), loaded then.
///
/// It gives what the SDFormat module gives for the same file (the same obstacles in the same
/// order, bit for bit: the poses are composed with the same ignition-math operations; the same
/// robot, start pose, warnings and errors: includes are resolved by the module's own
/// ModelUriResolver and IncludeScanner, meshes cut by its own function). It reads only what
/// decides that; anything it does not know for certain is "not plain", and the caller hands the
/// file to SDFormat, so any world, and any damaged file, ends exactly as it did before this
/// reader existed.
class PlainWorldReader {
 public:
  /// Reads `text`, the content of `request.path` (its includes from their files). True: `out`
  /// is the world. False: the world is not plain (or not well-formed XML), `out` is untouched
  /// and `why` (when given) names the first reason with its line. Never throws: an unknown
  /// robot name or a mesh that cannot be cut is `out.error`, as the module reports it.
  static bool read(const std::string& text, const SdfWorldRequest& request, SdfWorld& out,
                   std::string* why = nullptr);
};

}  // namespace apfm::sim
