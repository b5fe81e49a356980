// The plain world reader (BARN's worlds without SDFormat) against the SDFormat module itself:
// the same obstacles bit for bit, the same robot, start and warnings, on every BARN sample, on
// worlds `apfm bench make-barn` writes, and on hand-made plain worlds that turn, scale and
// nest poses; on the TurtleBot3 worlds and hand-made ones with includes, nested models and
// meshes. What it does not know goes to SDFormat, and bad input ends in one line, the same.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "apfm/bench/barn_worlds.h"
#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/sim/world_importer.h"
#include "plain_world_reader.h"
#include "scoped_env.h"
#include "sdf_module.h"
#include "temp_files.h"

namespace apfm::sim {
namespace {

namespace fs = std::filesystem;

const std::string kBarn = std::string(APFM_SAMPLES_DIR) + "/benchmarks/barn";
const std::string kData = APFM_SIM_TEST_DATA;

SdfWorldRequest requestFor(const std::string& path, const std::string& robot = "") {
  SdfWorldRequest r;
  r.path = path;
  r.lidar_height_m = 0.17;
  r.robot_name = robot;
  return r;
}

SdfWorld viaSdformat(const SdfWorldRequest& request) {
  std::string why;
  const ReadSdfWorldFn read = SdfModule::reader(why);
  EXPECT_NE(read, nullptr) << why;
  SdfWorld world;
  if (read) read(&request, &world);
  return world;
}

/// Every field of two readings, compared exactly: the same decimal text through the same
/// operations.
void expectSameWorld(const SdfWorld& plain, const SdfWorld& sdf) {
  EXPECT_EQ(plain.error, sdf.error);
  ASSERT_EQ(plain.obstacles.size(), sdf.obstacles.size());
  for (std::size_t i = 0; i < sdf.obstacles.size(); ++i) {
    const SdfObstacle& a = plain.obstacles[i];
    const SdfObstacle& b = sdf.obstacles[i];
    EXPECT_EQ(a.kind, b.kind) << i;
    EXPECT_EQ(a.x_m, b.x_m) << i;
    EXPECT_EQ(a.y_m, b.y_m) << i;
    EXPECT_EQ(a.yaw_rad, b.yaw_rad) << i;
    EXPECT_EQ(a.size_x_m, b.size_x_m) << i;
    EXPECT_EQ(a.size_y_m, b.size_y_m) << i;
    EXPECT_EQ(a.radius_m, b.radius_m) << i;
    ASSERT_EQ(a.paths.size(), b.paths.size()) << i;
    for (std::size_t k = 0; k < a.paths.size(); ++k) {
      EXPECT_EQ(a.paths[k].closed, b.paths[k].closed) << i << " " << k;
      EXPECT_EQ(a.paths[k].xy_m, b.paths[k].xy_m) << i << " " << k;
    }
  }
  EXPECT_EQ(plain.has_robot, sdf.has_robot);
  EXPECT_EQ(plain.start_x_m, sdf.start_x_m);
  EXPECT_EQ(plain.start_y_m, sdf.start_y_m);
  EXPECT_EQ(plain.start_yaw_rad, sdf.start_yaw_rad);
  EXPECT_EQ(plain.warnings, sdf.warnings);
}

/// Both readers on one file: the plain one must accept it and agree exactly.
void expectSameAsSdformat(const std::string& path, const std::string& robot = "") {
  SCOPED_TRACE(path);
  const SdfWorldRequest request = requestFor(path, robot);
  SdfWorld plain;
  std::string why;
  ASSERT_TRUE(PlainWorldReader::read(readTextFile(path), request, plain, &why)) << why;
  expectSameWorld(plain, viaSdformat(request));
}

/// The importer's way: the plain reader when it takes the file, else the module. `plain` says
/// which it was.
SdfWorld viaImporter(const SdfWorldRequest& request, bool& plain, std::string& why) {
  SdfWorld world;
  plain = PlainWorldReader::read(readTextFile(request.path), request, world, &why);
  return plain ? world : viaSdformat(request);
}

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("apfm_plain_world_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string writeScratch(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

TEST(PlainWorld, EveryBarnSampleAsSdformatReadsIt) {
  int worlds = 0;
  for (const auto& entry : fs::directory_iterator(kBarn)) {
    if (entry.path().extension() != ".world") continue;
    expectSameAsSdformat(entry.path().string());
    ++worlds;
  }
  EXPECT_EQ(worlds, 12);
}

TEST(PlainWorld, MakeBarnWorldsAsSdformatReadsThem) {
  // The cylinders of two samples, then variants as `apfm bench make-barn` makes them (mirrored,
  // cylinders moved), written by the same function the command uses.
  // SDFormat takes seconds a world: three worlds, both kinds of variant.
  for (const auto& [name, variants] : std::vector<std::pair<std::string, std::vector<int>>>{
           {"world_0", {1, 2}}, {"world_275", {3}}}) {
    const ImportedWorld source = importWorld(kBarn + "/" + name + ".world", Parameters{});
    bench::BarnLayout layout;
    for (const auto& shape : source.room.obstacles()) {
      layout.cylinders_m.push_back(shape->boundingCircle().center_m);
    }
    for (const int variant : variants) {
      const std::string path =
          writeScratch(name + "_" + std::to_string(variant) + ".world",
                       bench::barnWorldSdf(bench::barnVariant(layout, variant, 1)));
      expectSameAsSdformat(path);
    }
  }
}

TEST(PlainWorld, TurnedScaledAndNestedPosesAsSdformatReadsThem) {
  // A robot, boxes turned about every axis, link and collision poses under the model's, a
  // state that moves and scales models and sets a link's pose, spheres cut at the plane, a
  // plane, an empty collision, shapes below and above the LiDAR's plane; SDF 1.6 and 1.9.
  for (const std::string version : {"1.6", "1.9"}) {
    const std::string text = "<?xml version='1.0'?>\n<sdf version='" + version + R"('>
<world name='w'>
  <model name='ground_plane'><static>1</static><link name='link'>
    <collision name='collision'><geometry><plane><normal>0 0 1</normal></plane></geometry></collision>
  </link></model>
  <model name='turtlebot3_waffle_pi'><pose>1 2 0 0 0 -2.5</pose><link name='base'>
    <collision name='c'><geometry><box><size>0.3 0.3 0.2</size></box></geometry></collision>
  </link></model>
  <model name='tilted'><pose frame=''>3 -1 0.4 0.3 -0.2 2.9</pose>
    <link name='a'><pose>0.5 0.25 0.1 0.1 0.2 -0.7</pose>
      <collision name='box'><pose>0.1 -0.3 0 0 0 1.3</pose>
        <geometry><box><size>1.5 0.4 0.8</size></box></geometry></collision>
      <collision name='drum'><pose>-0.4 0 0 0.05 0 0</pose>
        <geometry><cylinder><radius>0.3</radius><length>0.6</length></cylinder></geometry></collision>
      <collision name='nothing'><geometry><empty/></geometry></collision>
      <visual name='v'><geometry><mesh><uri>model://nowhere/m.dae</uri></mesh></geometry></visual>
    </link>
    <link name='b'><pose>-1 1 0 0 0 3.14159265358979</pose>
      <collision name='ball'><pose>0 0 0.2 0 0 0</pose><geometry><sphere><radius>0.1</radius></sphere></geometry></collision>
      <collision name='high'><pose>0 0 3 0 0 0</pose><geometry><box><size>1 1 1</size></box></geometry></collision>
    </link>
  </model>
  <model name='crate'><pose>-4 -4 0.5 0 0 0</pose><link name='link'>
    <collision name='collision'><geometry><box><size>1 2 1</size></box></geometry></collision>
  </link><link name='lid'><pose>0 0 0.2 0 0 0.4</pose>
    <collision name='collision'><geometry><box><size>0.5 0.5 0.1</size></box></geometry></collision>
  </link></model>
  <model name='drum'><pose>6 6 0.5 0 0 0</pose><link name='link'>
    <collision name='collision'><geometry><cylinder><radius>0.5</radius><length>1</length></cylinder></geometry></collision>
  </link></model>
  <state world_name='w'>
    <model name='crate'><pose>2 1 0.5 0 0 0.7853981633974483</pose><scale>0.5 0.25 1</scale>
      <link name='link'><pose>2 1 0.5 0 0 0.7853981633974483</pose></link></model>
    <model name='drum'><scale>0.6 0.6 1</scale></model>
    <model name='turtlebot3_waffle_pi'><pose>0.5 -0.25 0.01 0 0 1.5707963267948966</pose></model>
  </state>
</world></sdf>
)";
    expectSameAsSdformat(writeScratch("varied_" + version + ".sdf", text));
  }
  for (const char* name : {"state_world.sdf", "corners_world.sdf"}) {
    const std::string path = kData + "/" + name;
    SdfWorld plain;
    if (PlainWorldReader::read(readTextFile(path), requestFor(path), plain)) {
      expectSameAsSdformat(path);
    }
  }
}

TEST(PlainWorld, ARobotNamedButAbsentIsTheModulesError) {
  const std::string path = kBarn + "/world_0.world";
  SdfWorld plain;
  ASSERT_TRUE(PlainWorldReader::read(readTextFile(path), requestFor(path, "jackal"), plain));
  EXPECT_EQ(plain.error, viaSdformat(requestFor(path, "jackal")).error);
  EXPECT_THAT(plain.error, testing::HasSubstr("no model named 'jackal'"));
}

TEST(PlainWorld, WhatItDoesNotKnowGoesToSdformat) {
  const std::string head = "<sdf version='1.6'><world name='w'>";
  const std::string box =
      "<model name='m'><link name='l'><collision name='c'><geometry><box><size>1 1 1</size>"
      "</box></geometry></collision></link></model>";
  const std::string tail = "</world></sdf>";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"include", head + "<include><uri>model://sun</uri></include>" + box + tail},
      {"mesh", head +
                   "<model name='m'><link name='l'><collision name='c'><geometry><mesh><uri>x.dae"
                   "</uri></mesh></geometry></collision></link></model>" +
                   tail},
      {"nested frame", head + "<model name='o'>" + box + "<frame name='f'/></model>" + tail},
      {"file include", head + "<include><uri>file:///nowhere/m</uri></include>" + box + tail},
      {"relative_to", head +
                          "<model name='m'><pose relative_to='x'>0 0 0 0 0 0</pose><link "
                          "name='l'/></model>" +
                          tail},
      {"degrees", head +
                      "<model name='m'><pose degrees='true'>0 0 0 0 0 90</pose><link "
                      "name='l'/></model>" +
                      tail},
      {"version", "<sdf version='1.4'><world name='w'>" + box + tail},
      {"five numbers",
       head + "<model name='m'><pose>0 0 0 0 0</pose><link name='l'/></model>" + tail},
      {"hex", head + "<model name='m'><pose>0x1 0 0 0 0 0</pose><link name='l'/></model>" + tail},
      {"twin", head + box + box + tail},
      {"no link", head + "<model name='m'/>" + tail},
      {"urdf", "<robot name='r'><link name='l'/></robot>"},
      {"broken", head + box},
      {"doctype", "<!DOCTYPE sdf [<!ENTITY a 'b'>]>" + head + box + tail},
      {"gearbox joint", head +
                            "<model name='m'><link name='a'/><link name='b'/><joint name='j' "
                            "type='gearbox'><parent>a</parent><child>b</child></joint></model>" +
                            tail},
  };
  for (const auto& [what, text] : cases) {
    SdfWorld out;
    out.warnings.push_back("untouched");
    std::string why;
    EXPECT_FALSE(PlainWorldReader::read(text, requestFor("w.sdf"), out, &why)) << what;
    EXPECT_FALSE(why.empty()) << what;
    EXPECT_EQ(out.warnings, std::vector<std::string>{"untouched"}) << what;
  }
  // Through the importer, a world of nested models (now plain) still ends in its room.
  const std::string nested = writeScratch(
      "nested.sdf", head + "<model name='o'>" + box + "<link name='l'/></model>" + tail);
  EXPECT_EQ(importWorld(nested, Parameters{}).room.obstacles().size(), 1u);
}

