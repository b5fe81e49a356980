#include "export/report_text.h"

#include <QFileInfo>
#include <cmath>
#include <numbers>

#include "apfm/sim/navigation_status.h"
#include "run_model.h"

namespace {

const QString kDegree = QString(QChar(0x00B0));

QString number(double value, int decimals = 2) { return QString::number(value, 'f', decimals); }

QString degrees(double rad) { return number(rad * 180.0 / std::numbers::pi, 1) + kDegree; }

QString frameAndTime(const RunModel& model) {
  const apfm::Frame* frame = model.currentFrame();
  QString text = QStringLiteral("frame %1").arg(model.currentIndex());
  text += QStringLiteral(" (the paper's t%1").arg(model.currentIndex() + 1);
  if (frame && frame->time_s) text += QStringLiteral(", time %1 s").arg(number(*frame->time_s, 1));
  return text + QLatin1Char(')');
}

QString obstacleSentence(const RunModel& model) {
  const auto& obstacles = model.currentSeries().obstacles;
  const QString source = model.currentSeries().obstacles_from_file
                             ? QStringLiteral("")
                             : QStringLiteral(" (detected from the scan)");
  if (obstacles.empty()) {
    return QStringLiteral("No region lies under the threshold line: APFM detects no obstacle%1.")
        .arg(source);
  }
  QStringList parts;
  for (const apfm::Obstacle& obstacle : obstacles) {
    const double half = obstacle.width_rad / 2.0;
    parts << QStringLiteral("[%1, %2] at %3 m")
                 .arg(degrees(obstacle.center_rad - half), degrees(obstacle.center_rad + half),
                      number(obstacle.distance_m));
  }
  const bool one = obstacles.size() == 1;
  return QStringLiteral(
             "%1 continuous region%2 under the threshold line, at %3: APFM detects %4 "
             "obstacle%5%6.")
      .arg(one ? QStringLiteral("One") : QString::number(obstacles.size()),
           one ? QString() : QStringLiteral("s"), parts.join(QStringLiteral(" and ")),
           one ? QStringLiteral("one") : QString::number(obstacles.size()),
           one ? QString() : QStringLiteral("s"), source);
}

}  // namespace

QString reportTitle(const RunModel& model) {
  return QStringLiteral("APFM run report: %1").arg(QFileInfo(model.source()).fileName());
}

QStringList parameterLines(const RunModel& model) {
  const apfm::Parameters& p = model.parameters();
  QStringList lines;
  if (!model.hasRunParameters()) {
    lines << QStringLiteral("The file carries no parameters; the defaults (Table 2) are shown.");
  }
  lines << QStringLiteral("threshold %1 m, robot width %2 m, range max %3 m")
               .arg(number(p.threshold), number(p.robot_width), number(p.range_max))
        << QStringLiteral("gamma %1, goal %2%3, kernel %4, method %5")
               .arg(number(p.gamma), number(p.goal_deg, 1), kDegree,
                    QString::fromStdString(p.kernel), QString::fromStdString(p.method))
        << QStringLiteral("speed %1 m/s, step time %2 s, goal tolerance %3 m, max steps %4")
               .arg(number(p.speed), number(p.step_time), number(p.goal_tolerance))
               .arg(p.max_steps)
        << QStringLiteral("LiDAR: %1 beams from %2%3 every %4%3, noise %5 m, dropout %6, seed %7")
               .arg(p.lidar_beams)
               .arg(number(p.lidar_angle_min_deg, 1), kDegree, number(p.lidar_increment_deg, 2),
                    number(p.lidar_noise_sigma, 3), number(p.lidar_dropout, 3))
               .arg(p.seed);
  return lines;
}

QString endStatusLine(const RunModel& model) {
  QString text = QStringLiteral("%1 frames.").arg(model.frameCount());
  const auto& meta = model.run().meta;
  if (!meta) return text + QStringLiteral(" A file of the paper's ROS 2 node: no end status.");
  text += QStringLiteral(" End status: %1.")
              .arg(meta->status.empty() ? QStringLiteral("in progress") : model.statusText());
  if (meta->final_pose) {
    text += QStringLiteral(" Final pose x %1 m, y %2 m, heading %3.")
                .arg(number(meta->final_pose->x_m), number(meta->final_pose->y_m),
                     degrees(meta->final_pose->yaw_rad));
  }
  return text;
}

QString trajectoryCaption(const RunModel& model, int figure) {
  return QStringLiteral(
             "Fig. %1. Traversed path over the %2 frames of the run, with the room's "
             "walls and obstacles, the heading where the safe direction differs from "
             "the goal, and the robot at the last frame.")
      .arg(figure)
      .arg(model.frameCount());
}

QString scanCaption(const RunModel& model, int figure) {
  return QStringLiteral(
             "Fig. %1. 1D LiDAR scan at %2. Solid curve: the scan; dashed line: the "
             "threshold distance (%3 m). %4")
      .arg(figure)
      .arg(frameAndTime(model), number(model.thresholdM()), obstacleSentence(model));
}

QString forcesCaption(const RunModel& model, int figure) {
  const FrameSeries& series = model.currentSeries();
  QString safe = QStringLiteral("The frame has no safe angle.");
  if (series.safe_angle_deg) {
    const double goal = model.parameters().goal_deg;
    safe = QStringLiteral("The safe angle is %1%2 (goal direction %3%2)%4.")
               .arg(number(*series.safe_angle_deg, 1), kDegree, number(goal, 1),
                    std::abs(*series.safe_angle_deg - goal) < 0.5
                        ? QStringLiteral(": it aligns with the target direction")
                        : QString());
  }
  return QStringLiteral(
             "Fig. %1. Repulsive (circles), attractive (dashed line) and total "
             "(triangles) forces at %2. %3")
      .arg(figure)
      .arg(frameAndTime(model), safe);
}
