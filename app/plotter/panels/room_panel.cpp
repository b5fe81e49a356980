#include "panels/room_panel.h"

#include <QFontMetricsF>
#include <QGraphicsEllipseItem>
#include <QGraphicsItemGroup>
#include <QGraphicsLineItem>
#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QToolBar>
#include <QVBoxLayout>
#include <cmath>

#include "apfm/angles.h"
#include "apfm/sim/room.h"
#include "axis_span.h"
#include "frame_series.h"
#include "panels/chart_context_menu.h"
#include "panels/off_thread_path_item.h"
#include "panels/room_edit_tool.h"
#include "panels/room_marks.h"
#include "panels/room_read_out.h"
#include "panels/room_track.h"
#include "panels/room_view.h"
#include "room_editor.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {

/// A path item of the per-frame drawing, rasterized off the GUI thread (OffThreadPathItem).
OffThreadPathItem* addOffThreadPath(QGraphicsScene* scene) {
  auto* item = new OffThreadPathItem;
  scene->addItem(item);
  return item;
}

using room_marks::addDot;
using room_marks::cosmeticPen;
using room_marks::poseOf;
using room_marks::touchPoint;
using room_marks::trajectoryOf;

}  // namespace

RoomPanel::RoomPanel(RunModel* model, QWidget* parent)
    : Panel(model, tr("Room and trajectory"), parent),
      scene_(new QGraphicsScene(this)),
      view_(new RoomView(scene_, this)) {
  contentLayout()->addWidget(view_);
  new ChartContextMenu(view_);  // before the room editor's tool, whose menu comes first
  new RoomReadOut(view_);
  // Items never move between frames except the robot, so the BSP index only costs time.
  scene_->setItemIndexMethod(QGraphicsScene::NoIndex);

  floor_ = scene_->addRect(QRectF());
  markers_ = scene_->addPath(QPainterPath());
  full_path_ = addOffThreadPath(scene_);
  rays_ = addOffThreadPath(scene_);
  rays_->setAntialiasing(false);
  path_ = addOffThreadPath(scene_);
  headings_ = addOffThreadPath(scene_);
  hits_ = addOffThreadPath(scene_);
  returns_ = addOffThreadPath(scene_);
  map_ = addOffThreadPath(scene_);
  map_->setAntialiasing(false);
  map_->setVisible(false);
  full_path_->setThinnedOnScreen(true);
  path_->setThinnedOnScreen(true);
  robot_ = new QGraphicsItemGroup;
  robot_body_ = new QGraphicsEllipseItem;
  robot_nose_ = new QGraphicsLineItem;
  robot_->addToGroup(robot_body_);
  robot_->addToGroup(robot_nose_);
  scene_->addItem(robot_);
  end_mark_ = scene_->addPath(QPainterPath());
  end_mark_->setZValue(6.5);
  end_text_ = scene_->addSimpleText(QString());
  end_text_->setFlag(QGraphicsItem::ItemIgnoresTransformations);
  end_text_->setZValue(7);
  hint_ = scene_->addSimpleText(QString());
  hint_->setFlag(QGraphicsItem::ItemIgnoresTransformations);
  start_label_ = scene_->addSimpleText(tr("start"));
  goal_label_ = scene_->addSimpleText(tr("goal"));
  for (QGraphicsSimpleTextItem* label : {start_label_, goal_label_}) {
    label->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    label->setZValue(7);
  }
  floor_->setZValue(-10);
  full_path_->setZValue(1);
  rays_->setZValue(2);
  path_->setZValue(3);
  headings_->setZValue(4);
  map_->setZValue(0.5);
  returns_->setZValue(4.5);
  hits_->setZValue(5);
  robot_->setZValue(6);
  hint_->setZValue(7);

  QAction* fit = toolBar()->addAction(tr("Fit"));
  fit->setToolTip(tr("Show the whole room (or double click the view)"));
  connect(fit, &QAction::triggered, view_, &RoomView::fit);
  QAction* zoom_in = toolBar()->addAction(tr("Zoom in"));
  connect(zoom_in, &QAction::triggered, view_, [this] { view_->zoomBy(1.25); });
  QAction* zoom_out = toolBar()->addAction(tr("Zoom out"));
  connect(zoom_out, &QAction::triggered, view_, [this] { view_->zoomBy(0.8); });
  map_action_ = toolBar()->addAction(tr("Returns map"));
  map_action_->setCheckable(true);
  map_action_->setToolTip(tr("Show the returns of every frame so far, faint: what the robot saw"));
  connect(map_action_, &QAction::toggled, this, &RoomPanel::setReturnsMapShown);
  restyle();
  showRun();
}

