#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <functional>
#include <string>

namespace apfm::test {

/// The address space a hostile input is read in: what the second attack ran with (issue 29).
inline constexpr rlim_t kAttackAddressSpaceBytes = rlim_t{2} << 30;

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSpaceLimited = false;  // ASan's shadow alone reserves terabytes
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSpaceLimited = false;
#else
inline constexpr bool kAddressSpaceLimited = true;
#endif
#else
inline constexpr bool kAddressSpaceLimited = true;
#endif

/// Runs `body` in a child process under a 2 GB address-space limit (none under ASan, whose
/// shadow memory needs more), with a watchdog that kills a child that hangs (a FIFO waited on
/// for ever fails the test instead of stalling the suite; no speed is asserted). `body` returns
/// "" when all is well, else what is wrong. Returns "" or what went wrong: the body's text, an
/// exception, or the signal that ended the child.
inline std::string inLimitedChild(const std::function<std::string()>& body,
                                  unsigned watchdog_s = 900) {
  int fds[2];
  if (::pipe(fds) != 0) return "pipe failed";
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return "fork failed";
  if (pid == 0) {
    ::close(fds[0]);
    if (kAddressSpaceLimited) {
      const rlimit limit{kAttackAddressSpaceBytes, kAttackAddressSpaceBytes};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    ::alarm(watchdog_s);
    std::string problem;
    try {
      problem = body();
    } catch (const std::exception& e) {
      problem = std::string("threw: ") + e.what();
    } catch (...) {
      problem = "threw something";
    }
    if (!problem.empty()) {
      const ssize_t written = ::write(fds[1], problem.data(), problem.size());
      (void)written;
    }
    ::close(fds[1]);
    ::_exit(problem.empty() ? 0 : 3);
  }
  ::close(fds[1]);
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(fds[0], buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFSIGNALED(status)) {
    return "the child died of signal " + std::to_string(WTERMSIG(status)) +
           (WTERMSIG(status) == SIGALRM ? " (it hung)" : "");
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    return out.empty() ? "the child exited " + std::to_string(WEXITSTATUS(status)) : out;
  }
  return "";
}

}  // namespace apfm::test
