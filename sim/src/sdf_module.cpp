#include "sdf_module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace apfm::sim {
namespace {

constexpr const char* kModuleFile = "libapfm_sdf_world.so";

std::vector<std::string> candidates() {
  // A module named by the user is the only one tried: a wrong path says so instead of quietly
  // reading worlds with another build's reader.
  if (const char* env = std::getenv("APFM_SDF_MODULE"); env && *env) return {env};
  std::vector<std::string> paths;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path dir = exe.parent_path();
    paths.push_back((dir / kModuleFile).string());
    paths.push_back((dir / APFM_SDF_MODULE_INSTALL_RELATIVE / kModuleFile).lexically_normal());
  }
  paths.emplace_back(APFM_SDF_MODULE_BUILD_PATH);
  paths.emplace_back(kModuleFile);  // the loader's search path: LD_LIBRARY_PATH, ld.so.cache
  return paths;
}

struct Loaded {
  ReadSdfWorldFn reader = nullptr;
  CutSdfMeshesFn mesh_cutter = nullptr;
  std::string why;
};

Loaded load() {
  Loaded loaded;
  std::string tried;
  auto note = [&](const std::string& what) { tried += (tried.empty() ? "" : "; ") + what; };
  for (const std::string& path : candidates()) {
    // A bare file name goes to the loader's search; a path is tried only if it is there.
    const bool bare = path.find('/') == std::string::npos;
    std::error_code ec;
    if (!bare && !std::filesystem::is_regular_file(path, ec)) {
      note("no " + path);
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* error = dlerror();
      note(error ? error : path);
      continue;
    }
    // Never closed: SDFormat keeps static state that must outlive every call.
    void* entry = dlsym(handle, kSdfWorldEntry);
    void* mesh_entry = dlsym(handle, kSdfMeshEntry);
    if (entry && mesh_entry) {
      loaded.reader = reinterpret_cast<ReadSdfWorldFn>(entry);
      loaded.mesh_cutter = reinterpret_cast<CutSdfMeshesFn>(mesh_entry);
      return loaded;
    }
    note(path + " has no " + (entry ? kSdfMeshEntry : kSdfWorldEntry));
  }
  loaded.why = std::string("reading Gazebo worlds needs ") + kModuleFile + ", not found (" +
               (tried.empty() ? "no candidate" : tried) + "); set APFM_SDF_MODULE to its path";
  return loaded;
}

const Loaded& loadedOnce() {
  static const Loaded loaded = load();
  return loaded;
}

}  // namespace

ReadSdfWorldFn SdfModule::reader(std::string& why) {
  why = loadedOnce().why;
  return loadedOnce().reader;
}

CutSdfMeshesFn SdfModule::meshCutter(std::string& why) {
  why = loadedOnce().why;
  return loadedOnce().mesh_cutter;
}

}  // namespace apfm::sim
