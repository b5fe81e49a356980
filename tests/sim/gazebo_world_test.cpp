// Gazebo worlds as users have them: model URIs and their search order, the Fuel cache, missing
// models, nested and self-including models, and mesh collisions cut by the LiDAR's plane. Every
// fixture is written by the test into its own folder.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include "../support/address_limit.h"
#include "apfm/sim/box.h"
#include "apfm/sim/lidar.h"
#include "apfm/sim/polyline.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/world_importer.h"
#include "apfm/sim/world_sample.h"
#include "scoped_env.h"
#include "temp_files.h"

namespace apfm::sim {
namespace {

namespace fs = std::filesystem;
using test::Env;
using test::errorOf;
using test::TempDir;
using testing::HasSubstr;

std::string worldXml(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\">\n<world name=\"w\">\n" + body +
         "\n</world>\n</sdf>\n";
}

std::string include(const std::string& uri, const std::string& extra = "") {
  return "<include><uri>" + uri + "</uri>" + extra + "</include>";
}

/// A static box of `side` metres (0.5 m tall, standing on the floor) in a model of its own.
std::string boxModelSdf(const std::string& name, double side, const std::string& more = "") {
  return "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\"><model name=\"" + name +
         "\"><static>true</static><link name=\"l\"><collision name=\"c\"><pose>0 0 0.25 0 0 "
         "0</pose><geometry><box><size>" +
         std::to_string(side) + " " + std::to_string(side) +
         " 0.5</size></box></geometry></collision></link>" + more + "</model></sdf>\n";
}

std::string meshModelSdf(const std::string& name, const std::string& uri,
                         const std::string& scale = "1 1 1",
                         const std::string& pose = "0 0 0 0 0 0") {
  return "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\"><model name=\"" + name +
         "\"><static>true</static><link name=\"l\"><collision name=\"c\"><pose>" + pose +
         "</pose><geometry><mesh><uri>" + uri + "</uri><scale>" + scale +
         "</scale></mesh></geometry></collision></link></model></sdf>\n";
}

/// A model folder as Gazebo has them: model.config naming model.sdf.
void writeModel(const fs::path& dir, const std::string& sdf) {
  fs::create_directories(dir);
  std::ofstream(dir / "model.config")
      << "<?xml version=\"1.0\"?><model><name>m</name><sdf version=\"1.7\">model.sdf</sdf></model>";
  std::ofstream(dir / "model.sdf") << sdf;
}

const Box& onlyBox(const ImportedWorld& w) {
  EXPECT_EQ(w.room.obstacles().size(), 1u);
  const auto* box = dynamic_cast<const Box*>(w.room.obstacles().at(0).get());
  EXPECT_NE(box, nullptr);
  return *box;
}

/// A model "crate" (a box of `side` metres) in `folder`.
void writeCrate(const fs::path& folder, double side) {
  writeModel(folder / "crate", boxModelSdf("crate", side));
}

/// The side of the one box `world` holds, read with `model_paths` first.
double crateWidth(const std::string& world, const std::vector<std::string>& model_paths = {}) {
  return onlyBox(importWorld(world, Parameters{}, "", model_paths)).widthM();
}

TEST(GazeboWorld, ModelPathsComeFirstThenEachVariableInOrder) {
  Env env;
  TempDir dir;
  const fs::path a = dir.path() / "a", b = dir.path() / "b", c = dir.path() / "c";
  writeCrate(a, 0.1);
  writeCrate(b, 0.2);
  writeCrate(c, 0.3);
  const std::string world = dir.write("w.sdf", worldXml(include("model://crate")));

  // The environment lists are colon-separated; a folder without the model is passed over.
  env.set("GAZEBO_MODEL_PATH", (dir.path() / "none").string() + ":" + b.string());
  EXPECT_NEAR(crateWidth(world, {a.string()}), 0.1, 1e-12);
  EXPECT_NEAR(crateWidth(world), 0.2, 1e-12);
  for (const char* name : {"GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH"}) {
    Env only;
    only.set(name, a.string());
    only.set("GAZEBO_MODEL_PATH", (dir.path() / "none").string());
    EXPECT_NEAR(crateWidth(world), 0.1, 1e-12) << name;
  }
  {
    Env only;
    only.set("SDF_PATH", c.string());
    EXPECT_NEAR(crateWidth(world), 0.3, 1e-12);
  }
}

// SDFormat itself looks in $SDF_PATH (and the working directory) before it asks a reader's
// callback: the same model in $SDF_PATH and in a folder that comes before it must not win.
TEST(GazeboWorld, SdfPathComesAfterTheOtherPlacesAndBeforeTheWorldsFolder) {
  Env env;
  TempDir dir;
  const fs::path a = dir.path() / "a", b = dir.path() / "b", d = dir.path() / "d";
  writeCrate(a, 0.1);
  writeCrate(b, 0.2);
  writeCrate(d, 0.4);
  fs::create_directories(dir.path() / "worlds");
  writeCrate(dir.path() / "worlds", 0.5);
  const std::string world = dir.write("worlds/w.sdf", worldXml(include("model://crate")));
  env.set("SDF_PATH", d.string());
  EXPECT_NEAR(crateWidth(world, {a.string()}), 0.1, 1e-12);
  for (const char* name :
       {"GAZEBO_MODEL_PATH", "GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH"}) {
    Env only;
    only.set("SDF_PATH", d.string());
    only.set(name, b.string());
    EXPECT_NEAR(crateWidth(world), 0.2, 1e-12) << name;
  }
  EXPECT_NEAR(crateWidth(world), 0.4, 1e-12);
  {
    Env none;
    EXPECT_NEAR(crateWidth(world), 0.5, 1e-12);
  }
  // A model nested in an included model is looked up in the same order.
  writeModel(a / "shelf",
             boxModelSdf("shelf", 0.05, "<include><uri>model://crate</uri></include>"));
  writeModel(d / "shelf",
             boxModelSdf("shelf", 0.05, "<include><uri>model://crate</uri></include>"));
  const std::string nested = dir.write("worlds/n.sdf", worldXml(include("model://shelf")));
  const ImportedWorld w = importWorld(nested, Parameters{}, "", {a.string()});
  ASSERT_EQ(w.room.obstacles().size(), 2u);
  double widths = 0.0;
  for (const auto& o : w.room.obstacles()) widths += dynamic_cast<const Box&>(*o).widthM();
  EXPECT_NEAR(widths, 0.05 + 0.1, 1e-12);
}

TEST(GazeboWorld, TheWorldsFolderItsModelsSubfolderAndItsModelsNeighbour) {
  Env env;
  TempDir dir;
  fs::create_directories(dir.path() / "worlds");
  const std::string world = dir.write("worlds/w.world", worldXml(include("model://crate")));
  writeCrate(dir.path() / "models", 0.3);
  EXPECT_NEAR(crateWidth(world), 0.3, 1e-12);
  writeCrate(dir.path() / "worlds" / "models", 0.2);
  EXPECT_NEAR(crateWidth(world), 0.2, 1e-12);
  writeCrate(dir.path() / "worlds", 0.1);
  EXPECT_NEAR(crateWidth(world), 0.1, 1e-12);
}

TEST(GazeboWorld, FileUrisPathsNameAndPoseOverridesAndStatic) {
  Env env;
  TempDir dir;
  writeCrate(dir.path() / "lib", 0.2);
  const std::string abs = (dir.path() / "lib" / "crate").string();
  const std::string world = dir.write(
      "w.sdf",
      worldXml(include("file://" + abs,
                       "<name>left</name><pose>1 2 0 0 0 0.5</pose><static>false</static>") +
               include(abs, "<name>mid</name><pose>0 3 0 0 0 0</pose>") +
               include("lib/crate", "<name>right</name><pose>-1 -2 0 0 0 0</pose>")));
  const ImportedWorld w = importWorld(world, Parameters{});
  ASSERT_EQ(w.room.obstacles().size(), 3u);
  const auto& left = dynamic_cast<const Box&>(*w.room.obstacles()[0]);
  EXPECT_NEAR(left.center().x(), 1.0, 1e-12);
  EXPECT_NEAR(left.center().y(), 2.0, 1e-12);
  EXPECT_NEAR(left.yawRad(), 0.5, 1e-12);
  EXPECT_NEAR(dynamic_cast<const Box&>(*w.room.obstacles()[1]).center().y(), 3.0, 1e-12);
  EXPECT_NEAR(dynamic_cast<const Box&>(*w.room.obstacles()[2]).center().x(), -1.0, 1e-12);
}

TEST(GazeboWorld, NestedIncludesComposeTheirPoses) {
  Env env;
  TempDir dir;
  writeModel(dir.path() / "inner", boxModelSdf("inner", 0.2));
  writeModel(dir.path() / "outer",
             "<?xml version=\"1.0\"?><sdf version=\"1.7\"><model name=\"outer\">" +
                 include("model://inner", "<pose>1 0 0 0 0 0</pose>") + "</model></sdf>");
  const std::string world = dir.write(
      "w.sdf", worldXml(include("model://outer", "<pose>0 2 0 0 0 1.5707963267948966</pose>")));
  const ImportedWorld imported = importWorld(world, Parameters{});  // the box lives in it
  const Box& box = onlyBox(imported);
  // (1, 0) in the outer model, turned a quarter and moved by (0, 2): (0, 3).
  EXPECT_NEAR(box.center().x(), 0.0, 1e-9);
  EXPECT_NEAR(box.center().y(), 3.0, 1e-9);
}

TEST(GazeboWorld, AMissingGroundPlaneIsAWarningAnyOtherModelAnError) {
  Env env;
  TempDir dir;
  env.set("HOME", dir.file("home"));
  const std::string fuel = "https://fuel.gazebosim.org/1.0/OpenRobotics/models/Ground Plane";
  const std::string ok = dir.write(
      "ok.sdf",
      worldXml(include(fuel) + include("https://fuel.gazebosim.org/1.0/OpenRobotics/models/Sun")));
  const ImportedWorld w = importWorld(ok, Parameters{});
  EXPECT_TRUE(w.room.obstacles().empty());
  ASSERT_GE(w.warnings.size(), 2u);
  EXPECT_THAT(w.warnings[0], HasSubstr("'" + fuel + "' not found, skipped"));

  env.set("GAZEBO_MODEL_PATH", dir.file("gm"));
  const std::string bad = dir.write("bad.sdf", worldXml(include("model://nowhere")));
  const std::string e = errorOf([&] { importWorld(bad, Parameters{}, "", {dir.file("mine")}); });
  EXPECT_THAT(e, HasSubstr(bad + ": model 'model://nowhere' (included in " + bad + ") not found"));
  // Every place searched, in order.
  EXPECT_THAT(e, HasSubstr("searched: " + dir.file("mine") + "/nowhere, " + dir.file("gm") +
                           "/nowhere, " + dir.path().string() + "/nowhere"));
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(GazeboWorld, FuelUrisResolveFromTheLocalCacheOnly) {
  Env env;
  TempDir dir;
  env.set("HOME", dir.file("home"));
  env.set("GZ_FUEL_CACHE_PATH", dir.file("cache"));
  const fs::path model = dir.path() / "cache" / "fuel.gazebosim.org" / "openrobotics" / "models";
  writeModel(model / "crate box" / "1", boxModelSdf("crate", 0.1));
  writeModel(model / "crate box" / "3", boxModelSdf("crate", 0.3));
  const std::string base = "https://fuel.gazebosim.org/1.0/OpenRobotics/models/Crate Box";
  // No version: the newest in the cache; a version: that one; %20 is a space.
  EXPECT_NEAR(
      onlyBox(importWorld(dir.write("a.sdf", worldXml(include(base))), Parameters{})).widthM(), 0.3,
      1e-12);
  EXPECT_NEAR(onlyBox(importWorld(dir.write("b.sdf", worldXml(include(base + "/1"))), Parameters{}))
                  .widthM(),
              0.1, 1e-12);
  EXPECT_NEAR(
      onlyBox(importWorld(
                  dir.write("c.sdf", worldXml(include("https://fuel.gazebosim.org/1.0/openrobotics/"
                                                      "models/crate%20box/tip"))),
                  Parameters{}))
          .widthM(),
      0.3, 1e-12);
  // The home caches are searched too.
  writeModel(dir.path() / "home" / ".ignition" / "fuel" / "fuel.gazebosim.org" / "someone" /
                 "models" / "drum" / "2",
             boxModelSdf("drum", 0.2));
  EXPECT_NEAR(
      onlyBox(importWorld(
                  dir.write("d.sdf", worldXml(include(
                                         "https://fuel.gazebosim.org/1.0/someone/models/drum"))),
                  Parameters{}))
          .widthM(),
      0.2, 1e-12);
  // A miss names every cache looked in.
  const std::string miss = dir.write(
      "e.sdf", worldXml(include("https://fuel.gazebosim.org/1.0/OpenRobotics/models/Table/2")));
  const std::string e = errorOf([&] { importWorld(miss, Parameters{}); });
  EXPECT_THAT(e, HasSubstr("models/Table/2' (included in"));
  EXPECT_THAT(e, HasSubstr(dir.file("cache") + "/fuel.gazebosim.org/openrobotics/models/table/2"));
  EXPECT_THAT(e, HasSubstr(dir.file("home") + "/.gz/fuel/fuel.gazebosim.org/openrobotics"));
}

TEST(GazeboWorld, SelfIncludesAndDeepTreesAreRefusedWithTheirBound) {
  Env env;
  TempDir dir;
  writeModel(dir.path() / "loop",
             "<?xml version=\"1.0\"?><sdf version=\"1.7\"><model name=\"loop\">" +
                 include("model://loop") + "</model></sdf>");
  const std::string self = dir.write("self.sdf", worldXml(include("model://loop")));
  EXPECT_THAT(errorOf([&] { importWorld(self, Parameters{}); }),
              HasSubstr("'model://loop' includes itself"));
  writeModel(dir.path() / "ping", "<?xml version=\"1.0\"?><sdf version=\"1.7\"><model name=\"a\">" +
                                      include("model://pong") + "</model></sdf>");
  writeModel(dir.path() / "pong", "<?xml version=\"1.0\"?><sdf version=\"1.7\"><model name=\"b\">" +
                                      include("model://ping") + "</model></sdf>");
  EXPECT_THAT(errorOf([&] {
                importWorld(dir.write("p.sdf", worldXml(include("model://ping"))), Parameters{});
              }),
              HasSubstr("includes itself"));
  for (int i = 0; i < 40; ++i) {
    writeModel(dir.path() / ("m" + std::to_string(i)),
               "<?xml version=\"1.0\"?><sdf version=\"1.7\"><model name=\"m" + std::to_string(i) +
                   "\">" + include("model://m" + std::to_string(i + 1)) + "</model></sdf>");
  }
  EXPECT_THAT(errorOf([&] {
                importWorld(dir.write("deep.sdf", worldXml(include("model://m0"))), Parameters{});
              }),
              HasSubstr("nested more than 32 deep"));
}

TEST(GazeboWorld, EntityDeclarationsAreRefused) {
  Env env;
  TempDir dir;
  const std::string bomb =
      dir.write("bomb.sdf",
                "<?xml version=\"1.0\"?>\n<!DOCTYPE sdf [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b "
                "\"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">]>\n<sdf version=\"1.7\"><world "
                "name=\"&b;\"></world></sdf>\n");
  EXPECT_EQ(errorOf([&] { importWorld(bomb, Parameters{}); }),
            bomb + ": line 2: an XML entity declaration (not read: SDF and Collada need none)");
}

// A unit cube standing on the floor, in each format.
const char* kCubeObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
    "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

std::string cubeStl() {
  const double v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::string s = "solid cube\n";
  for (const auto& t : f) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k : t) {
      s += "   vertex " + std::to_string(v[k][0]) + " " + std::to_string(v[k][1]) + " " +
           std::to_string(v[k][2]) + "\n";
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid cube\n";
}

/// A box 1 x 1 x `height` inches (`<unit meter="0.0254">`, so 1 inch = 0.0254 m) with a node
/// moving it by (10, 0, 0) inches, and marked Y_UP as SketchUp writes it (Gazebo ignores the
/// mark: honoured, it would stand the box on its 1-inch side).
std::string cubeDae(int height_in) {
  const std::string h = std::to_string(height_in);
  return R"(<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
 <asset><unit name="inch" meter="0.0254"/><up_axis>Y_UP</up_axis></asset>
 <library_geometries><geometry id="g"><mesh>
  <source id="p"><float_array id="pa" count="24">0 0 0 1 0 0 1 1 0 0 1 0 0 0 )" +
         h + " 1 0 " + h + " 1 1 " + h + " 0 1 " + h + R"(</float_array>
   <technique_common><accessor source="#pa" count="8" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
  <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
  <triangles count="12"><input semantic="VERTEX" source="#v" offset="0"/>
   <p>0 2 1 0 3 2 4 5 6 4 6 7 0 1 5 0 5 4 1 2 6 1 6 5 2 3 7 2 7 6 3 0 4 3 4 7</p></triangles>
 </mesh></geometry></library_geometries>
 <library_visual_scenes><visual_scene id="s"><node><matrix>1 0 0 10 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
  <instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
 <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
}

struct Extent {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
};

Extent extentOf(const Polyline& p) {
  Extent e;
  for (const auto& path : p.paths()) {
    for (const auto& q : path.points_m) {
      e.x0 = std::min(e.x0, q.x());
      e.x1 = std::max(e.x1, q.x());
      e.y0 = std::min(e.y0, q.y());
      e.y1 = std::max(e.y1, q.y());
    }
  }
  return e;
}

const Polyline& onlyPolyline(const ImportedWorld& w) {
  EXPECT_EQ(w.room.obstacles().size(), 1u);
  const auto* p = dynamic_cast<const Polyline*>(w.room.obstacles().at(0).get());
  EXPECT_NE(p, nullptr);
  return *p;
}

// The Collada box is 10 inches (0.254 m) tall, so that the LiDAR's plane (0.17 m) cuts it; a
// 1-inch one lies wholly below the plane and adds nothing, as in Gazebo (were the units
// ignored, it would be 1 m tall and cut).
TEST(GazeboWorld, MeshesOfEachFormatWithScaleUnitsAndNodes) {
  Env env;
  TempDir dir;
  dir.write("cube.obj", kCubeObj);
  dir.write("cube.stl", cubeStl());
  dir.write("cube.dae", cubeDae(10));
  dir.write("flat.dae", cubeDae(1));
  for (const std::string file : {"cube.obj", "cube.stl", "cube.dae"}) {
    SCOPED_TRACE(file);
    writeModel(dir.path() / "m", meshModelSdf("m", "model://m/../" + file, "2 3 1", "1 0 0 0 0 0"));
    const std::string world = dir.write("w.sdf", worldXml(include("model://m")));
    const ImportedWorld w = importWorld(world, Parameters{});
    ASSERT_EQ(w.warnings.size(), 1u);  // only: no robot model
    EXPECT_THAT(w.warnings[0], HasSubstr("no robot model"));
    ASSERT_EQ(w.room.obstacles().size(), 1u);
    const Polyline& p = onlyPolyline(w);
    ASSERT_EQ(p.paths().size(), 1u);
    EXPECT_TRUE(p.paths()[0].closed);
    EXPECT_EQ(p.paths()[0].points_m.size(), 4u);  // collinear cut points are dropped
    const double unit = file == "cube.dae" ? 0.0254 : 1.0;
    const double shift = file == "cube.dae" ? 10.0 * unit : 0.0;
    const Extent e = extentOf(p);
    // Assimp reads vertices as floats: 1e-6 m.
    EXPECT_NEAR(e.x0, 1.0 + 2.0 * shift, 1e-6);
    EXPECT_NEAR(e.x1, 1.0 + 2.0 * (shift + unit), 1e-6);
    EXPECT_NEAR(e.y0, 0.0, 1e-6);
    EXPECT_NEAR(e.y1, 3.0 * unit, 1e-6);
  }
  writeModel(dir.path() / "m", meshModelSdf("m", "model://m/../flat.dae", "2 3 1", "1 0 0 0 0 0"));
  const ImportedWorld flat =
      importWorld(dir.write("w.sdf", worldXml(include("model://m"))), Parameters{});
  EXPECT_TRUE(flat.room.obstacles().empty());
}

TEST(GazeboWorld, AHollowWallCutsIntoTwoClosedLoopsAndTheRoomInsideIsFree) {
  Env env;
  TempDir dir;
  // A square tube 1 m tall: outer side 4 m, inner side 3 m, centred on the origin; made of the
  // four wall blocks' outer, inner and end faces (top and bottom rings as quads).
  std::string obj;
  const double o = 2.0, i = 1.5;
  const double ring[8][2] = {{-o, -o}, {o, -o}, {o, o}, {-o, o},
                             {-i, -i}, {i, -i}, {i, i}, {-i, i}};
  for (int z = 0; z < 2; ++z) {
    for (const auto& p : ring) {
      obj +=
          "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(z) + "\n";
    }
  }
  // Vertex k at z=0 is k+1, at z=1 is k+9 (OBJ counts from 1).
  auto quad = [&](int a, int b, int c, int d) {
    obj += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " +
           std::to_string(d) + "\n";
  };
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    quad(k + 1, n + 1, n + 9, k + 9);    // outer face
    quad(k + 5, k + 13, n + 13, n + 5);  // inner face
    quad(k + 1, k + 5, n + 5, n + 1);    // bottom
    quad(k + 9, n + 9, n + 13, k + 13);  // top
  }
  dir.write("tube.obj", obj);
  writeModel(dir.path() / "tube", meshModelSdf("tube", "model://tube/../tube.obj"));
  const std::string world = dir.write("w.sdf", worldXml(include("model://tube")));
  const ImportedWorld w = importWorld(world, Parameters{});
  const Polyline& p = onlyPolyline(w);
  ASSERT_EQ(p.paths().size(), 2u);
  EXPECT_TRUE(p.paths()[0].closed);
  EXPECT_TRUE(p.paths()[1].closed);
  EXPECT_FALSE(p.inside({0.0, 0.0}));  // the room
  EXPECT_TRUE(p.inside({1.75, 0.0}));  // the wall
  EXPECT_FALSE(p.inside({3.0, 0.0}));  // outside
  EXPECT_EQ(p.distanceTo({0.0, 0.0}), 1.5);
  Parameters params;
  Lidar lidar(params);
  Room room = w.room;
  const Scan scan = lidar.scan(room, Pose2D{});
  for (std::size_t k = 0; k < scan.size(); ++k) {
    const double a = scan.angleRad(k);
    const double expect = 1.5 / std::max(std::abs(std::cos(a)), std::abs(std::sin(a)));
    EXPECT_NEAR(scan.ranges_m[k], expect, 1e-9) << k;
  }
  // Written and read back as a room file: the same shape.
  const Room back = roomFromJson(roomToJson(w.room), JsonPath("room"));
  EXPECT_EQ(roomToJson(back).dump(), roomToJson(w.room).dump());
}

