#pragma once

#include <string>
#include <vector>

namespace apfm::sim {

/// Finds the file or folder a URI of a Gazebo world names, on this machine only (never the
/// network), in the order Gazebo looks (README, "Your own Gazebo world"):
/// - `model://NAME/REST`: in each `--model-path` folder, then each folder of
///   $GAZEBO_MODEL_PATH, $GZ_SIM_RESOURCE_PATH, $IGN_GAZEBO_RESOURCE_PATH and $SDF_PATH
///   (colon-separated lists), then the world's own folder, its `models/` subfolder and the
///   `models/` folder beside it;
/// - `http(s)://HOST/1.0/OWNER/models/NAME[/VERSION][/files/REST]` (a Fuel URI): in the local
///   Fuel caches, $GZ_FUEL_CACHE_PATH, ~/.gz/fuel, ~/.ignition/fuel, as
///   `CACHE/HOST/OWNER/models/NAME/VERSION` (the newest version when none or `tip` is given;
///   the owner and name as written or in lower case, as the Fuel tools store them);
/// - `file://PATH` or a plain path: as it is when absolute, else from `base_dir`.
/// Used by the world module and by the plain world reader: std::filesystem only.
class ModelUriResolver {
 public:
  ModelUriResolver(const std::string& world_path, const std::vector<std::string>& model_paths);

  struct Result {
    std::string path;                   ///< empty when nothing was found
    std::vector<std::string> searched;  ///< every place looked at, in order
  };
  /// `base_dir`: the folder of the file the URI is written in (for relative paths).
  Result resolve(const std::string& uri, const std::string& base_dir) const;
  /// The model-name search folders, in order (for messages and tests).
  const std::vector<std::string>& modelDirs() const { return model_dirs_; }

  /// Places searched as the readers' messages list them: "A, B, C".
  static std::string listed(const std::vector<std::string>& places);

  /// "NAME" of `model://NAME/...` or of a Fuel URI's model, else "".
  static std::string modelName(const std::string& uri);

 private:
  Result resolveModel(const std::string& rest) const;
  Result resolveFuel(const std::string& host, const std::string& rest) const;

  std::vector<std::string> model_dirs_;
  std::vector<std::string> fuel_caches_;
};

}  // namespace apfm::sim
