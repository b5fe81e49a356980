#include "apfm/run.h"

namespace apfm {

const Frame& Run::frameAt(std::size_t i, Frame& scratch) const {
  const Frame& frame = frames[i];
  if (!isStored(i)) return frame;
  // Keep the scratch scan's buffer: expanding frame after frame then allocates nothing.
  std::optional<Scan> scan = std::move(scratch.scan);
  scratch = frame;
  if (!scan) scan.emplace();
  scans.scanInto(i, *scan);
  scratch.scan = std::move(scan);
  return scratch;
}

void Run::expandScans() {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (isStored(i)) frames[i].scan = scans.scan(i);
  }
  scans = ScanStore{};
}

}  // namespace apfm
