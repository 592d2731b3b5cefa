// SPDX-License-Identifier: BSD-3-Clause
// A session and the scene (scene/SessionScene.h): key frames and
// measurements hold object ids, so renaming an object after keying it keeps
// its playback, in memory and through a saved file opened into a new scene.
#include "TestShapes.h"
#include "math/Transforms.h"
#include "scene/SessionScene.h"
#include "session/SessionInterpolation.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>

namespace {

// A key frame holding every object's matrix, as K in a view captures one
// (interactors/SessionPlayback.h).
qv::Keyframe keyAll(double time, const qv::Scene& scene) {
  qv::Keyframe k;
  k.time = time;
  k.camera.zEye = 4.0;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    k.objects[scene.at(i).id] = scene.at(i).matrix;
  }
  return k;
}

// What playback does with a sample: each matrix onto the object of its id.
void play(const qv::Session& s, double time, qv::Scene& scene) {
  for (const auto& [id, matrix] : qv::sample(s, time).objects) {
    scene.setMatrix(id, matrix);
  }
}

} // namespace

TEST(SessionScene, RenamingAnObjectAfterKeyingItKeepsItsPlaybackInMemoryAndThroughAFile) {
  qv::Scene scene;
  const std::size_t c = scene.add("cube", "/data/cube.off", "off", qvtest::makeCube());
  scene.add("knot", "/data/knot.ply", "ply", qvtest::makeCube());
  const qv::ObjectId cube = scene.at(c).id;
  qv::Session s;
  qv::addKeyframe(s, keyAll(0.0, scene));
  const qv::Mat4 there = qv::translation(qv::Vec3(2.0, 0.0, -1.0));
  scene.setMatrix(cube, there);
  qv::addKeyframe(s, keyAll(1.0, scene));
  const qv::Vec3 a(0.5, 0.5, 1.0);
  scene.setMeasurements({{"m1", {cube, a}, {cube, qv::Vec3(0.0)}, 1.0}});

  scene.setName(cube, "box"); // after keying and measuring
  play(s, 0.0, scene);
  EXPECT_EQ(scene.at(c).matrix, qv::Mat4(1.0));
  play(s, 1.0, scene);
  EXPECT_EQ(scene.at(c).matrix, there) << "the renamed object still plays";
  ASSERT_TRUE(scene.worldPoint(scene.measurements()[0].a));
  EXPECT_EQ(*scene.worldPoint(scene.measurements()[0].a), qv::transformPoint(there, a));

  // Saved and opened into a scene whose ids are others.
  const qv::Session file =
      qv::sessionFromJson(qv::sessionToJson(qv::sessionForFile(s, scene)), "s.json");
  ASSERT_EQ(file.meshes.size(), 2u);
  EXPECT_EQ(file.meshes[0].name, "box");
  EXPECT_EQ(file.meshes[0].id, 1u);
  qv::Scene other;
  other.add("earlier", "", "generated", qvtest::makeCube()); // takes id 1 here
  std::vector<qv::ObjectId> ids;
  for (const qv::MeshEntry& m : file.meshes) {
    ids.push_back(other.at(other.add(m.name, m.path, "off", qvtest::makeCube())).id);
  }
  qv::Session bound = file;
  qv::bindSession(other, bound, ids);
  const std::size_t box = *other.find("box");
  other.setName(other.at(box).id, "renamed again");
  play(bound, 1.0, other);
  EXPECT_EQ(other.at(box).matrix, there);
  EXPECT_EQ(other.at(0).matrix, qv::Mat4(1.0)) << "the object the file does not list stays";
  ASSERT_EQ(other.measurements().size(), 1u);
  EXPECT_EQ(other.measurements()[0].a.object, other.at(box).id);
}

TEST(SessionScene, AFileListsWhatCanBeOpenedAgainAndForgetsRemovedObjects) {
  qv::Scene scene;
  scene.add("trefoil", "", qv::kGeneratedFormat, qvtest::makeCube());
  scene.add("test only", "", "made by a test", qvtest::makeCube());
  const std::size_t g = scene.add("gone", "/data/gone.off", "off", qvtest::makeCube());
  const std::size_t k = scene.add("kept", "/data/kept.off", "off", qvtest::makeCube());
  const qv::ObjectId gone = scene.at(g).id, kept = scene.at(k).id;
  scene.setClipped(kept, false);
  qv::Session s;
  qv::addKeyframe(s, keyAll(0.0, scene));
  scene.setMeasurements({{"m1", {kept, qv::Vec3(0)}, {gone, qv::Vec3(1)}, 1.0},
                         {"m2", {kept, qv::Vec3(0)}, {kept, qv::Vec3(1)}, 1.0}});
  scene.remove(*scene.indexOf(gone));

  const qv::Session file = qv::sessionForFile(s, scene);
  ASSERT_EQ(file.meshes.size(), 2u) << "the trefoil and the kept file";
  EXPECT_EQ(file.meshes[0].generated, qv::kGeneratedTrefoil);
  EXPECT_EQ(file.meshes[1].path, "/data/kept.off");
  EXPECT_FALSE(file.meshes[1].clipped);
  // Keyed: the trefoil and the kept file, by their ids in the file; not the
  // object made by a test (nothing could open it) nor the removed one.
  std::vector<qv::ObjectId> keyed;
  for (const auto& entry : file.keyframes[0].objects) {
    keyed.push_back(entry.first);
  }
  EXPECT_EQ(keyed, (std::vector<qv::ObjectId>{file.meshes[0].id, file.meshes[1].id}));
  ASSERT_EQ(file.measurements.size(), 1u) << "the one on the removed object is left out";
  EXPECT_EQ(file.measurements[0].name, "m2");
  EXPECT_EQ(file.measurements[0].a.object, file.meshes[1].id);
  EXPECT_NO_THROW(qv::sessionToJson(file));
}

TEST(SessionScene, ObjectsAreNamedAfterTheirFiles) {
  EXPECT_EQ(qv::objectNameForFile("/data/meshes/bunny.ply"), "bunny");
  EXPECT_EQ(qv::objectNameForFile("scan.v2.PLY"), "scan.v2");
  EXPECT_EQ(qv::objectNameForFile("noext"), "noext");
}
