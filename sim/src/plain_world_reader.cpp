#include "plain_world_reader.h"

#include <expat.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <ignition/math/Matrix3.hh>
#include <ignition/math/Pose3.hh>
#include <ignition/math/Vector3.hh>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "plane_cut.h"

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
  std::vector<std::size_t> children;
};

/// Why a file is left to SDFormat: the reason and the line it was met on.
struct NotPlain {
  std::string why;
};

struct Document {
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
  return d;
}

[[noreturn]] void notPlain(const Node& n, const std::string& what) {
  throw NotPlain{"line " + std::to_string(n.line) + ": " + what};
}

using plane_cut::compose;

bool isDefaultRobot(const std::string& name) {
  return name == "turtlebot3_burger" || name.rfind("turtlebot3_waffle", 0) == 0;
}

/// Walks the tree of a world and decides, element by element, whether SDFormat would read it
/// as this reader does.
class Walk {
 public:
  Walk(const Document& doc, const SdfWorldRequest& request, SdfWorld& out)
      : doc_(doc), request_(request), out_(out) {}

  /// What was read, moved into the result once the whole file was found plain.
  void finish() {
    out_.obstacles = std::move(obstacles_);
    out_.warnings = std::move(warnings_);
  }

  void read() {
    const Node& sdf = doc_.nodes.front();
    if (sdf.name != "sdf") notPlain(sdf, "the root is <" + sdf.name + ">, not <sdf>");
    allowAttributes(sdf, {"version"});
    static const std::set<std::string> versions = {"1.6", "1.7", "1.8", "1.9"};
    if (!versions.count(attribute(sdf, "version"))) notPlain(sdf, "SDF version not 1.6-1.9");
    std::vector<const Node*> worlds;
    for (const std::size_t c : sdf.children) {
      const Node& n = doc_.nodes[c];
      if (n.name != "world") notPlain(n, "<" + n.name + "> beside the world");
      worlds.push_back(&n);
    }
    if (worlds.size() != 1) notPlain(sdf, "not exactly one <world>");
    readWorld(*worlds.front());
  }

 private:
  struct ModelState {
    std::optional<Pose3d> pose;
    Vector3d scale{1.0, 1.0, 1.0};
    std::map<std::string, Pose3d> link_poses;
  };

  const Node& node(std::size_t i) const { return doc_.nodes[i]; }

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
  static std::string nameOf(const Node& n) {
    bool given = false;
    std::string name;
    for (const auto& [k, v] : n.attributes) {
      if (k == "name") {
        given = true;
        name = v;
      }
    }
    if (!given || name.empty() || name == "world" || name.rfind("__", 0) == 0 ||
        name.find("::") != std::string::npos) {
      notPlain(n, "<" + n.name + "> without a plain name");
    }
    return name;
  }

  /// The child named `name`, or null; two of them are not plain.
  const Node* only(const Node& parent, const std::string& name) const {
    const Node* found = nullptr;
    for (const std::size_t c : parent.children) {
      if (node(c).name != name) continue;
      if (found) notPlain(node(c), "a second <" + name + ">");
      found = &node(c);
    }
    return found;
  }

