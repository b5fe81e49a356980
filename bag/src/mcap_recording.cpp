#include "apfm/bag/mcap_recording.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "apfm/angles.h"
#include "apfm/bag/bag_run.h"
#include "apfm/bag/recording_messages.h"
#include "apfm/bag/recording_schemas.h"
#include "apfm/bag/ros_messages.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"

namespace apfm::bag {
namespace {

constexpr const char* kFieldsTopic = "/apfm/fields";
constexpr const char* kScanTopic = "/scan";
constexpr const char* kPoseTopic = "/apfm/pose";
constexpr const char* kDecisionTopic = "/apfm/decision";
constexpr std::int64_t kEpochFloorNs = 1'000'000'000'000'000;

std::optional<std::size_t> topicIndex(const BagInfo& info, const std::string& name) {
  for (std::size_t i = 0; i < info.topics.size(); ++i) {
    if (info.topics[i].name == name) return i;
  }
  return std::nullopt;
}

FieldSeries fieldSeries(const std::vector<double>& values, double angle_min, double increment) {
  FieldSeries out;
  out.reserve(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isnan(values[i])) continue;  // no value at this beam (an irregular frame)
    out.push_back(FieldSample{radToDeg(angle_min + static_cast<double>(i) * increment), values[i]});
  }
  return out;
}

}  // namespace

bool isMcapRecording(const McapReader& mcap) {
  return mcap.metadata().count("apfm") && topicIndex(mcap.info(), kFieldsTopic).has_value();
}

Run readMcapRecording(McapReader& mcap, const std::string& source, const ProgressFn& progress,
                      const std::atomic<bool>* cancel) {
  const BagInfo& info = mcap.info();
  Run run;
  const auto& meta_record = mcap.metadata().at("apfm");
  if (auto it = meta_record.find("meta"); it != meta_record.end()) {
    nlohmann::json meta;
    try {
      meta = nlohmann::json::parse(it->second);
    } catch (const nlohmann::json::exception& e) {
      throw Error(source + ": metadata apfm.meta: not JSON (" + e.what() + ")");
    }
    // The JSON recording's own reader reads the meta, so both forms follow one set of rules.
    Run meta_run = runFromJson(nlohmann::json{{"meta", meta}, {"forces", nlohmann::json::array()}},
                               source + ": metadata apfm");
    run.meta = std::move(meta_run.meta);
    run.start_time_ns = meta_run.start_time_ns;
    run.warnings = std::move(meta_run.warnings);
  }
  const std::size_t fields_topic = *topicIndex(info, kFieldsTopic);
  const bool float32_fields = fieldsAreFloat32(mcap.schemaData(fields_topic));
  const auto scan_topic = topicIndex(info, kScanTopic);
  const auto pose_topic = topicIndex(info, kPoseTopic);
  const auto decision_topic = topicIndex(info, kDecisionTopic);
  std::vector<bool> wanted(info.topics.size(), false);
  wanted[fields_topic] = true;
  if (scan_topic) wanted[*scan_topic] = true;
  if (pose_topic) wanted[*pose_topic] = true;
  if (decision_topic) wanted[*decision_topic] = true;

  std::map<std::int64_t, Frame> frames;  // by header stamp
  std::map<std::int64_t, Scan> scans;
  std::map<std::int64_t, Pose2D> poses;
  std::map<std::int64_t, Frame> decisions;  // the command and debug values only
  std::vector<std::string> damage;
  mcap.readMessages(
      wanted,
      [&](const BagMessage& m) {
        try {
          if (m.topic == fields_topic) {
            const FieldsMessage f = decodeFields(m.data, float32_fields);
            Frame frame;
            frame.repulsive = fieldSeries(f.repulsive, f.angle_min_rad, f.angle_increment_rad);
            frame.attractive = fieldSeries(f.attractive, f.angle_min_rad, f.angle_increment_rad);
            frame.total = fieldSeries(f.total, f.angle_min_rad, f.angle_increment_rad);
            if (std::isfinite(f.safe_angle_rad)) {
              frame.safe_angle_deg = wrapAngleDeg(radToDeg(f.safe_angle_rad));
            }
            std::vector<Obstacle> obstacles;
            for (const FieldsObstacle& o : f.obstacles) {
              obstacles.push_back(Obstacle{o.first_beam, o.count, o.center_rad, o.width_rad,
                                           o.distance_m, o.sigma_rad, o.amplitude});
            }
            frame.obstacles = std::move(obstacles);
            frames[f.stamp.ns()] = std::move(frame);
          } else if (scan_topic && m.topic == *scan_topic) {
            const LaserScanMessage s = decodeLaserScan(m.data);
            scans[s.stamp.ns()] = scanFromMessage(s);
          } else if (decision_topic && m.topic == *decision_topic) {
            Frame decided;
            const std::int64_t stamp = decodeDecision(
                std::string_view(reinterpret_cast<const char*>(m.data.data()), m.data.size()),
                decided);
            decisions[stamp] = std::move(decided);
          } else {
            const PoseStampedMessage p = decodePoseStamped(m.data);
            poses[p.stamp.ns()] = Pose2D{p.position_m.x, p.position_m.y, p.orientation.yawRad()};
          }
        } catch (const CdrError& e) {
          damage.push_back(source + ": " + info.topics[m.topic].name + " message " +
                           std::to_string(m.number) + ": " + e.what + "; skipped");
        }
      },
      progress, cancel);
  std::vector<std::string> all = mcap.damage();
  all.insert(all.end(), damage.begin(), damage.end());
  if (frames.empty()) {
    throw Error(source + ": no frame loaded from " + kFieldsTopic +
                (all.empty() ? "" : "; " + damageWarning(all)));
  }
  // The clock the writer stamped from (meta.start_time_ns); files written before it was kept say
  // it only by their stamps: one past 1970-01-12 is a clock time, not a run time from 0.
  const std::int64_t first = frames.begin()->first;
  if (!run.start_time_ns && first >= kEpochFloorNs) run.start_time_ns = first;
  const std::int64_t t0 = run.start_time_ns.value_or(0);
  run.frames.reserve(frames.size());
  for (auto& [stamp, frame] : frames) {
    frame.time_s = static_cast<double>(stamp - t0) * 1e-9;
    if (auto s = scans.find(stamp); s != scans.end()) frame.scan = std::move(s->second);
    if (auto p = poses.find(stamp); p != poses.end()) frame.pose_world = p->second;
    if (auto d = decisions.find(stamp); d != decisions.end()) {
      frame.command_v_mps = d->second.command_v_mps;
      frame.command_w_rad_s = d->second.command_w_rad_s;
      frame.debug = std::move(d->second.debug);
    }
    run.frames.push_back(std::move(frame));
  }
  if (std::string w = damageWarning(all); !w.empty()) run.warnings.push_back(std::move(w));
  return run;
}

}  // namespace apfm::bag
