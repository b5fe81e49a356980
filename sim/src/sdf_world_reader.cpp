// The SDFormat world reader, built as a module of its own (libapfm_sdf_world.so) that
// world_importer.cpp loads on the first Gazebo world. libsdformat's, ignition's and Assimp's
// static initialisers cost about 35 ms at every process start; kept out of the programs, they
// run only for the runs that read a world.

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ignition/math/Matrix3.hh>
#include <ignition/math/Pose3.hh>
#include <map>
#include <mutex>
#include <optional>
#include <sdf/Box.hh>
#include <sdf/Collision.hh>
#include <sdf/Console.hh>
#include <sdf/Cylinder.hh>
#include <sdf/Element.hh>
#include <sdf/Geometry.hh>
#include <sdf/Link.hh>
#include <sdf/Mesh.hh>
#include <sdf/Model.hh>
#include <sdf/ParserConfig.hh>
#include <sdf/Root.hh>
#include <sdf/Sphere.hh>
#include <sdf/World.hh>
#include <stdexcept>
#include <type_traits>

#include "include_scanner.h"
#include "mesh_slicer.h"
#include "model_uri_resolver.h"
#include "plane_cut.h"
#include "sdf_world.h"

namespace apfm::sim {
namespace {

using ignition::math::Pose3d;
using ignition::math::Vector3d;

using plane_cut::compose;

/// What the world's `<state>` says about one model: world poses of the model and its links.
struct ModelState {
  std::optional<Pose3d> pose;
  Vector3d scale{1.0, 1.0, 1.0};
  std::map<std::string, Pose3d> link_poses;
};

std::map<std::string, ModelState> readState(const sdf::World& world) {
  std::map<std::string, ModelState> states;
  const sdf::ElementPtr elem = world.Element();
  if (!elem || !elem->HasElement("state")) return states;
  const sdf::ElementPtr state = elem->GetElement("state");
  if (!state->HasElement("model")) return states;
  for (sdf::ElementPtr m = state->GetElement("model"); m; m = m->GetNextElement("model")) {
    ModelState ms;
    if (m->HasElement("pose")) ms.pose = m->Get<Pose3d>("pose");
    if (m->HasElement("scale")) ms.scale = m->Get<Vector3d>("scale");
    if (m->HasElement("link")) {
      for (sdf::ElementPtr l = m->GetElement("link"); l; l = l->GetNextElement("link")) {
        if (l->HasElement("pose"))
          ms.link_poses[l->Get<std::string>("name")] = l->Get<Pose3d>("pose");
      }
    }
    states.emplace(m->Get<std::string>("name"), std::move(ms));
  }
  return states;
}

/// The message of the first error, as "<file>: [line L: ]<what>".
[[noreturn]] void failWith(const std::string& path, const sdf::Errors& errors) {
  const sdf::Error& e = errors.front();
  std::string where;
  if (e.LineNumber()) where = "line " + std::to_string(*e.LineNumber()) + ": ";
  std::string message = e.Message();
  // The parser says this for any XML it cannot parse, and names the file again.
  if (message.rfind("Unable to read file", 0) == 0) message = "not an SDF world (broken XML?)";
  std::replace(message.begin(), message.end(), '\n', ' ');
  throw std::runtime_error(path + ": " + where + message);
}

Pose3d resolved(const sdf::SemanticPose& semantic, const std::string& path) {
  Pose3d pose;
  const sdf::Errors errors = semantic.Resolve(pose);
  if (!errors.empty()) failWith(path, errors);
  return pose;
}

bool isDefaultRobot(const std::string& name) {
  return name == "turtlebot3_burger" || name.rfind("turtlebot3_waffle", 0) == 0;
}

std::string geometryName(sdf::GeometryType type) {
  switch (type) {
    case sdf::GeometryType::PLANE:
      return "plane";
    case sdf::GeometryType::MESH:
      return "mesh";
    case sdf::GeometryType::HEIGHTMAP:
      return "heightmap";
    case sdf::GeometryType::CAPSULE:
      return "capsule";
    case sdf::GeometryType::ELLIPSOID:
      return "ellipsoid";
    default:
      return "unsupported";
  }
}

/// One mesh collision resolved and cut: the one path both world readers' meshes take, so that
/// the plain reader's mesh obstacles and lines are the SDFormat path's.
SdfMeshResult cutMesh(const ModelUriResolver& resolver, MeshSlicer& slicer, const SdfMeshJob& job,
                      double lidar_height_m) {
  SdfMeshResult result;
  const ModelUriResolver::Result file =
      resolver.resolve(job.uri, job.base_dir.empty() ? "." : job.base_dir);
  if (file.path.empty()) {
    result.error = job.where + ": mesh '" + job.uri +
                   "' not found; searched: " + ModelUriResolver::listed(file.searched);
    return result;
  }
  MeshSlicer::Cut cut = slicer.cut(file.path, job.to_world, lidar_height_m);
  if (!cut.error.empty()) {
    result.error = job.where + ": " + cut.error;
  } else if (!cut.paths.empty()) {
    result.has_obstacle = true;
    result.obstacle.kind = SdfObstacle::Kind::kPolyline;
    result.obstacle.paths = std::move(cut.paths);
  } else if (cut.spans_plane) {
    result.warning = job.where + ": mesh " + file.path +
                     " reaches the LiDAR's plane but its cut is empty; skipped";
  }
  return result;
}

/// While alive, the process's stderr goes to /dev/null: libsdformat's URDF parser (urdfdom)
/// prints its own lines through console_bridge, which SetQuiet does not reach. The reader's
/// errors come back through sdf::Errors instead. Loads hold a lock, so no other load's
/// redirection is undone early.
class QuietStderr {
 public:
  QuietStderr() : lock_(mutex()) {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  int saved_ = -1;
};

/// Walks the world's models and collects the collisions that cut the LiDAR's plane.
class SdfWorldReader {
 public:
  SdfWorldReader(const SdfWorldRequest& request, SdfWorld& out)
      : path_(request.path),
        lidar_height_m_(request.lidar_height_m),
        resolver_(request.path, request.model_paths),
        out_(out) {}