TEST(GazeboWorld, BadMeshesAreOneLineNamingTheModelAndTheFile) {
  Env env;
  TempDir dir;
  auto errorFor = [&](const std::string& uri) {
    writeModel(dir.path() / "m", meshModelSdf("statue", uri));
    return errorOf(
        [&] { importWorld(dir.write("w.sdf", worldXml(include("model://m"))), Parameters{}); });
  };
  EXPECT_THAT(errorFor("model://m/none.dae"),
              HasSubstr("model 'statue', collision 'c': mesh 'model://m/none.dae' not found"));
  dir.write("m/empty.stl", "");
  EXPECT_THAT(errorFor("model://m/empty.stl"), HasSubstr("m/empty.stl: the file is empty"));
  dir.write("m/junk.obj", "this is no mesh at all\n");
  EXPECT_THAT(errorFor("model://m/junk.obj"), HasSubstr("model 'statue', collision 'c': mesh "));
  dir.write("m/shape.fbx", "x");
  EXPECT_THAT(errorFor("model://m/shape.fbx"), HasSubstr("format '.fbx' not read"));
  {
    // 10 million triangles' worth of binary STL (a sparse file: no disc is used): refused by
    // its size before Assimp reads a byte of it.
    std::ofstream big(dir.file("m/big.stl"), std::ios::binary);
    std::string header(80, ' ');
    const std::uint32_t count = 10'000'000;
    big.write(header.data(), 80);
    big.write(reinterpret_cast<const char*>(&count), 4);
  }
  fs::resize_file(dir.file("m/big.stl"), 84 + 50ull * 10'000'000ull);
  EXPECT_THAT(errorFor("model://m/big.stl"), HasSubstr("over the 64 MiB a mesh may have here"));
  for (const std::string& e : {errorFor("model://m/none.dae"), errorFor("model://m/big.stl")}) {
    EXPECT_EQ(e.find('\n'), std::string::npos);
  }
}

