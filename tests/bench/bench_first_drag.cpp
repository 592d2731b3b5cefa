// SPDX-License-Identifier: BSD-3-Clause
// The first drag right after opening a big file, as the window does it: the
// file drawn from its arrays, its halfedge mesh building and its
// level-of-detail proxy made on workers, the feature split pending, and a
// press and 40 mouse moves at once, 15 ms apart (about a second of a drag,
// while the workers finish). Each move's frame is timed (the window's budget
// for a drag frame is 100 ms); the first is what a person sees first.
//   QUATVIEW_BENCH_SIZES=1M xvfb-run -a build/bench/bench_first_drag
#include "BenchInputs.h"
#include "OffscreenView.h"
#include "SceneRenderer.h"
#include "ViewController.h"
#include "scene/MeshBuild.h"
#include "scene/Scene.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>

#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <thread>

namespace {

constexpr int kWidth = 800, kHeight = 600, kMoves = 40;

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void firstDrag(benchmark::State& state, const qvbench::GridSize& g) {
  std::vector<double> first, worst, press;
  for (auto _ : state) {
    state.PauseTiming();
    qv::Scene scene;
    qv::OffscreenView view(kWidth, kHeight);
    qv::ViewController& c = view.controller();
    c.sceneRenderer().setBackgroundProxies(true); // as the window
    c.style()->SetSpinEnabled(false);
    const std::string file = qvbench::torusPath(qvbench::inputDir(), g, "ply");
    qv::addOpened(scene, "torus", file, qv::openMesh(file));
    c.syncScene(scene);
    view.render(); // the first frame; the build, proxy and split run on
    state.ResumeTiming();
    vtkGenericRenderWindowInteractor* i = view.interactor();
    const auto t0 = Clock::now();
    i->SetEventInformation(kWidth / 2, kHeight / 2);
    i->InvokeEvent(vtkCommand::LeftButtonPressEvent);
    press.push_back(msSince(t0));
    double slowest = 0;
    for (int k = 1; k <= kMoves; ++k) {
      const auto t = Clock::now();
      i->SetEventInformation(kWidth / 2 + 4 * (k % 20), kHeight / 2 + 2 * (k % 20));
      i->InvokeEvent(vtkCommand::MouseMoveEvent);
      if (k == 1) {
        first.push_back(msSince(t0)); // press and first move: the first change seen
      }
      slowest = std::max(slowest, msSince(t));
      c.takeReadySplits(); // the window's poll between events
      std::this_thread::sleep_for(std::chrono::milliseconds(15)); // a hand's pace
    }
    worst.push_back(slowest);
    i->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
    state.PauseTiming();
    qv::finishMeshBuild(scene, 0); // not timed: the build's own end
    state.ResumeTiming();
  }
  std::sort(first.begin(), first.end());
  std::sort(worst.begin(), worst.end());
  std::sort(press.begin(), press.end());
  state.counters["first_frame_ms"] = first[first.size() / 2];
  state.counters["press_ms"] = press[press.size() / 2];
  state.counters["slowest_frame_ms"] = worst[worst.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
  for (const qvbench::GridSize& g : qvbench::enabledSizes()) {
    if (std::string(g.name) == "100k") {
      continue;
    }
    benchmark::RegisterBenchmark((std::string("first_drag/") + g.name).c_str(),
                                 [g](benchmark::State& s) { firstDrag(s, g); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