void RoomPanel::setEditor(RoomEditor* editor) {
  editor_ = editor;
  edit_tool_ = new RoomEditTool(view_, toolBar(), editor);
  const auto redraw = [this] {
    drawRoom();
    edit_tool_->refresh(theme());
  };
  connect(editor_, &RoomEditor::roomChanged, this, redraw);
  connect(edit_tool_, &RoomEditTool::editingChanged, this, redraw);
}

QList<QPainterPath> RoomPanel::drawnShapes() const {
  QList<QPainterPath> paths;
  for (const QGraphicsPathItem* item : shapes_) paths.append(item->path());
  return paths;
}

void RoomPanel::readRecordedRoom() {
  room_problem_.clear();
  const auto& meta = model()->run().meta;
  recorded_room_ = meta ? recordedRoom(meta->room, &room_problem_) : std::nullopt;
}

const apfm::sim::Room* RoomPanel::shownRoom() const {
  if (editor_ && editor_->hasRoom()) return &editor_->room();
  return recorded_room_ ? &*recorded_room_ : nullptr;
}

void RoomPanel::drawRoom() {
  const apfm::sim::Room* shown = shownRoom();
  const bool editing = edit_tool_ && edit_tool_->editing();
  const apfm::Frame* frame = model()->currentFrame();
  const double time_s = frame && !editing ? frame->time_s.value_or(0.0) : 0.0;
  if (!shown) {
    room_ = RoomDrawing{};
  } else {
    room_ = roomDrawingOf(shown->hasMovingObstacles() && time_s > 0.0 ? shown->at(time_s) : *shown);
  }
  while (shapes_.size() > room_.shapes.size()) delete shapes_.takeLast();
  while (shapes_.size() < room_.shapes.size()) {
    QGraphicsPathItem* item = scene_->addPath(QPainterPath());
    item->setZValue(0);
    item->setBrush(theme().shape_fill);
    item->setPen(cosmeticPen(theme().wall, 1.2));
    shapes_.append(item);
  }
  for (qsizetype i = 0; i < room_.shapes.size(); ++i) shapes_[i]->setPath(room_.shapes[i]);
  floor_->setRect(room_.walls.value_or(QRectF()));
  floor_->setVisible(room_.walls.has_value());

  QPainterPath markers;
  const double mark = 0.08;
  start_label_->setVisible(room_.start.has_value() && !editing);
  goal_label_->setVisible(room_.goal.has_value());
  if (room_.start && !editing) {
    const QPointF s = *room_.start;
    markers.addRect(QRectF(s - QPointF(mark, mark), s + QPointF(mark, mark)));
    start_label_->setPos(s);
  }
  if (room_.goal) goal_label_->setPos(*room_.goal);
  if (room_.goal) {
    const QPointF g = *room_.goal;
    markers.moveTo(g + QPointF(-mark, -mark));
    markers.lineTo(g + QPointF(mark, mark));
    markers.moveTo(g + QPointF(-mark, mark));
    markers.lineTo(g + QPointF(mark, -mark));
    markers.addEllipse(g, 2 * mark, 2 * mark);
  }
  if (editing && shown) {
    // Where a run starts, which the user may drag: the robot's outline and heading there.
    const apfm::Pose2D& start = shown->start();
    const QPointF s(start.x_m, start.y_m);
    const double radius = model()->parameters().robot_width / 2.0;
    markers.addEllipse(s, radius, radius);
    markers.moveTo(s);
    markers.lineTo(s + QPointF(std::cos(start.yaw_rad), std::sin(start.yaw_rad)) * 2.0 * radius);
  }
  markers_->setPath(markers);
}

QRectF RoomPanel::rebuildFullPath() {
  track_.update(model()->run(), model()->parameters().goal_deg);
  const QRectF bounds = track_.bounds();
  full_path_->setPieces(track_.wholePath(), bounds);
  return bounds;
}