TEST(PlainWorld, DamagedBarnWorldsEndInOneLineNamingTheFile) {
  const std::string text = readTextFile(kBarn + "/world_0.world");
  const std::vector<std::string> damaged = {
      text.substr(0, text.size() / 2),                               // cut in the middle
      std::string(text).replace(text.find("0.075000"), 8, "0.07x"),  // a number that is not
      std::string(text).replace(text.find("<state"), 6, "<stat"),    // mismatched tags
  };
  for (std::size_t i = 0; i < damaged.size(); ++i) {
    const std::string path = writeScratch("damaged_" + std::to_string(i) + ".world", damaged[i]);
    try {
      (void)importWorld(path, Parameters{});
      // A number SDFormat's stream reads in part is its business: it may take the world.
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path, 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

const std::string kTurtleBot3 = std::string(APFM_SAMPLES_DIR) + "/worlds/turtlebot3/worlds";

/// The seven TurtleBot3 worlds and the paper's, through both readers: the same, and plain.
/// `house_warnings`: how many the house gives in this test's environment.
void expectSamplesAsSdformatReadsThem(std::size_t house_warnings) {
  std::vector<std::string> worlds = {std::string(APFM_SAMPLES_DIR) +
                                     "/worlds/obstacle_avoidance.sdf"};
  for (const auto& entry : fs::directory_iterator(kTurtleBot3)) worlds.push_back(entry.path());
  std::sort(worlds.begin(), worlds.end());
  ASSERT_EQ(worlds.size(), 8u);
  for (const std::string& path : worlds) {
    SCOPED_TRACE(path);
    bool plain = false;
    std::string why;
    const SdfWorld world = viaImporter(requestFor(path), plain, why);
    expectSameWorld(world, viaSdformat(requestFor(path)));
    EXPECT_TRUE(world.error.empty()) << world.error;
    // The house is the world the plain reader's includes and meshes are for; the TurtleBot3
    // world's model is SDF 1.5; the paper world's robot has joints.
    EXPECT_TRUE(plain) << why;
    if (path.find("turtlebot3_house") != std::string::npos) {
      EXPECT_EQ(world.obstacles.size(), 60u);
      EXPECT_EQ(world.warnings.size(), house_warnings);
    }
  }
}

TEST(PlainWorld, TurtleBot3WorldsAndThePaperWorldAsSdformatReadsThem) {
  // No Fuel cache: the ground plane and sun are the warnings they are for a user without one.
  test::Env env;
  test::TempDir home;
  env.set("HOME", home.file("home"));
  expectSamplesAsSdformatReadsThem(2);
}

/// A model folder: model.config naming model.sdf (of `version`).
void writeModel(const fs::path& dir, const std::string& sdf, const std::string& version = "1.7") {
  fs::create_directories(dir);
  std::ofstream(dir / "model.config")
      << "<?xml version=\"1.0\"?><model><name>m</name><sdf version=\"" + version +
             "\">model.sdf</sdf></model>";
  std::ofstream(dir / "model.sdf") << sdf;
}

TEST(PlainWorld, TurtleBot3WorldsWithAFuelCacheAsSdformatReadsThem) {
  // Fuel's Ground Plane (a model with a plane) and Sun (a light) in the cache, as a Gazebo
  // user has them.
  test::Env env;
  test::TempDir dir;
  env.set("HOME", dir.path().string());
  const fs::path models = dir.path() / ".gz/fuel/fuel.gazebosim.org/openrobotics/models";
  writeModel(models / "ground plane" / "1",
             "<?xml version='1.0'?>\n<sdf version='1.6'><model name='ground_plane'><static>true"
             "</static><link name='link'><collision name='collision'><geometry><plane><normal>0 0 "
             "1</normal><size>100 100</size></plane></geometry></collision></link></model></sdf>",
             "1.6");
  writeModel(models / "sun" / "1",
             "<?xml version='1.0'?>\n<sdf version='1.6'><light type='directional' name='sun'>"
             "<cast_shadows>true</cast_shadows><pose>0 0 10 0 0 0</pose><diffuse>0.8 0.8 0.8 1"
             "</diffuse><specular>0.2 0.2 0.2 1</specular><attenuation><range>1000</range>"
             "<constant>0.9</constant><linear>0.01</linear><quadratic>0.001</quadratic>"
             "</attenuation><direction>-0.5 0.1 -0.9</direction></light></sdf>",
             "1.6");
  expectSamplesAsSdformatReadsThem(1);  // the ground plane's plane
}

std::string modelSdf(const std::string& version, const std::string& name, const std::string& body) {
  return "<?xml version='1.0'?>\n<sdf version='" + version + "'><model name='" + name + "'>" +
         body + "</model></sdf>\n";
}

std::string linkSdf(const std::string& name, const std::string& pose, const std::string& geometry,
                    const std::string& collision_pose = "0 0 0 0 0 0") {
  return "<link name='" + name + "'><pose>" + pose + "</pose><collision name='c_" + name +
         "'><pose>" + collision_pose + "</pose><geometry>" + geometry +
         "</geometry></collision></link>";
}

std::string meshSdf(const std::string& uri, const std::string& scale = "") {
  return "<mesh><uri>" + uri + "</uri>" + (scale.empty() ? "" : "<scale>" + scale + "</scale>") +
         "</mesh>";
}

const std::string kBox = "<box><size>0.4 0.3 0.5</size></box>";
const std::string kDrum = "<cylinder><radius>0.2</radius><length>0.6</length></cylinder>";

/// Model folders the hand-made worlds include: "props" (SDF 1.6: two Collada meshes of the
/// TurtleBot3 house, one scaled and turned, a nested model turned about every axis holding a
/// nested include renamed and moved), "crate" (a box, SDF 1.9) and a Fuel model "drum" (SDF
/// 1.5).
void writeProps(const fs::path& dir) {
  const std::string house =
      std::string(APFM_SAMPLES_DIR) + "/worlds/turtlebot3/models/turtlebot3_house";
  fs::create_directories(dir / "props" / "meshes");
  fs::copy_file(house + "/cafe_table/meshes/cafe_table.dae", dir / "props/meshes/table.dae");
  fs::copy_file(house + "/mailbox/meshes/mailbox.dae", dir / "props/meshes/mailbox.dae");
  writeModel(dir / "crate", modelSdf("1.9", "crate", linkSdf("l", "0 0 0.25 0 0 0.3", kBox)),
             "1.9");
  writeModel(dir / "props",
             modelSdf("1.6", "props",
                      "<pose frame=''>0.5 -0.5 0 0 0 0.2</pose>" +
                          linkSdf("table", "1 0 0 0 0 0.7",
                                  meshSdf("model://props/meshes/table.dae", "0.5 0.8 0.7"),
                                  "0.1 0.2 0 0 0 -0.4") +
                          linkSdf("mailbox", "-1 0.5 0 0 0 2.1",
                                  meshSdf("model://props/meshes/mailbox.dae")) +
                          "<model name='shelf'><pose>0 2 0.1 0.02 -0.03 1.1</pose>" +
                          linkSdf("board", "0.3 0 0 0 0 0.4", kBox, "0 0.1 0.05 0 0 0") +
                          "<include><uri>model://crate</uri><name>boxed</name>"
                          "<pose>0.5 0.5 0 0 0 -0.6</pose></include>"
                          "<model name='inner'><pose>-0.4 0.2 0 0 0 2.5</pose>" +
                          linkSdf("pole", "0.1 0 0 0 0 0", kDrum) + "</model></model>"),
             "1.6");
  writeModel(dir / "cache/fuel.gazebosim.org/openrobotics/models/drum/2",
             modelSdf("1.5", "drum", linkSdf("l", "0 0 0.3 0 0 0", kDrum)), "1.5");
}

/// writeProps() in a folder of the test's own, with no Fuel cache but the folder's.
struct PropsFolder {
  PropsFolder() {
    writeProps(dir.path());
    env.set("HOME", dir.file("home"));
    env.set("GZ_FUEL_CACHE_PATH", dir.file("cache"));
  }
  test::Env env;
  test::TempDir dir;
};

std::string worldSdf(const std::string& version, const std::string& body) {
  return "<?xml version='1.0'?>\n<sdf version='" + version + "'><world name='w'>" + body +
         "</world></sdf>\n";
}

TEST(PlainWorld, IncludesNestedModelsAndMeshesAsSdformatReadsThem) {
  const PropsFolder props;
  const test::TempDir& dir = props.dir;
  const std::string body =
      "<include><uri>https://fuel.gazebosim.org/1.0/OpenRobotics/models/Ground Plane</uri>"
      "</include>"
      "<include><uri>model://props</uri><name>props_a</name><pose>2 1 0 0 0 0.9</pose>"
      "<static>true</static></include>"
      "<include><uri>model://props</uri><name>props_b</name><pose>-3 -2 0 0 0 -2.2</pose>"
      "</include>"
      "<include><uri>model://props</uri></include>"
      "<include><uri>https://fuel.gazebosim.org/1.0/OpenRobotics/models/Drum</uri>"
      "<pose>4 -4 0 0 0 0</pose><plugin name='p' filename='libp.so'/></include>"
      "<model name='holder'><pose>1 -3 0 0 0 1.3</pose>" +
      linkSdf("base", "0 0 0 0 0 0", kBox) +
      "<include><uri>model://crate</uri><name>inner</name><pose>0.6 0 0 0 0 0.5</pose></include>"
      "<model name='deep'><pose>0 1 0 0.1 0 0.4</pose><include><uri>https://fuel.gazebosim.org/"
      "1.0/openrobotics/models/drum/2</uri></include></model></model>"
      "<model name='turtlebot3_burger'><pose>-1 -1 0 0 0 0.3</pose>" +
      linkSdf("base", "0 0 0 0 0 0", meshSdf("model://props/meshes/nothing_needed.dae")) +
      "</model>"
      "<state world_name='w'><model name='props_b'><pose>-3 -2.5 0 0 0 -2</pose>"
      "<scale>1.5 0.7 1</scale></model></state>";
  for (const std::string version : {"1.6", "1.8"}) {
    const std::string path = dir.write("w" + version + ".sdf", worldSdf(version, body));
    SCOPED_TRACE(path);
    SdfWorld plain;
    std::string why;
    ASSERT_TRUE(PlainWorldReader::read(readTextFile(path), requestFor(path), plain, &why)) << why;
    const SdfWorld sdf = viaSdformat(requestFor(path));
    expectSameWorld(plain, sdf);
    EXPECT_TRUE(sdf.error.empty()) << sdf.error;
    std::size_t meshes = 0;
    for (const SdfObstacle& o : sdf.obstacles) meshes += o.kind == SdfObstacle::Kind::kPolyline;
    EXPECT_EQ(meshes, 6u);               // two meshes in each of three props
    EXPECT_EQ(sdf.warnings.size(), 1u);  // the ground plane
    EXPECT_TRUE(sdf.has_robot);
  }
}

/// A joint of `type` from link `parent` to `child`, with `axis` (its content) when given.
std::string joint(const std::string& type, const std::string& parent, const std::string& child,
                  const std::string& axis = "") {
  return "<joint name='" + type + "_" + parent + "_" + child + "' type='" + type + "'><parent>" +
         parent + "</parent><child>" + child + "</child><pose>0 0.1 0.02 -1.57 0 0</pose>" +
         (axis.empty() ? "" : "<axis>" + axis + "</axis>") + "</joint>";
}

/// A model "m" of two turned links, a and b, and `joints`.
std::string twoLinks(const std::string& joints) {
  return "<model name='m'><pose>1 1 0 0 0 0.4</pose>" + linkSdf("a", "0.2 0 0 0 0 0.3", kBox) +
         linkSdf("b", "0 0.5 0 0 0 -1", kDrum) + joints + "</model>";
}

/// Joints as the paper world's robot has them: fixed, revolute with an axis and its limits and
/// dynamics, continuous, prismatic, ball, and a fixed one with an axis.
const std::string kJoints =
    joint("revolute", "a", "b",
          "<xyz>0 0 1</xyz><limit><lower>-1e+16</lower><upper>1e+16</upper></limit>"
          "<dynamics><spring_reference>0</spring_reference><damping>0.1</damping></dynamics>") +
    joint("fixed", "b", "a", "<xyz>0 0 1</xyz>") + joint("continuous", "a", "b") +
    joint("ball", "b", "a") +
    "<joint name='p' type='prismatic'><parent>a</parent><child>b</child>"
    "<axis><xyz>1 0 0</xyz></axis></joint>";

TEST(PlainWorld, BadIncludesAndMeshesEndAsTheModuleEndsThem) {
  const PropsFolder props;
  const test::TempDir& dir = props.dir;
  writeModel(dir.path() / "nomesh",
             modelSdf("1.8", "nomesh",
                      linkSdf("l", "0 0 0 0 0 0", meshSdf("model://props/meshes/gone.dae"))));
  writeModel(
      dir.path() / "elsewhere",
      modelSdf("1.8", "elsewhere", linkSdf("l", "0 0 0 0 0 0", meshSdf("model://nowhere/m.dae"))));
  fs::create_directories(dir.path() / "junk/meshes");
  std::ofstream(dir.path() / "junk/meshes/junk.dae") << "<COLLADA>not a mesh";
  writeModel(dir.path() / "junk",
             modelSdf("1.8", "junk",
                      linkSdf("l", "0 0 0 0 0 0", meshSdf("model://junk/meshes/junk.dae"))));
  writeModel(dir.path() / "above",
             modelSdf("1.8", "above",
                      linkSdf("l", "0 0 0 0 0 0", meshSdf("model://above/statue_above.obj"))));
  fs::copy_file(kData + "/statue_above.obj", dir.path() / "above/statue_above.obj");
  writeModel(dir.path() / "bomb",
             "<?xml version='1.0'?>\n<!DOCTYPE sdf [<!ENTITY a 'aaaa'>]>\n<sdf version='1.8'>"
             "<model name='&a;'>" +
                 linkSdf("l", "0 0 0 0 0 0", kBox) + "</model></sdf>");
  fs::create_directories(dir.path() / "noconfig");
  std::ofstream(dir.path() / "noconfig/model.sdf")
      << modelSdf("1.8", "noconfig", linkSdf("l", "0 0 0 0 0 0", kBox));
  writeModel(dir.path() / "light",
             "<?xml version='1.0'?><sdf version='1.8'><light name='lamp' type='point'/></sdf>");
  writeModel(
      dir.path() / "old",
      modelSdf("1.5", "old",
               linkSdf("l", "0 0 0 0 0 0", kBox) + "<model name='n'><pose>1 0 0 0 0 0.5</pose>" +
                   linkSdf("l", "0 0 0 0 0 0", kBox) + "</model>"),
      "1.5");
  // Nested far deeper than a world author would: left to SDFormat, never the walk's stack.
  std::string deep = linkSdf("l", "0 0 0 0 0 0", kBox);
  for (int i = 0; i < 200; ++i) {
    deep = "<model name='d" + std::to_string(i) + "'><pose>0.01 0 0 0 0 0.01</pose>" + deep +
           "</model>";
  }
  writeModel(dir.path() / "deep", modelSdf("1.8", "deep", deep));
  writeModel(dir.path() / "oddlight",
             "<?xml version='1.0'?><sdf version='1.8'><light name='lamp' type='point'>"
             "<glow>1</glow></light></sdf>");
  writeModel(dir.path() / "loop",
             modelSdf("1.8", "loop", "<include><uri>model://loop</uri></include>"));

  const auto inc = [](const std::string& uri, const std::string& more = "") {
    return "<include><uri>" + uri + "</uri>" + more + "</include>";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"a mesh file not there", inc("model://nomesh")},
      {"a mesh's model not there", inc("model://elsewhere")},
      {"a mesh Assimp does not read", inc("model://junk")},
      {"a mesh cut before a bad one", inc("model://props") + inc("model://junk")},
      {"a mesh above the plane", inc("model://above")},
      {"a model not there", inc("model://props") + inc("model://nowhere")},
      {"an entity in an included file", inc("model://bomb")},
      {"a model folder without model.config", inc("model://noconfig")},
      {"an included light SDFormat takes", inc("model://light")},
      {"an included light renamed", inc("model://light", "<name>lamp2</name>")},
      {"an included light of an unknown kind", inc("model://oddlight")},
      {"a light included in a model",
       "<model name='m'>" + linkSdf("l", "0 0 0 0 0 0", kBox) + inc("model://light") + "</model>"},
      {"a model including itself", inc("model://loop")},
      {"a nested model in an SDF 1.5 file", inc("model://old")},
      {"models nested 200 deep", inc("model://deep")},
      {"two includes of one name", inc("model://crate") + inc("model://crate")},
      {"a name override clashing",
       inc("model://props", "<name>crate</name>") + inc("model://crate")},
      {"an include merged", "<include merge='true'><uri>model://crate</uri></include>"},
      {"a nested model and a link of one name",
       "<model name='m'>" + linkSdf("x", "0 0 0 0 0 0", kBox) + "<model name='x'>" +
           linkSdf("y", "0 0 0 0 0 0", kBox) + "</model></model>"},
      {"an include pose relative to a frame",
       inc("model://crate", "<pose relative_to='world'>1 0 0 0 0 0</pose>")},
      {"a mesh with a submesh",
       "<model name='m'>" +
           linkSdf("l", "0 0 0 0 0 0",
                   "<mesh><uri>model://props/meshes/table.dae</uri><submesh>"
                   "<name>a</name></submesh></mesh>") +
           "</model>"},
      {"joints SDFormat takes", twoLinks(kJoints)},
      {"joints SDFormat takes, in a nested model",
       "<model name='o'>" + linkSdf("l", "0 0 0 0 0 0", kBox) + twoLinks(kJoints) + "</model>"},
      {"a joint to a link not there", twoLinks(joint("fixed", "a", "c"))},
      {"a joint to the world", twoLinks(joint("fixed", "world", "b"))},
      {"a joint from a link to itself", twoLinks(joint("revolute", "a", "a"))},
      {"a joint named as a link", twoLinks("<joint name='a' type='fixed'><parent>a</parent>"
                                           "<child>b</child></joint>")},
      {"a screw joint", twoLinks(joint("screw", "a", "b"))},
      {"an axis of length 0", twoLinks(joint("revolute", "a", "b", "<xyz>0 0 0</xyz>"))},
      {"an axis in another frame",
       twoLinks(joint("revolute", "a", "b", "<xyz expressed_in='b'>0 0 1</xyz>"))},
      {"a limit that is no number",
       twoLinks(joint("revolute", "a", "b", "<limit><lower>low</lower></limit>"))},
  };
  for (const auto& [what, body] : cases) {
    for (const std::string robot : {"", "turtlebot3_burger"}) {
      SCOPED_TRACE(what + (robot.empty() ? "" : ", robot named but absent"));
      const std::string path = dir.write("bad.sdf", worldSdf("1.8", body));
      bool plain = false;
      std::string why;
      const SdfWorld world = viaImporter(requestFor(path, robot), plain, why);
      expectSameWorld(world, viaSdformat(requestFor(path, robot)));
      // The mesh faults are the plain reader's own now (the cut is the module's).
      const bool own = (what.rfind("a mesh", 0) == 0 && what != "a mesh with a submesh") ||
                       what.rfind("joints SDFormat takes", 0) == 0 ||
                       what == "an included light SDFormat takes";
      EXPECT_EQ(plain, own) << why;
      if (!world.error.empty()) {
        // The world, or the included file the fault is in.
        EXPECT_EQ(world.error.rfind(dir.path().string(), 0), 0u) << world.error;
        EXPECT_EQ(world.error.find('\n'), std::string::npos) << world.error;
      }
    }
  }
}

TEST(PlainWorld, AModelFolderNamedWithAColonIsLeftToSdformat) {
  // SDFormat's own search cannot hold such a folder and may find the model further on.
  const PropsFolder props;
  const test::TempDir& dir = props.dir;
  writeModel(dir.path() / "odd:folder" / "crate",
             modelSdf("1.8", "crate", linkSdf("l", "0 0 0.25 0 0 0", kDrum)));
  const std::string path =
      dir.write("w.sdf", worldSdf("1.8", "<include><uri>model://crate</uri></include>"));
  SdfWorldRequest request = requestFor(path);
  SdfWorld plain;
  std::string why;
  EXPECT_TRUE(PlainWorldReader::read(readTextFile(path), request, plain, &why)) << why;
  request.model_paths = {(dir.path() / "odd:folder").string()};
  EXPECT_FALSE(PlainWorldReader::read(readTextFile(path), request, plain, &why));
  EXPECT_THAT(why, testing::HasSubstr("':'"));
}

}  // namespace
}  // namespace apfm::sim
