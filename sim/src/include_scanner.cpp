#include "include_scanner.h"

#include <expat.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "regular_file.h"

namespace apfm::sim {
namespace {

namespace fs = std::filesystem;

// An included file is read whole before SDFormat reads it: the bound of a world file.
constexpr std::uintmax_t kMaxIncludedFileBytes = std::uintmax_t{64} << 20;

/// The elements of one XML file this scanner wants, collected by expat's callbacks.
struct XmlWalk {
  XML_Parser parser = nullptr;
  std::vector<std::string> stack;
  std::string text;
  bool in_wanted = false;
  // For a world or model file: the `<uri>` of each `<include>`.
  std::vector<std::string> include_uris;
  // For model.config: each `<sdf version="V">FILE</sdf>` under `<model>`.
  std::vector<std::pair<std::string, std::string>> sdf_files;
  std::string version;
  bool entity_declared = false;
  int entity_line = 0;
};

void XMLCALL onStart(void* data, const XML_Char* name, const XML_Char** attrs) {
  auto& w = *static_cast<XmlWalk*>(data);
  const std::string element = name;
  const std::string parent = w.stack.empty() ? "" : w.stack.back();
  w.stack.push_back(element);
  w.in_wanted = (element == "uri" && parent == "include") ||
                (element == "sdf" && parent == "model" && w.stack.size() == 2);
  w.text.clear();
  w.version.clear();
  if (w.in_wanted && element == "sdf") {
    for (int i = 0; attrs[i]; i += 2) {
      if (std::string(attrs[i]) == "version") w.version = attrs[i + 1];
    }
  }
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

void XMLCALL onEnd(void* data, const XML_Char* /*name*/) {
  auto& w = *static_cast<XmlWalk*>(data);
  if (w.in_wanted) {
    if (w.stack.back() == "uri") {
      w.include_uris.push_back(trimmed(w.text));
    } else {
      w.sdf_files.emplace_back(w.version, trimmed(w.text));
    }
  }
  w.in_wanted = false;
  w.stack.pop_back();
}

void XMLCALL onText(void* data, const XML_Char* s, int len) {
  auto& w = *static_cast<XmlWalk*>(data);
  if (w.in_wanted) w.text.append(s, static_cast<std::size_t>(len));
}

void XMLCALL onEntity(void* data, const XML_Char*, int, const XML_Char*, int, const XML_Char*,
                      const XML_Char*, const XML_Char*, const XML_Char*) {
  auto& w = *static_cast<XmlWalk*>(data);
  w.entity_declared = true;
  w.entity_line = static_cast<int>(XML_GetCurrentLineNumber(w.parser));
  XML_StopParser(w.parser, XML_FALSE);
}

/// Parses `path`; "" or the error. A file that is not well-formed XML is no error here: SDFormat
/// reads it next and says where it breaks, in its own words.
std::string walkXml(const std::string& path, XmlWalk& w) {
  // Only a regular file, without blocking (an include that names a FIFO), within the world's
  // bound: read by us before SDFormat opens it.
  std::string text, why;
  if (!readRegularFile(path, kMaxIncludedFileBytes, text, why)) return path + ": " + why;
  XML_Parser parser = XML_ParserCreate(nullptr);
  if (!parser) return path + ": out of memory";
  w.parser = parser;
  XML_SetUserData(parser, &w);
  XML_SetElementHandler(parser, onStart, onEnd);
  XML_SetCharacterDataHandler(parser, onText);
  XML_SetEntityDeclHandler(parser, onEntity);
  // External entities and DTDs are never fetched: no handler for them is set.
  XML_SetParamEntityParsing(parser, XML_PARAM_ENTITY_PARSING_NEVER);
  XML_Parse(parser, text.data(), static_cast<int>(text.size()), XML_TRUE);
  XML_ParserFree(parser);
  if (w.entity_declared) {
    return path + ": line " + std::to_string(w.entity_line) +
           ": an XML entity declaration (not read: SDF and Collada need none)";
  }
  return "";
}

/// "1.5" as (1, 5) for comparison; a version that does not read as numbers is (0, 0).
std::pair<int, int> versionOf(const std::string& v) {
  std::pair<int, int> out{0, 0};
  std::istringstream in(v);
  char dot = 0;
  if (!(in >> out.first >> dot >> out.second) || dot != '.') return {0, 0};
  return out;
}

}  // namespace

bool IncludeScanner::harmless(const std::string& model_name) {
  std::string key;
  for (const unsigned char c : model_name) {
    if (std::isalnum(c)) key += static_cast<char>(std::tolower(c));
  }
  return key == "groundplane" || key == "sun";
}

std::string IncludeScanner::reportMissing(const std::string& world_path,
                                          std::vector<std::string>& warnings,
                                          std::vector<std::string>* skipped) const {
  for (const Missing& m : missing_) {
    if (!harmless(ModelUriResolver::modelName(m.uri))) {
      return world_path + ": model '" + m.uri + "' (included in " + m.file +
             ") not found; searched: " + ModelUriResolver::listed(m.searched);
    }
    warnings.push_back(world_path + ": model '" + m.uri +
                       "' not found, skipped (it has nothing at the LiDAR's plane)");
    if (skipped) skipped->push_back(m.uri);
  }
  return "";
}

std::string IncludeScanner::modelFile(const std::string& model_dir, std::string* refused) {
  const fs::path config = fs::path(model_dir) / "model.config";
  std::error_code ec;
  if (!fs::is_regular_file(config, ec)) return "";
  XmlWalk w;
  if (!walkXml(config.string(), w).empty()) return "";
  std::pair<int, int> best{-1, -1};
  std::string file;
  for (const auto& [version, name] : w.sdf_files) {
    const auto v = versionOf(version);
    if (v > std::pair{1, 9} || v <= best || name.empty()) continue;
    best = v;
    file = name;
  }
  if (file.empty()) return "";
  // The model's SDF file is in its folder: `<sdf>../../x</sdf>` or an absolute path is not read.
  const fs::path relative = fs::path(file).lexically_normal();
  if (relative.is_absolute() || (!relative.empty() && *relative.begin() == "..")) {
    if (refused) {
      *refused = config.string() + ": names the model's file '" + file +
                 "' outside the model's folder (not read)";
    }
    return "";
  }
  return (fs::path(model_dir) / file).lexically_normal().string();
}

const IncludeScanner::Parsed& IncludeScanner::parsed(const std::string& file) {
  const auto it = files_.find(file);
  if (it != files_.end()) return it->second;
  XmlWalk w;
  Parsed p;
  p.error = walkXml(file, w);
  p.uris = std::move(w.include_uris);
  return files_.emplace(file, std::move(p)).first->second;
}

std::string IncludeScanner::scan(const std::string& world_path) {
  std::vector<std::string> chain;
  return visit(world_path, chain);
}

std::string IncludeScanner::visit(const std::string& file, std::vector<std::string>& chain) {
  const Parsed& p = parsed(file);
  if (!p.error.empty()) return p.error;
  chain.push_back(file);
  const std::string base = fs::path(file).parent_path().string();
  for (const std::string& uri : p.uris) {
    const ModelUriResolver::Result r = resolver_.resolve(uri, base);
    if (r.path.empty()) {
      const bool known = std::any_of(missing_.begin(), missing_.end(),
                                     [&](const Missing& m) { return m.uri == uri; });
      if (!known) missing_.push_back({uri, file, r.searched});
      continue;
    }
    resolved_[uri] = r.path;
    std::error_code ec;
    std::string refused;
    const std::string model = fs::is_directory(r.path, ec) ? modelFile(r.path, &refused) : r.path;
    if (!refused.empty()) return refused;
    if (model.empty()) continue;  // SDFormat says what is wrong with the folder
    if (++models_ > kMaxModels) {
      return chain.front() + ": more than " + std::to_string(kMaxModels) +
             " included models (the reader's bound; at '" + uri + "')";
    }
    if (std::find(chain.begin(), chain.end(), model) != chain.end()) {
      return file + ": '" + uri + "' includes itself (" + model + " is already being read)";
    }
    if (static_cast<int>(chain.size()) > kMaxIncludeDepth) {
      return chain.front() + ": includes nested more than " + std::to_string(kMaxIncludeDepth) +
             " deep (the reader's bound; at '" + uri + "' in " + file + ")";
    }
    if (std::string error = visit(model, chain); !error.empty()) return error;
  }
  chain.pop_back();
  return "";
}

}  // namespace apfm::sim
