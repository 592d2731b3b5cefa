// SPDX-License-Identifier: BSD-3-Clause
// The scene following the data time (data/scene/SceneTime.h): each series
// object shows its step, its colouring and threshold follow, a bake applies
// to every step, and sessions key the data time.
#include "BatchHarness.h"
#include "SeriesFixture.h"
#include "math/Transforms.h"
#include "meshio/MeshLoadError.h"
#include "scene/FileObjects.h"
#include "scene/GeometryEdit.h"
#include "scene/SceneColoring.h"
#include "scene/SceneReload.h"
#include "scene/SceneThreshold.h"
#include "scene/SceneTime.h"
#include "scene/SessionScene.h"
#include "session/OrbitSession.h"
#include "session/SessionInterpolation.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>

using namespace qv;
using namespace qvtest;

namespace {

std::size_t openPvd(Scene& scene, const std::string& path) {
  const std::vector<MeshEntry> entries = objectsInFile(path);
  EXPECT_EQ(entries.size(), 1u);
  return addOpened(scene, entries[0].name, path, openSessionMesh(entries[0]));
}

std::string writeRun(const TempDir& dir, const std::vector<double>& times) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < times.size(); ++k) {
    names.push_back("s" + std::to_string(k) + ".vtp");
    writeStep(dir.file(names.back()), static_cast<int>(k), times[k]);
  }
  writeFile(dir.file("run.pvd"), pvdText(names, times));
  return dir.file("run.pvd");
}

} // namespace

TEST(SceneTime, EachObjectShowsTheStepInEffectAtTheDataTime) {
  TempDir dir;
  Scene scene;
  const std::size_t i = openPvd(scene, writeRun(dir, {0.0, 0.5, 1.0, 1.5}));
  EXPECT_EQ(scene.at(i).name, "run");
  EXPECT_EQ(scene.at(i).file, dir.file("run.pvd"));
  EXPECT_EQ(sceneTimes(scene), (std::vector<double>{0.0, 0.5, 1.0, 1.5}));
  EXPECT_EQ(scene.at(i).mesh->n_vertices(), 9u); // step 0: resolution 2
  int geometry = 0, time = 0;
  scene.observe([&](const SceneChange& c) {
    geometry += c.kind == SceneChange::Kind::Geometry;
    time += c.kind == SceneChange::Kind::Time;
  });
  const StepShow r = showDataTime(scene, 1.2, true);
  EXPECT_TRUE(r.pending.empty());
  EXPECT_TRUE(r.messages.empty());
  EXPECT_EQ(scene.at(i).series->shown, 2u);
  EXPECT_EQ(scene.at(i).mesh->n_vertices(), 25u); // step 2: resolution 4
  EXPECT_EQ(scene.at(i).polyData->GetNumberOfPoints(), 25);
  EXPECT_EQ(scene.at(i).fields.at(0).values.front(), 1.0);
  EXPECT_EQ(scene.dataTime(), 1.2);
  EXPECT_EQ(geometry, 1);
  EXPECT_EQ(time, 1);
  EXPECT_EQ(stepLabel(scene.at(i)), "step 2 (0..3), t = 1");
}

