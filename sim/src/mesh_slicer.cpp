#include "mesh_slicer.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>
#include <unordered_map>

#include "bounded_mesh_files.h"

namespace apfm::sim {
namespace {

namespace fs = std::filesystem;

struct Point {
  double x, y;
  bool operator==(const Point& o) const { return x == o.x && y == o.y; }
};

struct PointHash {
  std::size_t operator()(const Point& p) const {
    const std::size_t hx = std::hash<double>{}(p.x);
    return hx ^ (std::hash<double>{}(p.y) + 0x9e3779b97f4a7c15ULL + (hx << 6) + (hx >> 2));
  }
};

struct Vec3 {
  double x, y, z;
};

bool lexLess(const Vec3& a, const Vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

/// Where the edge crosses the plane, computed from the edge's ends in one fixed order so that
/// both triangles sharing the edge get the very same point.
Point crossing(Vec3 a, Vec3 b, double plane_z) {
  if (lexLess(b, a)) std::swap(a, b);
  const double t = (plane_z - a.z) / (b.z - a.z);
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             std::vector<float>& out, std::size_t& count, bool& too_many) {
  const aiMatrix4x4 m = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes && !too_many; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines have no wall to cut
      if (++count > MeshSlicer::kMaxTriangles) {
        too_many = true;
        return;
      }
      for (unsigned k = 0; k < 3; ++k) {
        const aiVector3D v = m * mesh.mVertices[face.mIndices[k]];
        out.insert(out.end(), {v.x, v.y, v.z});
      }
    }
  }
  for (unsigned c = 0; c < node.mNumChildren && !too_many; ++c) {
    collect(scene, *node.mChildren[c], m, out, count, too_many);
  }
}

/// Drops points that lie on the straight line through their neighbours (flat walls are cut
/// into many short collinear pieces, one per triangle).
std::vector<Point> simplified(const std::vector<Point>& pts, bool closed) {
  if (pts.size() < 3) return pts;
  std::vector<Point> out;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!closed && (i == 0 || i + 1 == n)) {
      out.push_back(pts[i]);
      continue;
    }
    const Point& a = out.empty() ? pts[(i + n - 1) % n] : out.back();
    const Point& b = pts[i];
    const Point& c = pts[(i + 1) % n];
    const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
    const double cross = ux * vy - uy * vx;
    const double scale = std::hypot(ux, uy) * std::hypot(vx, vy);
    if (std::abs(cross) <= 1e-12 * scale && ux * vx + uy * vy > 0.0) continue;
    out.push_back(b);
  }
  return out;
}

/// Whether a Collada file declares an XML entity (a billion-laughs file expands them).
bool declaresEntity(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.find("<!ENTITY") != std::string::npos;
}

}  // namespace

const MeshSlicer::Loaded& MeshSlicer::load(const std::string& file) {
  if (const auto it = files_.find(file); it != files_.end()) return it->second;
  Loaded loaded;
  std::string ext = fs::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(file, ec);
  if (ext != ".dae" && ext != ".stl" && ext != ".obj") {
    loaded.error = "mesh " + file + ": format '" + ext + "' not read (only .dae, .stl, .obj)";
  } else if (ec || !fs::is_regular_file(file, ec)) {
    loaded.error = "mesh " + file + ": cannot open the file";
  } else if (bytes == 0) {
    loaded.error = "mesh " + file + ": the file is empty";
  } else if (bytes > kMaxFileBytes) {
    loaded.error = "mesh " + file + ": " + std::to_string(bytes >> 20) + " MiB, over the " +
                   std::to_string(kMaxFileBytes >> 20) + " MiB a mesh may have here";
  } else {
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    // Every file Assimp opens (the mesh, an OBJ's .mtl, ...) is opened by us, under the mesh's
    // bound; the importer owns the handler.
    auto* files = new BoundedMeshFiles(kMaxFileBytes);
    importer.SetIOHandler(files);
    const bool entities = ext == ".dae" && declaresEntity(file);
    const aiScene* scene =
        entities ? nullptr
                 : importer.ReadFile(file, aiProcess_Triangulate | aiProcess_ValidateDataStructure |
                                               aiProcess_SortByPType);
    if (entities) {
      loaded.error = "mesh " + file + ": an XML entity declaration (refused: Collada needs none)";
    } else if (!files->problem().empty()) {
      loaded.error = "mesh " + file + ": " + files->problem();
    } else if (!scene || !scene->mRootNode) {
      std::string why = importer.GetErrorString();
      std::replace(why.begin(), why.end(), '\n', ' ');
      loaded.error = "mesh " + file + ": not a mesh Assimp reads (" + why + ")";
    } else {
      std::size_t count = 0;
      bool too_many = false;
      collect(*scene, *scene->mRootNode, aiMatrix4x4(), loaded.triangles, count, too_many);
      if (too_many) {
        loaded.triangles.clear();
        loaded.error = "mesh " + file + ": more than " + std::to_string(kMaxTriangles) +
                       " triangles (the reader's bound)";
      } else if (loaded.triangles.empty()) {
        loaded.error = "mesh " + file + ": no triangles in it";
      }
    }
  }
  return files_.emplace(file, std::move(loaded)).first->second;
}

