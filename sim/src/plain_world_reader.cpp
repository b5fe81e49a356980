#include "plain_world_reader.h"

#include <expat.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <ignition/math/Matrix3.hh>
#include <ignition/math/Pose3.hh>
#include <ignition/math/Vector3.hh>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/reached_file.h"
#include "apfm/sim/world_importer.h"
#include "include_scanner.h"
#include "model_uri_resolver.h"
#include "plane_cut.h"
#include "sdf_module.h"

namespace apfm::sim {
namespace {

using ignition::math::Pose3d;
using ignition::math::Vector3d;

/// One element of the file. The whole document is held as a flat array of these: a BARN world
/// has about 20 000 elements, which expat and this array take a few milliseconds over.
struct Node {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string text;
  int line = 0;
  std::vector<std::size_t> children;  ///< while parsing: indices into the document's nodes
  std::vector<const Node*> kids;      ///< once parsed: the children themselves
};

/// Why a file is left to SDFormat: the reason and the line it was met on.
struct NotPlain {
  std::string why;
};

/// Moved, never copied: its nodes point at each other.
struct Document {
  Document() = default;
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;
  Document(Document&&) = default;
  Document& operator=(Document&&) = default;
  ~Document() = default;

  XML_Parser parser = nullptr;
  std::vector<Node> nodes;
  std::vector<std::size_t> open;
  bool declares = false;  ///< a DOCTYPE or an entity: SDFormat's path decides what that means
};

void XMLCALL onStart(void* data, const XML_Char* name, const XML_Char** attributes) {
  auto& d = *static_cast<Document*>(data);
  Node node;
  node.name = name;
  node.line = static_cast<int>(XML_GetCurrentLineNumber(d.parser));
  for (int i = 0; attributes[i]; i += 2)
    node.attributes.emplace_back(attributes[i], attributes[i + 1]);
  const std::size_t index = d.nodes.size();
  if (!d.open.empty()) d.nodes[d.open.back()].children.push_back(index);
  d.nodes.push_back(std::move(node));
  d.open.push_back(index);
}

void XMLCALL onEnd(void* data, const XML_Char* /*name*/) {
  static_cast<Document*>(data)->open.pop_back();
}

void XMLCALL onText(void* data, const XML_Char* s, int len) {
  auto& d = *static_cast<Document*>(data);
  if (!d.open.empty()) d.nodes[d.open.back()].text.append(s, static_cast<std::size_t>(len));
}

void XMLCALL onDoctype(void* data, const XML_Char*, const XML_Char*, const XML_Char*, int) {
  auto& d = *static_cast<Document*>(data);
  d.declares = true;
  XML_StopParser(d.parser, XML_FALSE);
}

/// The file as a tree, or nullopt (with `why`) when expat does not read it to its end.
std::optional<Document> parse(const std::string& text, std::string& why) {
  Document d;
  d.parser = XML_ParserCreate(nullptr);
  if (!d.parser) {
    why = "out of memory";
    return std::nullopt;
  }
  XML_SetUserData(d.parser, &d);
  XML_SetElementHandler(d.parser, onStart, onEnd);
  XML_SetCharacterDataHandler(d.parser, onText);
  XML_SetStartDoctypeDeclHandler(d.parser, onDoctype);
  XML_SetParamEntityParsing(d.parser, XML_PARAM_ENTITY_PARSING_NEVER);
  const bool ok =
      text.size() <= static_cast<std::size_t>(std::numeric_limits<int>::max()) &&
      XML_Parse(d.parser, text.data(), static_cast<int>(text.size()), XML_TRUE) == XML_STATUS_OK;
  if (!ok) {
    why = d.declares ? std::string("a DOCTYPE")
                     : "line " + std::to_string(XML_GetCurrentLineNumber(d.parser)) + ": " +
                           XML_ErrorString(XML_GetErrorCode(d.parser));
  }
  XML_ParserFree(d.parser);
  d.parser = nullptr;
  if (!ok || d.nodes.empty()) {
    if (ok) why = "no element";
    return std::nullopt;
  }
  for (Node& n : d.nodes) {
    for (const std::size_t c : n.children) n.kids.push_back(&d.nodes[c]);
    n.children.clear();
  }
  return d;
}

[[noreturn]] void notPlain(const Node& n, const std::string& what) {
  throw NotPlain{"line " + std::to_string(n.line) + ": " + what};
}

using plane_cut::compose;

bool isDefaultRobot(const std::string& name) {
  return name == "turtlebot3_burger" || name.rfind("turtlebot3_waffle", 0) == 0;
}

/// A `model://` or Fuel URI: where it leads does not hang on the folder of the file it is in.
bool isModelOrFuelUri(const std::string& uri) {
  const std::size_t scheme = uri.find("://");
  if (scheme == std::string::npos) return false;
  std::string kind = uri.substr(0, scheme);
  std::transform(kind.begin(), kind.end(), kind.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return kind == "model" || kind == "http" || kind == "https";
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// Walks the tree of a world and decides, element by element, whether SDFormat would read it
/// as this reader does.
class Walk {
 public:
  Walk(const Document& doc, const SdfWorldRequest& request, SdfWorld& out)
      : doc_(doc), request_(request), out_(out) {}

  /// What was read, moved into the result once the whole file was found plain. `meshes`: the
  /// module's results for meshJobs(), in order (up to the first error, which is the world's).
  void finish(const std::vector<SdfMeshResult>& meshes) {
    std::vector<SdfObstacle> obstacles;
    std::vector<std::string> warnings;
    std::size_t o = 0, w = 0;
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      const PendingMesh& p = pending_[i];
      while (o < p.obstacle_at) obstacles.push_back(std::move(obstacles_[o++]));
      while (w < p.warning_at) warnings.push_back(std::move(warnings_[w++]));
      const std::string error =
          i < meshes.size() ? meshes[i].error : request_.path + ": the mesh reader stopped";
      if (!error.empty()) {
        out_ = SdfWorld{};
        out_.error = error;
        return;
      }
      if (!meshes[i].warning.empty()) warnings.push_back(meshes[i].warning);
      if (meshes[i].has_obstacle) obstacles.push_back(meshes[i].obstacle);
    }
    while (o < obstacles_.size()) obstacles.push_back(std::move(obstacles_[o++]));
    while (w < warnings_.size()) warnings.push_back(std::move(warnings_[w++]));
    out_.obstacles = std::move(obstacles);
    out_.warnings = std::move(warnings);
  }

  /// The mesh collisions met, in the order the SDFormat path cuts them.
  const std::vector<SdfMeshJob>& meshJobs() const { return jobs_; }

  void read() {
    const Node& sdf = doc_.nodes.front();
    checkRoot(sdf, false);
    std::vector<const Node*> worlds;
    for (const Node* n : sdf.kids) {
      if (n->name != "world") notPlain(*n, "<" + n->name + "> beside the world");
      worlds.push_back(n);
    }
    if (worlds.size() != 1) notPlain(sdf, "not exactly one <world>");
    const bool includes = std::any_of(doc_.nodes.begin(), doc_.nodes.end(),
                                      [](const Node& n) { return n.name == "include"; });
    if (includes) scanIncludes();
    readWorld(*worlds.front());
  }

 private:
  struct ModelState {
    std::optional<Pose3d> pose;
    Vector3d scale{1.0, 1.0, 1.0};
    std::map<std::string, Pose3d> link_poses;
  };

  /// A model as its parent holds it: written in place, or included with its overrides.
  struct Entry {
    const Node* model = nullptr;
    std::string name;
    std::optional<Pose3d> pose;  ///< the include's `<pose>`, in place of the model's own
    std::string dir;             ///< the folder of the file the model is written in
  };

  /// Where a mesh's result goes among the obstacles and warnings met so far.
  struct PendingMesh {
    std::size_t obstacle_at = 0;
    std::size_t warning_at = 0;
  };

  /// `included`: a model file, which may be SDF 1.5 too (the TurtleBot3 world's is): SDFormat's
  /// conversion from 1.5 to 1.6 moves a world's gravity and rewrites IMU noise, nothing here.
  static void checkRoot(const Node& sdf, bool included) {
    if (sdf.name != "sdf") notPlain(sdf, "the root is <" + sdf.name + ">, not <sdf>");
    allowAttributes(sdf, {"version"});
    static const std::set<std::string> versions = {"1.6", "1.7", "1.8", "1.9"};
    const std::string version = attribute(sdf, "version");
    if (!versions.count(version) && !(included && version == "1.5")) {
      notPlain(sdf, "SDF version not 1.6-1.9");
    }
  }

  /// The include tree walked as the module walks it first: its bounds, its self-includes and
  /// its missing models are the module's to report, but for the harmless ones it skips.
  void scanIncludes() {
    resolver_ = std::make_unique<ModelUriResolver>(request_.path, request_.model_paths);
    scanner_ = std::make_unique<IncludeScanner>(*resolver_);
    // SDFormat's own model:// search skips a folder whose name holds ':' (its URI map cannot
    // hold it) and may find the model further on; the module's scan would not.
    for (const std::string& dir : resolver_->modelDirs()) {
      if (dir.find(':') != std::string::npos)
        notPlain(doc_.nodes.front(), "a model folder with ':'");
    }
    if (!scanner_->scan(request_.path).empty()) notPlain(doc_.nodes.front(), "an include error");
    if (!scanner_->reportMissing(request_.path, warnings_).empty()) {
      notPlain(doc_.nodes.front(), "a model not found");
    }
  }

  static std::string attribute(const Node& n, const std::string& key) {
    for (const auto& [k, v] : n.attributes) {
      if (k == key) return v;
    }
    return {};
  }

  static void allowAttributes(const Node& n, const std::set<std::string>& allowed) {
    for (const auto& [k, v] : n.attributes) {
      if (!allowed.count(k)) notPlain(n, "attribute '" + k + "' of <" + n.name + ">");
    }
  }

  /// A name SDFormat takes as it is: given, not reserved, no scope separator.
  static void checkName(const Node& n, bool given, const std::string& name) {
    if (!given || name.empty() || name == "world" || name.rfind("__", 0) == 0 ||
        name.find("::") != std::string::npos) {
      notPlain(n, "<" + n.name + "> without a plain name");
    }
  }

  static std::string nameOf(const Node& n) {
    bool given = false;
    std::string name;
    for (const auto& [k, v] : n.attributes) {
      if (k == "name") {
        given = true;
        name = v;
      }
    }
    checkName(n, given, name);
    return name;
  }

  /// The text of an element that holds a word (a URI, a name): no element inside it and no
  /// space around it, so that SDFormat's reading of it, trimmed or not, is this one.
  static const std::string& word(const Node& n) {
    const std::string& t = n.text;
    if (!n.kids.empty() || t.empty() || isSpace(t.front()) || isSpace(t.back())) {
      notPlain(n, "<" + n.name + "> not one plain word");
    }
    return t;
  }

  /// The child named `name`, or null; two of them are not plain.
  static const Node* only(const Node& parent, const std::string& name) {
    const Node* found = nullptr;
    for (const Node* c : parent.kids) {
      if (c->name != name) continue;
      if (found) notPlain(*c, "a second <" + name + ">");
      found = c;
    }
    return found;
  }

  static void allowChildren(const Node& n, const std::set<std::string>& allowed) {
    for (const Node* c : n.kids) {
      if (!allowed.count(c->name)) notPlain(*c, "<" + c->name + "> in <" + n.name + ">");
    }
  }

  /// The numbers of a value as SDFormat's stream reads them; anything else is not plain.
  static std::vector<double> numbers(const Node& n, std::size_t count) {
    std::vector<double> out;
    const std::string& s = n.text;
    std::size_t at = 0;
    while (true) {
      while (at < s.size() && isSpace(s[at])) ++at;
      if (at == s.size()) break;
      std::size_t end = at;
      while (end < s.size() && !isSpace(s[end])) ++end;
      std::string_view token(s.data() + at, end - at);
      // The stream SDFormat reads with takes one leading '+'; from_chars takes none.
      if (token.size() > 1 && token.front() == '+' && token[1] != '+' && token[1] != '-') {
        token.remove_prefix(1);
      }
      const bool plain_chars = std::all_of(token.begin(), token.end(), [](char c) {
        return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == 'e' || c == 'E' || c == '+';
      });
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
      if (!plain_chars || ec != std::errc() || ptr != token.data() + token.size() ||
          !std::isfinite(v)) {
        notPlain(n, "<" + n.name + "> value '" + std::string(token.substr(0, 20)) + "'");
      }
      out.push_back(v);
      at = end;
    }
    if (out.size() != count)
      notPlain(n, "<" + n.name + "> without " + std::to_string(count) + " numbers");
    return out;
  }

  static double positive(const Node& n) {
    const double v = numbers(n, 1).front();
    if (!(v > 0.0)) notPlain(n, "<" + n.name + "> not above 0");
    return v;
  }

  /// A `<pose>` in its parent's frame (6 numbers, Euler angles in radians); identity when absent.
  static Pose3d poseOf(const Node* pose) {
    if (!pose) return Pose3d();
    for (const auto& [k, v] : pose->attributes) {
      if ((k != "frame" && k != "relative_to") || !v.empty()) {
        notPlain(*pose, "attribute '" + k + "' of <pose>");
      }
    }
    const std::vector<double> v = numbers(*pose, 6);
    return Pose3d(v[0], v[1], v[2], v[3], v[4], v[5]);
  }

  static Vector3d scaleOf(const Node& scale) {
    const std::vector<double> s = numbers(scale, 3);
    return Vector3d(s[0], s[1], s[2]);
  }

  std::map<std::string, ModelState> readState(const Node& state) const {
    std::map<std::string, ModelState> states;
    for (const Node* m : state.kids) {
      if (m->name != "model") continue;
      allowAttributes(*m, {"name"});
      ModelState ms;
      if (const Node* pose = only(*m, "pose")) ms.pose = poseOf(pose);
      if (const Node* scale = only(*m, "scale")) {
        ms.scale = scaleOf(*scale);
        if (!(ms.scale.X() > 0.0 && ms.scale.Y() > 0.0 && ms.scale.Z() > 0.0)) {
          notPlain(*scale, "a scale not above 0");
        }
      }
      for (const Node* link : m->kids) {
        if (link->name != "link") continue;
        if (const Node* pose = only(*link, "pose")) ms.link_poses[nameOf(*link)] = poseOf(pose);
      }
      // The module keeps the first state of a name, as its map's emplace does.
      states.emplace(nameOf(*m), std::move(ms));
    }
    return states;
  }

  /// The model an `<include>` brings, with its overrides; nullopt for a harmless model that is
  /// not there (warned about by scanIncludes(); SDFormat skips its include) and for a light
  /// included in the world as it is (Fuel's Sun: no collision).
  std::optional<Entry> included(const Node& include, bool in_world) {
    allowAttributes(include, {});
    allowChildren(include, {"uri", "name", "pose", "static", "plugin"});
    const Node* uri_node = only(include, "uri");
    if (!uri_node) notPlain(include, "an <include> without <uri>");
    const std::string& uri = word(*uri_node);
    if (!isModelOrFuelUri(uri)) notPlain(*uri_node, "an include URI not model:// or Fuel's");
    if (!scanner_) notPlain(include, "an include the scan did not meet");
    const auto& missing = scanner_->missing();
    if (std::any_of(missing.begin(), missing.end(),
                    [&uri](const IncludeScanner::Missing& m) { return m.uri == uri; })) {
      return std::nullopt;
    }
    const auto found = scanner_->resolved().find(uri);
    if (found == scanner_->resolved().end()) notPlain(*uri_node, "an include not resolved");
    std::error_code ec;
    const std::string file = std::filesystem::is_directory(found->second, ec)
                                 ? IncludeScanner::modelFile(found->second)
                                 : found->second;
    if (file.empty()) notPlain(*uri_node, "a model folder without its SDF file");
    const Document& doc = load(file, *uri_node);
    const Node& sdf = doc.nodes.front();
    checkRoot(sdf, true);
    // Nested models are held to SDFormat's answers for SDF 1.6 and later only.
    const auto nesting = [](const Node& n) { return n.name == "model" || n.name == "include"; };
    if (attribute(sdf, "version") == "1.5" &&
        std::count_if(doc.nodes.begin(), doc.nodes.end(), nesting) > 1) {
      notPlain(*uri_node, "nested models in an SDF 1.5 file");
    }
    if (in_world && include.kids.size() == 1 && sdf.kids.size() == 1 &&
        sdf.kids.front()->name == "light") {
      checkLight(*sdf.kids.front());
      return std::nullopt;
    }
    if (sdf.kids.size() != 1 || sdf.kids.front()->name != "model") {
      notPlain(*uri_node, "an included file that is not one <model>");
    }
    Entry e;
    e.model = sdf.kids.front();
    e.name = nameOf(*e.model);
    e.dir = std::filesystem::path(file).parent_path().string();
    if (const Node* name = only(include, "name")) {
      e.name = word(*name);
      checkName(*name, true, e.name);
    }
    if (const Node* pose = only(include, "pose")) e.pose = poseOf(pose);
    if (const Node* is_static = only(include, "static")) {
      static const std::set<std::string> bools = {"0", "1", "true", "false"};
      if (!bools.count(word(*is_static))) notPlain(*is_static, "<static> not a plain bool");
    }
    for (const Node* plugin : include.kids) {
      if (plugin->name != "plugin") continue;
      allowAttributes(*plugin, {"name", "filename"});
      if (attribute(*plugin, "name").empty() || attribute(*plugin, "filename").empty()) {
        notPlain(*plugin, "a <plugin> without its name and filename");
      }
    }
    return e;
  }

  /// A light gives no obstacle, but SDFormat must accept it: its common values, plainly written.
  static void checkLight(const Node& light) {
    allowAttributes(light, {"name", "type"});
    nameOf(light);
    static const std::set<std::string> types = {"directional", "point", "spot"};
    if (!types.count(attribute(light, "type"))) notPlain(light, "a light of another type");
    static const std::map<std::string, std::size_t> values = {
        {"diffuse", 4}, {"specular", 4}, {"direction", 3}, {"intensity", 1}};
    static const std::map<std::string, std::set<std::string>> groups = {
        {"attenuation", {"range", "constant", "linear", "quadratic"}},
        {"spot", {"inner_angle", "outer_angle", "falloff"}}};
    for (const Node* c : light.kids) {
      only(light, c->name);  // each once
      if (c->name == "pose") {
        poseOf(c);
      } else if (c->name == "cast_shadows") {
        static const std::set<std::string> bools = {"0", "1", "true", "false"};
        if (!bools.count(word(*c))) notPlain(*c, "<cast_shadows> not a plain bool");
      } else if (const auto v = values.find(c->name); v != values.end()) {
        numbers(*c, v->second);
      } else if (const auto g = groups.find(c->name); g != groups.end()) {
        allowChildren(*c, g->second);
        for (const Node* n : c->kids) {
          only(*c, n->name);
          numbers(*n, 1);
        }
      } else {
        notPlain(*c, "<" + c->name + "> in a light");
      }
    }
  }

  /// An included file, parsed once; anything expat does not read whole is not plain.
  const Document& load(const std::string& file, const Node& at) {
    if (const auto it = included_.find(file); it != included_.end()) return it->second;
    std::string text, why;
    try {
      text = readRegularFile(file, kMaxWorldFileBytes);
    } catch (const Error&) {
      notPlain(at, "an included file not read");
    }
    std::optional<Document> doc = parse(text, why);
    if (!doc) notPlain(at, "an included file: " + why);
    return included_.emplace(file, std::move(*doc)).first->second;
  }

  /// The models of a world or of a model, in their order, each name once.
  std::vector<Entry> entries(const Node& parent, const std::string& dir,
                             std::set<std::string>& names, bool in_world) {
    std::vector<Entry> out;
    for (const Node* n : parent.kids) {
      std::optional<Entry> e;
      if (n->name == "model") {
        e = Entry{n, nameOf(*n), std::nullopt, dir};
      } else if (n->name == "include") {
        e = included(*n, in_world);
      }
      if (!e) continue;
      if (!names.insert(e->name).second) notPlain(*n, "a second model of one name");
      out.push_back(std::move(*e));
    }
    return out;
  }

  void readWorld(const Node& world) {
    if (attribute(world, "name").empty()) notPlain(world, "a <world> without a name");
    static const std::set<std::string> structural = {"frame", "population", "joint"};
    const Node* state = nullptr;
    for (const Node* n : world.kids) {
      if (structural.count(n->name)) notPlain(*n, "<" + n->name + ">");
      if (n->name == "state" && !state) state = n;
    }
    std::set<std::string> names;
    const std::string dir = std::filesystem::path(request_.path).parent_path().string();
    const std::vector<Entry> models = entries(world, dir, names, true);
    const auto states = state ? readState(*state) : std::map<std::string, ModelState>{};

    const Entry* robot = nullptr;
    for (const Entry& m : models) {
      if (request_.robot_name.empty() ? isDefaultRobot(m.name) : m.name == request_.robot_name) {
        robot = &m;
        break;
      }
    }
    for (const Entry& m : models) {
      const auto it = states.find(m.name);
      const ModelState* ms = it != states.end() ? &it->second : nullptr;
      const Pose3d model_world = ms && ms->pose ? *ms->pose : poseIn(m);
      if (&m == robot) {
        out_.has_robot = true;
        out_.start_x_m = model_world.Pos().X();
        out_.start_y_m = model_world.Pos().Y();
        out_.start_yaw_rad = model_world.Rot().Yaw();
      }
      // The robot's links give no obstacle, but SDFormat would still have to accept them.
      readModel(m, model_world, ms, m.name, &m == robot, 0);
    }
    // After the walk, as the module reports SDFormat's errors before this one.
    if (!request_.robot_name.empty() && !robot) {
      out_.error =
          request_.path + ": no model named '" + request_.robot_name + "' to use as the robot";
    }
  }

  /// A model's pose in its parent's frame: an include's, else its own.
  static Pose3d poseIn(const Entry& m) { return m.pose ? *m.pose : poseOf(only(*m.model, "pose")); }

  /// A model's links, then its nested models (in their order), as the module walks them.
  /// `depth`: the models above it; deeper than the include bound is SDFormat's to judge (and
  /// this walk's recursion stays short).
  void readModel(const Entry& entry, const Pose3d& model_world, const ModelState* state,
                 const std::string& label, bool is_robot, int depth) {
    const Node& model = *entry.model;
    if (depth > IncludeScanner::kMaxIncludeDepth) notPlain(model, "models nested too deep");
    allowAttributes(model, {"name"});
    // Links, joints and nested models share one namespace in SDFormat's frame graph.
    std::set<std::string> names, link_names;
    std::vector<const Node*> joints;
    std::size_t links = 0;
    for (const Node* link : model.kids) {
      if (link->name == "frame") notPlain(*link, "<frame> in a model");
      if (link->name == "joint") joints.push_back(link);
      if (link->name != "link") continue;
      ++links;
      allowAttributes(*link, {"name"});
      const std::string link_name = nameOf(*link);
      if (!names.insert(link_name).second) notPlain(*link, "a second link of one name");
      link_names.insert(link_name);
      const Pose3d link_pose = poseOf(only(*link, "pose"));
      Pose3d link_world = compose(model_world, link_pose);
      // SDFormat resolves a collision's pose through its link's frame graph, as
      // (L^-1 * L) * X with its own operators: not exactly X when the link is turned.
      const Pose3d through_link = link_pose.Inverse() * link_pose;
      if (state) {
        const auto it = state->link_poses.find(link_name);
        if (it != state->link_poses.end()) link_world = it->second;
      }
      const Vector3d scale = state ? state->scale : Vector3d(1.0, 1.0, 1.0);
      std::set<std::string> collision_names;
      for (const Node* collision : link->kids) {
        if (collision->name == "frame") notPlain(*collision, "<frame> in a link");
        if (collision->name != "collision") continue;
        allowAttributes(*collision, {"name"});
        if (!collision_names.insert(nameOf(*collision)).second) {
          notPlain(*collision, "a second collision of one name");
        }
        const Pose3d world = compose(link_world, through_link * poseOf(only(*collision, "pose")));
        readCollision(*collision, world, scale, label, is_robot, entry.dir);
      }
    }
    const std::vector<Entry> nested = entries(model, entry.dir, names, false);
    if (links == 0 && nested.empty()) notPlain(model, "a model without links");
    for (const Node* joint : joints) {
      if (!names.insert(nameOf(*joint)).second) notPlain(*joint, "a joint's name taken");
      checkJoint(*joint, link_names);
    }
    for (const Entry& n : nested) {
      readModel(n, compose(model_world, poseIn(n)), nullptr, label + "::" + n.name, is_robot,
                depth + 1);
    }
  }

  /// A joint moves nothing here (every model stands where its pose puts it), but SDFormat must
  /// accept it: a common type, between two links of its model, with plain numbers.
  static void checkJoint(const Node& joint, const std::set<std::string>& link_names) {
    allowAttributes(joint, {"name", "type"});
    static const std::set<std::string> axial = {"revolute", "continuous", "prismatic"};
    const std::string type = attribute(joint, "type");
    if (!axial.count(type) && type != "fixed" && type != "ball") {
      notPlain(joint, "a joint of type '" + type + "'");
    }
    allowChildren(joint, {"parent", "child", "pose", "axis"});
    const Node* parent = only(joint, "parent");
    const Node* child = only(joint, "child");
    if (!parent || !child || !link_names.count(word(*parent)) || !link_names.count(word(*child)) ||
        parent->text == child->text) {
      notPlain(joint, "a joint not between two links of its model");
    }
    poseOf(only(joint, "pose"));
    if (const Node* axis = only(joint, "axis")) {
      allowChildren(*axis, {"xyz", "limit", "dynamics"});
      if (const Node* xyz = only(*axis, "xyz")) {
        allowAttributes(*xyz, {});
        if (!(scaleOf(*xyz).Length() > 0.0)) notPlain(*xyz, "an axis of length 0");
      }
      static const std::map<std::string, std::set<std::string>> values = {
          {"limit", {"lower", "upper", "effort", "velocity", "stiffness", "dissipation"}},
          {"dynamics", {"damping", "friction", "spring_reference", "spring_stiffness"}}};
      for (const auto& [group, keys] : values) {
        const Node* g = only(*axis, group);
        if (!g) continue;
        allowChildren(*g, keys);
        for (const Node* v : g->kids) numbers(*v, 1);
      }
    }
  }

  void readCollision(const Node& collision, const Pose3d& world, const Vector3d& scale,
                     const std::string& label, bool is_robot, const std::string& dir) {
    const Node* geometry = only(collision, "geometry");
    if (!geometry) notPlain(collision, "a collision without <geometry>");
    if (geometry->kids.size() != 1) notPlain(*geometry, "<geometry> without one shape");
    const Node& shape = *geometry->kids.front();
    const double h = request_.lidar_height_m;
    const auto add = [&](std::optional<SdfObstacle> o) {
      if (o && !is_robot) obstacles_.push_back(*o);
    };
    const auto value = [&](const char* key) -> const Node& {
      const Node* n = only(shape, key);
      if (!n) notPlain(shape, std::string("<") + shape.name + "> without <" + key + ">");
      return *n;
    };
    if (shape.name == "box") {
      const std::vector<double> s = numbers(value("size"), 3);
      if (!(s[0] > 0.0 && s[1] > 0.0 && s[2] > 0.0)) notPlain(shape, "a box size not above 0");
      add(plane_cut::box(world, Vector3d(s[0], s[1], s[2]) * scale, h));
    } else if (shape.name == "cylinder") {
      const double radius = positive(value("radius")) * scale.X();
      const double length = positive(value("length")) * scale.Z();
      add(plane_cut::cylinder(world, radius, length, h));
    } else if (shape.name == "sphere") {
      add(plane_cut::sphere(world, positive(value("radius")) * scale.X(), h));
    } else if (shape.name == "plane") {
      if (!is_robot) {
        warnings_.push_back(request_.path + ": model '" + label + "': plane collision '" +
                            nameOf(collision) + "' skipped");
      }
    } else if (shape.name == "mesh") {
      readMesh(collision, shape, world, scale, label, is_robot, dir);
    } else if (shape.name != "empty") {
      notPlain(shape, "a <" + shape.name + "> collision");
    }
  }

  /// A mesh is cut by the module (Assimp is there), after the walk: here it is only queued,
  /// with the place its result takes among the obstacles and warnings.
  void readMesh(const Node& collision, const Node& mesh, const Pose3d& world, const Vector3d& scale,
                const std::string& label, bool is_robot, const std::string& dir) {
    allowChildren(mesh, {"uri", "scale"});
    const Node* uri = only(mesh, "uri");
    if (!uri) notPlain(mesh, "a <mesh> without <uri>");
    if (!isModelOrFuelUri(word(*uri))) notPlain(*uri, "a mesh URI not model:// or Fuel's");
    const Node* mesh_scale = only(mesh, "scale");
    const Vector3d s = mesh_scale ? scaleOf(*mesh_scale) : Vector3d(1.0, 1.0, 1.0);
    // The module never cuts the robot's meshes: nothing of them is looked for.
    if (is_robot) return;
    SdfMeshJob job;
    job.where = request_.path + ": model '" + label + "', collision '" + nameOf(collision) + "'";
    job.uri = uri->text;
    job.base_dir = dir;
    job.to_world = plane_cut::meshAffine(world, s * scale);
    jobs_.push_back(std::move(job));
    pending_.push_back({obstacles_.size(), warnings_.size()});
  }

  const Document& doc_;
  const SdfWorldRequest& request_;
  SdfWorld& out_;
  std::unique_ptr<ModelUriResolver> resolver_;
  std::unique_ptr<IncludeScanner> scanner_;
  std::map<std::string, Document> included_;  ///< by file; a map keeps each Node where it is
  std::vector<SdfObstacle> obstacles_;
  std::vector<std::string> warnings_;
  std::vector<SdfMeshJob> jobs_;
  std::vector<PendingMesh> pending_;
};

}  // namespace

bool PlainWorldReader::read(const std::string& text, const SdfWorldRequest& request, SdfWorld& out,
                            std::string* why) {
  std::string reason;
  std::optional<Document> doc = parse(text, reason);
  if (!doc) {
    if (why) *why = reason;
    return false;
  }
  SdfWorld world;
  try {
    Walk walk(*doc, request, world);
    walk.read();
    if (world.error.empty()) {
      std::vector<SdfMeshResult> meshes;
      if (!walk.meshJobs().empty()) {
        // Loaded only now: a world without meshes never loads SDFormat or Assimp.
        std::string module_why;
        const CutSdfMeshesFn cut = SdfModule::meshCutter(module_why);
        if (!cut) {
          if (why) *why = module_why;
          return false;
        }
        cut(&request, &walk.meshJobs(), &meshes);
      }
      walk.finish(meshes);
    }
  } catch (const NotPlain& e) {
    if (why) *why = e.why;
    return false;
  }
  out = std::move(world);
  return true;
}

}  // namespace apfm::sim