TEST(SceneTime, WithoutWaitingAStepComesWhenItHasLoaded) {
  TempDir dir;
  Scene scene;
  const std::size_t i = openPvd(scene, writeRun(dir, {0.0, 1.0, 2.0}));
  const StepShow r = showDataTime(scene, 2.0, false);
  if (!r.pending.empty()) {                   // usually: the step loads on the cache's thread
    EXPECT_EQ(scene.at(i).series->shown, 0u); // the old step stays meanwhile
    for (int k = 0; k < 1000 && !showArrivedSteps(scene).pending.empty(); ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  EXPECT_EQ(scene.at(i).series->shown, 2u);
  EXPECT_FALSE(scene.at(i).series->pending);
}

TEST(SceneTime, TheColouringAndTheThresholdFollowTheStep) {
  TempDir dir;
  Scene scene;
  const std::size_t i = openPvd(scene, writeRun(dir, {0.0, 1.0, 2.0}));
  Coloring c;
  c.array = "temp";
  ASSERT_EQ(setColoring(scene, i, c), "");
  ASSERT_EQ(setThreshold(scene, i, Threshold{"temp", -1.0, 1.5}), "");
  showDataTime(scene, 2.0, true);
  ASSERT_TRUE(scene.at(i).colorField);
  EXPECT_EQ(scene.at(i).colorField->tuples(), 25u); // the new step's points
  EXPECT_EQ(scene.at(i).colorField->values.front(), 2.0);
  ASSERT_TRUE(scene.at(i).thresholdField);
  EXPECT_EQ(scene.at(i).thresholdField->tuples(), 25u);
  EXPECT_TRUE(scene.at(i).threshold.active()); // kept, though no value of step 2 is in it
}

TEST(SceneTime, ABakeAppliesToEveryStepAndTheCacheKeepsTheFile) {
  TempDir dir;
  Scene scene;
  const std::size_t i = openPvd(scene, writeRun(dir, {0.0, 1.0}));
  const Mat4 twice = glm::scale(Mat4(1.0), Vec3(2.0));
  const GeometryRecord record = bakeGeometry(scene, i, twice);
  EXPECT_NEAR(localBounds(scene.at(i)).max.x, 1.0, 1e-6);
  showDataTime(scene, 1.0, true);
  EXPECT_NEAR(localBounds(scene.at(i)).max.x, 1.0, 1e-6); // step 1, baked too
  showDataTime(scene, 0.0, true);
  EXPECT_NEAR(localBounds(scene.at(i)).max.x, 1.0, 1e-6);
  // Undo of the bake after the time moved: the step shown, unbaked (the
  // points kept were another step's).
  showDataTime(scene, 1.0, true);
  restoreGeometry(scene, i, record);
  EXPECT_NEAR(localBounds(scene.at(i)).max.x, 0.5, 1e-6);
  EXPECT_EQ(scene.at(i).mesh->n_vertices(), 16u);
  EXPECT_EQ(scene.at(i).baked, Mat4(1.0));
  showDataTime(scene, 0.0, true);
  EXPECT_NEAR(localBounds(scene.at(i)).max.x, 0.5, 1e-6);
  // The cached step is the file's.
  EXPECT_NEAR(scene.at(i).series->cache->cached(0)->mesh.mesh->point(PolyMesh::VertexHandle(1))[0],
              0.0, 0.5 + 1e-6);
}

TEST(SceneTime, SessionsKeyTheDataTimeAndPlayItLinearly) {
  Session s;
  Keyframe a, b, c;
  a.time = 0.0;
  a.dataTime = 10.0;
  a.interpolation = Interpolation::Linear;
  b.time = 2.0;
  b.dataTime = 20.0;
  b.ease = Ease::InOut;
  c.time = 3.0; // no data time: holds the one before it
  s.keyframes = {a, b, c};
  EXPECT_DOUBLE_EQ(*sample(s, 0.5).dataTime, 12.5);
  EXPECT_DOUBLE_EQ(*sample(s, 2.0).dataTime, 20.0);
  EXPECT_DOUBLE_EQ(*sample(s, 2.5).dataTime, 20.0);
  s.keyframes[1].dataTime.reset();
  s.keyframes[1].interpolation = Interpolation::Smooth;
  EXPECT_DOUBLE_EQ(*sample(s, 1.0).dataTime, 10.0);
  Session none;
  none.keyframes = {Keyframe{}};
  EXPECT_FALSE(sample(none, 0.0).dataTime); // today's sessions keep today's behaviour

  // The file keeps it, and reads back the same session.
  s.keyframes[1].dataTime = 20.25;
  const Session back = sessionFromJson(sessionToJson(s), "mem");
  EXPECT_EQ(back.keyframes, s.keyframes);
  EXPECT_NE(sessionToJson(s).find("\"data_time\": 20.25"), std::string::npos);
}

TEST(SceneTime, AnOrbitOverASeriesEndsAtItsLastTime) {
  Session s = makeOrbitSession(CameraState{}, 8.0);
  playDataTime(s, 0.0, 4.0);
  EXPECT_FALSE(s.closed);
  ASSERT_EQ(s.keyframes.size(), 5u);
  EXPECT_DOUBLE_EQ(s.keyframes.back().time, 8.0);
  EXPECT_DOUBLE_EQ(*sample(s, 0.0).dataTime, 0.0);
  EXPECT_DOUBLE_EQ(*sample(s, 3.0).dataTime, 1.5);
  EXPECT_DOUBLE_EQ(*sample(s, 8.0).dataTime, 4.0);
  // The camera still comes round to where it started.
  const CameraState end = sample(s, 8.0).camera;
  EXPECT_NEAR(std::abs(glm::dot(end.qRot, s.keyframes.front().camera.qRot)), 1.0, 1e-9);
}

TEST(SceneTime, ASessionReopensTheSeriesItWasSavedWith) {
  TempDir dir;
  Scene scene;
  openPvd(scene, writeRun(dir, {0.0, 1.0}));
  const Session s = sessionForFile(Session{}, scene);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].series, SeriesSource::Listing);
  saveSession(s, dir.file("s.json"));
  const Session back = loadSession(dir.file("s.json"));
  const auto entries = resolveMeshPaths(back, dir.file("s.json"));
  EXPECT_EQ(entries[0].path, dir.file("run.pvd"));
  EXPECT_EQ(entries[0].series, SeriesSource::Listing);
  const OpenedMesh reopened = openSessionMesh(entries[0]);
  ASSERT_TRUE(reopened.series);
  EXPECT_EQ(reopened.series->listing.steps.size(), 2u);
}

