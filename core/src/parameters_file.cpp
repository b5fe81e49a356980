#include "apfm/parameters_file.h"

#include <functional>

#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/method_registry.h"
#include "apfm/quoted.h"

namespace apfm {
namespace {

// One row per parameter: its file name, how to read it, and how to write it. The table is the
// single list of names, so the reader, the writer and the unknown-key check cannot disagree.
struct Field {
  const char* name;
  std::function<void(const nlohmann::json&, const JsonPath&, Parameters&)> read;
  std::function<nlohmann::json(const Parameters&)> write;
};

template <typename T>
Field number(const char* name, T Parameters::*member) {
  return {name,
          [member](const nlohmann::json& v, const JsonPath& p, Parameters& out) {
            out.*member = p.number(v);
          },
          [member](const Parameters& in) { return nlohmann::json(in.*member); }};
}

Field integer(const char* name, int Parameters::*member, long long min, long long max) {
  return {name,
          [=](const nlohmann::json& v, const JsonPath& p, Parameters& out) {
            out.*member = static_cast<int>(p.integer(v, min, max));
          },
          [member](const Parameters& in) { return nlohmann::json(in.*member); }};
}

Field text(const char* name, std::string Parameters::*member) {
  return {name,
          [member](const nlohmann::json& v, const JsonPath& p, Parameters& out) {
            out.*member = p.string(v);
          },
          [member](const Parameters& in) { return nlohmann::json(in.*member); }};
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      number("threshold", &Parameters::threshold),
      number("robot_width", &Parameters::robot_width),
      number("range_max", &Parameters::range_max),
      number("gamma", &Parameters::gamma),
      number("goal_deg", &Parameters::goal_deg),
      text("kernel", &Parameters::kernel),
      text("method", &Parameters::method),
      number("k_att", &Parameters::k_att),
      number("k_rep", &Parameters::k_rep),
      text("exec_command", &Parameters::exec_command),
      number("planner_timeout", &Parameters::planner_timeout),
      text("planner_cpu", &Parameters::planner_cpu),
      number("speed", &Parameters::speed),
      number("step_time", &Parameters::step_time),
      number("goal_tolerance", &Parameters::goal_tolerance),
      integer("max_steps", &Parameters::max_steps, 1, 100000000),
      number("lidar_angle_min_deg", &Parameters::lidar_angle_min_deg),
      number("lidar_increment_deg", &Parameters::lidar_increment_deg),
      integer("lidar_beams", &Parameters::lidar_beams, 1, 1000000),
      number("lidar_height", &Parameters::lidar_height),
      number("lidar_noise_sigma", &Parameters::lidar_noise_sigma),
      number("lidar_dropout", &Parameters::lidar_dropout),
      text("turn_time", &Parameters::turn_time),
      number("time_limit", &Parameters::time_limit),
      {"end_when_stuck",
       [](const nlohmann::json& v, const JsonPath& p, Parameters& out) {
         if (!v.is_boolean()) p.fail("must be true or false");
         out.end_when_stuck = v.get<bool>();
       },
       [](const Parameters& in) { return nlohmann::json(in.end_when_stuck); }},
      {"seed",
       [](const nlohmann::json& v, const JsonPath& p, Parameters& out) {
         out.seed = static_cast<std::uint64_t>(p.integer(v, 0, 9007199254740992LL));
       },
       [](const Parameters& in) { return nlohmann::json(in.seed); }},
  };
  return table;
}

// The keys a named robot sets, unless the file gives them too.
void applyRobot(const RobotModel& robot, const nlohmann::json& file, Parameters& out) {
  out.robot = robot;
  auto unless_given = [&file](const char* key, auto& member, auto value) {
    if (!file.contains(key)) member = value;
  };
  unless_given("robot_width", out.robot_width, robot.width_m);
  unless_given("range_max", out.range_max, robot.lidar_range_max_m);
  unless_given("lidar_angle_min_deg", out.lidar_angle_min_deg, robot.lidar_angle_min_deg);
  unless_given("lidar_increment_deg", out.lidar_increment_deg, robot.lidar_increment_deg);
  unless_given("lidar_beams", out.lidar_beams, robot.lidar_beams);
}

// The keys of a robot given as an object; each reads into `out`.
using RobotReader = std::function<void(const nlohmann::json&, const JsonPath&, RobotModel&)>;

RobotReader robotNumber(double RobotModel::*member) {
  return [member](const nlohmann::json& v, const JsonPath& p, RobotModel& out) {
    out.*member = p.number(v);
  };
}

const std::vector<std::pair<std::string, RobotReader>>& robotFields() {
  static const std::vector<std::pair<std::string, RobotReader>> table = {
      {"name",
       [](const nlohmann::json& v, const JsonPath& p, RobotModel& out) { out.name = p.string(v); }},
      {"base", [](const nlohmann::json&, const JsonPath&, RobotModel&) {}},  // read first
      {"footprint",
       [](const nlohmann::json& v, const JsonPath& p, RobotModel& out) {
         out.footprint_m.clear();
         if (v.is_string() && v.get<std::string>() == "disc") return;
         p.array(v);
         for (std::size_t i = 0; i < v.size(); ++i) {
           const JsonPath at = p.index(i);
           at.array(v[i]);
           if (v[i].size() != 2) at.fail("a corner is [x, y] (m)");
           out.footprint_m.emplace_back(at.index(0).number(v[i][0]), at.index(1).number(v[i][1]));
         }
       }},
      {"padding", robotNumber(&RobotModel::padding_m)},
      {"lidar_x", robotNumber(&RobotModel::lidar_x_m)},
      {"lidar_y", robotNumber(&RobotModel::lidar_y_m)},
      {"width", robotNumber(&RobotModel::width_m)},
      {"max_speed", robotNumber(&RobotModel::max_speed_mps)},
      {"max_turn_rate_deg_s",
       [](const nlohmann::json& v, const JsonPath& p, RobotModel& out) {
         out.max_turn_rate_rad_s = p.number(v) * 3.14159265358979323846 / 180.0;
       }},
      {"range_min", robotNumber(&RobotModel::lidar_range_min_m)},
      {"range_max", robotNumber(&RobotModel::lidar_range_max_m)},
      {"lidar_angle_min_deg", robotNumber(&RobotModel::lidar_angle_min_deg)},
      {"lidar_increment_deg", robotNumber(&RobotModel::lidar_increment_deg)},
      {"lidar_beams",
       [](const nlohmann::json& v, const JsonPath& p, RobotModel& out) {
         out.lidar_beams = static_cast<int>(p.integer(v, 1, 1000000));
       }},
  };
  return table;
}

RobotModel robotFromJson(const nlohmann::json& v, const JsonPath& where) {
  try {
    if (v.is_string()) return robotModelByName(v.get<std::string>());
    where.object(v);
    std::vector<std::string> allowed;
    for (const auto& [name, read] : robotFields()) allowed.push_back(name);
    where.rejectUnknownKeys(v, allowed);
    RobotModel out =
        v.contains("base") ? robotModelByName(where.key("base").string(v["base"])) : RobotModel{};
    if (!v.contains("name")) out.name = "custom";
    for (const auto& [name, read] : robotFields()) {
      if (v.contains(name)) read(v[name], where.key(name), out);
    }
    out.validate();
    return out;
  } catch (const Error& e) {
    const std::string what = e.what();
    // Messages of JsonPath name the file already; those of the model do not.
    if (what.rfind(where.source(), 0) == 0) throw;
    where.fail(what);
  }
}

nlohmann::json robotToJson(const RobotModel& robot) {
  for (const std::string& name : robotModelNames()) {
    if (robotModelByName(name) == robot) return name;
  }
  nlohmann::json footprint = "disc";
  if (!robot.isDisc()) {
    footprint = nlohmann::json::array();
    for (const auto& p : robot.footprint_m) footprint.push_back({p.x(), p.y()});
  }
  return {{"name", robot.name},
          {"footprint", footprint},
          {"padding", robot.padding_m},
          {"lidar_x", robot.lidar_x_m},
          {"lidar_y", robot.lidar_y_m},
          {"width", robot.width_m},
          {"max_speed", robot.max_speed_mps},
          {"max_turn_rate_deg_s", robot.max_turn_rate_rad_s * 180.0 / 3.14159265358979323846},
          {"range_min", robot.lidar_range_min_m},
          {"range_max", robot.lidar_range_max_m},
          {"lidar_angle_min_deg", robot.lidar_angle_min_deg},
          {"lidar_increment_deg", robot.lidar_increment_deg},
          {"lidar_beams", robot.lidar_beams}};
}

}  // namespace

