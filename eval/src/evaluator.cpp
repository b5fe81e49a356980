#include "apfm/eval/evaluator.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string_view>
#include <thread>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/method_registry.h"
#include "apfm/planner.h"
#include "apfm/quoted.h"
#include "apfm/sim/navigation_status.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/recorder.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/room_loader.h"

namespace apfm::eval {
namespace {

// How far the robot turned off its heading at a frame (degrees): the safe direction, or a
// velocity command's turn over the step.
double turnDeg(const Frame& f, const Parameters& params) {
  if (f.safe_angle_deg) return *f.safe_angle_deg;
  return radToDeg(f.command_w_rad_s.value_or(0.0) * params.step_time);
}

RunMetrics measure(const GeneratedRoom& room, const std::string& method, const Parameters& params,
                   const sim::Navigator& nav, bool external) {
  RunMetrics m;
  m.room = room.name;
  m.difficulty = room.difficulty;
  m.method = method;
  m.status = std::string(sim::statusName(nav.status()));
  const auto& frames = nav.frames();
  m.steps = static_cast<int>(frames.size());
  m.path_length_m = nav.pathLengthM();
  const Eigen::Vector2d start(room.room.start().x_m, room.room.start().y_m);
  const Eigen::Vector2d end(nav.pose().x_m, nav.pose().y_m);
  m.path_efficiency =
      m.path_length_m > 0 ? std::min(1.0, (end - start).norm() / m.path_length_m) : 0.0;
  m.min_clearance_m = nav.minClearanceM();
  m.time_s = nav.timeS();
  double clearance_sum = 0.0, turn_sum = 0.0;
  sim::Robot robot(sim::Footprint(params.robot, params.robot_width));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    // Moving obstacles count where they were when the frame was taken.
    robot.setPose(*frames[i].pose_world);
    const double clearance = room.room.hasMovingObstacles()
                                 ? robot.clearanceM(room.room.at(*frames[i].time_s))
                                 : robot.clearanceM(room.room);
    clearance_sum += clearance;
    if (i > 0)
      turn_sum +=
          std::abs(wrapAngleDeg(turnDeg(frames[i], params) - turnDeg(frames[i - 1], params)));
  }
  m.mean_clearance_m = frames.empty() ? 0.0 : clearance_sum / static_cast<double>(frames.size());
  m.heading_oscillation_deg =
      frames.size() > 1 ? turn_sum / static_cast<double>(frames.size() - 1) : 0.0;
  // The planner's own time per scan, measured apart from the LiDAR and the robot: re-solved for
  // a method of fields, as the loop measured it for the others (stateful ones, exec planners).
  if (external || methodByName(methodWord(params)).fields == nullptr) {
    m.mean_compute_us = nav.planMeanUs();
    m.max_compute_us = nav.planMaxUs();
    return m;
  }
  const auto planner = makePlanner(params);
  double total_us = 0.0, max_us = 0.0;
  for (const Frame& f : frames) {
    const auto t0 = std::chrono::steady_clock::now();
    const Solution s = planner->solve(*f.scan);
    const auto t1 = std::chrono::steady_clock::now();
    (void)s;
    const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    total_us += us;
    max_us = std::max(max_us, us);
  }
  m.mean_compute_us = frames.empty() ? 0.0 : total_us / static_cast<double>(frames.size());
  m.max_compute_us = max_us;
  return m;
}

}  // namespace

