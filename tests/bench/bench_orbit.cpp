// SPDX-License-Identifier: BSD-3-Clause
// Frame time while orbiting: an offscreen 800x600 vtkRenderWindow (no MSAA,
// as batch mode) showing the PLY input with quatview's look (SceneRenderer),
// and one recorded drag played through the interactor, once through
// vtkQuatviewTrackballStyle and once through VTK's
// vtkInteractorStyleTrackballCamera, from the same starting camera.
//   orbit/<size>/{ours,vtk,bare}
// "bare" sets the cameras of the same drag (recorded from our style) with no
// style at all: the render cost alone. A frame is one mouse move: from handing the event to the
// interactor until the pixels are finished (glFinish). The reported time is
// the median frame of the drag; counters give its 95th percentile and max,
// style_ms the median part of a frame spent outside vtkRenderWindow::Render
// (event dispatch, the style's math, the camera update), and faults the page
// faults per frame.
// With QUATVIEW_BENCH_EXTRA=1 also orbit/<size>/proxy: the bare orbit drawing
// a vtkQuadricClustering proxy instead of the full mesh (a level of detail
// for the duration of a drag).
#include "BatchHarness.h"
#include "BenchMesh.h"
#include "EventPlayer.h"
#include "LevelOfDetail.h"
#include "SceneRenderer.h"
#include "batch/EventLog.h"
#include "scene/Scene.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkQuadricClustering.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <sys/resource.h>
#include <time.h>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kWidth = 800;
constexpr int kHeight = 600;

// A drag there and back, 200 pixels each way: 2 x 12 moves at 100k
// triangles, 2 x 6 at 1M, 2 x 3 at 5M (slow frames, same path).
std::vector<qv::LoggedEvent> dragLog(const qvbench::GridSize& g) {
  const int steps = g.triangles() >= 5000000 ? 3 : g.triangles() >= 1000000 ? 6 : 12;
  qvtest::EventLogBuilder log;
  log.drag("Left", 300, 300, 492, 364, steps).drag("Left", 492, 364, 300, 300, steps);
  return qv::parseEventLog(log.text(), "orbit drag");
}

struct View {
  qv::Scene scene;
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  std::unique_ptr<qv::SceneRenderer> sceneRenderer;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor;
  vtkSmartPointer<vtkQuatviewTrackballStyle> ours;
  vtkSmartPointer<vtkInteractorStyleTrackballCamera> theirs;
  vtkSmartPointer<vtkCallbackCommand> frameCounter, renderTimer;
  vtkSmartPointer<vtkPolyData> proxy;
  qv::CameraState start;
  struct Pose {
    double position[3], focal[3], up[3];
  };
  std::vector<Pose> path; // the camera after each move of the drag
  long frames = 0;
  Clock::time_point renderStart;
  // The "lod" case: quatview's level of detail (ViewController's wiring:
  // the style's Start/EndInteractionEvent switch the SceneRenderer).
  bool lod = false;
  vtkSmartPointer<vtkCallbackCommand> lodSwitch;
};

void switchLod(vtkObject*, unsigned long event, void* clientData, void*) {
  auto* v = static_cast<View*>(clientData);
  if (v->lod) {
    v->sceneRenderer->setInteracting(event == vtkCommand::StartInteractionEvent);
  }
}

void countFrame(vtkObject*, unsigned long, void* clientData, void*) {
  ++static_cast<View*>(clientData)->frames;
}

void markRenderStart(vtkObject*, unsigned long, void* clientData, void*) {
  static_cast<View*>(clientData)->renderStart = Clock::now();
}

