#include "test_support.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "main_window.h"
#include "panels/series_panel.h"
#include "run_loader.h"

namespace apfm::plotter {

QStringList sampleForcesFiles() {
  QStringList files;
  for (const QString& folder : {QStringLiteral("runs"), QStringLiteral("paper_node")}) {
    const QDir dir(QStringLiteral(APFM_SAMPLES_DIR "/") + folder);
    for (const QString& name : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
      files.append(dir.absoluteFilePath(name));
    }
  }
  return files;
}

bool loadAndWait(MainWindow& window, const QString& path) {
  QSignalSpy loaded(window.loader(), &RunLoader::loaded);
  QSignalSpy failed(window.loader(), &RunLoader::failed);
  window.openFile(path);
  if (!QTest::qWaitFor([&] { return !loaded.isEmpty() || !failed.isEmpty(); }, 60000)) {
    qWarning("timed out loading %s", qPrintable(path));
    return false;
  }
  if (!failed.isEmpty()) {
    qWarning("failed: %s", qPrintable(failed.front().value(1).toString()));
    return false;
  }
  return true;
}

nlohmann::json readJson(const QString& path) {
  std::ifstream in(path.toStdString());
  return nlohmann::json::parse(in);
}

QList<QPointF> filePoints(const nlohmann::json& doc, int frame, const QString& key) {
  const bool lidar = key == QLatin1String("lidar");
  const nlohmann::json& array = lidar ? doc.at("lidar").at(frame).at("samples")
                                      : doc.at("forces").at(frame).at(key.toStdString());
  QList<QPointF> points;
  for (const nlohmann::json& sample : array) {
    double angle = std::remainder(sample.at("angle").get<double>(), 360.0);
    if (angle <= -180.0) angle += 360.0;
    points.append(QPointF(angle, sample.at(lidar ? "distance" : "magnitude").get<double>()));
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
  return points;
}

int inkPixels(const QImage& image, const QRect& area, const QColor& background) {
  int count = 0;
  for (int y = area.top(); y <= area.bottom(); ++y) {
    for (int x = area.left(); x <= area.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      const int diff = std::abs(c.red() - background.red()) +
                       std::abs(c.green() - background.green()) +
                       std::abs(c.blue() - background.blue());
      if (diff > 120) ++count;
    }
  }
  return count;
}

bool hasColour(const QImage& image, const QColor& colour) {
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
              std::abs(c.blue() - colour.blue()) <
          30) {
        return true;
      }
    }
  }
  return false;
}

SeriesPanel* raisedSeries(MainWindow& window) {
  if (auto* dock = window.findChild<QDockWidget*>(QStringLiteral("seriesDock"))) dock->raise();
  QApplication::processEvents();
  return window.seriesPanel();
}

}  // namespace apfm::plotter
