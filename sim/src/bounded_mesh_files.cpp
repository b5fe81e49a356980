#include "bounded_mesh_files.h"

#include <assimp/MemoryIOWrapper.h>
#include <sys/stat.h>

#include <cstring>

#include "regular_file.h"

namespace apfm::sim {

bool BoundedMeshFiles::Exists(const char* file) const {
  // Anything there "exists": Open then refuses what is not a regular file, and says so (a FIFO
  // reported missing would be skipped without a word).
  struct stat st {};
  return file && ::stat(file, &st) == 0;
}

Assimp::IOStream* BoundedMeshFiles::Open(const char* file, const char* mode) {
  if (!file || !mode || std::strchr(mode, 'w') || std::strchr(mode, 'a')) return nullptr;
  const auto refuse = [&](const std::string& why) -> Assimp::IOStream* {
    if (problem_.empty()) problem_ = std::string(file) + ": " + why;
    return nullptr;
  };
  std::string text, why;
  if (!readRegularFile(file, left_, text, why)) {
    return refuse(why + (left_ < budget_ ? " (the mesh and its side files share " +
                                               std::to_string(budget_ >> 20) + " MiB)"
                                         : std::string()));
  }
  left_ -= text.size();
  texts_.push_back(std::move(text));
  const std::string& kept = texts_.back();
  return new Assimp::MemoryIOStream(reinterpret_cast<const std::uint8_t*>(kept.data()),
                                    kept.size());
}

void BoundedMeshFiles::Close(Assimp::IOStream* stream) { delete stream; }

}  // namespace apfm::sim
