#pragma once

#include <string>

namespace apfm {

/// What a program says before it blocks on a FIFO it was told to read: a path named on the
/// command line may block like `cat` does (issue 29), but not silently. Off until enable() is
/// called (the programs' main does, before parsing); the libraries then print, on stderr and
/// before the open that blocks, "PROGRAM: waiting for data on FIFO PATH…". Thread-safe once
/// enabled (enable is called once, before any reader runs).
class FifoNotice {
 public:
  /// From now on, beforeOpening() names `program` in its line.
  static void enable(const std::string& program);
  /// Prints the line when notices are enabled and `path` is a FIFO (a regular file, a missing
  /// one or anything else: nothing).
  static void beforeOpening(const std::string& path);
  /// Whether `path` is a FIFO, a device or a socket: something that has no size and cannot be
  /// read twice, so a reader must not open it to peek at its first bytes.
  static bool isStream(const std::string& path);
};

}  // namespace apfm