TEST(GazeboWorld, AMeshAboveThePlaneAddsNothing) {
  Env env;
  TempDir dir;
  dir.write("cube.obj", kCubeObj);
  writeModel(dir.path() / "m",
             meshModelSdf("shelf", "model://m/../cube.obj", "1 1 1", "0 0 0.5 0 0 0"));
  const ImportedWorld w =
      importWorld(dir.write("w.sdf", worldXml(include("model://m"))), Parameters{});
  EXPECT_TRUE(w.room.obstacles().empty());
}

// From each TurtleBot3 world's spawn pose (its launch file's, carried in samples.json), the
// simulated LiDAR sees a closed arena: every beam returns, and the robot is inside no shape.
TEST(GazeboWorld, TurtleBot3WorldsAreClosedArenasFromTheirSpawnPoses) {
  Env env;
  const auto samples = readWorldSamples(APFM_SAMPLES_DIR "/worlds/samples.json");
  ASSERT_EQ(samples.size(), 6u);
  Parameters params;
  params.range_max = 100.0;
  for (const WorldSample& s : samples) {
    ImportedWorld w = importWorld(s.world_path, params);
    for (const auto& warning : w.warnings) {
      EXPECT_THAT(warning, testing::AnyOf(HasSubstr("Ground Plane' not found"),
                                          HasSubstr("Sun' not found"), HasSubstr("no robot model")))
          << s.name;
    }
    w.room.setStart(s.start_world);
    const Eigen::Vector2d start(s.start_world.x_m, s.start_world.y_m);
    for (const auto& shape : w.room.shapes()) EXPECT_FALSE(shape->contains(start)) << s.name;
    EXPECT_GT(w.room.clearance(start), params.robot_width / 2.0) << s.name;
    Lidar lidar(params);
    const Scan scan = lidar.scan(w.room, s.start_world);
    // The house's spawn pose (-2, -0.5) is not inside the house but in its yard, as the world's
    // own SDF has it (models/turtlebot3_house/model.sdf, placed at the origin): walled by
    // Wall_88 on the west (x = -5.15, y down to -4.0), Wall_108 and Wall_92 on the north
    // (y = -0.175) and Wall_93 on the east (x = 4.9, y down to -5.35), and open to the south
    // between Wall_88's south-east corner (-5.0765, -3.99625) and Wall_93's south-west corner
    // (4.825, -5.35). Gazebo's LiDAR sees nothing between those corners' bearings (-131.3 and
    // -35.4 degrees) either; every other beam returns.
    const bool house = s.name == "TurtleBot3 house";
    auto bearingDeg = [&](double x, double y) {
      return std::atan2(y - start.y(), x - start.x()) * 180.0 / 3.141592653589793;
    };
    const double open_from_deg = bearingDeg(-5.0765, -3.99625) + 0.1;
    const double open_to_deg = bearingDeg(4.825, -5.35) - 0.1;
    int open_beams = 0;
    for (std::size_t k = 0; k < scan.size(); ++k) {
      const double deg = scan.angleRad(k) * 180.0 / 3.141592653589793;
      if (house && deg > open_from_deg && deg < open_to_deg) {
        ++open_beams;
        EXPECT_FALSE(std::isfinite(scan.ranges_m[k]) && scan.ranges_m[k] < 20.0)
            << s.name << " beam " << k << " (the open side)";
        continue;
      }
      EXPECT_TRUE(std::isfinite(scan.ranges_m[k])) << s.name << " beam " << k;
      EXPECT_LT(scan.ranges_m[k], 20.0) << s.name << " beam " << k;
    }
    if (house) {
      EXPECT_EQ(open_beams, 96) << "beams -131 .. -36 degrees";
    }
  }
}

