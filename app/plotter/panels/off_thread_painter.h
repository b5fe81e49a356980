#pragma once

#include <QImage>
#include <QRectF>
#include <functional>

class QPainter;

namespace apfm::plotter {

/// Rasterizes heavy drawing (a noisy scan's hundreds of spikes, a LiDAR fan) on a thread of Qt's
/// global thread pool into a reused image, then blits the image onto the widget.
///
/// Why: Qt 6.4's raster engine splits every fill of more than about a hundred spans (a long line
/// stroke, a large or jagged fill) into pieces that it hands to the global thread pool, and waits
/// for them. On the two shared cores of a small machine each hand-off (a futex wake of a pool
/// thread and one back) costs more than the pixels: a noisy scan made a thousand of them per
/// frame switch, most of the switch. Drawing that runs on a thread of the pool itself is not split,
/// so the same drawing done there costs one hand-off in all. Where no pool thread is free (a long
/// job holds them), the drawing runs on the calling thread as before, so painting never waits for
/// a job.
///
/// Only raster targets take this path; a vector target (SVG, PDF, print) gets the drawing
/// itself, so vector figures are unchanged. The result is the same pixels as drawing directly,
/// within the rounding of one blend of premultiplied colours.
class OffThreadPainter {
 public:
  /// Where the image is kept. Own: a buffer of the painter's, kept between paints, so that an
  /// unchanged drawing is blitted again. Shared: one buffer for every such painter of the
  /// thread, for drawing that changes at each paint (a chart's lines): one image for all the
  /// charts rather than one each. Painting on one thread is one paint at a time, and the image
  /// is blitted before paint() returns, so they never draw into it together.
  enum class Buffer { Own, Shared };
  explicit OffThreadPainter(Buffer buffer = Buffer::Own) : shared_(buffer == Buffer::Shared) {}

  /// Draws `draw` with `painter`'s current world transform and render hints, clipped to
  /// `bounds` (in the painter's current coordinates) widened by `pad_px` device pixels (for
  /// cosmetic pens, whose width is in pixels), and to the painter's device and clip.
  /// `draw` runs on another thread: it must use only the data it captured (copies of paths,
  /// pens, points), never a QObject or a QPixmap.
  /// With `unchanged` (the caller's drawing is what it was at the last paint), an image of the
  /// same place and transform is blitted again without drawing (a run's whole path, a room);
  /// a Shared painter always draws.
  void paint(QPainter* painter, const QRectF& bounds, double pad_px,
             const std::function<void(QPainter&)>& draw, bool unchanged = false);

  /// Whether `painter` paints on a raster device, where the off-thread path is taken.
  static bool isRaster(const QPainter* painter);

 private:
  QImage buffer_;  // reused between paints: first touching fresh pages costs more than drawing
  bool shared_ = false;
  // What the buffer holds now: drawn with this transform into this part of the device.
  bool drawn_ = false;
  QTransform drawn_world_;
  QRect drawn_target_;
  qreal drawn_ratio_ = 0.0;
};

}  // namespace apfm::plotter
