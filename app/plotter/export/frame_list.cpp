#include "export/frame_list.h"

#include <QStringList>
#include <algorithm>
#include <cmath>

#include "apfm/error.h"

namespace apfm::plotter {

namespace {

int parseFrame(const QString& text, int frame_count) {
  bool ok = false;
  const int frame = text.trimmed().toInt(&ok);
  if (!ok || frame < 0) {
    throw apfm::Error("--frames: not a frame number: '" + text.toStdString() + "'");
  }
  if (frame >= frame_count) {
    throw apfm::Error("--frames: frame " + std::to_string(frame) + " is past the last frame (" +
                      std::to_string(frame_count - 1) + ")");
  }
  return frame;
}

}  // namespace

std::vector<int> parseFrameList(const QString& list, int frame_count) {
  std::vector<int> frames;
  if (list.trimmed() == QLatin1String("all")) {
    for (int i = 0; i < frame_count; ++i) frames.push_back(i);
    return frames;
  }
  if (list.trimmed().isEmpty()) throw apfm::Error("--frames: empty list");
  for (const QString& item : list.split(QLatin1Char(','))) {
    const qsizetype dash = item.indexOf(QLatin1Char('-'), 1);
    if (dash < 0) {
      frames.push_back(parseFrame(item, frame_count));
      continue;
    }
    const int first = parseFrame(item.left(dash), frame_count);
    const int last = parseFrame(item.mid(dash + 1), frame_count);
    if (last < first) {
      throw apfm::Error("--frames: range '" + item.toStdString() + "' runs backwards");
    }
    for (int i = first; i <= last; ++i) frames.push_back(i);
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

std::vector<int> paperFrames(int frame_count) {
  if (frame_count <= 0) return {};
  const int last = frame_count - 1;
  const int middle = static_cast<int>(std::lround(last * 15.0 / 27.0));
  std::vector<int> frames{0, middle, last};
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

}  // namespace apfm::plotter
