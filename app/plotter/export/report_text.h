#pragma once

#include <QString>
#include <QStringList>

#include "apfm/parameters.h"
#include "apfm/run.h"

namespace apfm::plotter {

struct FigureStyle;
class RunModel;

/// The words of the report, shared by its PDF and HTML forms. Figures are numbered by the report
/// itself (Figure 1, 2, ...), never with the paper's numbers; the series are named by how the
/// style draws them (solid, dashed, dotted line; markers), so that a caption stays true in any
/// style and in grayscale.

/// Title line naming the run's file.
QString reportTitle(const RunModel& model);
/// "name: value" lines of every parameter of the run (or a note that the file has none) and the
/// run's end (status, frames, final pose).
QStringList parameterLines(const RunModel& model);
QString endStatusLine(const RunModel& model);
/// Caption of the trajectory figure.
QString trajectoryCaption(const RunModel& model, int figure, const FigureStyle& style);
/// Caption of one frame's row, the model's current frame: (a) the scan with its obstacles
/// (angle ranges and distances), (b) the fields and the safe direction, in the paper's words
/// (Section V), including that the safe direction is ignored at the last frame of a run that
/// reached its goal.
QString frameCaption(const RunModel& model, int figure, const FigureStyle& style);
/// The safe-direction sentence of the current frame (part of frameCaption).
QString safeDirectionSentence(const RunModel& model);
/// How `style` draws field `which` (0 repulsive, 1 attractive, 2 total): "dashed line",
/// "solid line with triangles".
QString fieldLook(const FigureStyle& style, int which);

/// The names a comparison gives its runs (the main run first), short enough for a legend in a
/// paper's column: each run's kernel (or its method, apf), and the file's stem instead where two
/// runs share one.
QStringList automaticRunNames(const RunModel& model);
/// The header and one row of the table of outcomes, in the words of `apfm simulate`'s summary:
/// run, status, steps, path length, minimum clearance, final distance to the goal (RunOutcome).
QStringList outcomeHeader();
QStringList outcomeRow(const QString& name, const apfm::Run& run, const apfm::Parameters& params);
QString outcomeCaption(int table);
/// Caption of one frame's row when the model compares runs: (a) the main run's scan, (b) every
/// run's fields overlaid (the forces panel's comparison), with each run's safe direction, or that
/// it has no frame there, or that it is ignored because that run has reached its goal.
QString comparisonFrameCaption(const RunModel& model, int figure, const FigureStyle& style);

}  // namespace apfm::plotter
