#pragma once

#include <string>

#include "sdf_world.h"

namespace apfm::sim {

/// A reader for plain Gazebo worlds, such as BARN's 300: one `<world>` of models whose links
/// hold box, cylinder, sphere and plane collisions, with `<state>` poses and scales, and nothing
/// that needs SDFormat's machinery (no `<include>`, meshes, nested models, joints, `<frame>`s,
/// `relative_to`/`frame` names, degrees or quaternions). SDFormat takes about 2 s of CPU for
/// one BARN world; this reader takes milliseconds, so the benchmark's 300 worlds cost nothing.
///
/// It gives what the SDFormat module gives for the same file (the same obstacles in the same
/// order, bit for bit: the poses are composed with the same ignition-math operations; the same
/// robot, start pose and warnings). It reads only what decides that; anything it does not know
/// for certain is "not plain", and the caller hands the file to SDFormat, so any world, and any
/// damaged file, ends exactly as it did before this reader existed.
class PlainWorldReader {
 public:
  /// Reads `text`, the content of `request.path`. True: `out` is the world. False: the world
  /// is not plain (or not well-formed XML), `out` is untouched and `why` (when given) names
  /// the first reason with its line. Never throws: an unknown robot name is `out.error`, as
  /// the module reports it.
  static bool read(const std::string& text, const SdfWorldRequest& request, SdfWorld& out,
                   std::string* why = nullptr);
};

}  // namespace apfm::sim
