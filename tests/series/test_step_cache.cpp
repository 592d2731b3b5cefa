// SPDX-License-Identifier: BSD-3-Clause
// A series' steps loaded on a worker within a memory budget
// (data/series/StepCache.h), on real files through the real loader.
#include "BatchHarness.h"
#include "SeriesFixture.h"
#include "meshio/MeshLoadError.h"
#include "series/StepCache.h"

#include <chrono>
#include <gtest/gtest.h>
#include <thread>

using namespace qv;
using namespace qvtest;

namespace {

// Polls for up to ten seconds (a load takes milliseconds).
bool eventually(const std::function<bool()>& condition) {
  for (int i = 0; i < 1000; ++i) {
    if (condition()) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return condition();
}

} // namespace

TEST(StepCache, WaitLoadsTheStepItsFileHolds) {
  TempDir dir;
  const auto files = writeNumbered(dir.path().string(), {0.0, 1.0, 2.0});
  StepCache cache(files, std::size_t{1} << 30);
  const auto step = cache.wait(2);
  ASSERT_TRUE(step);
  EXPECT_EQ(step->mesh.file, files[2]);
  EXPECT_EQ(step->mesh.mesh->n_vertices(), 25u); // resolution 4: 5 x 5 points
  EXPECT_GT(step->bytes, 25u * 12u);
  EXPECT_EQ(cache.cached(2), step);
  EXPECT_EQ(cache.loads(), 1u);
}

TEST(StepCache, WantPrefetchesTheNextStepsInTheDirectionOfPlay) {
  TempDir dir;
  const auto files = writeNumbered(dir.path().string(), {0, 1, 2, 3, 4, 5});
  StepCache cache(files, std::size_t{1} << 30);
  cache.want(4, +1, 2); // 4, then 5 and (wrapping) 0
  EXPECT_TRUE(eventually([&] { return cache.cached(0) != nullptr; }));
  EXPECT_TRUE(cache.cached(4));
  EXPECT_TRUE(cache.cached(5));
  EXPECT_FALSE(cache.cached(1));
  cache.want(1, -1, 1); // backwards: 1 then 0 (held already)
  EXPECT_TRUE(eventually([&] { return cache.cached(1) != nullptr; }));
  EXPECT_FALSE(cache.cached(2));
}

TEST(StepCache, TheBudgetBoundsWhatIsHeld) {
  TempDir dir;
  std::vector<double> times(8, 0.0);
  // Every step the same size: resolution 2 for all.
  std::vector<std::string> files;
  for (int k = 0; k < 8; ++k) {
    files.push_back(dir.file("s_" + std::to_string(k) + ".vtp"));
    writeStep(files.back(), 30, k);
  }
  std::size_t one = 0;
  {
    StepCache probe(files, std::size_t{1} << 30);
    one = probe.wait(0)->bytes;
  }
  const std::size_t budget = one * 5 / 2; // two and a half steps
  StepCache cache(files, budget);
  for (std::size_t k = 0; k < files.size(); ++k) {
    cache.wait(k);
    EXPECT_LE(cache.bytes(), budget) << "after step " << k;
  }
  EXPECT_LE(cache.peakBytes(), budget + one);
  EXPECT_TRUE(cache.cached(7)); // the newest stays
  EXPECT_FALSE(cache.cached(0));
  cache.setBudget(0); // a smaller budget evicts at once, all but the step last asked for
  EXPECT_LE(cache.bytes(), one);
  EXPECT_FALSE(cache.cached(6));
  EXPECT_TRUE(cache.cached(7));
}

TEST(StepCache, ABudgetOfOneStepStillShowsEveryStepWhilePrefetching) {
  TempDir dir;
  const auto files = writeNumbered(dir.path().string(), {0, 1, 2, 3, 4, 5, 6, 7});
  StepCache cache(files, 1); // smaller than any step: prefetches must not push out the asked one
  for (std::size_t k = 0; k < files.size(); ++k) {
    cache.want(k, +1, 2);
    const auto step = cache.wait(k);
    ASSERT_TRUE(step);
    EXPECT_EQ(step->mesh.file, files[k]);
  }
}

TEST(StepCache, AStepThatFailsToLoadSaysWhy) {
  TempDir dir;
  const auto files = writeNumbered(dir.path().string(), {0.0, 1.0});
  writeFile(files[1], "<VTKFile type=\"PolyData\"><broken");
  StepCache cache(files, std::size_t{1} << 30);
  try {
    cache.wait(1);
    FAIL() << "a broken step loaded";
  } catch (const MeshLoadError& e) {
    EXPECT_NE(std::string(e.what()).find(files[1]), std::string::npos) << e.what();
  }
  EXPECT_FALSE(cache.problem(1).empty());
  EXPECT_TRUE(cache.problem(0).empty());
  EXPECT_TRUE(cache.wait(0)); // the others still load
}
