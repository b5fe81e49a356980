#pragma once

#include <assimp/IOSystem.hpp>
#include <cstdint>
#include <deque>
#include <string>

namespace apfm::sim {

/// The files Assimp reads for one mesh (the mesh and its side files: an OBJ's `.mtl`, ...),
/// opened by us rather than by Assimp's own file system: only regular files, opened without
/// blocking (a FIFO is refused, not waited on), and all of them together at most `budget_bytes`
/// (the mesh's own bound), each read whole into memory before Assimp sees it. The first refusal
/// is kept in problem(); Assimp then finds the file missing.
class BoundedMeshFiles : public Assimp::IOSystem {
 public:
  explicit BoundedMeshFiles(std::uintmax_t budget_bytes)
      : left_(budget_bytes), budget_(budget_bytes) {}

  bool Exists(const char* file) const override;
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override;
  void Close(Assimp::IOStream* stream) override;

  /// "FILE: why" for the first file refused, or empty.
  const std::string& problem() const { return problem_; }

 private:
  std::deque<std::string> texts_;  ///< what the open streams read from
  std::uintmax_t left_;
  std::uintmax_t budget_;
  std::string problem_;
};

}  // namespace apfm::sim
