#pragma once

#include <string>

#include "sdf_world.h"

namespace apfm::sim {

/// The SDFormat world reader module (libapfm_sdf_world.so), loaded on first use and kept for
/// the life of the process. With $APFM_SDF_MODULE set, that file and no other; else, in order:
/// beside the program; in the install tree relative to the program (../lib/.../apfm); where
/// this build put it; then on the loader's own search path.
class SdfModule {
 public:
  /// The module's reader, or nullptr with `why` saying what was tried. Thread-safe.
  static ReadSdfWorldFn reader(std::string& why);
  /// The module's mesh cutter (the same module, the same search), or nullptr with `why`.
  static CutSdfMeshesFn meshCutter(std::string& why);
};

}  // namespace apfm::sim