  void read(const std::string& robot_name) {
    // The parser reports through its returned errors; its console would add lines of its own.
    sdf::Console::Instance()->SetQuiet(true);
    IncludeScanner scanner(resolver_);
    if (std::string error = scanner.scan(path_); !error.empty()) throw std::runtime_error(error);
    std::vector<std::string> skipped;
    if (std::string error = scanner.reportMissing(path_, out_.warnings, &skipped); !error.empty()) {
      throw std::runtime_error(error);
    }

    sdf::ParserConfig config;
    const std::string world_dir = std::filesystem::path(path_).parent_path().string();
    config.SetFindCallback([&scanner, this, world_dir](const std::string& uri) {
      const auto it = scanner.resolved().find(uri);
      return it != scanner.resolved().end() ? it->second : resolver_.resolve(uri, world_dir).path;
    });
    // sdf::findFile tries its URI map first, and $SDF_PATH and the working directory before the
    // callback: the map, holding every folder of our order, makes that order the one that counts
    // (a folder whose name holds ':' cannot be written in it; the callback still finds it).
    std::string uri_dirs;
    for (const std::string& dir : resolver_.modelDirs()) {
      if (dir.find(':') == std::string::npos) uri_dirs += (uri_dirs.empty() ? "" : ":") + dir;
    }
    if (!uri_dirs.empty()) config.AddURIPath("model://", uri_dirs);
    // Includes inside included model files are looked up through the global configuration: it
    // is this read's for the read, and what it was before again when the read ends (under the
    // lock QuietStderr holds, so that reads on other threads do not swap it meanwhile).
    struct ScopedGlobalConfig {
      explicit ScopedGlobalConfig(const sdf::ParserConfig& c)
          : saved(sdf::ParserConfig::GlobalConfig()) {
        sdf::ParserConfig::GlobalConfig() = c;
      }
      ~ScopedGlobalConfig() { sdf::ParserConfig::GlobalConfig() = saved; }
      ScopedGlobalConfig(const ScopedGlobalConfig&) = delete;
      ScopedGlobalConfig& operator=(const ScopedGlobalConfig&) = delete;
      sdf::ParserConfig saved;
    };
    sdf::Root root;
    sdf::Errors errors;
    {
      const QuietStderr quiet;
      const ScopedGlobalConfig global(config);
      errors = root.Load(path_, config);
    }
    // A harmless model that is not there was warned about above; SDFormat skips its include.
    errors.erase(std::remove_if(errors.begin(), errors.end(),
                                [&skipped](const sdf::Error& e) {
                                  return e.Code() == sdf::ErrorCode::URI_LOOKUP &&
                                         std::any_of(skipped.begin(), skipped.end(),
                                                     [&e](const std::string& uri) {
                                                       return e.Message().find(uri) !=
                                                              std::string::npos;
                                                     });
                                }),
                 errors.end());
    if (!errors.empty()) failWith(path_, errors);
    if (root.WorldCount() == 0) throw std::runtime_error(path_ + ": no <world> in the file");
    const sdf::World& world = *root.WorldByIndex(0);
    const auto states = readState(world);

    const sdf::Model* robot = nullptr;
    for (uint64_t i = 0; i < world.ModelCount() && !robot; ++i) {
      const sdf::Model* model = world.ModelByIndex(i);
      if (robot_name.empty() ? isDefaultRobot(model->Name()) : model->Name() == robot_name) {
        robot = model;
      }
    }
    if (!robot_name.empty() && !robot) {
      throw std::runtime_error(path_ + ": no model named '" + robot_name + "' to use as the robot");
    }
    for (uint64_t i = 0; i < world.ModelCount(); ++i) {
      const sdf::Model& model = *world.ModelByIndex(i);
      const auto it = states.find(model.Name());
      const ModelState* state = it != states.end() ? &it->second : nullptr;
      const Pose3d model_world =
          state && state->pose ? *state->pose : resolved(model.SemanticPose(), path_);
      if (&model == robot) {
        out_.has_robot = true;
        out_.start_x_m = model_world.Pos().X();
        out_.start_y_m = model_world.Pos().Y();
        out_.start_yaw_rad = model_world.Rot().Yaw();
        continue;
      }
      addModel(model, model_world, state, model.Name());
    }
  }

