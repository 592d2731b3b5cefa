// SPDX-License-Identifier: BSD-3-Clause
// The state a --dump-state writes (batch/StateDump.h), from a scene and a
// view's snapshot made here: every key, with the values given.
#include "TestShapes.h"
#include "batch/StateDump.h"
#include "math/Transforms.h"
#include "scene/SceneColoring.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

struct Fixture {
  qv::Scene scene;
  qv::StateSnapshot snap;
  Fixture() {
    const std::size_t cube = scene.add("cube", "/data/cube.off", "off", qvtest::makeCube());
    const std::size_t b = scene.add("box", "", "generated", qvtest::makeCube());
    const qv::ObjectId box = scene.at(b).id;
    scene.setMatrix(box, qv::translation(qv::Vec3(3, 0, 0)));
    scene.setVisible(box, false);
    scene.setClipped(box, false);
    qv::Coloring c;
    c.array = "area";
    c.scalarBar = true;
    EXPECT_EQ(qv::setColoring(scene, 0, c), "");
    scene.setSection(qv::makeSectionPlane(qv::Vec3(0.5, 0.5, 0.5), qv::Vec3(0, 0, 1)));
    scene.setMeasurements(
        {{"m1", {scene.at(cube).id, qv::Vec3(0, 0, 0)}, {box, qv::Vec3(0, 0, 0)}, 3.0}});
    snap.camera.zEye = 5.0;
    snap.frame.eye = qv::Vec3(0, 0, 5);
    snap.frame.up = qv::Vec3(0, 1, 0);
    snap.viewWidth = 320;
    snap.viewHeight = 240;
    snap.objectMode = true;
    snap.selected = "cube";
  }
};

} // namespace

TEST(StateDump, WritesTheCameraTheObjectsThePlaneAndTheMeasurements) {
  Fixture f;
  const auto j = nlohmann::json::parse(qv::stateDumpJson(f.snap, f.scene));
  EXPECT_EQ(j["view_size"], nlohmann::json::array({320, 240}));
  EXPECT_EQ(j["mode"], "object");
  EXPECT_EQ(j["selected"], "cube");
  EXPECT_EQ(j["camera"]["z_eye"], 5.0);
  EXPECT_EQ(j["camera"]["position"], nlohmann::json::array({0.0, 0.0, 5.0}));
  ASSERT_EQ(j["objects"].size(), 2u);
  const auto& cube = j["objects"][0];
  EXPECT_EQ(cube["name"], "cube");
  EXPECT_EQ(cube["file"], "/data/cube.off");
  EXPECT_TRUE(cube["visible"].get<bool>());
  EXPECT_EQ(cube["coloring"]["array"], "area");
  EXPECT_EQ(cube["coloring"]["association"], "cell");
  EXPECT_EQ(cube["coloring"]["range_kind"], "full range");
  EXPECT_TRUE(cube["coloring"]["drawn_range"].is_array());
  const auto& box = j["objects"][1];
  EXPECT_TRUE(box["file"].is_null());
  EXPECT_FALSE(box["visible"].get<bool>());
  EXPECT_FALSE(box["clipped"].get<bool>());
  EXPECT_TRUE(box["coloring"].is_null());
  EXPECT_EQ(box["matrix"][3], 3.0) << "row-major: the translation ends the first row";
  EXPECT_TRUE(j["clip"]["enabled"].get<bool>());
  EXPECT_TRUE(j["clip"]["keeps_any_face"].get<bool>());
  EXPECT_FALSE(j["clip"]["picked"].get<bool>());
  ASSERT_EQ(j["measurements"].size(), 1u);
  EXPECT_EQ(j["measurements"][0]["a_object"], "cube");
  EXPECT_EQ(j["measurements"][0]["b"], nlohmann::json::array({3.0, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(j["measurements"][0]["distance"].get<double>(), 3.0);
}

TEST(StateDump, AMeasurementWhoseObjectIsGoneIsNotListed) {
  Fixture f;
  f.scene.remove(1);
  const auto j = nlohmann::json::parse(qv::stateDumpJson(f.snap, f.scene));
  EXPECT_EQ(j["objects"].size(), 1u);
  EXPECT_TRUE(j["measurements"].empty());
}

TEST(StateDump, IsFullPrecisionAndEndsWithANewline) {
  Fixture f;
  f.snap.camera.zEye = 0.1 + 0.2;
  const std::string text = qv::stateDumpJson(f.snap, f.scene);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(nlohmann::json::parse(text)["camera"]["z_eye"].get<double>(), 0.1 + 0.2);
}
