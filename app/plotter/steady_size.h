#pragma once

#include <QSize>

class QWidget;

namespace apfm::plotter {

/// Fixes `widget` at a size that only grows: at least its size hint now, and never smaller than
/// the size it was held at before. Call it after each change of a text that changes at every
/// frame (a time, a frame number, a live run's frame count).
///
/// Why: a widget whose text changes asks its parents for a new layout, and Qt passes the request
/// up to the window (its menu bar, docks and every panel) unless the widget has a fixed size. At
/// 40 frames a second that relayout was a tenth of the GUI thread. Held, the widget relayouts the
/// window only when a text outgrows it.
void holdSteadySize(QWidget* widget);

/// Lets `widget` take its own size again, at least `floor` (a new run, whose texts may be
/// shorter): the next holdSteadySize holds it at its size hint then.
void releaseSteadySize(QWidget* widget, const QSize& floor = QSize(0, 0));

}  // namespace apfm::plotter