void RoomPanel::showAppended() {
  rebuildFullPath();
  drawEnd();
  // The first frames of a session that began empty (a robot connected to): not "open a file".
  updateHint();
}

QString RoomPanel::endText() const { return end_text_->text(); }

QRectF RoomPanel::robotRect() const {
  if (!robot_->isVisible()) return {};
  return robot_->mapRectToScene(robot_body_->rect());
}

QRectF RoomPanel::pathRect() const { return RoomTrack::piecesBounds(path_->pieces()); }

QRectF RoomPanel::returnsRect() const {
  QRectF bounds;
  for (const OffThreadPathItem* item : {returns_, hits_}) {
    if (item->path().elementCount() > 0) bounds = bounds.united(item->path().boundingRect());
  }
  return bounds;
}

QPainterPath RoomPanel::scanFan() const { return rays_->path(); }

QString RoomPanel::hintText() const { return hint_->text(); }

bool RoomPanel::returnsMapShown() const { return map_action_->isChecked(); }

void RoomPanel::setReturnsMapShown(bool on) {
  if (map_action_->isChecked() != on) map_action_->setChecked(on);
  map_->setVisible(on);
  drawReturnsMap();
}

void RoomPanel::drawReturnsMap() {
  map_cells_ = 0;
  const int index = model()->currentIndex();
  if (!map_->isVisible() || index < 0) {
    map_->setPath({});
    return;
  }
  map_->setPath(room_marks::returnsMap(model()->run(), index, model()->parameters(),
                                       model()->hasRunParameters(), &map_cells_));
}

QRectF RoomPanel::homeBounds() {
  QRectF bounds = room_.bounds().united(rebuildFullPath());
  if (!room_.isEmpty() || !model()->extents().has_poses) return bounds;
  // No room: what the robot saw is the room, so the view holds the returns too.
  return room_marks::withReturns(bounds, model()->run(), model()->frameCount(),
                                 model()->parameters(), model()->hasRunParameters());
}

QString RoomPanel::runHint() const {
  if (model()->isEmpty() && !room_.isEmpty()) {
    // A room without frames: a live session that has not stepped yet.
    return tr("Live room: press Step or Run; Edit room changes it");
  }
  if (model()->isEmpty()) return tr("Open a recording (File → Open) to see the room and the path");
  if (!model()->extents().has_poses) {
    return tr("No poses in this file: the scan is drawn around the robot");
  }
  if (!room_problem_.isEmpty()) return tr("The room does not read: %1").arg(room_problem_);
  return room_.isEmpty() ? tr("No room in this recording") : QString();
}

void RoomPanel::updateHint() {
  const apfm::Frame* frame = model()->currentFrame();
  if (frame && !frame->pose_world && model()->extents().has_poses) {
    // Short: it must fit a column-wide figure.
    hint_->setText(tr("No pose yet (no odometry): no robot"));
  } else {
    hint_->setText(runHint());
  }
}

QGraphicsPathItem* RoomPanel::comparedPath(int position) const {
  return position >= 0 && position < others_.size() ? others_[position].path : nullptr;
}

QGraphicsSimpleTextItem* RoomPanel::comparedEndLabel(int position) const {
  return position >= 0 && position < others_.size() ? others_[position].end : nullptr;
}

void RoomPanel::drawEnd() {
  contact_.reset();
  const auto& meta = model()->run().meta;
  const auto& frames = model()->run().frames;
  std::optional<apfm::Pose2D> end;
  if (meta && meta->final_pose) {
    end = meta->final_pose;
  } else if (!frames.empty()) {
    end = frames.back().pose_world;
  }
  const QString status = model()->statusText();
  // In a comparison every run's end is labelled, as the compared runs' are: a main run with no
  // status (a bag) by its name, or only the others would be. (With a status the label stays
  // short: the details and the status bar name the runs, and a paper figure is narrow.)
  const bool comparing = !model()->comparisons().empty();
  const QString text = status.isEmpty() && comparing ? model()->runName(0) : status;
  if (!end || text.isEmpty()) {
    end_mark_->setPath({});
    end_text_->setText(QString());
    return;
  }
  const QPointF at(end->x_m, end->y_m);
  QPainterPath mark;
  const double radius = model()->parameters().robot_width / 2.0;
  mark.addEllipse(at, radius, radius);
  if (meta && meta->status == "collision") {
    const apfm::sim::Room* room = shownRoom();
    contact_ = room ? touchPoint(*room, *end, radius) : std::optional<QPointF>(at);
    const double s = 0.06;
    const QPointF c = *contact_;
    mark.moveTo(c + QPointF(-s, -s));
    mark.lineTo(c + QPointF(s, s));
    mark.moveTo(c + QPointF(-s, s));
    mark.lineTo(c + QPointF(s, -s));
    mark.addEllipse(c, s * 0.6, s * 0.6);
  }
  end_mark_->setPath(mark);
  end_text_->setText(text);
  end_text_->setPos(at + QPointF(radius, radius));
  stackEndLabels();
}

