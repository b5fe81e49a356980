#pragma once

#include <QString>
#include <QStringList>

class RunModel;

/// The words of the report, shared by its PDF and HTML forms.

/// Title line naming the run's file.
QString reportTitle(const RunModel& model);
/// "name: value" lines of every parameter of the run (or a note that the file has none) and the
/// run's end (status, frames, final pose).
QStringList parameterLines(const RunModel& model);
QString endStatusLine(const RunModel& model);
/// Caption of the trajectory figure (the paper's Fig. 12).
QString trajectoryCaption(const RunModel& model, int figure);
/// Captions of the scan and forces figures of the model's current frame, in the paper's words
/// (Section V): frame, time, the obstacles (angle ranges in degrees and distance), the safe angle.
QString scanCaption(const RunModel& model, int figure);
QString forcesCaption(const RunModel& model, int figure);
