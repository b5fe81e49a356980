#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "apfm/external_planner.h"

namespace apfm {

/// Splits a command line into words as a POSIX shell would, without running one: blanks separate
/// words; 'single quotes' keep everything; "double quotes" keep everything but \" \\ \$ \` and
/// a backslash-newline; a backslash outside quotes keeps the next character. No variables,
/// globs or tildes are expanded. Throws apfm::Error for an unclosed quote or no word at all.
std::vector<std::string> splitCommandLine(const std::string& command);

/// The `exec:COMMAND` planner: COMMAND started once (split by splitCommandLine, found on PATH,
/// never through a shell) with sockets as its stdin and stdout (its stderr is ours), one JSON
/// line written and one read per step. Every failure is a PlannerError: the program cannot be
/// started, it exits or closes its stdout, writes a line that is not a JSON object or one longer
/// than kMaxAnswerBytes, or does not answer within `timeout_s`. After a failure the process is
/// killed; otherwise the destructor closes its stdin and waits a moment for it to exit (then
/// kills it). Never leaves a zombie.
class ExecPlanner final : public ExternalPlanner {
 public:
  static constexpr std::size_t kMaxAnswerBytes = 64u << 20;

  ExecPlanner(const std::string& command, double timeout_s);
  ~ExecPlanner() override;
  ExecPlanner(const ExecPlanner&) = delete;
  ExecPlanner& operator=(const ExecPlanner&) = delete;

  nlohmann::json answer(const nlohmann::json& request) override;
  /// Writes the request line straight from the loop's request (appendPlannerRequestLine).
  nlohmann::json answerRequest(const PlannerRequest& request) override;
  /// The child's process id (-1 when it could not be started or has been ended).
  pid_t pid() const { return pid_; }

 private:
  /// Sends `line_` (one request, its newline included) and reads one answer line.
  nlohmann::json exchange();
  [[noreturn]] void fail(const std::string& what);
  [[noreturn]] void failTimeout();
  /// Ends the child: closes our end, then waits up to `grace_s` before killing it.
  void end(double grace_s);
  std::string exitText();

  std::string program_;
  double timeout_s_;
  std::string start_error_;  ///< why the program could not be started, or empty
  int to_child_ = -1;        ///< our end of its stdin (a socket: writes never raise SIGPIPE)
  int from_child_ = -1;      ///< our end of its stdout
  pid_t pid_ = -1;
  int exit_status_ = -1;  ///< waitpid's status once reaped
  std::string buffer_;    ///< bytes read past the last answer line
  std::string line_;      ///< the request being sent, reused from step to step
  bool failed_ = false;
};

}  // namespace apfm
