// SPDX-License-Identifier: BSD-3-Clause
// Orbiting a point cloud (issue 30): frame time of an offscreen 800x600 view
// (no MSAA, as batch mode) drawing 100k, 1M and 10M points with quatview's look
// (SceneRenderer: round lit sprites of 3 px, coloured by a point property),
// the camera turned 1 degree a frame:
//   cloud/<size>/still  every point (a frame after the drag ends)
//   cloud/<size>/drag   while a drag runs: the sample of about
//                       SceneRenderer::kDefaultPointBudget points
// A frame is Render() until the pixels are finished (WaitForCompletion).
// The points: a noisy sphere shell, as a scan of a round object gives.
#include "SceneRenderer.h"
#include "scene/Scene.h"
#include "scene/SceneColoring.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <benchmark/benchmark.h>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>

namespace {

struct CloudView {
  qv::Scene scene;
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  std::unique_ptr<qv::SceneRenderer> drawing;
};

CloudView& view(std::size_t points) {
  static std::map<std::size_t, std::unique_ptr<CloudView>> made;
  auto& slot = made[points];
  if (slot) {
    return *slot;
  }
  slot = std::make_unique<CloudView>();
  CloudView& v = *slot;
  std::mt19937 rng(7);
  std::normal_distribution<float> n;
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToFloat();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(points));
  qv::FieldArray height{"height", qv::FieldAssociation::Point, 1, {}};
  height.values.reserve(points);
  for (std::size_t i = 0; i < points; ++i) {
    float d[3] = {n(rng), n(rng), n(rng)};
    const float r = (1.0f + 0.01f * n(rng)) / std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    pts->SetPoint(static_cast<vtkIdType>(i), d[0] * r, d[1] * r, d[2] * r);
    height.values.push_back(d[2] * r);
  }
  auto o = std::make_unique<qv::SceneObject>();
  o->name = "cloud";
  o->polyData = vtkSmartPointer<vtkPolyData>::New();
  o->polyData->SetPoints(pts);
  o->polyData->SetPolys(vtkSmartPointer<vtkCellArray>::New());
  o->mesh = std::make_shared<qv::PolyMesh>();
  for (std::size_t i = 0; i < points; ++i) { // the vertex count a colouring checks
    o->mesh->add_vertex(qv::PolyMesh::Point(0, 0, 0));
  }
  o->fields.push_back(std::move(height));
  v.scene.add(std::move(o));
  qv::Coloring c;
  c.array = "height";
  qv::setColoring(v.scene, 0, c);
  v.window = vtkSmartPointer<vtkRenderWindow>::New();
  v.window->SetOffScreenRendering(1);
  v.window->SetMultiSamples(0);
  v.window->SetSize(800, 600);
  v.renderer = vtkSmartPointer<vtkRenderer>::New();
  v.window->AddRenderer(v.renderer);
  v.drawing = std::make_unique<qv::SceneRenderer>(v.renderer);
  v.drawing->sync(v.scene);
  v.renderer->ResetCamera();
  v.window->Render();
  return v;
}

void orbit(benchmark::State& state, std::size_t points, bool drag) {
  CloudView& v = view(points);
  v.drawing->setInteracting(drag);
  v.window->Render(); // the sample's first upload is not a frame of the orbit
  for (auto _ : state) {
    v.renderer->GetActiveCamera()->Azimuth(1.0);
    v.renderer->ResetCameraClippingRange();
    v.window->Render();
    v.window->WaitForCompletion();
  }
  v.drawing->setInteracting(false);
  state.counters["points"] = static_cast<double>(points);
}

const int kRegistered = [] {
  for (const auto& [name, points] : {std::pair<const char*, std::size_t>{"100k", 100'000},
                                     {"1M", 1'000'000},
                                     {"10M", 10'000'000}}) {
    for (const bool drag : {false, true}) {
      const std::string n = std::string("cloud/") + name + (drag ? "/drag" : "/still");
      benchmark::RegisterBenchmark(n.c_str(), orbit, points, drag)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(1.0);
    }
  }
  return 0;
}();

} // namespace

BENCHMARK_MAIN();
