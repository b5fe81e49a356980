#pragma once

#include <QColor>
#include <QImage>
#include <QList>
#include <QPointF>
#include <QRect>
#include <QString>
#include <QStringList>
#include <nlohmann/json.hpp>

namespace apfm::plotter {

class MainWindow;
class SeriesPanel;

/// Every forces file among the samples: recordings in samples/runs and files of the paper's node
/// in samples/paper_node.
QStringList sampleForcesFiles();

/// Loads `path` into the window's model through its loader; false (with a QtTest warning) when
/// the read fails or takes longer than a minute.
bool loadAndWait(MainWindow& window, const QString& path);

/// The window's Series panel with its tab brought to the front, as a user clicks it: a tab behind
/// another holds its lines back until then.
SeriesPanel* raisedSeries(MainWindow& window);

/// The file parsed with nlohmann-json directly: the tests compare against the file itself, not
/// against what the project's reader made of it.
nlohmann::json readJson(const QString& path);

/// The (angle wrapped into (-180, 180], value) pairs of `key` in frame `frame` of a forces file,
/// sorted by angle. For `lidar` the value is the distance.
QList<QPointF> filePoints(const nlohmann::json& doc, int frame, const QString& key);

/// Pixels of `image` inside `area` that differ clearly from `background`.
int inkPixels(const QImage& image, const QRect& area, const QColor& background);

/// True when some pixel of `image` is close to `colour` (anti-aliasing blends the edges).
bool hasColour(const QImage& image, const QColor& colour);

}  // namespace apfm::plotter
