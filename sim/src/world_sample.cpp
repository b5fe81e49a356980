#include "apfm/sim/world_sample.h"

#include <filesystem>

#include "apfm/angles.h"
#include "apfm/json_file.h"
#include "apfm/json_path.h"

namespace apfm::sim {

std::vector<WorldSample> readWorldSamples(const std::string& path) {
  const nlohmann::json doc = readJsonFile(path);
  const JsonPath root(path);
  const auto& obj = root.object(doc);
  root.rejectUnknownKeys(obj, {"samples"});
  const JsonPath at = root.key("samples");
  const auto& list = at.array(root.required(obj, "samples"));
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::vector<WorldSample> samples;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const JsonPath item = at.index(i);
    const auto& s = item.object(list[i]);
    item.rejectUnknownKeys(s, {"name", "world", "start"});
    WorldSample sample;
    sample.name = item.key("name").string(item.required(s, "name"));
    const std::filesystem::path world = item.key("world").string(item.required(s, "world"));
    sample.world_path = (world.is_absolute() ? world : dir / world).lexically_normal().string();
    const JsonPath st = item.key("start");
    const auto& start = st.object(item.required(s, "start"));
    st.rejectUnknownKeys(start, {"x", "y", "yaw_deg"});
    sample.start_world.x_m = st.key("x").number(st.required(start, "x"));
    sample.start_world.y_m = st.key("y").number(st.required(start, "y"));
    if (start.contains("yaw_deg")) {
      sample.start_world.yaw_rad = degToRad(st.key("yaw_deg").number(start.at("yaw_deg")));
    }
    samples.push_back(std::move(sample));
  }
  return samples;
}

}  // namespace apfm::sim
