#include "export/report_text.h"

#include <QFileInfo>
#include <cmath>
#include <numbers>

#include "apfm/sim/navigation_status.h"
#include "figure_style.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {

const QString kDegree = QString(QChar(0x00B0));

QString number(double value, int decimals = 2) {
  // A typographic minus: captions go into papers.
  return QString::number(value, 'f', decimals).replace(QLatin1Char('-'), QChar(0x2212));
}

QString degrees(double rad) { return number(rad * 180.0 / std::numbers::pi, 1) + kDegree; }

QString frameAndTime(const RunModel& model) {
  const apfm::Frame* frame = model.currentFrame();
  QString text = QStringLiteral("Frame %1 of %2").arg(model.currentIndex()).arg(model.frameCount());
  if (frame && frame->time_s) text += QStringLiteral(" (t = %1 s)").arg(number(*frame->time_s, 1));
  return text;
}

QString obstacleSentence(const RunModel& model) {
  const auto& obstacles = model.currentSeries().obstacles;
  const QString source = model.currentSeries().obstacles_from_file
                             ? QStringLiteral("")
                             : QStringLiteral(" (detected from the scan)");
  if (obstacles.empty()) {
    return QStringLiteral("no region lies under the threshold line: APFM detects no obstacle%1.")
        .arg(source);
  }
  QStringList parts;
  // A cluttered scan lists its first few regions; the count says the rest.
  const std::size_t listed = std::min<std::size_t>(obstacles.size(), 4);
  for (std::size_t i = 0; i < listed; ++i) {
    const apfm::Obstacle& obstacle = obstacles[i];
    const double half = obstacle.width_rad / 2.0;
    parts << QStringLiteral("[%1, %2] at %3 m")
                 .arg(degrees(obstacle.center_rad - half), degrees(obstacle.center_rad + half),
                      number(obstacle.distance_m));
  }
  if (listed < obstacles.size()) parts << QStringLiteral("%1 more").arg(obstacles.size() - listed);
  const bool one = obstacles.size() == 1;
  return QStringLiteral(
             "%1 continuous region%2 lie%3 under the threshold line, at %4: APFM detects %5 "
             "obstacle%6%7.")
      .arg(one ? QStringLiteral("one") : QString::number(obstacles.size()),
           one ? QString() : QStringLiteral("s"), one ? QStringLiteral("s") : QString(),
           parts.join(QStringLiteral(", ")),
           one ? QStringLiteral("one") : QString::number(obstacles.size()),
           one ? QString() : QStringLiteral("s"), source);
}

QString dashWord(Qt::PenStyle dash) {
  switch (dash) {
    case Qt::DashLine:
      return QStringLiteral("dashed line");
    case Qt::DotLine:
      return QStringLiteral("dotted line");
    case Qt::DashDotLine:
      return QStringLiteral("dash-dotted line");
    default:
      return QStringLiteral("solid line");
  }
}