Evaluator::Evaluator(std::vector<std::string> methods, Parameters params, int jobs)
    : methods_(std::move(methods)), params_(std::move(params)), jobs_(jobs) {
  for (const auto& m : methods_) parametersFor(m).validate();
  if (jobs_ <= 0) jobs_ = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

Parameters Evaluator::parametersFor(const std::string& method) const {
  const auto it = per_method_.find(method);
  Parameters p = it != per_method_.end() ? it->second : params_;
  if (!external_.contains(method)) applyMethodWord(method, p);  // a clear error for a typo
  return p;
}

void Evaluator::addExternalMethod(std::string name,
                                  std::function<std::unique_ptr<ExternalPlanner>()> make) {
  if (std::find(methods_.begin(), methods_.end(), name) != methods_.end()) {
    throw Error("method '" + name + "' is evaluated twice");
  }
  external_[name] = std::move(make);
  methods_.push_back(std::move(name));
  parametersFor(methods_.back()).validate();
}

void Evaluator::setRecordFormat(const std::string& format) {
  if (format != "mcap" && format != "json") {
    throw Error("--record-format '" + format + "': want mcap or json");
  }
  record_extension_ = "." + format;
}

RunMetrics Evaluator::runOne(const GeneratedRoom& room, const std::string& method) const {
  const Parameters params = parametersFor(method);
  const auto external = external_.find(method);
  sim::Navigator nav = external == external_.end()
                           ? sim::Navigator(room.room, params)
                           : sim::Navigator(room.room, params, external->second());
  nav.run();
  if (nav.status() == sim::NavigationStatus::kPlannerError) {
    // One line, then the evaluation goes on: the row records the status.
    std::fprintf(stderr, "apfm: %s with %s: %s\n", room.name.c_str(), method.c_str(),
                 nav.plannerError().c_str());
  }
  const bool failed = !sim::isReachedStatus(sim::statusName(nav.status()));
  if (!record_dir_.empty() && (failed || !record_only_failures_)) {
    sim::Recorder recorder(params, sim::roomToJson(room.room));
    for (const Frame& f : nav.frames()) recorder.addFrame(f);
    recorder.finish(std::string(sim::statusName(nav.status())), nav.pose());
    recorder.write((std::filesystem::path(record_dir_) /
                    (room.name + "_" + methodFileWord(method) + record_extension_))
                       .string());
  }
  return measure(room, method, params, nav, external != external_.end());
}

std::vector<RunMetrics> Evaluator::run(const std::vector<GeneratedRoom>& rooms) const {
  // Checked here, not when built: addExternalMethod may add the only one.
  if (methods_.empty()) throw Error("no method to evaluate");
  if (!record_dir_.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(record_dir_, ec);
    if (ec) throw Error(record_dir_ + ": cannot create the folder: " + ec.message());
    for (const auto& r : rooms) {
      writeFileAtomic((std::filesystem::path(record_dir_) / (r.name + ".room.json")).string(),
                      sim::roomToJson(r.room).dump(2) + "\n");
    }
  }
  const std::size_t total = rooms.size() * methods_.size();
  std::vector<RunMetrics> results(total);
  std::vector<std::string> errors(total);
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  auto worker = [&] {
    for (std::size_t job; (job = next.fetch_add(1)) < total;) {
      const auto& room = rooms[job / methods_.size()];
      const auto& method = methods_[job % methods_.size()];
      try {
        results[job] = runOne(room, method);
      } catch (const std::exception& e) {
        errors[job] = room.name + " with " + method + ": " + e.what();
      }
      std::lock_guard lock(mutex);
      ++done;
      if (progress_) progress_(done, total);
    }
  };
  std::vector<std::thread> threads;
  const int n = static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(jobs_), std::max<std::size_t>(total, 1)));
  for (int i = 0; i < n; ++i) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  for (const auto& e : errors) {
    if (!e.empty()) throw Error(e);
  }
  return results;
}

std::vector<GeneratedRoom> loadRoomDir(const std::string& dir, const Parameters& params,
                                       const std::vector<std::string>& model_paths,
                                       std::vector<std::string>* warnings) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": not a folder of rooms");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".json" && !sim::isWorldFile(e.path().string())) continue;
    std::error_code type_error;
    if (e.is_regular_file(type_error)) {
      files.push_back(e.path());
    } else if (warnings && !e.is_directory(type_error)) {
      // A room file's name on something else is said, not silently left out.
      warnings->push_back(e.path().string() +
                          ": skipped: not a regular file (a dangling link, FIFO or device)");
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<std::string> paths(files.begin(), files.end());
  if (paths.empty()) throw Error(dir + ": no room files (.json, .sdf, .world) in the folder");
  return loadRoomFiles(paths, params, model_paths);
}

std::vector<GeneratedRoom> loadRoomFiles(const std::vector<std::string>& paths,
                                         const Parameters& params,
                                         const std::vector<std::string>& model_paths) {
  namespace fs = std::filesystem;
  std::vector<GeneratedRoom> rooms;
  for (const fs::path f : paths) {
    std::string name = f.stem().string();
    if (name.size() > 5 && name.ends_with(".room")) name.resize(name.size() - 5);
    std::string difficulty;
    for (const char* d : {"easy", "medium", "hard", "dynamic"}) {
      if (name.ends_with(std::string("_") + d)) difficulty = d;
    }
    rooms.push_back(
        {name, difficulty, sim::loadRoom(f.string(), params, "", nullptr, model_paths)});
  }
  return rooms;
}

std::vector<GeneratedRoom> shard(std::vector<GeneratedRoom> rooms, std::uint64_t index,
                                 std::uint64_t count) {
  if (count < 1 || index >= count) {
    throw Error("--shard " + std::to_string(index) + "/" + std::to_string(count) +
                ": want I/N with 0 <= I < N");
  }
  std::vector<GeneratedRoom> out;
  // Counted in 64 bits: a step of 2^32 + 1 must not wrap to 1.
  for (std::uint64_t i = index; i < rooms.size(); i += count) {
    out.push_back(std::move(rooms[static_cast<std::size_t>(i)]));
    if (count > rooms.size()) break;
  }
  return out;
}

std::pair<std::uint64_t, std::uint64_t> parseShard(const std::string& text) {
  const auto fail = [&](const std::string& why) -> std::pair<std::uint64_t, std::uint64_t> {
    throw Error("--shard " + quotedExcerpt(text) + ": " + why);
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return fail("want I/N, such as 0/4");
  const auto number = [&](std::string_view part, std::uint64_t& value) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return !part.empty() && ec == std::errc() && end == part.data() + part.size();
  };
  std::uint64_t index = 0, count = 0;
  const std::string_view all(text);
  if (!number(all.substr(0, slash), index) || !number(all.substr(slash + 1), count)) {
    return fail("want I/N of whole numbers below 2^64, such as 0/4");
  }
  if (count < 1 || index >= count) return fail("want I/N with 0 <= I < N");
  return {index, count};
}

}  // namespace apfm::eval