 private:
  void addModel(const sdf::Model& model, const Pose3d& model_world, const ModelState* state,
                const std::string& label) {
    for (uint64_t i = 0; i < model.LinkCount(); ++i) {
      const sdf::Link& link = *model.LinkByIndex(i);
      Pose3d link_world = compose(model_world, resolved(link.SemanticPose(), path_));
      if (state) {
        const auto it = state->link_poses.find(link.Name());
        if (it != state->link_poses.end()) link_world = it->second;
      }
      const Vector3d scale = state ? state->scale : Vector3d(1.0, 1.0, 1.0);
      for (uint64_t c = 0; c < link.CollisionCount(); ++c) {
        const sdf::Collision& collision = *link.CollisionByIndex(c);
        addCollision(collision, compose(link_world, resolved(collision.SemanticPose(), path_)),
                     scale, label);
      }
    }
    for (uint64_t i = 0; i < model.ModelCount(); ++i) {
      const sdf::Model& nested = *model.ModelByIndex(i);
      addModel(nested, compose(model_world, resolved(nested.SemanticPose(), path_)), nullptr,
               label + "::" + nested.Name());
    }
  }

  void addMesh(const sdf::Collision& collision, const sdf::Mesh& mesh, const Pose3d& world,
               const Vector3d& scale, const std::string& label) {
    SdfMeshJob job;
    job.where = path_ + ": model '" + label + "', collision '" + collision.Name() + "'";
    job.uri = mesh.Uri();
    job.base_dir = std::filesystem::path(mesh.FilePath()).parent_path().string();
    job.to_world = plane_cut::meshAffine(world, mesh.Scale() * scale);
    SdfMeshResult result = cutMesh(resolver_, slicer_, job, lidar_height_m_);
    if (!result.error.empty()) throw std::runtime_error(result.error);
    if (!result.warning.empty()) out_.warnings.push_back(std::move(result.warning));
    if (result.has_obstacle) out_.obstacles.push_back(std::move(result.obstacle));
  }