double cpuSeconds() { // every thread of the process (llvmpipe renders in several)
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

long minorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

View& view(const qvbench::GridSize& g) {
  static std::map<std::string, std::unique_ptr<View>> views;
  auto& slot = views[g.name];
  if (slot) {
    return *slot;
  }
  slot = std::make_unique<View>();
  View& v = *slot;
  qv::LoadedMesh loaded = qv::loadMesh(qvbench::inputPath(qvbench::inputDir(), g, "ply"));
  v.scene.add("grid", "", loaded.format, std::move(loaded.mesh));
  v.window = vtkSmartPointer<vtkRenderWindow>::New();
  v.window->SetOffScreenRendering(1);
  v.window->SetMultiSamples(0);
  v.window->SetSize(kWidth, kHeight);
  v.renderer = vtkSmartPointer<vtkRenderer>::New();
  v.window->AddRenderer(v.renderer);
  v.sceneRenderer = std::make_unique<qv::SceneRenderer>(v.renderer);
  v.interactor = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  v.interactor->SetRenderWindow(v.window);
  v.interactor->SetSize(kWidth, kHeight);
  v.ours = vtkSmartPointer<vtkQuatviewTrackballStyle>::New();
  v.ours->SetDefaultRenderer(v.renderer);
  v.ours->SetSpinEnabled(false);
  v.ours->SetPlaybackMode(true);
  v.theirs = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  v.theirs->SetDefaultRenderer(v.renderer);
  v.interactor->SetInteractorStyle(v.ours);
  v.interactor->Initialize(); // enables rendering from the interactor
  v.sceneRenderer->sync(v.scene);
  v.window->Render();
  v.ours->ResetView(); // quatview's framing, the start of every drag
  v.start = v.ours->GetCameraState();
  v.frameCounter = vtkSmartPointer<vtkCallbackCommand>::New();
  v.frameCounter->SetClientData(&v);
  v.frameCounter->SetCallback(countFrame);
  v.window->AddObserver(vtkCommand::EndEvent, v.frameCounter);
  v.renderTimer = vtkSmartPointer<vtkCallbackCommand>::New();
  v.renderTimer->SetClientData(&v);
  v.renderTimer->SetCallback(markRenderStart);
  v.window->AddObserver(vtkCommand::StartEvent, v.renderTimer);
  v.lodSwitch = vtkSmartPointer<vtkCallbackCommand>::New();
  v.lodSwitch->SetClientData(&v);
  v.lodSwitch->SetCallback(switchLod);
  v.ours->AddObserver(vtkCommand::StartInteractionEvent, v.lodSwitch);
  v.ours->AddObserver(vtkCommand::EndInteractionEvent, v.lodSwitch);
  // One untimed drag: warms the pipeline up and records the camera path.
  vtkCamera* cam = v.renderer->GetActiveCamera();
  for (const qv::LoggedEvent& e : dragLog(g)) {
    qv::playEvents(v.interactor, {e});
    if (e.name == "MouseMoveEvent") {
      View::Pose p{};
      cam->GetPosition(p.position);
      cam->GetFocalPoint(p.focal);
      cam->GetViewUp(p.up);
      v.path.push_back(p);
    }
  }
  return v;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

struct Frames {
  std::vector<double> wall, outside, cpu;
  long faults = 0;
  void clear() {
    wall.clear();
    outside.clear();
    cpu.clear();
    faults = 0;
  }
};

void report(benchmark::State& state, const Frames& f, const View& v) {
  const std::vector<double>& frames = f.wall;
  state.SetIterationTime(percentile(frames, 0.5));
  state.counters["cpu_ms"] = 1e3 * percentile(f.cpu, 0.5);
  state.counters["style_ms"] = 1e3 * percentile(f.outside, 0.5);
  state.counters["faults"] = static_cast<double>(f.faults) / static_cast<double>(frames.size());
  state.counters["p95_ms"] = 1e3 * percentile(frames, 0.95);
  state.counters["max_ms"] = 1e3 * percentile(frames, 1.0);
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["triangles"] = static_cast<double>(v.scene.at(0).mesh->n_faces());
}

// Plays the drag through a style; each mouse move must render one frame.
// With `lod`, quatview's shipping configuration: big meshes drawn with their
// proxy while the mouse is down (counters: the proxy's cost and size, the
// press and the full-resolution frame after the release).
void orbitStyle(benchmark::State& state, const qvbench::GridSize& g, bool useOurs, bool lod) {
  View& v = view(g);
  const std::vector<qv::LoggedEvent> log = dragLog(g);
  Frames frames;
  std::vector<double> presses, releases;
  v.lod = lod;
  for (auto _ : state) {
    v.interactor->SetInteractorStyle(nullptr);
    v.ours->SetCameraState(v.start); // the same camera for both styles
    if (useOurs) {
      v.interactor->SetInteractorStyle(v.ours);
      v.ours->SetCurrentRenderer(v.renderer);
    } else {
      v.interactor->SetInteractorStyle(v.theirs);
    }
    v.window->Render();
    v.window->WaitForCompletion();
    frames.clear();
    for (const qv::LoggedEvent& e : log) {
      const long before = v.frames;
      const long f0 = minorFaults();
      const double c0 = cpuSeconds();
      const auto t0 = Clock::now();
      qv::playEvents(v.interactor, {e});
      v.window->WaitForCompletion();
      const auto t1 = Clock::now();
      if (e.name == "MouseMoveEvent") {
        if (v.frames != before + 1) {
          state.SkipWithError("a mouse move did not render exactly one frame");
          return;
        }
        frames.faults += minorFaults() - f0;
        frames.cpu.push_back(cpuSeconds() - c0);
        frames.wall.push_back(std::chrono::duration<double>(t1 - t0).count());
        // What is not between Render's StartEvent and the finished pixels
        // is the style's (and the event dispatch's).
        const double render = std::chrono::duration<double>(t1 - v.renderStart).count();
        frames.outside.push_back(std::max(0.0, frames.wall.back() - render));
      } else if (e.name == "LeftButtonPressEvent") {
        presses.push_back(std::chrono::duration<double>(t1 - t0).count());
      } else if (e.name == "LeftButtonReleaseEvent") {
        releases.push_back(std::chrono::duration<double>(t1 - t0).count());
      }
    }
  }
  v.lod = false;
  v.sceneRenderer->setInteracting(false);
  report(state, frames, v);
  if (lod && qv::drawnTriangles(v.scene.at(0).polyData) > v.sceneRenderer->lodThreshold()) {
    // What the first drag after loading (or a bake) pays once, on the press.
    const auto t0 = Clock::now();
    const auto proxy =
        qv::makeLodProxy(v.scene.at(0).polyData, qv::SceneRenderer::kDefaultLodBudget);
    state.counters["proxy_ms"] = 1e3 * std::chrono::duration<double>(Clock::now() - t0).count();
    state.counters["proxy_triangles"] = static_cast<double>(qv::drawnTriangles(proxy));
    state.counters["press_ms"] = 1e3 * percentile(presses, 0.5);
    state.counters["release_ms"] = 1e3 * percentile(releases, 0.5);
  }
}

// The cameras of the same drag set directly: the render cost only.
void orbitBare(benchmark::State& state, const qvbench::GridSize& g, vtkPolyData* replacement) {
  View& v = view(g);
  vtkActor* actor = v.sceneRenderer->actor(0);
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  if (replacement) {
    mapper->SetInputData(replacement);
  }
  Frames frames;
  for (auto _ : state) {
    v.interactor->SetInteractorStyle(nullptr);
    v.ours->SetCameraState(v.start);
    v.window->Render();
    v.window->WaitForCompletion();
    frames.clear();
    vtkCamera* cam = v.renderer->GetActiveCamera();
    for (const View::Pose& p : v.path) {
      const long f0 = minorFaults();
      const double c0 = cpuSeconds();
      const auto t0 = Clock::now();
      cam->SetPosition(p.position);
      cam->SetFocalPoint(p.focal);
      cam->SetViewUp(p.up);
      v.renderer->ResetCameraClippingRange();
      v.window->Render();
      v.window->WaitForCompletion();
      const auto t1 = Clock::now();
      frames.faults += minorFaults() - f0;
      frames.cpu.push_back(cpuSeconds() - c0);
      frames.wall.push_back(std::chrono::duration<double>(t1 - t0).count());
      frames.outside.push_back(std::max(
          0.0, frames.wall.back() - std::chrono::duration<double>(t1 - v.renderStart).count()));
    }
  }
  if (replacement) {
    mapper->SetInputData(v.scene.at(0).polyData);
    v.window->Render();
  }
  report(state, frames, v);
}

// Our style with a section plane through the middle (issue 18): what the
// GPU clipping and the inside colour add to a frame.
void orbitClipped(benchmark::State& state, const qvbench::GridSize& g, bool lod) {
  View& v = view(g);
  v.scene.setSection(
      qv::makeSectionPlane(v.scene.visibleBounds().center(), qv::Vec3(0.3, 0.2, -1)));
  v.sceneRenderer->updateSection(v.scene);
  orbitStyle(state, g, true, lod);
  v.scene.setSection(qv::SectionPlane{});
  v.sceneRenderer->updateSection(v.scene);
}

void orbitProxy(benchmark::State& state, const qvbench::GridSize& g) {
  View& v = view(g);
  if (!v.proxy) {
    const auto t0 = Clock::now();
    auto cluster = vtkSmartPointer<vtkQuadricClustering>::New();
    cluster->SetInputData(v.scene.at(0).polyData);
    cluster->SetNumberOfDivisions(400, 400, 400);
    cluster->Update();
    v.proxy = cluster->GetOutput();
    std::fprintf(stderr, "bench_orbit: %s proxy of %lld triangles in %.0f ms\n", g.name,
                 static_cast<long long>(v.proxy->GetNumberOfPolys()),
                 1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
  }
  orbitBare(state, g, v.proxy);
  state.counters["proxy_triangles"] = static_cast<double>(v.proxy->GetNumberOfPolys());
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const bool extra = std::getenv("QUATVIEW_BENCH_EXTRA") != nullptr;
  // One drag per repetition; the time is the median frame of the drag.
  auto setup = [](benchmark::internal::Benchmark* b) {
    b->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
  };
  for (const auto& g : qvbench::enabledSizes()) {
    const std::string base = std::string("orbit/") + g.name + "/";
    setup(benchmark::RegisterBenchmark((base + "ours").c_str(), orbitStyle, g, true, false));
    setup(benchmark::RegisterBenchmark((base + "vtk").c_str(), orbitStyle, g, false, false));
    setup(benchmark::RegisterBenchmark((base + "clipped").c_str(), orbitClipped, g, false));
    setup(benchmark::RegisterBenchmark((base + "clipped-lod").c_str(), orbitClipped, g, true));
    setup(benchmark::RegisterBenchmark((base + "lod").c_str(), orbitStyle, g, true, true));
    setup(benchmark::RegisterBenchmark((base + "bare").c_str(), orbitBare, g, nullptr));
    if (extra) {
      setup(benchmark::RegisterBenchmark((base + "proxy").c_str(), orbitProxy, g));
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