bool reachedAtLastFrame(const RunModel& model) {
  const auto& meta = model.run().meta;
  return meta && meta->status == "reached" && model.currentIndex() == model.frameCount() - 1;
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

QString fieldLook(const FigureStyle& style, int which) {
  const FigureStyle::Line* lines[] = {&style.repulsive, &style.attractive, &style.total};
  const char* marks[] = {"circles", "diamonds", "triangles"};
  QString look = dashWord(lines[which]->dash);
  if (style.marker_every == 1) {
    look += QStringLiteral(" with %1").arg(QLatin1String(marks[which]));
  } else if (style.marker_every > 1) {
    look += QStringLiteral(" with %1 every %2 beams")
                .arg(QLatin1String(marks[which]))
                .arg(style.marker_every);
  }
  return look;
}

QString trajectoryCaption(const RunModel& model, int figure, const FigureStyle& style) {
  return QStringLiteral(
             "Figure %1. Traversed path (%2) over the %3 frames of the run, to scale, with the "
             "room's walls and obstacles, the start and the goal. Heading vectors (%4) mark the "
             "local heading adjustments where the calculated safe direction differs from the "
             "target direction; the robot is drawn at the last frame.")
      .arg(figure)
      .arg(dashWord(style.path.dash))
      .arg(model.frameCount())
      .arg(
          dashWord(style.heading.dash).replace(QStringLiteral(" line"), QStringLiteral(" arrows")));
}

QString safeDirectionSentence(const RunModel& model) {
  const FrameSeries& series = model.currentSeries();
  if (!series.safe_angle_deg) return QStringLiteral("The frame has no safe direction.");
  const double goal = model.parameters().goal_deg;
  const QString safe = number(*series.safe_angle_deg, 1) + kDegree;
  if (reachedAtLastFrame(model)) {
    // The paper (Section V): once the target is reached the computed direction is disregarded.
    return QStringLiteral("The goal is reached; the safe direction %1 is ignored.").arg(safe);
  }
  if (std::abs(*series.safe_angle_deg - goal) < 0.5) {
    return QStringLiteral(
               "The safe direction, the minimum of the total field, is %1: it aligns with the "
               "target direction.")
        .arg(safe);
  }
  return QStringLiteral(
             "The safe direction, the minimum of the total field, is %1 (target direction "
             "%2%3): the robot adjusts its heading to avoid the obstacles.")
      .arg(safe, number(goal, 1), kDegree);
}

QString frameCaption(const RunModel& model, int figure, const FigureStyle& style) {
  return QStringLiteral(
             "Figure %1. %2. (a) 1D LiDAR scan (%3) with the threshold distance %4 m (%5); %6 "
             "(b) Repulsive (%7), attractive (%8) and total (%9) fields. %10")
      .arg(figure)
      .arg(frameAndTime(model), dashWord(style.scan.dash), number(model.thresholdM()),
           dashWord(style.threshold.dash), obstacleSentence(model), fieldLook(style, 0),
           fieldLook(style, 1), fieldLook(style, 2))
      .arg(safeDirectionSentence(model));
}

QString runLabel(const RunModel& model, bool with_file) {
  const apfm::Parameters& p = model.parameters();
  QString label =
      p.method == "apfm" ? QString::fromStdString(p.kernel) : QString::fromStdString(p.method);
  if (with_file) label += QStringLiteral(" (%1)").arg(QFileInfo(model.source()).fileName());
  return label;
}

QStringList outcomeHeader() {
  return {QStringLiteral("run"),        QStringLiteral("kernel"), QStringLiteral("method"),
          QStringLiteral("frames"),     QStringLiteral("status"), QStringLiteral("path (m)"),
          QStringLiteral("to goal (m)")};
}

QStringList outcomeRow(const RunModel& model) {
  const apfm::Parameters& p = model.parameters();
  double length = 0.0;
  const apfm::Pose2D* previous = nullptr;
  for (const apfm::Frame& frame : model.run().frames) {
    if (!frame.pose_world) continue;
    if (previous) {
      length +=
          std::hypot(frame.pose_world->x_m - previous->x_m, frame.pose_world->y_m - previous->y_m);
    }
    previous = &*frame.pose_world;
  }
  const auto& meta = model.run().meta;
  QString to_goal = QStringLiteral("–");
  if (meta && meta->final_pose && meta->room.is_object() && meta->room.contains("goal")) {
    const auto& goal = meta->room["goal"];
    if (goal.is_object() && goal.contains("x") && goal.contains("y") && goal["x"].is_number() &&
        goal["y"].is_number()) {
      to_goal = number(std::hypot(goal["x"].get<double>() - meta->final_pose->x_m,
                                  goal["y"].get<double>() - meta->final_pose->y_m));
    }
  }
  return {
      QFileInfo(model.source()).fileName(),
      QString::fromStdString(p.kernel),
      QString::fromStdString(p.method),
      QString::number(model.frameCount()),
      meta && !meta->status.empty() ? QString::fromStdString(meta->status) : QStringLiteral("–"),
      previous ? number(length) : QStringLiteral("–"),
      to_goal};
}

QString outcomeCaption(int table) {
  return QStringLiteral(
             "Table %1. Outcomes of the runs compared: how each ended, its frames, the length "
             "of its path and its final distance to the goal.")
      .arg(table);
}

QString comparisonCaption(int figure, int frame, const QStringList& labels) {
  return QStringLiteral(
             "Figure %1. Total fields of the runs compared at frame %2 (a shorter run at its "
             "last frame): %3. Each run's safe direction is the minimum of its own curve.")
      .arg(figure)
      .arg(frame)
      .arg(labels.join(QStringLiteral(", ")));
}

}  // namespace apfm::plotter