QFont RoomPanel::labelFont() const {
  QFont font(figureStyle().font_family);
  font.setPointSizeF(figureStyle().legend_pt);
  return font;
}

void RoomPanel::stackEndLabels() {
  QList<QGraphicsSimpleTextItem*> labels{end_text_};
  for (const Other& other : std::as_const(others_)) labels.append(other.end);
  const double row = QFontMetricsF(labelFont()).height() * 1.15;
  // Ends nearer than this (metres) share a place: labels a robot's width apart still collide at
  // the zoom that shows a whole room.
  const double near = 0.75;
  for (qsizetype i = 0; i < labels.size(); ++i) {
    int rows = 0;
    for (qsizetype j = 0; j < i; ++j) {
      // A hidden label (the main run's before its last frame) takes no row.
      if (labels[j]->text().isEmpty() || !labels[j]->isVisible()) continue;
      if (QLineF(labels[j]->pos(), labels[i]->pos()).length() < near) ++rows;
    }
    labels[i]->setTransform(QTransform::fromTranslate(0.0, rows * row));
  }
}

void RoomPanel::showComparison() {
  const auto& compared = model()->comparisons();
  const auto count = static_cast<qsizetype>(compared.size());
  while (others_.size() > count) {
    const Other other = others_.takeLast();
    delete other.path;
    delete other.robot;
    delete other.end;
  }
  while (others_.size() < count) {
    Other other{scene_->addPath(QPainterPath()), scene_->addEllipse(QRectF()),
                scene_->addSimpleText(QString())};
    other.path->setZValue(3);
    other.robot->setZValue(6);
    other.end->setZValue(7);
    other.end->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    others_.append(other);
  }
  const double radius = model()->parameters().robot_width / 2.0;
  for (qsizetype i = 0; i < count; ++i) {
    const ComparedRun& run = compared[static_cast<std::size_t>(i)];
    const QPainterPath path = trajectoryOf(run.run);
    const std::optional<QPointF> last =
        path.elementCount() == 0 ? std::nullopt : std::optional<QPointF>(path.currentPosition());
    others_[i].path->setPath(path);
    others_[i].path->setPen(cosmeticPen(run.colour, 2.0));
    others_[i].robot->setRect(QRectF(-radius, -radius, 2 * radius, 2 * radius));
    others_[i].robot->setPen(cosmeticPen(run.colour, 2.0));
    const QString ended = run.run.meta ? RunModel::statusText(run.run.meta->status) : QString();
    others_[i].end->setText(ended.isEmpty() ? run.name
                                            : QStringLiteral("%1: %2").arg(run.name, ended));
    others_[i].end->setBrush(run.colour);
    others_[i].end->setVisible(last.has_value());
    others_[i].end->setFont(labelFont());
    if (last) others_[i].end->setPos(*last);
  }
  drawEnd();  // the main run's label names it only in a comparison
  stackEndLabels();
}

