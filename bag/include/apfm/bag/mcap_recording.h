#pragma once

#include <atomic>
#include <string>

#include "apfm/bag/mcap_reader.h"
#include "apfm/run.h"

namespace apfm::bag {

/// True when an MCAP file is one of our recordings (MCAP_LAYOUT: a metadata record `apfm` and
/// a `/apfm/fields` channel), not a foreign bag to solve.
bool isMcapRecording(const McapReader& mcap);

/// Our MCAP recording as the recording it is: meta from the `apfm` metadata record (the JSON
/// recording's `meta`, read by the same rules), one frame per `/apfm/fields` message with the
/// `/scan` and `/apfm/pose` messages of the same stamp. Frame times are the stamps counted from
/// the first frame's, except that stamps below 1e15 ns (under twelve days: a simulated run's
/// clock, not the epoch) are the run's own times. Throws apfm::Error naming `source`.
Run readMcapRecording(McapReader& mcap, const std::string& source, const ProgressFn& progress = {},
                      const std::atomic<bool>* cancel = nullptr);

}  // namespace apfm::bag