  void addCollision(const sdf::Collision& collision, const Pose3d& world, const Vector3d& scale,
                    const std::string& label) {
    const sdf::Geometry* geom = collision.Geom();
    if (!geom) return;
    auto add = [this](std::optional<SdfObstacle> o) {
      if (o) out_.obstacles.push_back(*o);
    };
    switch (geom->Type()) {
      case sdf::GeometryType::BOX: {
        const Vector3d size = geom->BoxShape()->Size() * scale;
        if (!(size.X() > 0.0 && size.Y() > 0.0 && size.Z() > 0.0)) {
          skipDegenerate(collision, "box", label);
        } else {
          add(plane_cut::box(world, size, lidar_height_m_));
        }
        return;
      }
      case sdf::GeometryType::CYLINDER: {
        const double radius = geom->CylinderShape()->Radius() * scale.X();
        const double length = geom->CylinderShape()->Length() * scale.Z();
        if (!(radius > 0.0 && length > 0.0)) {
          skipDegenerate(collision, "cylinder", label);
        } else {
          add(plane_cut::cylinder(world, radius, length, lidar_height_m_));
        }
        return;
      }
      case sdf::GeometryType::SPHERE: {
        const double radius = geom->SphereShape()->Radius() * scale.X();
        if (!(radius > 0.0)) {
          skipDegenerate(collision, "sphere", label);
          return;
        }
        add(plane_cut::sphere(world, radius, lidar_height_m_));
        return;
      }
      case sdf::GeometryType::MESH:
        addMesh(collision, *geom->MeshShape(), world, scale, label);
        return;
      case sdf::GeometryType::EMPTY:
        return;
      default:
        out_.warnings.push_back(path_ + ": model '" + label + "': " + geometryName(geom->Type()) +
                                " collision '" + collision.Name() + "' skipped");
    }
  }

  /// A shape of zero, negative or NaN size (or scale) is no obstacle, but the user is told.
  void skipDegenerate(const sdf::Collision& collision, const char* kind, const std::string& label) {
    out_.warnings.push_back(path_ + ": model '" + label + "': " + kind + " collision '" +
                            collision.Name() + "' has a size or scale <= 0: skipped");
  }

  std::string path_;
  double lidar_height_m_;
  ModelUriResolver resolver_;
  MeshSlicer slicer_;
  SdfWorld& out_;
};

}  // namespace
}  // namespace apfm::sim

extern "C" __attribute__((visibility("default"))) void apfmCutSdfMeshes1(
    const apfm::sim::SdfWorldRequest* request, const std::vector<apfm::sim::SdfMeshJob>* jobs,
    std::vector<apfm::sim::SdfMeshResult>* results) {
  static_assert(std::is_same_v<decltype(&apfmCutSdfMeshes1), apfm::sim::CutSdfMeshesFn>);
  results->clear();
  try {
    const apfm::sim::ModelUriResolver resolver(request->path, request->model_paths);
    apfm::sim::MeshSlicer slicer;
    for (const apfm::sim::SdfMeshJob& job : *jobs) {
      results->push_back(apfm::sim::cutMesh(resolver, slicer, job, request->lidar_height_m));
      if (!results->back().error.empty()) return;
    }
  } catch (const std::exception& e) {
    results->emplace_back().error = request->path + ": " + e.what();
  } catch (...) {
    results->emplace_back().error = request->path + ": the mesh reader failed";
  }
}

extern "C" __attribute__((visibility("default"))) void apfmReadSdfWorld2(
    const apfm::sim::SdfWorldRequest* request, apfm::sim::SdfWorld* out) {
  static_assert(std::is_same_v<decltype(&apfmReadSdfWorld2), apfm::sim::ReadSdfWorldFn>);
  *out = apfm::sim::SdfWorld{};
  try {
    apfm::sim::SdfWorldReader(*request, *out).read(request->robot_name);
  } catch (const std::exception& e) {
    *out = apfm::sim::SdfWorld{};
    out->error = e.what();
  } catch (...) {
    *out = apfm::sim::SdfWorld{};
    out->error = request->path + ": the SDFormat reader failed";
  }
}
