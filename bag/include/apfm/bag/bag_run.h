#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "apfm/bag/message_source.h"
#include "apfm/bag/ros_messages.h"
#include "apfm/bag/topic_choice.h"
#include "apfm/pose2d.h"
#include "apfm/run.h"

namespace apfm::bag {

/// A bag's run: one frame per LaserScan of the chosen topic, fields not solved (a caller solves
/// them all, as `apfm resolve` does, or per frame when shown, as the plotter does; a scan solves
/// in microseconds while its fields take ten times the scan's memory).
///
/// Each frame's time is the scan's header stamp (its log time where the stamp is 0) counted
/// from the first scan, frames in time order; beam i points at angle_min + i * angle_increment;
/// a range that is not finite or lies outside [range_min, range_max] is no return (NaN, REP
/// 117); the scan's range_max is the sensor's. With odometry each frame's pose is the
/// odometry's at its time (interpolated between the two messages around it; the last one's
/// after the end; none before the first). Messages that do not decode are skipped and, with the
/// storage's damage, make up one warning line in Run::warnings. Throws apfm::Error naming
/// `source` and the topic when no scan loads. With `compact_scans` the scans go to Run::scans
/// (float32, frame i's scan at i) and the frames have none; the readings are the same.
Run readBagRun(MessageSource& bag, const TopicChoice& choice, const std::string& source,
               const ProgressFn& progress = {}, const std::atomic<bool>* cancel = nullptr,
               bool compact_scans = false);

/// A LaserScan as a Scan, REP 117 applied as readBagRun describes. Throws CdrError on a scan
/// with beams but no angle increment.
Scan scanFromMessage(const LaserScanMessage& message);

/// An odometry sample in time, and the pose at time `t_ns` among samples sorted by time:
/// interpolated between the two around it (heading along the shorter arc), the last one's after
/// the end, none before the first.
struct TimedPose {
  std::int64_t t_ns = 0;
  Pose2D pose;
};
std::optional<Pose2D> poseAt(const std::vector<TimedPose>& poses, std::int64_t t_ns);

}  // namespace apfm::bag
