#include "apfm/sim/room_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "apfm/sim/room_file.h"
#include "apfm/sim/world_importer.h"

namespace apfm::sim {

bool isWorldFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".sdf" || ext == ".world";
}

Room loadRoom(const std::string& path, const Parameters& params, const std::string& robot_name,
              std::vector<std::string>* warnings, const std::vector<std::string>& model_paths) {
  if (!isWorldFile(path)) return readRoomFile(path);
  ImportedWorld world = importWorld(path, params, robot_name, model_paths);
  if (warnings) warnings->insert(warnings->end(), world.warnings.begin(), world.warnings.end());
  return std::move(world.room);
}

}  // namespace apfm::sim
