#include "apfm/bag/bag_run.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <thread>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/large_page_allocator.h"
#include "apfm/scan.h"
#include "apfm/scan_store.h"

namespace apfm::bag {

namespace {

/// A scan the planner would refuse is damage of its message (skipped with a warning), not of the
/// bag: the same bounds as every scan reader's, and at least one beam.
void checkIncrement(const LaserScanMessage& m) {
  if (m.ranges_m.empty()) throw CdrError{"the scan has no beams"};
  if (const std::string problem = scanBoundsProblem(
          radToDeg(m.angle_min_rad), radToDeg(m.angle_increment_rad), m.ranges_m.size());
      !problem.empty()) {
    throw CdrError{problem};
  }
}

std::optional<double> sensorRangeM(const LaserScanMessage& m) {
  if (std::isfinite(m.range_max_m) && m.range_max_m > 0.0f) return m.range_max_m;
  return std::nullopt;
}

/// REP 117: a reading that is not finite or lies outside [range_min, range_max] is no return.
bool isReturn(float r, const LaserScanMessage& m) {
  return std::isfinite(r) && r >= m.range_min_m && r <= m.range_max_m;
}

/// The scan of `m` into `store`, REP 117 applied to m's ranges in place (float32 all the way,
/// so that no double copy of a long bag's scans is ever made).
void appendScan(LaserScanMessage& m, ScanStore& store) {
  checkIncrement(m);
  for (float& r : m.ranges_m) {
    if (!isReturn(r, m)) r = std::numeric_limits<float>::quiet_NaN();
  }
  store.append(m.angle_min_rad, m.angle_increment_rad, sensorRangeM(m), m.ranges_m);
}

double nsBetween(std::int64_t from, std::int64_t to) {
  // In unsigned arithmetic, where the difference of any two int64 stamps (up to 2^64 - 1) is
  // exact: a signed subtraction overflows for stamps logged near +-2^63.
  return static_cast<double>(static_cast<std::uint64_t>(to) - static_cast<std::uint64_t>(from));
}

}  // namespace

Scan scanFromMessage(const LaserScanMessage& m) {
  checkIncrement(m);
  Scan scan;
  scan.angle_min_rad = m.angle_min_rad;
  scan.increment_rad = m.angle_increment_rad;
  scan.range_max_m = sensorRangeM(m);
  scan.ranges_m.resize(m.ranges_m.size());
  for (std::size_t i = 0; i < m.ranges_m.size(); ++i) {
    const float r = m.ranges_m[i];
    scan.ranges_m[i] = isReturn(r, m) ? r : std::numeric_limits<double>::quiet_NaN();
  }
  return scan;
}

std::optional<Pose2D> poseAt(const std::vector<TimedPose>& poses, std::int64_t t_ns) {
  auto after = std::upper_bound(poses.begin(), poses.end(), t_ns,
                                [](std::int64_t t, const TimedPose& p) { return t < p.t_ns; });
  if (after == poses.begin()) return std::nullopt;
  const TimedPose& a = *(after - 1);
  if (after == poses.end() || a.t_ns == t_ns) return a.pose;
  const TimedPose& b = *after;
  const double f = nsBetween(a.t_ns, t_ns) / nsBetween(a.t_ns, b.t_ns);
  Pose2D p;
  p.x_m = a.pose.x_m + f * (b.pose.x_m - a.pose.x_m);
  p.y_m = a.pose.y_m + f * (b.pose.y_m - a.pose.y_m);
  p.yaw_rad = wrapAngle(a.pose.yaw_rad + f * wrapAngle(b.pose.yaw_rad - a.pose.yaw_rad));
  return p;
}

Run readBagRun(MessageSource& bag, const TopicChoice& choice, const std::string& source,
               const ProgressFn& progress, const std::atomic<bool>* cancel, bool compact_scans) {
  const BagInfo& info = bag.info();
  const ChosenTopics topics = chooseTopics(info, choice, source);
  const std::string& scan_topic = info.topics[topics.scan].name;
  std::vector<bool> wanted(info.topics.size(), false);
  wanted[topics.scan] = true;
  if (topics.odom) wanted[*topics.odom] = true;

  // What each part of the storage (read on threads of their own: readMessagesInParts) gave:
  // the scans as read (in one of the two), their stamps, the poses, the messages that did not
  // decode. Frames are made once, in time order, so that the run's frame list is the only one.
  struct Undecoded {
    std::uint64_t number;  ///< in its part
    std::size_t topic;
    std::string what;
  };
  struct Part {
    ScanStore store;
    std::vector<Scan> scans;
    std::vector<std::int64_t> stamps;
    std::vector<TimedPose> poses;
    std::vector<Undecoded> undecoded;
  };
  const auto expected =
      static_cast<std::size_t>(std::min<std::uint64_t>(info.topics[topics.scan].count, 10'000'000));
  const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 4);
  std::vector<Part> parts(threads);
  // Each part's room for about its share, made here: the parts' threads then rarely allocate
  // (memory a thread allocates stays with its arena after the load).
  const std::size_t odometry = topics.odom ? static_cast<std::size_t>(std::min<std::uint64_t>(
                                                 info.topics[*topics.odom].count, 30'000'000))
                                           : 0;
  // The first part's room is for the whole run, as the others are joined to it (room never
  // filled is never paged in).
  for (Part& part : parts) {
    const bool first = &part == &parts.front();
    part.stamps.reserve((first ? expected : expected / threads + expected / 8) + 16);
    part.poses.reserve((first ? odometry : odometry / threads + odometry / 8) + 16);
  }
  const std::vector<std::uint64_t> counts = bag.readMessagesInParts(
      wanted,
      [&](std::size_t p, const BagMessage& m) {
        Part& part = parts[p];
        try {
          if (m.topic == topics.scan) {
            LaserScanMessage msg = decodeLaserScan(m.data);
            if (!compact_scans) {
              part.scans.push_back(scanFromMessage(msg));
            } else {
              // Room for every scan at the first one's size: no growth copies at the peak.
              // Capped, as a damaged index may claim any count; unused room is never paged in.
              if (part.store.empty()) {
                part.store.reserve(expected, std::min<std::size_t>(expected * msg.ranges_m.size(),
                                                                   std::size_t{1} << 26));
              }
              appendScan(msg, part.store);
            }
            part.stamps.push_back(msg.stamp.isZero() ? m.log_time_ns : msg.stamp.ns());
          } else {
            const OdometryMessage msg = decodeOdometry(m.data);
            part.poses.push_back(
                TimedPose{msg.stamp.isZero() ? m.log_time_ns : msg.stamp.ns(),
                          Pose2D{msg.position_m.x, msg.position_m.y, msg.orientation.yawRad()}});
          }
        } catch (const CdrError& e) {
          part.undecoded.push_back(Undecoded{m.number, m.topic, e.what});
        }
      },
      threads, progress, cancel);
  // The parts joined in storage order; message numbers count across them.
  Run run;
  std::vector<Scan> scans;
  std::vector<std::int64_t> stamps;
  std::vector<TimedPose> poses;
  std::vector<std::string> damage;
  std::size_t scan_count = 0, pose_count = 0;
  for (const Part& part : parts) {
    scan_count += part.stamps.size();
    pose_count += part.poses.size();
  }
  if (!compact_scans) scans.reserve(scan_count);
  std::uint64_t before = 0;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    Part& part = parts[p];
    if (p == 0) {
      run.scans = std::move(part.store);
      // The others are joined to the first part's lists: its entries are not copied.
      stamps = std::move(part.stamps);
      poses = std::move(part.poses);
      stamps.reserve(scan_count);
      poses.reserve(pose_count);
    } else {
      run.scans.append(part.store);
      stamps.insert(stamps.end(), part.stamps.begin(), part.stamps.end());
      poses.insert(poses.end(), part.poses.begin(), part.poses.end());
    }
    scans.insert(scans.end(), std::make_move_iterator(part.scans.begin()),
                 std::make_move_iterator(part.scans.end()));
    for (const Undecoded& u : part.undecoded) {
      damage.push_back(source + ": " + info.topics[u.topic].name + " message " +
                       std::to_string(before + u.number) + ": " + u.what + "; skipped");
    }
    if (p < counts.size()) before += counts[p];
    part = Part{};
  }
  std::vector<std::string> all = bag.damage();
  all.insert(all.end(), damage.begin(), damage.end());
  if (stamps.empty()) {
    std::string why = info.topics[topics.scan].count == 0 ? "it has no messages" : "none decoded";
    const std::string warning = damageWarning(all);
    throw Error(source + ": no scan loaded from " + scan_topic + " (" + why + ")" +
                (warning.empty() ? "" : "; " + warning));
  }

  // Frames in time order, times from the first scan.
  std::vector<std::size_t> order(stamps.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Sorted only when out of order: a recording almost always is in order, and the sort's buffer
  // would be megabytes of fresh pages.
  if (!std::is_sorted(stamps.begin(), stamps.end())) {
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return stamps[a] < stamps[b]; });
  }
  const auto earlier = [](const TimedPose& a, const TimedPose& b) { return a.t_ns < b.t_ns; };
  if (!std::is_sorted(poses.begin(), poses.end(), earlier)) {
    std::stable_sort(poses.begin(), poses.end(), earlier);
  }
  if (compact_scans) {
    run.scans.releaseSpare();
    run.scans.reorder(order);
  }
  run.frames.reserve(stamps.size());
  adviseHugePages(run.frames.data(), stamps.size() * sizeof(Frame));
  run.frames.resize(stamps.size());
  const std::int64_t t0 = stamps[order.front()];
  // A recording's clock starts at or after 1970 (what its readers accept): an earlier first
  // stamp keeps the times from the first scan and says so.
  if (t0 >= 0) {
    run.start_time_ns = t0;
  } else {
    run.warnings.push_back(source + ": the first scan is stamped " + std::to_string(t0) +
                           " ns, before 1970; times count from it, the clock is not kept");
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    Frame& f = run.frames[k];
    if (!compact_scans) f.scan = std::move(scans[i]);
    f.time_s = nsBetween(t0, stamps[i]) * 1e-9;
    if (topics.odom) f.pose_world = poseAt(poses, stamps[i]);
  }
  if (std::string w = damageWarning(all); !w.empty()) run.warnings.push_back(std::move(w));
  return run;
}

}  // namespace apfm::bag
