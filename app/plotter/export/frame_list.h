#pragma once

#include <QString>
#include <vector>

namespace apfm::plotter {

/// The frames a `--frames LIST` names, for a run of `frame_count` frames (frames count from 0):
/// `all`, single frames and inclusive ranges separated by commas (`0,15,27`, `10-20`). The result
/// is sorted and without repeats. Throws apfm::Error "--frames: <what>" on a malformed list or a
/// frame outside the run.
std::vector<int> parseFrameList(const QString& list, int frame_count);

/// The frames the paper shows: first, middle and last. The middle is round((n-1) * 15 / 27),
/// which for the paper's 28-frame run gives frame 15 (its t16); repeats are dropped for short runs.
std::vector<int> paperFrames(int frame_count);

}  // namespace apfm::plotter