// The second attack (issue 29): paths that leave the model paths, FIFOs and oversized side
// files reached through a world, entity declarations in Collada, absurd scales.
namespace hostile {

/// The import's error, or "" (in a child under a 2 GB address-space limit, with a watchdog: a
/// FIFO waited on fails the test instead of stalling the suite).
std::string limitedError(const std::string& world) {
  const std::string problem = ::apfm::test::inLimitedChild(
      [&]() -> std::string {
        return "ERROR " + errorOf([&] { importWorld(world, Parameters{}); });
      },
      120);
  return problem;
}

}  // namespace hostile

TEST(GazeboWorld, UrisThatLeaveTheModelPathsAreFoundNowhere) {
  Env env;
  TempDir dir;
  writeCrate(dir.path() / "secret", 1.0);
  fs::create_directories(dir.path() / "w");
  const std::string secret = (dir.path() / "secret" / "crate").string();
  for (const std::string& uri :
       {std::string("model://../secret/crate"), std::string("model://%2e%2e/secret/crate"),
        std::string("model://crate/../../secret/crate"), "model://" + secret}) {
    SCOPED_TRACE(uri);
    const std::string world = dir.write("w/w.sdf", worldXml(include(uri)));
    EXPECT_THAT(errorOf([&] { importWorld(world, Parameters{}); }), HasSubstr("not found"));
  }
  // A model folder that is a link out of every model path.
  fs::create_directories(dir.path() / "w" / "models");
  fs::create_directory_symlink(dir.path() / "secret" / "crate",
                               dir.path() / "w" / "models" / "crate");
  const std::string linked = dir.write("w/w.sdf", worldXml(include("model://crate")));
  EXPECT_THAT(errorOf([&] { importWorld(linked, Parameters{}); }), HasSubstr("not found"));
  // ... but one inside them is followed.
  EXPECT_DOUBLE_EQ(crateWidth(linked, {(dir.path() / "secret").string()}), 1.0);
  // A model.config whose <sdf> leaves its folder.
  fs::create_directories(dir.path() / "w" / "models" / "escape");
  std::ofstream(dir.path() / "w" / "models" / "escape" / "model.config")
      << "<?xml version=\"1.0\"?><model><name>m</name><sdf version=\"1.7\">../../../secret/crate/"
         "model.sdf</sdf></model>";
  const std::string escape = dir.write("w/w.sdf", worldXml(include("model://escape")));
  EXPECT_THAT(errorOf([&] { importWorld(escape, Parameters{}); }),
              HasSubstr("outside the model's folder"));
}

