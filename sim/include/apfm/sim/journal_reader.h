#pragma once

#include <string>

#include "apfm/run.h"

namespace apfm::sim {

/// Reads the journal a Recorder leaves beside a recording while a run goes on (see recorder.h)
/// and turns it into the recording the run would have written: the frames journalled so far,
/// meta with the parameters and room, status "interrupted" and the last frame's pose as the
/// final pose. A last line cut short by a kill is dropped (with a warning in `warnings`); any
/// other bad line is an apfm::Error "<path>: line L: <what>".
Run readJournal(const std::string& path);

}  // namespace apfm::sim