Parameters parametersFromJson(const nlohmann::json& value, const JsonPath& where,
                              const Parameters& base) {
  where.object(value);
  Parameters out = base;
  // The robot first: the keys it sets give way to the file's own.
  if (value.contains("robot")) {
    applyRobot(robotFromJson(value["robot"], where.key("robot")), value, out);
  }
  for (const auto& [key, v] : value.items()) {
    if (key == "robot") continue;
    const Field* field = nullptr;
    for (const Field& f : fields()) {
      if (key == f.name) field = &f;
    }
    if (!field) {
      // A baseline's own parameter (dwa_*, vfh_*, ...): the method registry names them.
      const MethodParameter* own = methodParameterByName(key);
      if (!own || own->member) where.key(key).fail("unknown parameter " + quotedExcerpt(key));
      out.method_values[key] = where.key(key).number(v);
      continue;
    }
    field->read(v, where.key(key), out);
  }
  try {
    out.validate();
  } catch (const Error& e) {
    where.fail(e.what());
  }
  return out;
}

Parameters readParametersFile(const std::string& path, const Parameters& base) {
  return parametersFromJson(readJsonFile(path), JsonPath(path), base);
}

nlohmann::json parametersToJson(const Parameters& params) {
  nlohmann::json j = nlohmann::json::object();
  const Parameters defaults;
  for (const Field& f : fields()) {
    // The keys robot models brought are written only when they differ from the defaults, so
    // that a run of the paper's robot writes the very file it wrote before them.
    const std::string name = f.name;
    if (name == "turn_time" || name == "time_limit" || name == "end_when_stuck" ||
        name == "exec_command" || name == "planner_timeout" || name == "planner_cpu") {
      if (f.write(params) == f.write(defaults)) continue;
    }
    j[f.name] = f.write(params);
  }
  if (!(params.robot == defaults.robot)) j["robot"] = robotToJson(params.robot);
  for (const auto& [name, value] : params.method_values) j[name] = value;
  return j;
}

}  // namespace apfm