TEST(SceneReload, AReloadReadsTheFileAgainAndKeepsWhatTheUserMadeOfIt) {
  TempDir dir;
  Scene scene;
  writeStep(dir.file("sheet.vtp"), 0, 0.5);
  const std::size_t i = addOpened(scene, "sheet", dir.file("sheet.vtp"),
                                  openSessionMesh(MeshEntry("sheet", dir.file("sheet.vtp"))));
  finishMeshBuild(scene, i);
  const Mat4 moved = glm::translate(Mat4(1.0), Vec3(1.0, 2.0, 3.0));
  scene.setMatrix(scene.at(i).id, moved);
  Coloring c;
  c.array = "temp";
  ASSERT_EQ(setColoring(scene, i, c), "");
  writeStep(dir.file("sheet.vtp"), 3, 0.75); // rewritten: finer, another value
  EXPECT_TRUE(reloadObject(scene, i).empty());
  EXPECT_EQ(scene.at(i).mesh->n_vertices(), 36u);
  EXPECT_EQ(scene.at(i).matrix, moved);
  EXPECT_TRUE(scene.at(i).coloring.active());
  ASSERT_TRUE(scene.at(i).colorField);
  EXPECT_EQ(scene.at(i).colorField->tuples(), 36u);
  EXPECT_EQ(scene.at(i).colorField->values.front(), 0.75);
  // A file that no longer loads: said, the object as it was.
  writeFile(dir.file("sheet.vtp"), "<VTKFile");
  EXPECT_THROW(reloadObject(scene, i), MeshLoadError);
  EXPECT_EQ(scene.at(i).mesh->n_vertices(), 36u);
  EXPECT_EQ(watchedPaths(scene.at(i)), std::vector<std::string>{dir.file("sheet.vtp")});
}

TEST(SceneReload, AGrowingSeriesShowsItsNewStepsAtTheSameTime) {
  TempDir dir;
  Scene scene;
  const std::size_t i = openPvd(scene, writeRun(dir, {0.0, 1.0}));
  showDataTime(scene, 1.0, true);
  EXPECT_EQ(scene.at(i).series->shown, 1u);
  writeRun(dir, {0.0, 1.0, 2.0}); // the simulation wrote another step
  reloadObject(scene, i);
  EXPECT_EQ(sceneTimes(scene), (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_EQ(scene.dataTime(), 1.0);
  EXPECT_EQ(scene.at(i).series->shown, 1u) << "the time shown stays";
  EXPECT_EQ(scene.at(i).mesh->n_vertices(), 16u);
  const auto paths = watchedPaths(scene.at(i));
  EXPECT_EQ(paths.size(), 4u); // the .pvd and its three steps
}
