#pragma once

#include <map>
#include <string>
#include <vector>

#include "model_uri_resolver.h"

namespace apfm::sim {

/// Walks a world's `<include>` tree before SDFormat reads it, so that a model that includes
/// itself (directly or through others) or a tree too large to read is refused with one line
/// instead of recursing until the stack ends, and so that every URI is resolved once with the
/// search order of ModelUriResolver. Each file is parsed once (expat), with entity declarations
/// refused: SDFormat's parser expands none, so none is needed. Used by the world module and by
/// the plain world reader (expat only), so that both report the same models the same way.
class IncludeScanner {
 public:
  /// Bounds of one world's include tree.
  static constexpr int kMaxIncludeDepth = 32;  ///< nested `<include>`s below the world
  static constexpr int kMaxModels = 10000;     ///< included model instances in all

  /// A URI that named nothing on this machine.
  struct Missing {
    std::string uri;
    std::string file;  ///< the file the `<include>` is in
    std::vector<std::string> searched;
  };

  explicit IncludeScanner(const ModelUriResolver& resolver) : resolver_(resolver) {}

  /// Scans `world_path`'s includes. Returns "" or the error line ("<file>: <what>").
  std::string scan(const std::string& world_path);

  /// Where each include URI found resolves (a model folder or file).
  const std::map<std::string, std::string>& resolved() const { return resolved_; }
  /// The URIs that resolved to nothing, in the order they were met, each once.
  const std::vector<Missing>& missing() const { return missing_; }

  /// The lines the world readers give for missing models, after scan(): a harmless one (a
  /// ground plane, a sun) is a warning appended to `warnings` (its URI to `skipped`, when
  /// given: SDFormat skips its include); the first other one is the error returned ("" when
  /// there is none), "<world>: model 'URI' (included in FILE) not found; searched: ...".
  std::string reportMissing(const std::string& world_path, std::vector<std::string>& warnings,
                            std::vector<std::string>* skipped = nullptr) const;

  /// Ground planes and suns: models that, when not there, are skipped, as nothing of them is
  /// at the LiDAR's plane (a plane at z = 0 is below it, a light has no collision).
  static bool harmless(const std::string& model_name);

  /// The SDF file of a model folder, as SDFormat picks it from `model.config` (the `<sdf>` of
  /// the highest version it reads, 1.9 at most), or "" when there is none. One outside the
  /// folder (`..`, an absolute path) is none, and said in `refused` when given.
  static std::string modelFile(const std::string& model_dir, std::string* refused = nullptr);

 private:
  struct Parsed {
    std::vector<std::string> uris;
    std::string error;
  };
  const Parsed& parsed(const std::string& file);
  std::string visit(const std::string& file, std::vector<std::string>& chain);

  const ModelUriResolver& resolver_;
  std::map<std::string, Parsed> files_;
  std::map<std::string, std::string> resolved_;
  std::vector<Missing> missing_;
  int models_ = 0;
};

}  // namespace apfm::sim
