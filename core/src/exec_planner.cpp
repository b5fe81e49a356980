#include "apfm/exec_planner.h"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "apfm/error.h"
#include "apfm/method_planner.h"
#include "apfm/quoted.h"
#include "cpu_pair.h"
#include "methods.h"

extern char** environ;

namespace apfm {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kSpin = std::chrono::microseconds(40);  ///< see exchange()

int millisLeft(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(std::min<long long>(left + 1, 1 << 30));
}

std::string number(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

PlannerCpu plannerCpuFromWord(const std::string& word) {
  if (word == "auto") return PlannerCpu::kAuto;
  if (word == "any") return PlannerCpu::kAny;
  throw Error("planner_cpu " + quotedExcerpt(word) + " is neither auto nor any");
}

std::vector<std::string> splitCommandLine(const std::string& command) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (std::size_t i = 0; i < command.size(); ++i) {
    const char c = command[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(std::move(word));
      word.clear();
      in_word = false;
    } else if (c == '\'') {
      const std::size_t end = command.find('\'', i + 1);
      if (end == std::string::npos)
        throw Error("command " + quotedExcerpt(command) + ": unclosed '");
      word.append(command, i + 1, end - i - 1);
      i = end;
      in_word = true;
    } else if (c == '"') {
      std::size_t j = i + 1;
      for (; j < command.size() && command[j] != '"'; ++j) {
        const char n = j + 1 < command.size() ? command[j + 1] : '\0';
        if (command[j] == '\\' && (n == '"' || n == '\\' || n == '$' || n == '`')) {
          word += n;
          ++j;
        } else if (command[j] == '\\' && n == '\n') {
          ++j;
        } else {
          word += command[j];
        }
      }
      if (j >= command.size()) throw Error("command " + quotedExcerpt(command) + ": unclosed \"");
      i = j;
      in_word = true;
    } else if (c == '\\') {
      if (i + 1 < command.size() && command[i + 1] != '\n') word += command[i + 1];
      in_word = in_word || i + 1 < command.size();
      ++i;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(std::move(word));
  if (words.empty()) throw Error("command " + quotedExcerpt(command) + " names no program");
  return words;
}

ExecPlanner::ExecPlanner(const std::string& command, double timeout_s, PlannerCpu cpu)
    : timeout_s_(timeout_s), cpu_(cpu), pair_(std::make_unique<CpuPair>()) {
  const std::vector<std::string> words = splitCommandLine(command);
  program_ = words.front();
  // Two sockets rather than pipes: send() with MSG_NOSIGNAL never raises SIGPIPE in this
  // process when the planner has gone, and its closing its stdout is seen apart from its stdin.
  int in[2], out[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in) != 0) {
    start_error_ = std::string("cannot make its pipe: ") + std::strerror(errno);
    return;
  }
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, out) != 0) {
    start_error_ = std::string("cannot make its pipe: ") + std::strerror(errno);
    close(in[0]);
    close(in[1]);
    return;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // dup2 clears close-on-exec on the copies: the child keeps its stdin and stdout only.
  posix_spawn_file_actions_adddup2(&actions, in[1], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  std::vector<char*> argv;
  for (const auto& w : words) argv.push_back(const_cast<char*>(w.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, program_.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(in[1]);
  close(out[1]);
  if (rc != 0) {
    close(in[0]);
    close(out[0]);
    start_error_ = "cannot start " + quotedExcerpt(program_) + ": " + std::strerror(rc);
    return;
  }
  to_child_ = in[0];
  from_child_ = out[0];
  pid_ = pid;
}

ExecPlanner::~ExecPlanner() { end(failed_ ? 0.0 : 1.0); }

int ExecPlanner::pinnedCpu() const { return pair_->cpu(); }

void ExecPlanner::noteAnswer(double seconds) {
  if (cpu_ != PlannerCpu::kAuto || answer_s_.size() >= kAnswersToDecide) return;
  answer_s_.push_back(seconds);
  if (answer_s_.size() < kAnswersToDecide) return;
  // The median, not the mean: the first answer carries the planner's start-up.
  std::vector<double> sorted = answer_s_;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  if (sorted[sorted.size() / 2] < fast_answer_s_) pair_->pin(pid_);
}

void ExecPlanner::end(double grace_s) {
  pair_->release();
  for (int* fd : {&to_child_, &from_child_}) {
    if (*fd >= 0) close(*fd);
    *fd = -1;
  }
  if (pid_ <= 0) return;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(grace_s));
  for (;;) {
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_ || (r < 0 && errno != EINTR)) {
      exit_status_ = status;
      break;
    }
    if (Clock::now() >= deadline) {
      kill(pid_, SIGKILL);
      while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      exit_status_ = status;
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  pid_ = -1;
}

std::string ExecPlanner::exitText() {
  // Give an exiting child a moment so that its status can be told.
  if (pid_ > 0) {
    int status = 0;
    for (int i = 0; i < 100; ++i) {
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        exit_status_ = status;
        pid_ = -1;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  if (pid_ > 0 || exit_status_ < 0) return "closed its stdout";
  if (WIFEXITED(exit_status_))
    return "exited with status " + std::to_string(WEXITSTATUS(exit_status_));
  if (WIFSIGNALED(exit_status_))
    return "was killed by signal " + std::to_string(WTERMSIG(exit_status_));
  return "ended";
}

void ExecPlanner::fail(const std::string& what) {
  failed_ = true;
  if (pid_ > 0) kill(pid_, SIGKILL);
  end(0.0);
  throw PlannerError(what);
}

void ExecPlanner::failTimeout() {
  fail("the planner " + quotedExcerpt(program_) + " gave no answer within " + number(timeout_s_) +
       " s (--planner-timeout)");
}

nlohmann::json ExecPlanner::answer(const nlohmann::json& request) {
  line_ = request.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  line_ += '\n';
  return exchange();
}

nlohmann::json ExecPlanner::answerRequest(const PlannerRequest& request) {
  const Parameters& p = *request.params;
  if (robot_text_.empty() || !(p == params_of_text_)) {
    robot_text_ = plannerRobotText(p);
    params_of_text_ = p;
  }
  line_.clear();
  appendPlannerRequestLine(request, robot_text_, line_);
  line_ += '\n';
  return exchange();
}

nlohmann::json ExecPlanner::exchange() {
  if (!start_error_.empty()) {
    failed_ = true;
    throw PlannerError(start_error_);
  }
  if (to_child_ < 0) throw PlannerError("the planner has ended");
  const auto started = Clock::now();
  const auto deadline = started + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(timeout_s_));
  for (std::size_t sent = 0; sent < line_.size();) {
    const ssize_t n =
        send(to_child_, line_.data() + sent, line_.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{to_child_, POLLOUT, 0};
      const int left = millisLeft(deadline);
      if (left == 0 || poll(&p, 1, left) == 0) failTimeout();
      continue;
    }
    fail("the planner " + quotedExcerpt(program_) + " " + exitText() + " (reading its request)");
  }
  std::size_t scanned = 0;
  for (;;) {
    const std::size_t newline = buffer_.find('\n', scanned);
    if (newline != std::string::npos) {
      const std::string_view text(buffer_.data(), newline);
      nlohmann::json answer = nlohmann::json::parse(text, nullptr, false);
      if (answer.is_discarded() || !answer.is_object()) {
        const std::string excerpt = quotedExcerpt(text);
        fail("the planner's answer is not a JSON object: " + excerpt);
      }
      buffer_.erase(0, newline + 1);
      noteAnswer(std::chrono::duration<double>(Clock::now() - started).count());
      return answer;
    }
    scanned = buffer_.size();
    if (buffer_.size() > kMaxAnswerBytes) {
      fail("the planner's answer line is longer than " + std::to_string(kMaxAnswerBytes >> 20) +
           " MiB");
    }
    char chunk[65536];
    // A planner that answers at once does so within tens of microseconds: ask again for a
    // moment before sleeping in poll(), since waking a sleeping thread on a busy or virtual
    // machine costs about as much again. Yielding between the attempts lets a planner that
    // shares our CPU (PlannerCpu::kAuto) run at once rather than at the end of our time slice.
    // The cost: at most kSpin of CPU a step when the planner is slower than that.
    const auto spin_until = Clock::now() + kSpin;
    ssize_t got = -1;
    while (Clock::now() < spin_until) {
      got = recv(from_child_, chunk, sizeof chunk, MSG_DONTWAIT);
      if (got >= 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) break;
      sched_yield();
    }
    if (got > 0) {
      buffer_.append(chunk, static_cast<std::size_t>(got));
      continue;
    }
    pollfd p{from_child_, POLLIN, 0};
    const int left = millisLeft(deadline);
    const int ready = left == 0 ? 0 : poll(&p, 1, left);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) failTimeout();
    const ssize_t n = recv(from_child_, chunk, sizeof chunk, MSG_DONTWAIT);
    if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
    if (n <= 0)
      fail("the planner " + quotedExcerpt(program_) + " " + exitText() + " before answering");
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

std::unique_ptr<MethodPlanner> makeExecMethod(const Parameters& params) {
  return makeExternalMethod(std::make_unique<ExecPlanner>(
      params.exec_command, params.planner_timeout, plannerCpuFromWord(params.planner_cpu)));
}

}  // namespace apfm
