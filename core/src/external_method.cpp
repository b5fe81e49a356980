#include <cmath>
#include <string>

#include "apfm/angles.h"
#include "apfm/method_planner.h"
#include "round_trip_number.h"

namespace apfm {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

nlohmann::json robotJson(const RobotModel& r, const Parameters& params) {
  nlohmann::json footprint = "disc";
  if (!r.isDisc()) {
    footprint = nlohmann::json::array();
    for (const auto& p : r.footprint_m) footprint.push_back({p.x(), p.y()});
  }
  return {{"name", r.name},
          {"footprint", footprint},
          {"diameter", r.isDisc() ? params.robot_width : 0.0},
          {"padding", r.padding_m},
          {"lidar_x", r.lidar_x_m},
          {"lidar_y", r.lidar_y_m},
          {"max_speed", r.max_speed_mps},
          {"max_turn_rate_deg_s", r.max_turn_rate_rad_s * kRadToDeg},
          {"speed", params.speed},
          {"step_time", params.step_time}};
}

double finiteNumber(const nlohmann::json& answer, const char* key) {
  const auto it = answer.find(key);
  if (it == answer.end()) throw PlannerError(std::string("the answer has no \"") + key + "\"");
  if (!it->is_number() || !std::isfinite(it->get<double>())) {
    throw PlannerError(std::string("\"") + key + "\" is not a finite number");
  }
  return it->get<double>();
}

std::vector<double> numbers(const nlohmann::json& v, const std::string& where, std::size_t size) {
  if (!v.is_array()) throw PlannerError(where + " is not an array");
  if (v.size() != size) {
    throw PlannerError(where + " has " + std::to_string(v.size()) + " values, the scan " +
                       std::to_string(size) + " beams");
  }
  std::vector<double> out;
  out.reserve(v.size());
  for (const auto& x : v) {
    if (!x.is_number() || !std::isfinite(x.get<double>())) {
      throw PlannerError(where + " holds what is not a finite number");
    }
    out.push_back(x.get<double>());
  }
  return out;
}

class ExternalMethod final : public MethodPlanner {
 public:
  explicit ExternalMethod(std::unique_ptr<ExternalPlanner> planner)
      : planner_(std::move(planner)) {}
  void plan(const PlannerRequest& request, PlannerCommand& out) override {
    const nlohmann::json answer = planner_->answerRequest(request);
    readPlannerAnswer(answer, *request.scan, out);
  }
  bool facesGoal() const override { return false; }

 private:
  std::unique_ptr<ExternalPlanner> planner_;
};

}  // namespace

nlohmann::json ExternalPlanner::answerRequest(const PlannerRequest& request) {
  return answer(plannerRequestJson(request));
}

std::string plannerRobotText(const Parameters& params) {
  // The model's name comes from a user's file: invalid UTF-8 is replaced, as a dump would.
  return robotJson(params.robot, params)
      .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void appendPlannerRequestLine(const PlannerRequest& request, std::string_view robot_text,
                              std::string& out) {
  const Scan& scan = *request.scan;
  const Parameters& params = *request.params;
  // Keys in the (sorted) order plannerRequestJson's dump() gives them, for the reader's eye.
  out += "{\"goal\":";
  if (request.goal_world) {
    out += "{\"x\":";
    appendRoundTripNumber(out, request.goal_world->x());
    out += ",\"y\":";
    appendRoundTripNumber(out, request.goal_world->y());
    out += '}';
  } else {
    out += "null";
  }
  out += ",\"pose\":{\"x\":";
  appendRoundTripNumber(out, request.pose_world.x_m);
  out += ",\"y\":";
  appendRoundTripNumber(out, request.pose_world.y_m);
  out += ",\"yaw_deg\":";
  appendRoundTripNumber(out, request.pose_world.yaw_rad * kRadToDeg);
  out += "},\"robot\":";
  out += robot_text;
  out += ",\"scan\":{\"angle_increment_deg\":";
  appendRoundTripNumber(out, scan.increment_rad * kRadToDeg);
  out += ",\"angle_min_deg\":";
  appendRoundTripNumber(out, scan.angle_min_rad * kRadToDeg);
  out += ",\"range_max\":";
  appendRoundTripNumber(out, scan.range_max_m.value_or(params.range_max));
  out += ",\"range_min\":";
  appendRoundTripNumber(out, params.robot.lidar_range_min_m);
  out += ",\"ranges\":[";
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (i > 0) out += ',';
    appendRoundTripNumber(out, scan.ranges_m[i]);  // a no return (non-finite) is null
  }
  out += "]},\"step\":";
  out += std::to_string(request.step);
  out += ",\"time_s\":";
  appendRoundTripNumber(out, request.time_s);
  out += '}';
}

