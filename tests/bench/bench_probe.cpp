// SPDX-License-Identifier: BSD-3-Clause
// The probe (v) under a moving cursor on the closed torus of the bench
// inputs, in an 800x600 offscreen view: the pick through the view's cell
// locators (interactors/PickLocators.h) beside vtkCellPicker's own loop over
// every cell (what quatview did before), and the whole hover: the pick, the
// label and the frame that shows it (the scene's picture kept, the label
// drawn over it: InspectionTools).
//   QUATVIEW_BENCH_SIZES=1M xvfb-run -a build/bench/bench_probe
#include "BenchInputs.h"
#include "InspectionTools.h"
#include "OffscreenView.h"
#include "PickLocators.h"
#include "SceneRenderer.h"
#include "SurfaceProbe.h"
#include "ViewController.h"
#include "meshio/MeshLoader.h"
#include "scene/Scene.h"

#include <vtkRenderWindow.h>

#include <benchmark/benchmark.h>
#include <chrono>
#include <map>
#include <memory>

namespace {

constexpr int kWidth = 800, kHeight = 600;

struct ProbeView {
  qv::Scene scene;
  qv::OffscreenView view{kWidth, kHeight};
  qv::PickLocators locators;
  double buildMs = 0;
  int step = 0;
  // The cursor's next place: along the torus's upper half, left to right.
  std::pair<int, int> next() {
    step = (step + 7) % 400;
    return {200 + step, 200 + (step * 13) % 60};
  }
};

ProbeView& view(const qvbench::GridSize& g) {
  static std::map<std::string, std::unique_ptr<ProbeView>> views;
  auto& slot = views[g.name];
  if (!slot) {
    slot = std::make_unique<ProbeView>();
    ProbeView& v = *slot;
    qv::LoadedMesh m = qv::loadMesh(qvbench::torusPath(qvbench::inputDir(), g, "ply"));
    v.scene.add("torus", "", m.format, std::move(m.mesh));
    v.view.controller().syncScene(v.scene);
    v.view.render();
    const auto t0 = std::chrono::steady_clock::now();
    qv::probeAt(v.view.controller().renderer(), v.view.controller().sceneRenderer(), v.scene,
                kWidth / 2, kHeight / 3, &v.locators); // builds the locator
    v.buildMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  return *slot;
}

void pick(benchmark::State& state, const qvbench::GridSize& g, bool located) {
  ProbeView& v = view(g);
  qv::ViewController& c = v.view.controller();
  int hits = 0;
  for (auto _ : state) {
    const auto [x, y] = v.next();
    const auto r = qv::probeAt(c.renderer(), c.sceneRenderer(), v.scene, x, y,
                               located ? &v.locators : nullptr);
    hits += r ? 1 : 0;
    benchmark::DoNotOptimize(r);
  }
  state.counters["hit_fraction"] = double(hits) / double(state.iterations());
  state.counters["locator_build_ms"] = v.buildMs;
  state.counters["locator_builds"] = v.locators.builds();
}

// What a user waits for: hover() reads the surface, places the label and
// renders the frame that shows it (through the view's own locators).
void hover(benchmark::State& state, const qvbench::GridSize& g) {
  ProbeView& v = view(g);
  qv::InspectionTools& tools = v.view.controller().inspection();
  tools.setProbe(true);
  tools.hover(kWidth / 2, kHeight / 3); // the frame that adds the label's layer, untimed
  for (auto _ : state) {
    const auto [x, y] = v.next();
    tools.hover(x, kHeight - y);
  }
  tools.setProbe(false);
}

void registerAll() {
  for (const qvbench::GridSize& g : qvbench::enabledSizes()) {
    if (std::string(g.name) == "100k") {
      continue;
    }
    const std::string base = std::string("probe/") + g.name;
    benchmark::RegisterBenchmark((base + "/pick/locator").c_str(),
                                 [g](benchmark::State& s) { pick(s, g, true); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark((base + "/pick/vtkCellPicker").c_str(),
                                 [g](benchmark::State& s) { pick(s, g, false); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark((base + "/hover").c_str(),
                                 [g](benchmark::State& s) { hover(s, g); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

} // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
