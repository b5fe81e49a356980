#include "apfm/bag/bag_run.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "apfm/angles.h"
#include "apfm/error.h"

namespace apfm::bag {

Scan scanFromMessage(const LaserScanMessage& m) {
  if (!m.ranges_m.empty() && !(m.angle_increment_rad != 0.0f)) {
    throw CdrError{"angle_increment is 0 (or NaN) with " + std::to_string(m.ranges_m.size()) +
                   " beams"};
  }
  Scan scan;
  scan.angle_min_rad = m.angle_min_rad;
  scan.increment_rad = m.angle_increment_rad;
  if (std::isfinite(m.range_max_m) && m.range_max_m > 0.0f) scan.range_max_m = m.range_max_m;
  scan.ranges_m.resize(m.ranges_m.size());
  const double lo = m.range_min_m, hi = m.range_max_m;
  for (std::size_t i = 0; i < m.ranges_m.size(); ++i) {
    const double r = m.ranges_m[i];
    scan.ranges_m[i] =
        std::isfinite(r) && r >= lo && r <= hi ? r : std::numeric_limits<double>::quiet_NaN();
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
  const double f = static_cast<double>(t_ns - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
  Pose2D p;
  p.x_m = a.pose.x_m + f * (b.pose.x_m - a.pose.x_m);
  p.y_m = a.pose.y_m + f * (b.pose.y_m - a.pose.y_m);
  p.yaw_rad = wrapAngle(a.pose.yaw_rad + f * wrapAngle(b.pose.yaw_rad - a.pose.yaw_rad));
  return p;
}

Run readBagRun(MessageSource& bag, const TopicChoice& choice, const std::string& source,
               const ProgressFn& progress, const std::atomic<bool>* cancel) {
  const BagInfo& info = bag.info();
  const ChosenTopics topics = chooseTopics(info, choice, source);
  const std::string& scan_topic = info.topics[topics.scan].name;
  std::vector<bool> wanted(info.topics.size(), false);
  wanted[topics.scan] = true;
  if (topics.odom) wanted[*topics.odom] = true;

  std::vector<Frame> frames;
  std::vector<std::int64_t> stamps;
  std::vector<TimedPose> poses;
  std::vector<std::string> damage;
  frames.reserve(static_cast<std::size_t>(
      std::min<std::uint64_t>(info.topics[topics.scan].count, 10'000'000)));
  bag.readMessages(
      wanted,
      [&](const BagMessage& m) {
        try {
          if (m.topic == topics.scan) {
            const LaserScanMessage msg = decodeLaserScan(m.data);
            Frame f;
            f.scan = scanFromMessage(msg);
            stamps.push_back(msg.stamp.isZero() ? m.log_time_ns : msg.stamp.ns());
            frames.push_back(std::move(f));
          } else {
            const OdometryMessage msg = decodeOdometry(m.data);
            poses.push_back(
                TimedPose{msg.stamp.isZero() ? m.log_time_ns : msg.stamp.ns(),
                          Pose2D{msg.position_m.x, msg.position_m.y, msg.orientation.yawRad()}});
          }
        } catch (const CdrError& e) {
          damage.push_back(source + ": " + info.topics[m.topic].name + " message " +
                           std::to_string(m.number) + ": " + e.what + "; skipped");
        }
      },
      progress, cancel);

  std::vector<std::string> all = bag.damage();
  all.insert(all.end(), damage.begin(), damage.end());
  if (frames.empty()) {
    std::string why = info.topics[topics.scan].count == 0 ? "it has no messages" : "none decoded";
    const std::string warning = damageWarning(all);
    throw Error(source + ": no scan loaded from " + scan_topic + " (" + why + ")" +
                (warning.empty() ? "" : "; " + warning));
  }

  // Frames in time order, times from the first scan.
  std::vector<std::size_t> order(frames.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return stamps[a] < stamps[b]; });
  std::stable_sort(poses.begin(), poses.end(),
                   [](const TimedPose& a, const TimedPose& b) { return a.t_ns < b.t_ns; });
  Run run;
  run.frames.reserve(frames.size());
  const std::int64_t t0 = stamps[order.front()];
  run.start_time_ns = t0;
  for (std::size_t i : order) {
    Frame& f = frames[i];
    f.time_s = static_cast<double>(stamps[i] - t0) * 1e-9;
    if (topics.odom) f.pose_world = poseAt(poses, stamps[i]);
    run.frames.push_back(std::move(f));
  }
  if (std::string w = damageWarning(all); !w.empty()) run.warnings.push_back(std::move(w));
  return run;
}

}  // namespace apfm::bag