void appendPlannerRequestLine(const PlannerRequest& request, std::string& out) {
  appendPlannerRequestLine(request, plannerRobotText(*request.params), out);
}

nlohmann::json plannerRequestJson(const PlannerRequest& request) {
  const Scan& scan = *request.scan;
  const Parameters& params = *request.params;
  nlohmann::json ranges = nlohmann::json::array();
  ranges.get_ref<nlohmann::json::array_t&>().reserve(scan.size());
  for (const double r : scan.ranges_m) {
    if (std::isfinite(r)) {
      ranges.push_back(r);
    } else {
      ranges.push_back(nullptr);
    }
  }
  nlohmann::json goal = nullptr;
  if (request.goal_world) goal = {{"x", request.goal_world->x()}, {"y", request.goal_world->y()}};
  return {{"step", request.step},
          {"time_s", request.time_s},
          {"pose",
           {{"x", request.pose_world.x_m},
            {"y", request.pose_world.y_m},
            {"yaw_deg", request.pose_world.yaw_rad * kRadToDeg}}},
          {"goal", goal},
          {"robot", robotJson(params.robot, params)},
          {"scan",
           {{"angle_min_deg", scan.angle_min_rad * kRadToDeg},
            {"angle_increment_deg", scan.increment_rad * kRadToDeg},
            {"range_min", params.robot.lidar_range_min_m},
            {"range_max", scan.range_max_m.value_or(params.range_max)},
            {"ranges", std::move(ranges)}}}};
}

void readPlannerAnswer(const nlohmann::json& answer, const Scan& scan, PlannerCommand& out) {
  if (!answer.is_object()) throw PlannerError("the answer is not a JSON object");
  for (const auto& [key, v] : answer.items()) {
    if (key != "safe_angle_deg" && key != "v" && key != "w" && key != "fields" && key != "debug") {
      throw PlannerError("the answer has an unknown key \"" + key.substr(0, 40) + "\"");
    }
  }
  const bool heading = answer.contains("safe_angle_deg");
  const bool velocity = answer.contains("v") || answer.contains("w");
  if (heading == velocity) {
    throw PlannerError(heading ? "the answer has both safe_angle_deg and v/w"
                               : "the answer has neither safe_angle_deg nor v and w");
  }
  out.velocity = velocity;
  if (heading) {
    out.safe_angle_rad = wrapAngle(finiteNumber(answer, "safe_angle_deg") / kRadToDeg);
  } else {
    out.v_mps = finiteNumber(answer, "v");
    out.w_rad_s = finiteNumber(answer, "w");
  }
  out.has_fields = false;
  if (const auto f = answer.find("fields"); f != answer.end()) {
    if (!f->is_object()) throw PlannerError("\"fields\" is not an object");
    for (const auto& [key, v] : f->items()) {
      if (key != "angle_deg" && key != "total" && key != "repulsive" && key != "attractive") {
        throw PlannerError("\"fields\" has an unknown key \"" + key.substr(0, 40) + "\"");
      }
    }
    const std::size_t n = scan.size();
    Solution& s = out.solution;
    s = Solution{};
    if (f->contains("angle_deg")) {
      s.angles_rad = numbers((*f)["angle_deg"], "fields.angle_deg", n);
      for (double& a : s.angles_rad) a /= kRadToDeg;
    } else {
      for (std::size_t i = 0; i < n; ++i) s.angles_rad.push_back(scan.angleRad(i));
    }
    auto series = [&](const char* key) {
      return f->contains(key) ? numbers((*f)[key], std::string("fields.") + key, n)
                              : std::vector<double>(n, 0.0);
    };
    s.total = series("total");
    s.repulsive = series("repulsive");
    s.attractive = series("attractive");
    s.safe_angle_rad = out.safe_angle_rad;
    out.has_fields = true;
  }
  out.debug.clear();
  if (const auto d = answer.find("debug"); d != answer.end()) {
    if (!d->is_object()) throw PlannerError("\"debug\" is not an object");
    for (const auto& [name, v] : d->items()) {
      if (!v.is_number() || !std::isfinite(v.get<double>())) {
        throw PlannerError("debug \"" + name.substr(0, 40) + "\" is not a finite number");
      }
      out.debug.emplace_back(name, v.get<double>());
    }
  }
}

std::unique_ptr<MethodPlanner> makeExternalMethod(std::unique_ptr<ExternalPlanner> planner) {
  return std::make_unique<ExternalMethod>(std::move(planner));
}

}  // namespace apfm
