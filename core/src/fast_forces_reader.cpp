#include "apfm/fast_forces_reader.h"

#include <simdjson.h>

#include <cmath>

#include "apfm/error.h"
#include "apfm/json_file.h"
#include "forces_parts.h"
#include "json_depth.h"
#include "mapped_json_file.h"

namespace apfm {
namespace {

namespace od = simdjson::ondemand;

// Thrown when the fast reader cannot vouch for the file; caught in readForcesFileFast, which
// then hands the file to the DOM reader. Never an error by itself.
struct Decline {};
struct Cancelled {};

void check(simdjson::error_code e) {
  if (e != simdjson::SUCCESS) throw Decline{};
}

// Marks key `bit` seen in `seen`; a key seen twice is a duplicate, which the DOM reader refuses.
void mark(unsigned& seen, unsigned bit) {
  if (seen & bit) throw Decline{};
  seen |= bit;
}

// A number as the DOM reader reads it: finite, and an integer -0 is +0 (nlohmann stores the
// integer token -0 as the integer 0, while "-0.0" stays negative).
double number(od::value v) {
  const std::string_view token = v.raw_json_token();
  double d = 0.0;
  check(v.get_double().get(d));
  if (!std::isfinite(d)) throw Decline{};
  if (d == 0.0 && std::signbit(d) && token.find_first_of(".eE") == std::string_view::npos) {
    d = 0.0;
  }
  return d;
}

double numberOrNull(od::value v) {
  bool null = false;
  check(v.is_null().get(null));
  return null ? NAN : number(v);
}

// A value the fast reader does not walk itself (meta, a pose, obstacles), parsed by nlohmann from
// its own text, duplicates and depth checked as in the whole document; `depth_above` is how many
// levels enclose it there.
nlohmann::json subDocument(od::value v, const std::string& source, int depth_above) {
  od::json_type type;
  check(v.type().get(type));
  std::string_view raw;
  if (type == od::json_type::object) {
    od::object o;
    check(v.get_object().get(o));
    check(o.raw_json().get(raw));
  } else if (type == od::json_type::array) {
    od::array a;
    check(v.get_array().get(a));
    check(a.raw_json().get(raw));
  } else {
    throw Decline{};  // every such value is an object or an array in a file the DOM reader takes
  }
  if (firstTooDeep(raw, kMaxJsonDepth - depth_above) != std::string_view::npos) throw Decline{};
  return parseJsonText(std::string(raw), source);
}

// `{"angle": a, "<second>": b}` in any order, nothing else; returns {a, b}. The second value is
// a number, or also null when `second_may_be_null`.
std::pair<double, double> readPair(od::value v, std::string_view second, bool second_may_be_null) {
  od::object o;
  check(v.get_object().get(o));
  double first_value = 0.0, second_value = 0.0;
  unsigned seen = 0;
  for (auto field_result : o) {
    od::field field;
    check(std::move(field_result).get(field));
    const od::raw_json_string key = field.key();
    if (key == "angle") {
      mark(seen, 1);
      first_value = number(field.value());
    } else if (key == second) {
      mark(seen, 2);
      second_value = second_may_be_null ? numberOrNull(field.value()) : number(field.value());
    } else {
      throw Decline{};
    }
  }
  if (seen != 3) throw Decline{};
  return {first_value, second_value};
}

void readSeries(od::value v, FieldSeries& out, std::size_t size_hint) {
  od::array arr;
  check(v.get_array().get(arr));
  out.reserve(size_hint);
  for (auto element : arr) {
    od::value sample;
    check(std::move(element).get(sample));
    const auto [angle, magnitude] = readPair(sample, "magnitude", false);
    out.push_back({angle, magnitude});
  }
}

// Reports progress by bytes read, at most a hundred times.
class ProgressByBytes {
 public:
  ProgressByBytes(const ProgressFn& fn, const char* begin, std::size_t size)
      : fn_(fn), begin_(begin), size_(size) {}
  void update(od::document& doc) {
    if (!fn_ || size_ == 0) return;
    const char* at = nullptr;
    if (doc.current_location().get(at) != simdjson::SUCCESS) return;
    const double fraction = 0.05 + 0.95 * static_cast<double>(at - begin_) / size_;
    if (fraction < last_ + 0.01) return;
    last_ = fraction;
    fn_(std::min(fraction, 1.0));
  }

 private:
  const ProgressFn& fn_;
  const char* begin_;
  std::size_t size_;
  double last_ = 0.0;
};

struct LidarScan {
  std::vector<double> angles_deg;
  std::vector<double> ranges_m;
};

class FastReader {
 public:
  FastReader(std::string source, const ProgressFn& progress, const std::atomic<bool>* cancel)
      : source_(std::move(source)), progress_(progress), cancel_(cancel) {}

