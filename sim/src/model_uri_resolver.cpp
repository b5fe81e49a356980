#include "model_uri_resolver.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace apfm::sim {
namespace {

namespace fs = std::filesystem;

bool isThere(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

void addList(std::vector<std::string>& out, const char* env_name) {
  const char* value = std::getenv(env_name);
  if (!value) return;
  const std::string list = value;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(':', begin), list.size());
    if (end > begin) out.push_back(list.substr(begin, end - begin));
    begin = end + 1;
  }
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// %20 and the like, as a URI writes a space.
std::string percentDecoded(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (begin <= s.size()) {
    const std::size_t end = std::min(s.find('/', begin), s.size());
    if (end > begin) parts.push_back(s.substr(begin, end - begin));
    begin = end + 1;
  }
  return parts;
}

bool isNumber(const std::string& s) {
  return !s.empty() && s.size() < 10 &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// The Fuel URI after "HOST/": "1.0/OWNER/models/NAME[/...]", or the parts' count is wrong.
struct FuelParts {
  std::string owner, name, version, rest;
  bool ok = false;
};

FuelParts fuelParts(const std::string& after_host) {
  FuelParts p;
  std::vector<std::string> parts = split(percentDecoded(after_host));
  if (!parts.empty() && parts[0] == "1.0") parts.erase(parts.begin());
  if (parts.size() < 3 || lower(parts[1]) != "models") return p;
  // Nothing of a Fuel URI may lead out of its model's folder in the cache.
  if (std::find(parts.begin(), parts.end(), "..") != parts.end()) return p;
  p.owner = parts[0];
  p.name = parts[2];
  std::size_t i = 3;
  if (i < parts.size() && (isNumber(parts[i]) || parts[i] == "tip")) p.version = parts[i++];
  if (i < parts.size() && parts[i] == "files") ++i;
  for (; i < parts.size(); ++i) p.rest += (p.rest.empty() ? "" : "/") + parts[i];
  p.ok = true;
  return p;
}

/// Whether `p`, its links followed, lies under one of `dirs` (theirs followed): a link inside a
/// model path may point to another folder only when a model path holds that folder too.
bool staysUnder(const fs::path& p, const std::vector<std::string>& dirs) {
  std::error_code ec;
  const fs::path real = fs::canonical(p, ec);
  if (ec) return false;
  return std::any_of(dirs.begin(), dirs.end(), [&](const std::string& dir) {
    std::error_code dir_ec;
    const fs::path home = fs::canonical(dir, dir_ec);
    return !dir_ec &&
           std::mismatch(home.begin(), home.end(), real.begin(), real.end()).first == home.end();
  });
}

}  // namespace

ModelUriResolver::ModelUriResolver(const std::string& world_path,
                                   const std::vector<std::string>& model_paths)
    : model_dirs_(model_paths) {
  for (const char* env :
       {"GAZEBO_MODEL_PATH", "GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "SDF_PATH"}) {
    addList(model_dirs_, env);
  }
  fs::path dir = fs::path(world_path).parent_path();
  if (dir.empty()) dir = ".";
  model_dirs_.push_back(dir.string());
  model_dirs_.push_back((dir / "models").string());
  model_dirs_.push_back((dir / ".." / "models").lexically_normal().string());

  addList(fuel_caches_, "GZ_FUEL_CACHE_PATH");
  if (const char* home = std::getenv("HOME"); home && *home) {
    fuel_caches_.push_back((fs::path(home) / ".gz" / "fuel").string());
    fuel_caches_.push_back((fs::path(home) / ".ignition" / "fuel").string());
  }
}

std::string ModelUriResolver::listed(const std::vector<std::string>& places) {
  std::string list;
  for (const std::string& place : places) list += (list.empty() ? "" : ", ") + place;
  return list;
}

std::string ModelUriResolver::modelName(const std::string& uri) {
  const std::size_t scheme = uri.find("://");
  if (scheme == std::string::npos) return "";
  const std::string kind = lower(uri.substr(0, scheme));
  const std::string rest = uri.substr(scheme + 3);
  if (kind == "model") {
    const auto parts = split(rest);
    return parts.empty() ? "" : parts[0];
  }
  if (kind == "http" || kind == "https") {
    const std::size_t slash = rest.find('/');
    const FuelParts p = fuelParts(slash == std::string::npos ? "" : rest.substr(slash + 1));
    return p.ok ? p.name : "";
  }
  return "";
}

ModelUriResolver::Result ModelUriResolver::resolve(const std::string& uri,
                                                   const std::string& base_dir) const {
  const std::size_t scheme = uri.find("://");
  if (scheme == std::string::npos) {
    const fs::path p = fs::path(uri).is_absolute() ? fs::path(uri) : fs::path(base_dir) / uri;
    Result r;
    r.searched.push_back(p.lexically_normal().string());
    if (isThere(p)) r.path = p.lexically_normal().string();
    return r;
  }
  const std::string kind = lower(uri.substr(0, scheme));
  const std::string rest = uri.substr(scheme + 3);
  if (kind == "model") return resolveModel(percentDecoded(rest));
  if (kind == "file") return resolve(rest, base_dir);
  if (kind == "http" || kind == "https") {
    const std::size_t slash = rest.find('/');
    if (slash != std::string::npos)
      return resolveFuel(rest.substr(0, slash), rest.substr(slash + 1));
  }
  Result r;
  r.searched.push_back("(nowhere: a '" + kind + "://' URI has no place on this machine)");
  return r;
}

ModelUriResolver::Result ModelUriResolver::resolveModel(const std::string& rest) const {
  Result r;
  // A model:// URI names a place under a model path: an absolute path or a `..` past its start
  // (percent-decoded already) would leave them, and is found nowhere.
  const fs::path relative = fs::path(rest).lexically_normal();
  const bool leaves = relative.is_absolute() || (!relative.empty() && *relative.begin() == "..");
  if (leaves) {
    r.searched.push_back("(nowhere: 'model://" + rest + "' leads out of the model paths)");
    return r;
  }
  for (const std::string& dir : model_dirs_) {
    const fs::path p = (fs::path(dir) / rest).lexically_normal();
    r.searched.push_back(p.string());
    if (isThere(p) && staysUnder(p, model_dirs_)) {
      r.path = p.string();
      return r;
    }
  }
  return r;
}

ModelUriResolver::Result ModelUriResolver::resolveFuel(const std::string& host,
                                                       const std::string& after_host) const {
  Result r;
  const FuelParts p = fuelParts(after_host);
  if (!p.ok) {
    r.searched.push_back("(nowhere: not a Fuel model URI, HOST/1.0/OWNER/models/NAME)");
    return r;
  }
  for (const std::string& cache : fuel_caches_) {
    for (const auto& [owner, name] :
         {std::pair{lower(p.owner), lower(p.name)}, std::pair{p.owner, p.name}}) {
      const fs::path model = fs::path(cache) / lower(host) / owner / "models" / name;
      std::string version = p.version;
      if (version.empty() || version == "tip") {
        // The newest version is the largest number among the model's folders.
        long best = -1;
        std::error_code ec;
        for (fs::directory_iterator it(model, ec), end; !ec && it != end; it.increment(ec)) {
          const std::string v = it->path().filename().string();
          if (isNumber(v) && std::stol(v) > best) best = std::stol(v);
        }
        if (best >= 0) version = std::to_string(best);
      }
      const fs::path found = version.empty() ? model : model / version / p.rest;
      const std::string shown = version.empty() ? (model / "VERSION").string() : found.string();
      if (std::find(r.searched.begin(), r.searched.end(), shown) != r.searched.end()) continue;
      r.searched.push_back(shown);
      if (!version.empty() && isThere(found)) {
        r.path = found.lexically_normal().string();
        return r;
      }
    }
  }
  if (fuel_caches_.empty())
    r.searched.push_back("(no Fuel cache: $HOME and $GZ_FUEL_CACHE_PATH unset)");
  return r;
}

}  // namespace apfm::sim