void RoomPanel::showRun() {
  readRecordedRoom();
  drawRoom();
  QRectF bounds = homeBounds();
  const double reach = model()->extents().has_poses ? 0.5 : model()->rangeMaxM();
  if (bounds.width() < 1e-6 || bounds.height() < 1e-6) {
    bounds = QRectF(-reach, -reach, 2 * reach, 2 * reach);
  }
  const double pad = 0.04 * std::max(bounds.width(), bounds.height());
  QRectF home = bounds.adjusted(-pad, -pad, pad, pad);
  // The style's fixed ranges replace the fitted ones, end by end.
  const FigureStyle& style = figureStyle();
  const double left = style.room_x.min.value_or(home.left());
  const double right = style.room_x.max.value_or(home.right());
  const double bottom = style.room_y.min.value_or(home.top());
  const double top = style.room_y.max.value_or(home.bottom());
  if (usableSpan(left, right) && usableSpan(bottom, top))
    home = QRectF(QPointF(left, bottom), QPointF(right, top));
  view_->setHomeRect(home);

  const double radius = model()->parameters().robot_width / 2.0;
  robot_body_->setRect(QRectF(-radius, -radius, 2 * radius, 2 * radius));
  robot_nose_->setLine(0.0, 0.0, radius * 2.2, 0.0);
  hint_->setText(runHint());
  hint_->setPos(home.left(), home.bottom());
  drawEnd();
}

void RoomPanel::showFrame() {
  if (const apfm::sim::Room* shown = shownRoom(); shown && shown->hasMovingObstacles()) drawRoom();
  const apfm::Frame* frame = model()->currentFrame();
  // A bag's first scans may come before its first odometry: no pose, so no robot, rather than
  // one at the origin metres from where it is.
  const bool placed = frame && (frame->pose_world || !model()->extents().has_poses);
  robot_->setVisible(placed);
  updateHint();
  drawReturnsMap();
  if (!frame) {
    path_->setPieces({}, {});
    headings_->setPieces({}, {});
    rays_->setPath({});
    hits_->setPath({});
    returns_->setPath({});
    path_points_ = 0;
    return;
  }
  const int index = model()->currentIndex();
  // Chunks of the path and arrows: only those whose frames changed are built again (a live
  // run's newest), the others are shared with the items as they were.
  const apfm::Run& main_run = model()->run();
  track_.update(main_run, model()->parameters().goal_deg);
  const RoomTrack::Drawn drawn = track_.drawnTo(main_run, index);
  path_points_ = drawn.points;
  path_->setPieces(drawn.path, RoomTrack::piecesBounds(drawn.path));
  headings_->setPieces(drawn.headings, RoomTrack::piecesBounds(drawn.headings));

  // The end is marked on the frame where the run ended.
  const bool at_end = index == model()->frameCount() - 1;
  end_mark_->setVisible(at_end);
  if (end_text_->isVisible() != at_end) {
    end_text_->setVisible(at_end);
    stackEndLabels();  // the compared runs' labels below it move up or down a row
  }
  const auto& compared = model()->comparisons();
  for (qsizetype i = 0; i < others_.size() && i < static_cast<qsizetype>(compared.size()); ++i) {
    const ComparedRun& run = compared[static_cast<std::size_t>(i)];
    const apfm::Frame* at =
        run.matched < 0 ? nullptr : &run.run.frames[static_cast<std::size_t>(run.matched)];
    others_[i].robot->setVisible(at && at->pose_world);
    if (at && at->pose_world) others_[i].robot->setPos(at->pose_world->x_m, at->pose_world->y_m);
  }

  const apfm::Pose2D pose = poseOf(*frame);
  const QPointF origin(pose.x_m, pose.y_m);
  robot_->setPos(origin);
  robot_->setRotation(apfm::radToDeg(pose.yaw_rad));

  QPainterPath rays;
  QPainterPath hits;
  QPainterPath returns;
  if (frame->scan && placed) {
    const apfm::Scan& scan = *frame->scan;
    const double range_max = model()->rangeMaxM();
    const double threshold = model()->thresholdM();
    const double dot = 0.025;
    // The rays as one fan (the area the LiDAR sees) rather than 360 stroked lines: one fill
    // instead of 360 antialiased strokes keeps the frame switch cheap and reads the same.
    QPolygonF fan;
    fan.reserve(static_cast<qsizetype>(scan.size()) + 1);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const double r = scan.ranges_m[i];
      const bool returned = std::isfinite(r) && r > 0.0;
      const bool hit = returned && r <= range_max;
      const double a = pose.yaw_rad + scan.angleRad(i);
      const QPointF end = origin + QPointF(std::cos(a), std::sin(a)) * std::min(r, range_max);
      // A beam with no return is a gap in the fan (its corner at the robot), as in the scan
      // chart: filled out to the range it would read as a wall seen there.
      fan.append(returned ? end : origin);
      if (hit && r < threshold) {
        addDot(hits, end, dot);
      } else if (hit) {
        addDot(returns, end, 0.6 * dot);
      }
    }
    if (!scan.coversFullCircle()) fan.append(origin);
    rays.addPolygon(fan);
    rays.closeSubpath();
  }
  rays_->setPath(rays);
  hits_->setPath(hits);
  returns_->setPath(returns);
  if (placed && frame->pose_world) view_->keepInView(origin);
}

