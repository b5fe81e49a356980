#pragma once

#include <string>

namespace apfm {

/// The files this process has read, so that no output replaces one of them: the one guard
/// behind every writer (AtomicFileWriter asks it before it creates anything). Readers note the
/// files they open (readTextFile, the mapped JSON reader, the world importer); an output is
/// refused when it is the same file as a noted input: the same path, a symbolic link to it, or
/// a hard link of it (same device and inode).
///
/// The guard is off until guardOutputs() is called: one-shot programs (the command line, the
/// plotter's --export and --report) turn it on; the plotter's window leaves it off, since
/// saving a room over the file it was opened from is what Save means there. Thread-safe.
class InputFiles {
 public:
  /// Remembers `path` as an input (nothing happens when it cannot be stat'ed).
  static void note(const std::string& path);
  /// From now on checkOutput() refuses inputs.
  static void guardOutputs();
  /// Throws apfm::Error "<path>: refusing to overwrite the input <input>" when the guard is on
  /// and `path` names a noted input (directly, through a link, or as a hard link).
  static void checkOutput(const std::string& path);
};

}  // namespace apfm
