#pragma once

#include <QColor>
#include <QImage>
#include <QPainterPath>
#include <QRectF>

namespace apfm::plotter {

/// Images for QXYSeries::setLightMarker. Qt Charts draws light markers straight from the image
/// instead of one QGraphicsItem per point, which is what keeps a 360-point scatter cheap to
/// replace on every frame.
enum class MarkerShape { Circle, Triangle, Diamond };

/// A marker of `size_px` logical pixels at the screen's device pixel ratio.
QImage markerImage(MarkerShape shape, const QColor& fill, const QColor& outline, int size_px,
                   bool filled = true);

/// The outline of a marker filling `box`: what markerImage draws, and what a vector figure draws
/// as a path (MarkerPathItem) and a legend as its sample.
QPainterPath markerPath(MarkerShape shape, const QRectF& box);

}  // namespace apfm::plotter
