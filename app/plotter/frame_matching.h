#pragma once

#include "apfm/run.h"

namespace apfm::plotter {

/// Whether two runs are the same scans, frame for frame (a run and its re-solve): the same
/// number of frames, and every frame's scan has the same readings in both, or neither has one.
bool sharesScans(const apfm::Run& a, const apfm::Run& b);

/// The frame of `other` shown beside frame `index` of `main`: the same index when `by_index`
/// (-1 past the end of `other`); else the last frame of `other` at or before frame `index`'s
/// time (-1 when all of `other` is later). Runs without times match by index.
int matchFrame(const apfm::Run& main, int index, const apfm::Run& other, bool by_index);

}  // namespace apfm::plotter
