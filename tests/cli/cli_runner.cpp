#include "cli_runner.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace apfm::test {

CliResult runApfm(const std::string& args, const std::string& env) {
  return runCommand(env + std::string(APFM_CLI) + " " + args);
}

CliResult runCommand(const std::string& command_line) {
  // A file of its own per call: tests of one process may run programs from several threads.
  static std::atomic<int> calls{0};
  const std::string err_file = testing::TempDir() + "/apfm_cli_stderr_" + std::to_string(getpid()) +
                               "_" + std::to_string(calls++) + ".txt";
  const std::string command = command_line + " 2>" + err_file;
  CliResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 65536> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  in.close();
  std::filesystem::remove(err_file);
  return r;
}

std::size_t completeLines(const std::string& path) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) return 0;
  std::ifstream in(path, std::ios::binary);
  std::string text(size, '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace apfm::test
