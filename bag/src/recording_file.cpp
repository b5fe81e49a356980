#include "apfm/bag/recording_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <mutex>

#include "apfm/bag/mcap_recording_writer.h"
#include "apfm/bag/recording_messages.h"
#include "apfm/block_pipeline.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/method_registry.h"
#include "apfm/planner.h"
#include "apfm/recording_bounds.h"
#include "apfm/run_resolver.h"

namespace apfm::bag {
namespace {

// A solved bag is hundreds of MB of messages at once, mostly noisy float32 that zstd barely
// shrinks. On the one-hour bag's 299 MB of messages: level 18 makes 189 MB, 45 s of CPU more
// than level 1; level 1 193 MB in 0.43 s; level -3 211 MB in 0.18 s (-1: 209 MB, 0.22 s;
// -7: 216 MB, 0.14 s). Compression was the largest single cost of the whole resolve.
constexpr int kSolvedZstdLevel = -3;

// Frames a chunk of a solved recording holds: about McapWriter's chunk size of messages, from
// the first scan's beams (a float32 reading and three float32 fields a beam, and a few hundred
// bytes of headers, obstacles and pose).
std::size_t framesPerChunk(const Run& run) {
  std::size_t beams = 0;
  for (std::size_t i = 0; i < run.frames.size() && beams == 0; ++i) {
    Frame scratch;
    if (run.hasScan(i)) beams = run.frameAt(i, scratch).scan->size();
  }
  const std::size_t frame_bytes = 16 * beams + 512;
  return std::max<std::size_t>(1, McapWriter::Options{}.chunk_bytes / frame_bytes);
}

// One chunk of solved frames, as its thread hands it to the file.
struct SolvedChunk {
  McapChunk::Sealed sealed;
  std::vector<std::size_t> changed;  ///< frames whose safe direction changed
  std::size_t frames = 0;            ///< frames in the chunk
  std::size_t solved = 0;            ///< of which solved (they had a scan)
};

// What one thread keeps from chunk to chunk.
struct ChunkMaker {
  Frame scratch;
  Solution solution;
  Solution shown_solution;
  McapChunk chunk{kSolvedZstdLevel};
  std::string message;
};

// The run solved (as resolveFrames solves it) into `writer`, a chunk at a time: each chunk's
// frames are solved, encoded from their solutions (no Frame is made), compressed and CRC'd on
// one thread of many, and only written in order on this one.
ResolvedRecording writeSolvedChunks(McapRecordingWriter& writer, const Run& run,
                                    const Parameters& params, const std::string& source,
                                    const Parameters* shown) {
  const auto planner = makePlanner(params);
  // A frame that records no direction is compared with its scan solved by `shown`: the same
  // solution as this one when the parameters are the same, so it is solved again only when not.
  const auto shown_planner = shown && !(*shown == params) ? makePlanner(*shown) : nullptr;
  requireScans(run, source);
  const std::size_t n = run.frames.size();
  const std::size_t per_chunk = framesPerChunk(run);
  const std::size_t chunks = (n + per_chunk - 1) / per_chunk;
  // Every frame's sequence numbers are known before any is solved: a solved frame has its
  // scan, one without keeps its fields, and every frame has fields.
  std::vector<McapRecordingWriter::Sequences> starts(chunks);
  McapRecordingWriter::Sequences next;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % per_chunk == 0) starts[i / per_chunk] = next;
    if (run.hasScan(i)) ++next.scan;
    ++next.fields;
    if (run.frames[i].pose_world) ++next.pose;
    // A frame without a scan keeps what it recorded, its decision too.
    if (!run.hasScan(i) && hasDecision(run.frames[i])) ++next.decision;
  }
  writer.openChannels(true, next.pose > 0, next.decision > 0);

