#include "apfm/parameters_file.h"

#include <functional>

#include "apfm/error.h"
#include "apfm/json_file.h"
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
      {"seed",
       [](const nlohmann::json& v, const JsonPath& p, Parameters& out) {
         out.seed = static_cast<std::uint64_t>(p.integer(v, 0, 9007199254740992LL));
       },
       [](const Parameters& in) { return nlohmann::json(in.seed); }},
  };
  return table;
}

}  // namespace

Parameters parametersFromJson(const nlohmann::json& value, const JsonPath& where,
                              const Parameters& base) {
  where.object(value);
  Parameters out = base;
  for (const auto& [key, v] : value.items()) {
    const Field* field = nullptr;
    for (const Field& f : fields()) {
      if (key == f.name) field = &f;
    }
    if (!field) where.key(key).fail("unknown parameter " + quotedExcerpt(key));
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
  for (const Field& f : fields()) j[f.name] = f.write(params);
  return j;
}

}  // namespace apfm
