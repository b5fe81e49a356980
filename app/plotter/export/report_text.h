#pragma once

#include <QString>
#include <QStringList>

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

/// A comparison report's name of a run: its kernel (or method), and its file when two runs share
/// one.
QString runLabel(const RunModel& model, bool with_file);
/// The header and one row of the table of outcomes: file, kernel, method, frames, status, path
/// length, final distance to the goal.
QStringList outcomeHeader();
QStringList outcomeRow(const RunModel& model);
QString outcomeCaption(int table);
/// Caption of the overlay of the runs' total fields at frame `frame` (each run's own frame
/// `frame`, or its last when it is shorter).
QString comparisonCaption(int figure, int frame, const QStringList& labels);

}  // namespace apfm::plotter
