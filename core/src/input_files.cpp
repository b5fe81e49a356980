#include "apfm/input_files.h"

#include <sys/stat.h>

#include <atomic>
#include <map>
#include <mutex>
#include <utility>

#include "apfm/error.h"

namespace apfm {
namespace {

using FileId = std::pair<dev_t, ino_t>;

struct Registry {
  std::mutex mutex;
  std::map<FileId, std::string> inputs;  ///< the first path each file was read by
  std::atomic<bool> guarding{false};
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void InputFiles::note(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.inputs.try_emplace(FileId{st.st_dev, st.st_ino}, path);
}

void InputFiles::guardOutputs() { registry().guarding = true; }

void InputFiles::checkOutput(const std::string& path) {
  Registry& r = registry();
  if (!r.guarding) return;
  // stat follows symbolic links, so a link to an input is the input; a hard link shares its
  // inode. An output that does not exist yet cannot be an input.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;
  const std::lock_guard lock(r.mutex);
  const auto it = r.inputs.find(FileId{st.st_dev, st.st_ino});
  if (it == r.inputs.end()) return;
  const std::string same =
      it->second == path ? "it is an input of this command" : "it is the input " + it->second;
  throw Error(path + ": refusing to overwrite the file: " + same);
}

}  // namespace apfm
