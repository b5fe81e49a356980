#include "export/report_text.h"

#include <QFileInfo>
#include <cmath>
#include <numbers>

#include "apfm/bag/run_reader.h"
#include "apfm/sim/navigation_status.h"
#include "figure_style.h"
#include "fixed_text.h"
#include "run_model.h"
#include "run_outcome.h"

namespace apfm::plotter {

namespace {

const QString kDegree = QString(QChar(0x00B0));

QString number(double value, int decimals = 2) {
  // A typographic minus: captions go into papers.
  return fixedText(value, decimals).replace(QLatin1Char('-'), QChar(0x2212));
}

QString degrees(double rad) { return number(rad * 180.0 / std::numbers::pi, 1) + kDegree; }

/// Whether the run was read from a ROS 2 bag (its reader says so; false for a live run).
bool isBag(const RunModel& model) {
  try {
    return apfm::bag::readerFor(model.source().toStdString()).is_bag;
  } catch (const std::exception&) {
    return false;
  }
}

QString frameAndTime(const RunModel& model) {
  const apfm::Frame* frame = model.currentFrame();
  // The window's numbering ("11 / 27", from 0 over the last frame), not a second one.
  QString text = QStringLiteral("Frame %1").arg(model.frameText(model.currentIndex()));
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
  // Either reached word (the goal point, or the wall ahead): formats.md's status table.
  return meta && apfm::sim::isReachedStatus(meta->status) &&
         model.currentIndex() == model.frameCount() - 1;
}

QString runLabel(const apfm::Parameters& p) {
  return p.method == "apfm" ? QString::fromStdString(p.kernel) : QString::fromStdString(p.method);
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
  if (!meta) {
    return text + (isBag(model)
                       ? QStringLiteral(" A ROS 2 bag: no end status.")
                       : QStringLiteral(" A file of the paper's ROS 2 node: no end status."));
  }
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

namespace {

/// In a comparison, which run the figure's heading vectors and robot belong to and how the other
/// runs' paths are drawn.
QString comparedPathsSentence(const RunModel& model) {
  if (model.comparisons().empty()) return {};
  QStringList others;
  for (const ComparedRun& run : model.comparisons()) others << run.name;
  return QStringLiteral(
             " The path, heading vectors and robot are those of the %1 run; the paths of the "
             "runs compared with it (%2) are drawn in their colours, each with its end.")
      .arg(model.runName(0), others.join(QStringLiteral(", ")));
}

}  // namespace

QString trajectoryCaption(const RunModel& model, int figure, const FigureStyle& style) {
  return QStringLiteral(
             "Figure %1. Traversed path (%2) over the %3 frames of the run, to scale, with the "
             "room's walls and obstacles, the start and the goal. Heading vectors (%4) mark the "
             "local heading adjustments where the calculated safe direction differs from the "
             "target direction; the robot is drawn at the last frame.")
             .arg(figure)
             .arg(dashWord(style.path.dash))
             .arg(model.frameCount())
             .arg(dashWord(style.heading.dash)
                      .replace(QStringLiteral(" line"), QStringLiteral(" arrows"))) +
         comparedPathsSentence(model);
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

QStringList automaticRunNames(const RunModel& model) {
  QStringList names{runLabel(model.parameters())};
  QStringList files{QFileInfo(model.source()).completeBaseName()};
  for (const ComparedRun& run : model.comparisons()) {
    names << runLabel(run.params);
    // The file's stem ("paper_room_gaussian.json" -> "paper_room_gaussian").
    const QString stem = run.name.section(QLatin1Char('.'), 0, -2);
    files << (stem.isEmpty() ? run.name : stem);
  }
  // Two runs of one kernel are told apart by their files.
  for (qsizetype i = 0; i < names.size(); ++i) {
    if (names.count(names[i]) > 1) {
      const QString shared = names[i];
      for (qsizetype j = 0; j < names.size(); ++j) {
        if (names[j] == shared) names[j] = files[j];
      }
    }
  }
  return names;
}

QStringList outcomeHeader() {
  return {QStringLiteral("run"),
          QStringLiteral("status"),
          QStringLiteral("steps"),
          QStringLiteral("path (m)"),
          QStringLiteral("min clearance (m)"),
          QStringLiteral("to goal (m)")};
}

QStringList outcomeRow(const QString& name, const apfm::Run& run, const apfm::Parameters& params) {
  const RunOutcome outcome = runOutcome(run, params);
  const QString none = QStringLiteral("–");
  const auto metres = [&](const std::optional<double>& value) {
    return value ? number(*value) : none;
  };
  return {name,
          outcome.status.empty() ? none : RunModel::statusText(outcome.status),
          QString::number(outcome.steps),
          metres(outcome.path_length_m),
          metres(outcome.min_clearance_m),
          metres(outcome.to_goal_m)};
}

QString outcomeCaption(int table) {
  return QStringLiteral(
             "Table %1. Outcomes of the runs compared: how each run ended, its steps (frames), "
             "the length of its traversed path, its minimum clearance (the smallest gap between "
             "the robot and any obstacle along the path) and its final distance to the goal.")
      .arg(table);
}

QString comparisonFrameCaption(const RunModel& model, int figure, const FigureStyle& style) {
  const double goal = model.parameters().goal_deg;
  QStringList runs{model.runName(0)};
  for (const ComparedRun& run : model.comparisons()) runs << run.name;
  bool other_scans = false;
  for (const ComparedRun& run : model.comparisons()) other_scans = other_scans || !run.by_index;
  // Each run's safe direction at this frame, or why it has none.
  QStringList safe;
  const auto add = [&](const QString& name, const FrameSeries& series, bool ended) {
    if (!series.safe_angle_deg) {
      safe << QStringLiteral("%1 has no frame here").arg(name);
    } else {
      safe << QStringLiteral("%1 %2%3%4")
                  .arg(name, number(*series.safe_angle_deg, 1), kDegree,
                       ended ? QStringLiteral(" (ignored: the goal is reached)") : QString());
    }
  };
  add(model.runName(0), model.currentSeries(), reachedAtLastFrame(model));
  for (const ComparedRun& run : model.comparisons()) {
    const bool last = run.matched == static_cast<int>(run.run.frames.size()) - 1;
    const bool reached = run.run.meta && apfm::sim::isReachedStatus(run.run.meta->status);
    add(run.name, run.series, last && reached);
  }
  return QStringLiteral(
             "Figure %1. %2, the runs compared overlaid, each in its colour: %3. (a) 1D LiDAR "
             "scan (%5) of the %4 run with the threshold distance %6 m (%7)%8; %9 (b) Repulsive "
             "(%10) and "
             "total (%11) fields of every run and the attractive field (%12). The safe "
             "direction, the minimum of each run's total field (target direction %13%14): %15.")
      .arg(figure)
      .arg(frameAndTime(model), runs.join(QStringLiteral(", ")), model.runName(0),
           dashWord(style.scan.dash), number(model.thresholdM()), dashWord(style.threshold.dash),
           other_scans ? QStringLiteral(", the scans of the runs that took other paths overlaid")
                       : QString(),
           obstacleSentence(model))
      .arg(dashWord(style.repulsive.dash), dashWord(style.total.dash),
           dashWord(style.attractive.dash), number(goal, 1), kDegree,
           safe.join(QStringLiteral("; ")));
}

}  // namespace apfm::plotter
