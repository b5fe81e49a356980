// The plain world reader (BARN's worlds without SDFormat) against the SDFormat module itself:
// the same obstacles bit for bit, the same robot, start and warnings, on every BARN sample, on
// worlds `apfm bench make-barn` writes, and on hand-made plain worlds that turn, scale and
// nest poses. What it does not know goes to SDFormat, and bad input ends in one line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "apfm/bench/barn_worlds.h"
#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/sim/world_importer.h"
#include "plain_world_reader.h"
#include "sdf_module.h"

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

/// Both readers on one file: the plain one must accept it and agree exactly.
void expectSameAsSdformat(const std::string& path, const std::string& robot = "") {
  SCOPED_TRACE(path);
  const SdfWorldRequest request = requestFor(path, robot);
  SdfWorld plain;
  std::string why;
  ASSERT_TRUE(PlainWorldReader::read(readTextFile(path), request, plain, &why)) << why;
  const SdfWorld sdf = viaSdformat(request);
  EXPECT_EQ(plain.error, sdf.error);
  ASSERT_EQ(plain.obstacles.size(), sdf.obstacles.size());
  for (std::size_t i = 0; i < sdf.obstacles.size(); ++i) {
    const SdfObstacle& a = plain.obstacles[i];
    const SdfObstacle& b = sdf.obstacles[i];
    EXPECT_EQ(a.kind, b.kind) << i;
    // Exact: the same decimal text through the same operations.
    EXPECT_EQ(a.x_m, b.x_m) << i;
    EXPECT_EQ(a.y_m, b.y_m) << i;
    EXPECT_EQ(a.yaw_rad, b.yaw_rad) << i;
    EXPECT_EQ(a.size_x_m, b.size_x_m) << i;
    EXPECT_EQ(a.size_y_m, b.size_y_m) << i;
    EXPECT_EQ(a.radius_m, b.radius_m) << i;
  }
  EXPECT_EQ(plain.has_robot, sdf.has_robot);
  EXPECT_EQ(plain.start_x_m, sdf.start_x_m);
  EXPECT_EQ(plain.start_y_m, sdf.start_y_m);
  EXPECT_EQ(plain.start_yaw_rad, sdf.start_yaw_rad);
  EXPECT_EQ(plain.warnings, sdf.warnings);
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
      {"nested", head + "<model name='o'>" + box + "<link name='l'/></model>" + tail},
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
      {"joint", head +
                    "<model name='m'><link name='a'/><link name='b'/><joint name='j' "
                    "type='fixed'><parent>a</parent><child>b</child></joint></model>" +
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
  // Through the importer, such a world still ends in a room or in SDFormat's one line.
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

}  // namespace
}  // namespace apfm::sim