MeshSlicer::Cut MeshSlicer::cut(const std::string& file, const Affine& m, double plane_z_m) {
  Cut result;
  const Loaded& loaded = load(file);
  if (!loaded.error.empty()) {
    result.error = loaded.error;
    return result;
  }
  auto place = [&m](const float* v) {
    const double x = v[0], y = v[1], z = v[2];
    return Vec3{m[0] * x + m[1] * y + m[2] * z + m[3], m[4] * x + m[5] * y + m[6] * z + m[7],
                m[8] * x + m[9] * y + m[10] * z + m[11]};
  };
  // The pieces of the cut, each once whichever way round it was found.
  std::unordered_map<Point, std::vector<std::size_t>, PointHash> at;
  auto key = [](const Point& a, const Point& b) {
    return (a.x < b.x || (a.x == b.x && a.y < b.y)) ? std::pair{a, b} : std::pair{b, a};
  };
  std::vector<std::pair<Point, Point>> seen;
  bool below = false, above = false;
  const std::size_t n = loaded.triangles.size() / 9;
  for (std::size_t t = 0; t < n; ++t) {
    const Vec3 v[3] = {place(&loaded.triangles[9 * t]), place(&loaded.triangles[9 * t + 3]),
                       place(&loaded.triangles[9 * t + 6])};
    bool up[3];
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      finite = finite && std::isfinite(v[k].x) && std::isfinite(v[k].y) && std::isfinite(v[k].z);
      up[k] = v[k].z >= plane_z_m;
      (up[k] ? above : below) = true;
    }
    if (!finite || (up[0] == up[1] && up[1] == up[2])) continue;
    Point ends[2];
    int found = 0;
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      if (up[k] != up[j]) ends[found++] = crossing(v[k], v[j], plane_z_m);
    }
    if (ends[0] == ends[1]) continue;
    seen.push_back(key(ends[0], ends[1]));
  }
  result.spans_plane = below && above;
  std::sort(seen.begin(), seen.end(), [](const auto& a, const auto& b) {
    return std::tie(a.first.x, a.first.y, a.second.x, a.second.y) <
           std::tie(b.first.x, b.first.y, b.second.x, b.second.y);
  });
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
  const std::vector<std::pair<Point, Point>> pieces = std::move(seen);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    at[pieces[i].first].push_back(i);
    at[pieces[i].second].push_back(i);
  }

  std::vector<bool> used(pieces.size(), false);
  // Chains: first from every point where the cut does not go on in exactly one way (open
  // chains of an open mesh), then the loops that remain.
  auto run = [&](bool only_ends) {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (used[i]) continue;
      for (const Point& start : {pieces[i].first, pieces[i].second}) {
        if (used[i] || (only_ends && at[start].size() == 2)) continue;
        std::vector<Point> loop{start};
        Point cur = start;
        std::size_t piece = i;
        bool closed = false;
        while (true) {
          used[piece] = true;
          cur = pieces[piece].first == cur ? pieces[piece].second : pieces[piece].first;
          if (cur == start) {
            closed = true;
            break;
          }
          loop.push_back(cur);
          const auto& next = at[cur];
          const auto it =
              std::find_if(next.begin(), next.end(), [&](std::size_t p) { return !used[p]; });
          if (next.size() != 2 || it == next.end()) break;
          piece = *it;
        }
        SdfPath path;
        path.closed = closed && loop.size() >= 3;
        for (const Point& p : simplified(loop, path.closed)) {
          path.xy_m.insert(path.xy_m.end(), {p.x, p.y});
        }
        if (path.xy_m.size() >= 4) result.paths.push_back(std::move(path));
      }
    }
  };
  run(true);
  run(false);
  // A room's lengths are at most 1e6 m: a cut beyond them is a scale or a mesh gone wrong (a
  // <scale> of 1e200), not an obstacle.
  for (const SdfPath& path : result.paths) {
    for (const double c : path.xy_m) {
      if (!(std::abs(c) <= kMaxReachM)) {
        result.paths.clear();
        result.error = "mesh " + file + ": its cut reaches " + std::to_string(std::abs(c)) +
                       " m from the world's origin, beyond the " +
                       std::to_string(static_cast<long long>(kMaxReachM)) +
                       " m a room may span (check the <scale>)";
        return result;
      }
    }
  }
  return result;
}

}  // namespace apfm::sim
