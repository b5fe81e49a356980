// Forces files and journal lines as text written straight from the run: the same bytes as
// runToJson(run).dump() (and frameToJson / lidarToJson), without the document, whose
// two maps and strings per sample made writing a recording most of `apfm simulate`'s time.
#include <cmath>

#include "apfm/angles.h"
#include "apfm/atomic_file_writer.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/json_file.h"
#include "apfm/parameters_file.h"
#include "apfm/recording_bounds.h"
#include "json_text_writer.h"

namespace apfm {
namespace {

void writeSeries(JsonTextWriter& w, const FieldSeries& series) {
  w.beginArray();
  for (const FieldSample& s : series) {
    w.beginObject();
    w.key("angle");
    w.number(s.angle_deg);
    w.key("magnitude");
    w.number(s.magnitude);
    w.endObject();
  }
  w.endArray();
}

void writePose(JsonTextWriter& w, const Pose2D& pose) {
  w.beginObject();
  w.key("x");
  w.number(pose.x_m);
  w.key("y");
  w.number(pose.y_m);
  w.key("yaw_deg");
  w.number(tidyDeg(radToDeg(pose.yaw_rad)));
  w.endObject();
}

// Keys in the order of frameToJson's document (sorted).
void writeFrame(JsonTextWriter& w, const Frame& frame) {
  w.beginObject();
  w.key("attractive");
  writeSeries(w, frame.attractive);
  if (frame.command_v_mps && frame.command_w_rad_s) {
    w.key("command");
    w.value(nlohmann::json{{"v", *frame.command_v_mps}, {"w", *frame.command_w_rad_s}});
  }
  if (!frame.debug.empty()) {
    w.key("debug");
    w.value(debugToJson(frame.debug));
  }
  if (frame.obstacles) {
    w.key("obstacles");
    w.value(obstaclesToJson(*frame.obstacles));
  }
  if (frame.pose_world) {
    w.key("pose");
    writePose(w, *frame.pose_world);
  }
  w.key("repulsive");
  writeSeries(w, frame.repulsive);
  if (frame.safe_angle_deg) {
    w.key("safe_angle_deg");
    w.number(*frame.safe_angle_deg);
  }
  if (frame.time_s) {
    w.key("time");
    w.number(*frame.time_s);
  }
  w.key("total");
  writeSeries(w, frame.total);
  w.endObject();
}

void writeLidar(JsonTextWriter& w, const Scan& scan, double range_max_m) {
  w.beginObject();
  w.key("samples");
  w.beginArray();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges_m[i];
    const bool ret = std::isfinite(r) && r > 0.0 && r <= range_max_m;
    w.beginObject();
    w.key("angle");
    w.number(tidyDeg(radToDeg(scan.angleRad(i))));
    w.key("distance");
    w.number(ret ? r : range_max_m);
    w.endObject();
  }
  w.endArray();
  w.endObject();
}

// The whole file through `out`; after each frame and scan, spill(out) may take what is there
// and clear it, so that a file of any length streams through a small buffer.
template <typename Spill>
void writeRunText(const Run& run, std::string& out, Spill spill) {
  // Compact: recordings are kept by the hundred, and indentation was most of their bytes (any
  // layout loads, formats.md).
  JsonTextWriter w(out, -1);
  w.beginObject();
  w.key("forces");
  w.beginArray();
  for (const Frame& f : run.frames) {
    writeFrame(w, f);
    spill(out);
  }
  w.endArray();
  bool any_scan = false;
  for (const Frame& f : run.frames) any_scan = any_scan || f.scan.has_value();
  if (any_scan) {
    const double default_max =
        run.meta && run.meta->parameters ? run.meta->parameters->range_max : Parameters{}.range_max;
    w.key("lidar");
    w.beginArray();
    for (const Frame& f : run.frames) {
      if (f.scan) {
        writeLidar(w, *f.scan, f.scan->range_max_m.value_or(default_max));
      } else {
        w.value({{"samples", nlohmann::json::array()}});
      }
      spill(out);
    }
    w.endArray();
  }
  if (run.meta) {
    // The small part goes through the document, as runToJson builds it.
    Run meta_only;
    meta_only.meta = run.meta;
    meta_only.start_time_ns = run.start_time_ns;
    w.key("meta");
    w.value(runToJson(meta_only).at("meta"));
  }
  w.endObject();
  out += '\n';
}

}  // namespace

std::string forcesFileText(const Run& run) {
  std::string out;
  // About 40 bytes per sample, four series of samples per frame: one allocation.
  std::size_t samples = 0;
  for (const Frame& f : run.frames) {
    samples += f.repulsive.size() + f.attractive.size() + f.total.size();
    if (f.scan) samples += f.scan->size();
  }
  out.reserve(samples * 44 + 4096);
  writeRunText(run, out, [](std::string&) {});
  return out;
}

void writeForcesFile(const std::string& path, const Run& run) {
  // A buffer that stays in the cache and is touched once, where the whole text in one string
  // would cost a page fault every 4 KiB and was most of the writing time.
  constexpr std::size_t kChunkBytes = 256 * 1024;
  AtomicFileWriter file(path);
  std::string out;
  out.reserve(2 * kChunkBytes);
  std::size_t written = 0;
  // Nothing the readers would refuse is made: past their bound the temporary file is dropped.
  const auto bounded = [&](const std::string& text) {
    written += text.size();
    if (written > kMaxForcesFileBytes) {
      throw Error(path + ": a JSON recording of more than " +
                  std::to_string(kMaxForcesFileBytes >> 20) +
                  " MiB, more than inspect and the plotter read: write it as .mcap");
    }
    file.append(text);
  };
  writeRunText(run, out, [&](std::string& text) {
    if (text.size() < kChunkBytes) return;
    bounded(text);
    text.clear();
  });
  bounded(out);
  file.commit();
}

void appendFrameJson(std::string& out, const Frame& frame) {
  JsonTextWriter w(out, -1);
  writeFrame(w, frame);
}

void appendLidarJson(std::string& out, const Scan& scan, double range_max_m) {
  JsonTextWriter w(out, -1);
  writeLidar(w, scan, range_max_m);
}

}  // namespace apfm