TEST(GazeboWorld, FifosReachedThroughAWorldAreRefusedNotWaitedOn) {
  Env env;
  TempDir dir;
  // An included model's SDF file that is a FIFO.
  fs::create_directories(dir.path() / "m");
  std::ofstream(dir.path() / "m" / "model.config")
      << "<?xml version=\"1.0\"?><model><name>m</name><sdf version=\"1.7\">model.sdf</sdf></model>";
  ASSERT_EQ(::mkfifo(dir.file("m/model.sdf").c_str(), 0600), 0);
  const std::string world = dir.write("w.sdf", worldXml(include("model://m")));
  EXPECT_THAT(hostile::limitedError(world), HasSubstr("model.sdf: not a regular file"));
  // An OBJ whose mtllib is a FIFO, then a 3 GB sparse file.
  fs::remove_all(dir.path() / "m");
  writeModel(dir.path() / "m", meshModelSdf("m", "model://m/../cube.obj"));
  dir.write("cube.obj", std::string("mtllib side.mtl\n") + kCubeObj);
  ASSERT_EQ(::mkfifo(dir.file("side.mtl").c_str(), 0600), 0);
  EXPECT_THAT(hostile::limitedError(world), HasSubstr("side.mtl: not a regular file"));
  fs::remove(dir.file("side.mtl"));
  std::ofstream(dir.file("side.mtl")) << "newmtl a\n";
  fs::resize_file(dir.file("side.mtl"), 3ull << 30);
  EXPECT_THAT(hostile::limitedError(world), HasSubstr("side.mtl: 3072 MiB, over the"));
}

TEST(GazeboWorld, ColladaEntityDeclarationsAndAbsurdScalesAreRefused) {
  Env env;
  TempDir dir;
  std::string dae = cubeDae(10);
  dae.insert(dae.find("<COLLADA"), "<!DOCTYPE COLLADA [<!ENTITY a \"aaaaaaaa\">]>\n");
  dir.write("bomb.dae", dae);
  writeModel(dir.path() / "m", meshModelSdf("m", "model://m/../bomb.dae"));
  const std::string world = dir.write("w.sdf", worldXml(include("model://m")));
  EXPECT_THAT(errorOf([&] { importWorld(world, Parameters{}); }),
              HasSubstr("bomb.dae: an XML entity declaration"));
  dir.write("cube.obj", kCubeObj);
  writeModel(dir.path() / "m", meshModelSdf("m", "model://m/../cube.obj", "1e200 1e200 1"));
  EXPECT_THAT(errorOf([&] { importWorld(world, Parameters{}); }),
              HasSubstr("m a room may span (check the <scale>)"));
}

}  // namespace
}  // namespace apfm::sim