void RoomPanel::restyle() {
  const Theme& t = theme();
  view_->setBackgroundBrush(t.plot_background);
  // The grid is drawn behind the scene: a filled floor would hide it inside the room.
  floor_->setBrush(figureStyle().grid ? QBrush(Qt::NoBrush) : QBrush(t.room_floor));
  floor_->setPen(cosmeticPen(t.wall, 3.0));
  for (QGraphicsPathItem* item : shapes_) {
    item->setBrush(t.shape_fill);
    item->setPen(cosmeticPen(t.wall, 1.2));
  }
  markers_->setPen(cosmeticPen(t.attractive, 2.0));
  full_path_->setPen(cosmeticPen(t.path.lighter(t.isDark() ? 60 : 160), 1.0, Qt::DashLine));
  const FigureStyle& style = figureStyle();
  const double dpi = logicalDpiX();
  // A solid line of the style is a one-dash pattern for Qt Charts' sake (one SVG path per
  // series); a graphics item strokes a solid pen as one path anyway, while a dashed one costs the
  // raster engine's dash stroker over the whole path (a bag's track is 36,000 points).
  const auto itemPen = [&](const FigureStyle::Line& line, const QColor& colour) {
    QPen pen = style.pen(line, colour, dpi);
    pen.setCosmetic(true);
    if (line.dash == Qt::SolidLine) pen.setStyle(Qt::SolidLine);
    return pen;
  };
  path_->setPen(itemPen(style.path, t.path));
  headings_->setPen(itemPen(style.heading, t.heading));
  QFont label_font(style.font_family);
  label_font.setPointSizeF(style.legend_pt);
  for (QGraphicsSimpleTextItem* label : {start_label_, goal_label_}) {
    label->setFont(label_font);
    label->setBrush(t.text);
    // Beside the marker, up and to the right, at the same size at any zoom.
    label->setTransform(
        QTransform::fromTranslate(px(style.marker_pt) + 2.0, -px(style.legend_pt) * 1.6 - 2.0));
  }
  RoomView::Axes axes;
  axes.grid = style.grid;
  axes.font = QFont(style.font_family);
  axes.font.setPointSizeF(style.tick_pt);
  axes.text = t.text;
  axes.frame = t.axis;
  axes.grid_color = t.grid;
  axes.background = t.plot_background;
  axes.grid_width_px = px(style.grid_width_pt);
  view_->setAxes(axes);
  // The fan is filled only: the outline of a noisy scan's fan is hundreds of long spikes, whose
  // stroke cost more than the rest of the room together.
  rays_->setPen(Qt::NoPen);
  rays_->setBrush(t.rays);
  hits_->setPen(Qt::NoPen);
  hits_->setBrush(t.obstacle_points);
  returns_->setPen(Qt::NoPen);
  returns_->setBrush(t.scan);
  map_->setPen(Qt::NoPen);
  QColor faint = t.scan;
  faint.setAlphaF(0.3);
  map_->setBrush(faint);
  robot_body_->setBrush(t.plot_background);
  robot_body_->setPen(cosmeticPen(t.robot, 2.0));
  robot_nose_->setPen(cosmeticPen(t.robot, 2.0));
  hint_->setBrush(t.text);
  hint_->setFont(labelFont());
  end_text_->setFont(labelFont());
  for (const Other& other : std::as_const(others_)) other.end->setFont(labelFont());
  end_mark_->setPen(cosmeticPen(t.obstacle_points, 2.0));
  end_text_->setBrush(t.obstacle_points);
  if (edit_tool_) edit_tool_->refresh(t);
}

}  // namespace apfm::plotter