  const std::size_t threads = resolveThreads(n);
  std::vector<ChunkMaker> makers(threads);
  // A chunk's frames are a little over the writer's chunk size (a noisy scan's obstacles).
  for (ChunkMaker& m : makers) m.chunk.reserve(2 * McapWriter::Options{}.chunk_bytes);
  // Sealed chunks' buffers go back to the threads once written: a fresh MB a chunk would be
  // fresh pages, which the kernel zeroes (a quarter of a GB for the one-hour bag). For the same
  // reason only one chunk more than there are threads may wait to be written: writing one takes
  // a tenth of the time making one does, and each chunk waiting is another 1.4 MB paged in.
  std::mutex spare_mutex;
  std::vector<McapChunk::Sealed> spare;
  ResolvedRecording out;
  std::size_t solved = 0;
  BlockPipeline<SolvedChunk>::run(
      chunks, threads, threads + 1,
      [&](std::size_t c, std::size_t t) {
        ChunkMaker& m = makers[t];
        SolvedChunk done;
        {
          std::lock_guard lock(spare_mutex);
          if (!spare.empty()) {
            done.sealed = std::move(spare.back());
            spare.pop_back();
          }
        }
        McapRecordingWriter::Sequences sequences = starts[c];
        const std::size_t first = c * per_chunk;
        done.frames = std::min(n, first + per_chunk) - first;
        for (std::size_t i = first; i < first + done.frames; ++i) {
          const Frame& in = run.frameAt(i, m.scratch);
          const Solution* solution = nullptr;
          if (in.scan) {
            planner->solveInto(*in.scan, m.solution);
            solution = &m.solution;
            ++done.solved;
          }
          const std::optional<double> safe_deg =
              solution ? std::optional<double>(safeAngleDeg(*solution)) : recordedSafeAngleDeg(in);
          std::optional<double> before = recordedSafeAngleDeg(run.frames[i]);
          if (!before && solution && shown) {
            if (shown_planner) {
              shown_planner->solveInto(*in.scan, m.shown_solution);
              before = safeAngleDeg(m.shown_solution);
            } else {
              before = safe_deg;
            }
          }
          if (safeDirectionsDiffer(before, safe_deg)) done.changed.push_back(i);
          writer.encodeFrame(m.chunk, sequences, i, in, solution, m.message);
        }
        m.chunk.seal(done.sealed);
        return done;
      },
      [&](std::size_t, SolvedChunk&& done) {
        writer.addChunk(done.sealed, done.frames);
        {
          std::lock_guard lock(spare_mutex);
          spare.push_back(std::move(done.sealed));
        }
        out.changed_safe_direction.insert(out.changed_safe_direction.end(), done.changed.begin(),
                                          done.changed.end());
        solved += done.solved;
      });
  out.frames = n;
  out.warnings = resolveWarnings(run, solved, source);
  return out;
}

// A method without fields (DWA, VFH+, Follow the Gap, exec:) re-decides the frames in order
// (resolveFrames), each written as it comes: no chunks on other threads, since one instance of
// the method (an exec planner's one process) answers every frame.
ResolvedRecording writeDecidedFrames(McapRecordingWriter& writer, const Run& run,
                                     const Parameters& params, const std::string& source,
                                     const Parameters* shown) {
  const auto shown_planner =
      shown && methodByName(methodWord(*shown)).fields ? makePlanner(*shown) : nullptr;
  ResolvedRecording out;
  Frame scratch;
  Solution solution;
  const ResolvedFrames done = resolveFrames(run, params, source, [&](std::size_t i, Frame&& f) {
    const Frame& recorded = run.frames[i];
    std::optional<double> before = recordedSafeAngleDeg(recorded);
    if (!before && shown_planner && run.hasScan(i)) {
      shown_planner->solveInto(*run.frameAt(i, scratch).scan, solution);
      before = safeAngleDeg(solution);
    }
    if (safeDirectionsDiffer(before, recordedSafeAngleDeg(f)) || commandsDiffer(recorded, f)) {
      out.changed_safe_direction.push_back(i);
    }
    writer.addFrame(f);
  });
  out.frames = run.frames.size();
  out.warnings = done.warnings;
  return out;
}

}  // namespace

RecordingFormat recordingFormatFor(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".json") return RecordingFormat::kJson;
  if (ext == ".mcap") return RecordingFormat::kMcap;
  throw Error(path + ": unknown recording format '" + ext + "' (want .json or .mcap)");
}

void writeRecording(const std::string& path, const Run& run) {
  switch (recordingFormatFor(path)) {
    case RecordingFormat::kJson:
      writeForcesFile(path, run);
      return;
    case RecordingFormat::kMcap:
      writeMcapRecording(path, run);
      return;
  }
}

ResolvedRecording writeResolvedRecording(const std::string& path, const Run& run,
                                         const Parameters& params, const std::string& source,
                                         const Parameters* shown) {
  ResolvedRecording out;
  if (recordingFormatFor(path) == RecordingFormat::kJson) {
    // Refused before solving when even its fewest bytes are more than the readers read.
    std::size_t beams = run.scans.bytes() / sizeof(float);  // a little over the readings
    for (const Frame& f : run.frames) beams += f.scan ? f.scan->size() : 0;
    if (beams > kMaxForcesFileBytes / kMinJsonBytesPerBeam) {
      throw Error(path + ": " + std::to_string(run.frames.size()) + " frames of " +
                  std::to_string(beams) + " beams make a JSON recording of more than " +
                  std::to_string(kMaxForcesFileBytes >> 20) +
                  " MiB, more than inspect and the plotter read: write it as .mcap");
    }
    const Run solved = resolveRun(run, params, source);
    writeRecording(path, solved);
    out.frames = solved.frames.size();
    out.changed_safe_direction = changedSafeDirections(run, solved, 0.0, shown);
    out.warnings = solved.warnings;
    return out;
  }
  RecordingMeta meta = run.meta.value_or(RecordingMeta{});
  meta.parameters = params;
  McapWriter::Options options;
  options.zstd_level = kSolvedZstdLevel;
  McapRecordingWriter writer(path, meta, mcapStartNs(run), options);
  out = methodByName(methodWord(params)).fields
            ? writeSolvedChunks(writer, run, params, source, shown)
            : writeDecidedFrames(writer, run, params, source, shown);
  writer.finish(meta);
  return out;
}

}  // namespace apfm::bag