  Run read(simdjson::padded_string_view json) {
    od::parser parser;
    od::document doc;
    check(parser.iterate(json).get(doc));
    ProgressByBytes progress(progress_, json.data(), json.size());
    od::object root;
    check(doc.get_object().get(root));
    Run run;
    std::vector<std::string> meta_warnings;
    std::vector<LidarScan> lidar;
    bool has_lidar = false;
    unsigned seen = 0;
    for (auto field_result : root) {
      od::field field;
      check(std::move(field_result).get(field));
      const od::raw_json_string key = field.key();
      if (key == "forces") {
        mark(seen, 1);
        od::array frames;
        check(field.value().get_array().get(frames));
        for (auto element : frames) {
          od::value frame;
          check(std::move(element).get(frame));
          run.frames.push_back(readFrame(frame, run.frames.size()));
          cancelPoint();
          progress.update(doc);
        }
      } else if (key == "lidar") {
        mark(seen, 2);
        bool null = false;
        check(field.value().is_null().get(null));
        if (null) continue;
        has_lidar = true;
        od::array scans;
        check(field.value().get_array().get(scans));
        for (auto element : scans) {
          od::value scan;
          check(std::move(element).get(scan));
          lidar.push_back(readLidar(scan));
          cancelPoint();
          progress.update(doc);
        }
      } else if (key == "meta") {
        mark(seen, 4);
        bool null = false;
        check(field.value().is_null().get(null));
        if (null) continue;
        const nlohmann::json meta = subDocument(field.value(), source_, 1);
        const JsonPath meta_path = JsonPath(source_).key("meta");
        run.meta = readMeta(meta, meta_path, meta_warnings);
        run.start_time_ns = readStartTime(meta, meta_path);
      } else {
        throw Decline{};  // the DOM reader ignores it, but only after checking all of it
      }
    }
    // Nothing may follow the root value: at the end, current_location() reports out of bounds.
    const char* trailing = nullptr;
    if (!(seen & 1) || doc.current_location().get(trailing) == simdjson::SUCCESS) throw Decline{};
    assemble(run, std::move(meta_warnings), has_lidar, lidar);
    return run;
  }

 private:
  void cancelPoint() const {
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) throw Cancelled{};
  }

  Frame readFrame(od::value value, std::size_t index) {
    od::object o;
    check(value.get_object().get(o));
    Frame f;
    unsigned seen = 0;
    for (auto field_result : o) {
      od::field field;
      check(std::move(field_result).get(field));
      const od::raw_json_string key = field.key();
      if (key == "repulsive") {
        mark(seen, 1);
        readSeries(field.value(), f.repulsive, series_hint_);
      } else if (key == "attractive") {
        mark(seen, 2);
        readSeries(field.value(), f.attractive, series_hint_);
      } else if (key == "total") {
        mark(seen, 4);
        readSeries(field.value(), f.total, series_hint_);
      } else if (key == "time") {
        mark(seen, 8);
        f.time_s = number(field.value());
      } else if (key == "safe_angle_deg") {
        mark(seen, 16);
        f.safe_angle_deg = number(field.value());
      } else if (key == "pose") {
        mark(seen, 32);
        f.pose_world = readPose(subDocument(field.value(), source_, 3), framePath(index, "pose"));
      } else if (key == "obstacles") {
        mark(seen, 64);
        f.obstacles =
            readObstacles(subDocument(field.value(), source_, 3), framePath(index, "obstacles"));
      } else {
        throw Decline{};
      }
    }
    if ((seen & 7) != 7) throw Decline{};
    series_hint_ = f.total.size();
    return f;
  }

  LidarScan readLidar(od::value value) {
    od::object o;
    check(value.get_object().get(o));
    LidarScan scan;
    unsigned seen = 0;
    for (auto field_result : o) {
      od::field field;
      check(std::move(field_result).get(field));
      if (field.key() != "samples") throw Decline{};
      mark(seen, 1);
      od::array samples;
      check(field.value().get_array().get(samples));
      scan.angles_deg.reserve(series_hint_);
      scan.ranges_m.reserve(series_hint_);
      for (auto element : samples) {
        od::value sample;
        check(std::move(element).get(sample));
        const auto [angle, distance] = readPair(sample, "distance", true);
        scan.angles_deg.push_back(angle);
        scan.ranges_m.push_back(distance);
      }
    }
    if (seen != 1) throw Decline{};
    return scan;
  }

  // The DOM reader's order of warnings: meta's, the lidar count, then each scan's.
  void assemble(Run& run, std::vector<std::string> meta_warnings, bool has_lidar,
                std::vector<LidarScan>& lidar) const {
    run.warnings = std::move(meta_warnings);
    if (!has_lidar) return;
    std::optional<double> range_max;
    if (run.meta && run.meta->parameters) range_max = run.meta->parameters->range_max;
    if (lidar.size() != run.frames.size()) {
      run.warnings.push_back(lidarCountWarning(source_, lidar.size(), run.frames.size()));
    }
    const JsonPath lp = JsonPath(source_).key("lidar");
    for (std::size_t i = 0; i < lidar.size(); ++i) {
      Scan scan = scanFromSamples(std::move(lidar[i].angles_deg), std::move(lidar[i].ranges_m),
                                  range_max, lp.index(i).key("samples"), run.warnings);
      if (i < run.frames.size() && !scan.ranges_m.empty()) run.frames[i].scan = std::move(scan);
    }
  }

  JsonPath framePath(std::size_t index, const char* key) const {
    return JsonPath(source_).key("forces").index(index).key(key);
  }

  std::string source_;
  const ProgressFn& progress_;
  const std::atomic<bool>* cancel_;
  std::size_t series_hint_ = 0;  ///< the previous frame's length: frames are alike
};

}  // namespace

std::optional<Run> readForcesFileFast(const std::string& path, const ProgressFn& progress,
                                      const std::atomic<bool>* cancel) {
  if (progress) progress(0.0);
  MappedJsonFile file;
  if (!file.open(path) || file.size() > kMaxForcesFileBytes) return std::nullopt;
  if (cancel && cancel->load()) throw Error(path + ": cancelled");
  const simdjson::padded_string_view json = file.json();
  try {
    Run run = FastReader(path, progress, cancel).read(json);
    if (progress) progress(1.0);
    return run;
  } catch (const Cancelled&) {
    throw Error(path + ": cancelled");
  } catch (const Decline&) {
    return std::nullopt;
  } catch (const Error&) {
    return std::nullopt;  // from a part given to the DOM helpers: the DOM reader says it better
  }
}

}  // namespace apfm