  /// The numbers of a value as SDFormat's stream reads them; anything else is not plain.
  static std::vector<double> numbers(const Node& n, std::size_t count) {
    std::vector<double> out;
    const std::string& s = n.text;
    std::size_t at = 0;
    while (true) {
      while (at < s.size() && (s[at] == ' ' || s[at] == '\t' || s[at] == '\n' || s[at] == '\r')) {
        ++at;
      }
      if (at == s.size()) break;
      std::size_t end = at;
      while (end < s.size() && s[end] != ' ' && s[end] != '\t' && s[end] != '\n' &&
             s[end] != '\r') {
        ++end;
      }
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

  std::map<std::string, ModelState> readState(const Node& state) const {
    std::map<std::string, ModelState> states;
    for (const std::size_t c : state.children) {
      const Node& m = node(c);
      if (m.name != "model") continue;
      allowAttributes(m, {"name"});
      ModelState ms;
      if (const Node* pose = only(m, "pose")) ms.pose = poseOf(pose);
      if (const Node* scale = only(m, "scale")) {
        const std::vector<double> s = numbers(*scale, 3);
        if (!(s[0] > 0.0 && s[1] > 0.0 && s[2] > 0.0)) notPlain(*scale, "a scale not above 0");
        ms.scale = Vector3d(s[0], s[1], s[2]);
      }
      for (const std::size_t l : m.children) {
        const Node& link = node(l);
        if (link.name != "link") continue;
        if (const Node* pose = only(link, "pose")) ms.link_poses[nameOf(link)] = poseOf(pose);
      }
      // The module keeps the first state of a name, as its map's emplace does.
      states.emplace(nameOf(m), std::move(ms));
    }
    return states;
  }

  void readWorld(const Node& world) {
    if (attribute(world, "name").empty()) notPlain(world, "a <world> without a name");
    static const std::set<std::string> structural = {"include", "frame", "population", "joint"};
    std::vector<const Node*> models;
    std::set<std::string> names;
    const Node* state = nullptr;
    for (const std::size_t c : world.children) {
      const Node& n = node(c);
      if (structural.count(n.name)) notPlain(n, "<" + n.name + ">");
      if (n.name == "state" && !state) state = &n;
      if (n.name != "model") continue;
      if (!names.insert(nameOf(n)).second) notPlain(n, "a second model of one name");
      models.push_back(&n);
    }
    const auto states = state ? readState(*state) : std::map<std::string, ModelState>{};

    const Node* robot = nullptr;
    for (const Node* m : models) {
      const std::string name = nameOf(*m);
      if (request_.robot_name.empty() ? isDefaultRobot(name) : name == request_.robot_name) {
        robot = m;
        break;
      }
    }
    for (const Node* m : models) {
      const std::string name = nameOf(*m);
      allowAttributes(*m, {"name"});
      const auto it = states.find(name);
      const ModelState* ms = it != states.end() ? &it->second : nullptr;
      const Pose3d model_world = ms && ms->pose ? *ms->pose : poseOf(only(*m, "pose"));
      if (m == robot) {
        out_.has_robot = true;
        out_.start_x_m = model_world.Pos().X();
        out_.start_y_m = model_world.Pos().Y();
        out_.start_yaw_rad = model_world.Rot().Yaw();
      }
      // The robot's links give no obstacle, but SDFormat would still have to accept them.
      readModel(*m, model_world, ms, name, m == robot);
    }
    // After the walk, as the module reports SDFormat's errors before this one.
    if (!request_.robot_name.empty() && !robot) {
      out_.error =
          request_.path + ": no model named '" + request_.robot_name + "' to use as the robot";
    }
  }

  void readModel(const Node& model, const Pose3d& model_world, const ModelState* state,
                 const std::string& label, bool is_robot) {
    static const std::set<std::string> structural = {"include", "model", "frame", "joint"};
    std::set<std::string> link_names;
    std::size_t links = 0;
    for (const std::size_t c : model.children) {
      const Node& link = node(c);
      if (structural.count(link.name)) notPlain(link, "<" + link.name + "> in a model");
      if (link.name != "link") continue;
      ++links;
      allowAttributes(link, {"name"});
      const std::string link_name = nameOf(link);
      if (!link_names.insert(link_name).second) notPlain(link, "a second link of one name");
      Pose3d link_world = compose(model_world, poseOf(only(link, "pose")));
      if (state) {
        const auto it = state->link_poses.find(link_name);
        if (it != state->link_poses.end()) link_world = it->second;
      }
      const Vector3d scale = state ? state->scale : Vector3d(1.0, 1.0, 1.0);
      std::set<std::string> collision_names;
      for (const std::size_t k : link.children) {
        const Node& collision = node(k);
        if (collision.name == "frame") notPlain(collision, "<frame> in a link");
        if (collision.name != "collision") continue;
        allowAttributes(collision, {"name"});
        if (!collision_names.insert(nameOf(collision)).second) {
          notPlain(collision, "a second collision of one name");
        }
        const Pose3d world = compose(link_world, poseOf(only(collision, "pose")));
        readCollision(collision, world, scale, label, is_robot);
      }
    }
    if (links == 0) notPlain(model, "a model without links");
  }

  void readCollision(const Node& collision, const Pose3d& world, const Vector3d& scale,
                     const std::string& label, bool is_robot) {
    const Node* geometry = only(collision, "geometry");
    if (!geometry) notPlain(collision, "a collision without <geometry>");
    if (geometry->children.size() != 1) notPlain(*geometry, "<geometry> without one shape");
    const Node& shape = node(geometry->children.front());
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
    } else if (shape.name != "empty") {
      notPlain(shape, "a <" + shape.name + "> collision");
    }
  }

  const Document& doc_;
  const SdfWorldRequest& request_;
  SdfWorld& out_;
  std::vector<SdfObstacle> obstacles_;
  std::vector<std::string> warnings_;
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
    if (world.error.empty()) walk.finish();
  } catch (const NotPlain& e) {
    if (why) *why = e.why;
    return false;
  }
  out = std::move(world);
  return true;
}

}  // namespace apfm::sim
