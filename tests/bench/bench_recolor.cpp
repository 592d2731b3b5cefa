// SPDX-License-Identifier: BSD-3-Clause
// Colouring by a field, as a user changes it: an offscreen 800x600 view
// (quatview's SceneRenderer, as batch mode) of a grid of 1M or 5M vertices
// with two point fields, timed from the change to the finished frame
// (glFinish), so the upload of the new values is in it.
//   recolor/<size>/field      a different field each iteration (new values)
//   recolor/<size>/colormap   the same field, another colormap (the table only)
//   recolor/<size>/range      the same field, another fixed range
//   recolor/<size>/frame      nothing changed: one frame of the coloured mesh
//   recolor/<size>/solid      one frame of the same mesh in its solid colour
//   recolor/<size>/{field,colormap}-cpu   the change without the frame: what
//                             quatview computes before VTK maps and uploads
// The change rows also report plain_frame_ms, an unchanged frame drawn
// beside each timed one: the change costs its time minus that.
// Sizes are vertices; QUATVIEW_BENCH_SIZES=1M or 5M picks one (default both).
#include "BenchMesh.h"
#include "OffscreenView.h"
#include "SceneMeshes.h"
#include "ViewController.h"
#include "scene/SceneColoring.h"

#include <vtkRenderWindow.h>

#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>

namespace {

using qvbench::GridSize;

struct RecolorSize {
  const char* filter; // "1M", "5M"
  GridSize grid;
};
const RecolorSize kSizes[] = {{"1M", {"1Mv", 999, 999}}, {"5M", {"5Mv", 2499, 1999}}};

struct Fixture {
  qv::Scene scene;
  std::unique_ptr<qv::OffscreenView> view;
};

// The grid with fields "wave" and "ripple", in a view that has drawn it once.
Fixture& fixture(const GridSize& g) {
  static std::map<std::string, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[g.name];
  if (slot) {
    return *slot;
  }
  slot = std::make_unique<Fixture>();
  qv::PolyMesh mesh;
  qvbench::buildGrid(g, mesh);
  qv::computeNormals(mesh);
  qv::FieldArray wave{"wave", qv::FieldAssociation::Point, 1, {}};
  qv::FieldArray ripple{"ripple", qv::FieldAssociation::Point, 1, {}};
  for (const auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    wave.values.push_back(std::sin(3.0 * p[0]) * std::cos(2.0 * p[1]));
    ripple.values.push_back(std::cos(5.0 * std::hypot(p[0], p[1])));
  }
  qvtest::addWithArrays(slot->scene, "grid", std::move(mesh), {wave, ripple});
  slot->view = std::make_unique<qv::OffscreenView>(800, 600);
  slot->view->controller().syncScene(slot->scene);
  slot->view->render();
  return *slot;
}

void frame(Fixture& f, bool render = true) {
  f.view->controller().updateObject(0);
  if (render) {
    f.view->render();
    f.view->window()->WaitForCompletion();
  }
}

qv::Coloring coloringBy(const char* array) {
  qv::Coloring c;
  c.array = array;
  return c;
}

void run(benchmark::State& state, const GridSize& g, const std::string& name) {
  Fixture& f = fixture(g);
  // "-cpu": quatview's part alone (the colouring resolved, the values and
  // the transfer function made), no frame drawn.
  const bool render = name.find("-cpu") == std::string::npos;
  const std::string what = render ? name : name.substr(0, name.size() - 4);
  qv::Coloring a = coloringBy("wave"), b = coloringBy("wave");
  if (what == "field") {
    b = coloringBy("ripple");
  } else if (what == "colormap") {
    b.colormap = "inferno";
  } else if (what == "range") {
    a.range = std::array<double, 2>{-1.0, 1.0};
    b.range = std::array<double, 2>{-0.5, 0.5};
  } else if (what == "solid") {
    a = b = qv::Coloring{};
  }
  qv::setColoring(f.scene, 0, a);
  frame(f);
  const bool change = what != "frame" && what != "solid";
  bool flip = false;
  // Beside each timed change, untimed, a frame with no change: the paired
  // difference is what the change costs over drawing (llvmpipe's frame of
  // 2M triangles alone is far above 50 ms, and this machine is noisy).
  double plain = 0.0;
  for (auto _ : state) {
    if (change) {
      qv::setColoring(f.scene, 0, flip ? a : b);
      flip = !flip;
    }
    frame(f, render);
    if (change && render) {
      state.PauseTiming();
      const auto t0 = std::chrono::steady_clock::now();
      frame(f);
      plain +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      state.ResumeTiming();
    }
  }
  state.counters["vertices"] = static_cast<double>(g.vertices());
  if (change && render && state.iterations() > 0) {
    // Reported beside the time: the unchanged frame, and the change's cost
    // over it (time per iteration minus this).
    state.counters["plain_frame_ms"] = plain / static_cast<double>(state.iterations());
  }
}

void registerAll() {
  const char* env = std::getenv("QUATVIEW_BENCH_SIZES");
  for (const RecolorSize& s : kSizes) {
    if (env && *env && std::strstr(env, s.filter) == nullptr) {
      continue;
    }
    for (const char* what :
         {"field", "colormap", "range", "frame", "solid", "field-cpu", "colormap-cpu"}) {
      const std::string name = std::string("recolor/") + s.grid.name + "/" + what;
      const GridSize g = s.grid;
      benchmark::RegisterBenchmark(
          name.c_str(), [g, w = std::string(what)](benchmark::State& st) { run(st, g, w); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  registerAll();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
