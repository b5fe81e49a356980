#include "apfm/sim/journal_reader.h"

#include <sstream>

#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/json_file.h"

namespace apfm::sim {

Run readJournal(const std::string& path) {
  const std::string text = readTextFile(path, std::size_t{4} << 30);
  std::vector<std::string> lines;
  std::size_t start = 0;
  bool last_complete = true;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start));
      last_complete = false;
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  if (lines.empty()) throw Error(path + ": the journal is empty");

  std::vector<std::string> warnings;
  nlohmann::json forces = nlohmann::json::array(), lidar = nlohmann::json::array();
  nlohmann::json header;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string where = path + ": line " + std::to_string(i + 1);
    nlohmann::json line;
    try {
      line = nlohmann::json::parse(lines[i]);
    } catch (const nlohmann::json::exception&) {
      // Only the line a kill cut short may be broken: it is the scan in flight.
      if (i + 1 == lines.size() && (!last_complete || i > 0)) {
        warnings.push_back(where + ": an unfinished last line (the scan in flight) is dropped");
        break;
      }
      throw Error(where + ": not a line of an apfm journal");
    }
    if (i == 0) {
      // Compared as JSON: value("format", "") throws where the member is there but no string.
      const auto format = line.is_object() ? line.find("format") : line.end();
      if (!line.is_object() || format == line.end() || *format != "apfm-journal") {
        throw Error(where + ": not an apfm journal (its first line names no format apfm-journal)");
      }
      header = std::move(line);
      continue;
    }
    if (!line.is_object() || !line.contains("forces")) {
      throw Error(where + ": a journal line needs `forces`");
    }
    // Read as JSON first: value("frame", -1) throws nlohmann's own error where the member is
    // there but no number (an object, a string).
    const nlohmann::json frame = line.value("frame", nlohmann::json());
    if (!frame.is_number_integer() || frame != forces.size()) {
      throw Error(where + ": frame " + frame.dump() + " where frame " +
                  std::to_string(forces.size()) + " was due");
    }
    forces.push_back(line["forces"]);
    const nlohmann::json& l = line.contains("lidar") ? line["lidar"] : nlohmann::json();
    lidar.push_back(l.is_null() ? nlohmann::json{{"samples", nlohmann::json::array()}} : l);
  }
  nlohmann::json meta = {{"format", "apfm-recording"}, {"version", 1}, {"status", "interrupted"}};
  if (header.contains("parameters")) meta["parameters"] = header["parameters"];
  if (header.contains("room")) meta["room"] = header["room"];
  if (!forces.empty() && forces.back().contains("pose")) meta["final_pose"] = forces.back()["pose"];
  Run run = runFromJson({{"forces", forces}, {"lidar", lidar}, {"meta", meta}}, path);
  run.warnings.insert(run.warnings.begin(), warnings.begin(), warnings.end());
  return run;
}

}  // namespace apfm::sim
