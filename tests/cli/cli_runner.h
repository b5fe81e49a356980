#pragma once

#include <cstddef>
#include <string>

namespace apfm::test {

/// What one run of a program printed and how it ended.
struct CliResult {
  int exit_code = -1;  ///< the exit status, -1 when the program died of a signal
  std::string out;     ///< standard output, whole
  std::string err;     ///< standard error, whole
};

/// Runs the real `apfm` binary through the shell, as a user or a script would: `args` after the
/// program, `env` ("NAME=value ", may be empty) before it.
CliResult runApfm(const std::string& args, const std::string& env = "");
/// Runs a whole shell command line the same way (its stderr captured).
CliResult runCommand(const std::string& command);

/// The complete lines of `path` as far as it was written when asked (0 when it does not exist):
/// a run's journal can grow faster than a reader to its end could follow, so the read stops at
/// the size the file had.
std::size_t completeLines(const std::string& path);

}  // namespace apfm::test
