#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "apfm/external_planner.h"
#include "apfm/frame.h"
#include "apfm/method_planner.h"
#include "apfm/parameters.h"
#include "apfm/sim/lidar.h"
#include "apfm/sim/navigation_status.h"
#include "apfm/sim/robot.h"
#include "apfm/sim/room.h"

namespace apfm::sim {

/// The paper's navigation loop (laplace-apfm.md, section 6), one iteration per step(): face the
/// goal heading, scan, solve, record the frame; check the ends (reached, stuck from the 21st scan
/// on, max_steps); turn by the safe angle, drive speed * step_time stopping on contact
/// (collision); turn back. Deterministic: the same room and parameters give the same frames.
/// With turn_time "instant" frame k is taken at time k * step_time; with "max_rate" each turn
/// takes its angle over the robot's top turn rate, and the time includes the turns. Moving
/// obstacles are scanned where they are then and move during each drive and turn
/// (room().at(frame time) is the world a frame saw). The robot is params.robot's footprint (a
/// polygon footprint turns with collision checks too); the LiDAR sits at its mount. A run ends
/// as `timeout` at the first scan at or after `time_limit` (when it is not 0).
class Navigator {
 public:
  /// Validates `params` (throws apfm::Error, also for a polygon footprint in a room with moving
  /// obstacles, which only a disc meets). The robot starts at the room's start pose.
  Navigator(Room room, const Parameters& params);
  /// The same loop with `planner` as the method (params.method is not used to plan): each step
  /// asks it with the exec protocol's request and follows its answer (a safe_angle_deg answer
  /// as the paper's loop does, a v/w answer as an arc). A failure ends the run as
  /// kPlannerError. For planners outside this program (a Python callable, ...).
  Navigator(Room room, const Parameters& params, std::unique_ptr<ExternalPlanner> planner);

  /// One iteration. Returns true while the run goes on, false once it has ended (then a further
  /// call does nothing). Each call that runs records exactly one frame.
  bool step();
  /// Steps until the run ends; returns how it ended.
  NavigationStatus run();

  NavigationStatus status() const { return status_; }
  /// After kPlannerError: the one line saying at which step and what was wrong.
  const std::string& plannerError() const { return planner_error_; }
  bool finished() const { return status_ != NavigationStatus::kRunning; }
  /// The robot's pose now: after a collision where it touched, otherwise where it took the last
  /// scan (facing the goal heading) or, between steps, where the next scan will be taken.
  const Pose2D& pose() const { return robot_.pose(); }
  /// Every frame so far, frame 0 first; each has time_s, pose_world, scan, fields and obstacles.
  /// After keepNewestFrameOnly(), the newest frame alone.
  const std::vector<Frame>& frames() const { return frames_; }
  /// Frames taken so far (all of them, kept or not).
  std::size_t frameCount() const { return frame_count_; }
  /// From now on frames() keeps only the newest frame, so that a run of any length holds one
  /// frame: for callers that pass each frame on as it comes (a streamed recording).
  void keepNewestFrameOnly() { keep_all_frames_ = false; }
  /// The robot centre's positions: the start, then the end of each drive (world frame, m).
  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  /// Seconds of simulated time so far: the time of the last scan, or after a collision the
  /// time of the contact.
  double timeS() const { return time_s_; }
  /// The method's own time per step so far (microseconds): mean and largest.
  double planMeanUs() const { return plan_steps_ ? plan_total_us_ / plan_steps_ : 0.0; }
  double planMaxUs() const { return plan_max_us_; }
  /// Metres driven so far.
  double pathLengthM() const { return path_length_m_; }
  /// The smallest gap between the robot's disc and any shape along the path so far (m, >= 0;
  /// infinity in a room with no shape).
  double minClearanceM() const { return min_clearance_m_; }
  /// The goal heading the next (or last) scan faces, world frame, radians.
  double goalHeadingRad() const;

  /// The room at time 0 (the start), moving obstacles where they began.
  const Room& room() const { return room_; }
  const Parameters& parameters() const { return params_; }

 private:
  bool goalReached(const Scan& scan) const;
  /// Where the LiDAR is when the robot is at its pose now.
  Pose2D lidarPose() const;
  /// Turns to `yaw_rad` (world) from `start_s`, taking time with turn_time max_rate; returns the
  /// seconds it took and sets status_ to collision on contact (time_s_ then the contact's).
  double turnTo(double yaw_rad, double start_s);
  /// The quantity whose growth is progress: minus the distance to the goal point, or the
  /// distance covered along the start heading.
  double progressCoordinate() const;

  Room room_;
  Parameters params_;
  /// Drives the arc (v, w) for step_time from `start_s` in sub-steps (turn half, chord, turn
  /// half: each ends exactly on the arc); sets status_ to collision on contact.
  void driveArc(double v_mps, double w_rad_s, double start_s);

  std::unique_ptr<MethodPlanner> method_;
  PlannerCommand command_;
  std::string planner_error_;
  double plan_total_us_ = 0.0, plan_max_us_ = 0.0;
  std::size_t plan_steps_ = 0;
  double v_mps_ = 0.0;  ///< the speeds applied during the last step
  double w_rad_s_ = 0.0;
  Lidar lidar_;
  Robot robot_;
  NavigationStatus status_ = NavigationStatus::kRunning;
  std::vector<Frame> frames_;
  std::size_t frame_count_ = 0;
  bool keep_all_frames_ = true;
  std::vector<double> progress_;
  std::vector<Eigen::Vector2d> path_;
  double path_length_m_ = 0.0;
  double time_s_ = 0.0;       ///< of the last scan, or of the contact
  double next_scan_s_ = 0.0;  ///< when the next scan is taken
  double min_clearance_m_;
};

}  // namespace apfm::sim
