// SPDX-License-Identifier: BSD-3-Clause
// The solid section per drag frame (issue 30): the cost of cutting a
// tetrahedral grid with the section plane as it moves, at about 100k and 1M
// tetrahedra (a lattice of 28^3 / 60^3 points, each voxel cut into
// tetrahedra by vtkDataSetTriangleFilter), side by side with what ParaView's
// Clip filter (vtkTableBasedClipDataSet) costs on the same grid per move:
//   section/<size>/quatview     SectionCutRepresentation's recut (vtkCutter
//                                through its 3-D linear grid plane cutter), the
//                                plane moved each iteration as a drag moves it
//   section/<size>/vtkCutter     the bare filter, for the ratio
//   section/<size>/paraviewClip  vtkTableBasedClipDataSet by the same plane
// Counters: tets, cut triangles, and grid_MiB, the grid's memory as VTK
// counts it (GetActualMemorySize): what keeping a volume costs.
#include "SectionCutRepresentation.h"
#include "SurfaceColoring.h"
#include "TestShapes.h"
#include "mesh/MeshBridge.h"

#include <vtkCutter.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkTableBasedClipDataSet.h>
#include <vtkUnstructuredGrid.h>

#include <benchmark/benchmark.h>
#include <map>
#include <memory>
#include <string>

namespace {

const std::vector<std::uint32_t> kNoCopies;

struct Size {
  const char* name;
  int points; // per side
};
const Size kSizes[] = {{"100k", 28}, {"1M", 60}}; // 5 (n - 1)^3 tets: 98k, 1.03M

vtkSmartPointer<vtkUnstructuredGrid> tetGrid(int n) {
  static std::map<int, vtkSmartPointer<vtkUnstructuredGrid>> made;
  auto& g = made[n];
  if (g == nullptr) {
    vtkNew<vtkImageData> image;
    image->SetDimensions(n, n, n);
    image->SetSpacing(1.0 / (n - 1), 1.0 / (n - 1), 1.0 / (n - 1));
    vtkNew<vtkDataSetTriangleFilter> tets;
    tets->SetInputData(image);
    tets->Update();
    g = tets->GetOutput();
    vtkNew<vtkDoubleArray> t;
    t->SetName("temperature");
    for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) {
      double p[3];
      g->GetPoint(i, p);
      t->InsertNextValue(p[0] + 2 * p[1] + 3 * p[2]);
    }
    g->GetPointData()->AddArray(t);
  }
  return g;
}

// The plane of iteration i: a drag sweeping it through the middle third.
void movePlane(vtkPlane* plane, std::int64_t i) {
  plane->SetOrigin(0.5, 0.5, 0.33 + 0.33 * static_cast<double>(i % 97) / 97.0);
  plane->SetNormal(0.2, 0.3, -1.0);
}

void counters(benchmark::State& state, vtkUnstructuredGrid* g, vtkIdType triangles) {
  state.counters["tets"] = static_cast<double>(g->GetNumberOfCells());
  state.counters["cut_triangles"] = static_cast<double>(triangles);
  state.counters["grid_MiB"] = static_cast<double>(g->GetActualMemorySize()) / 1024.0;
}

// An object's SectionCutRepresentation in a renderer of its own, and the
// plane a drag moves: one recut per move() is the cost of a drag frame.
struct MovingCut {
  qv::SceneObject object;
  vtkNew<vtkRenderer> renderer;
  qv::SurfaceColoring coloring;
  std::unique_ptr<qv::SectionCutRepresentation> cut;
  vtkNew<vtkPlane> plane;
  vtkNew<vtkPlaneCollection> planes;
  void start(vtkPolyData* surface) {
    cut = std::make_unique<qv::SectionCutRepresentation>(renderer, coloring);
    object.polyData = surface; // what a cap cuts
    vtkNew<vtkMatrix4x4> placement;
    cut->update(qv::DrawState{object, surface, placement, {kNoCopies, kNoCopies, true}});
    planes->AddItem(plane);
  }
  vtkIdType move() {
    cut->setClipping(planes); // what a drag of the plane calls each frame
    return cut->cut()->GetNumberOfCells();
  }
};

void BM_Quatview(benchmark::State& state, int n) {
  const vtkSmartPointer<vtkUnstructuredGrid> g = tetGrid(n);
  MovingCut m;
  m.object.volume = g;
  vtkNew<vtkPolyData> surface;
  m.start(surface);
  std::int64_t i = 0;
  vtkIdType triangles = 0;
  for (auto _ : state) {
    movePlane(m.plane, i++);
    benchmark::DoNotOptimize(triangles = m.move());
  }
  counters(state, g, triangles);
}

// A VTK filter alone, cut by the moving plane: vtkCutter or ParaView's Clip.
template <typename Filter>
void BM_Filter(benchmark::State& state, int n, void (Filter::*setFunction)(vtkImplicitFunction*)) {
  const vtkSmartPointer<vtkUnstructuredGrid> g = tetGrid(n);
  vtkNew<vtkPlane> plane;
  vtkNew<Filter> filter;
  filter->SetInputData(g);
  (filter.Get()->*setFunction)(plane);
  std::int64_t i = 0;
  for (auto _ : state) {
    movePlane(plane, i++);
    filter->Update();
  }
  counters(state, g, vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfCells());
}

// The cap of a closed surface (no volume): a torus of around x around / 2
// quads, capped where the moving plane cuts it, as a drag of the plane
// would (outside a drag: during one a big surface's cap waits).
void BM_Cap(benchmark::State& state, int around) {
  MovingCut m;
  m.object.mesh = std::make_shared<qv::PolyMesh>(qvtest::makeTorus(around, around / 2, 1.0, 0.4));
  vtkSmartPointer<vtkPolyData> surface = qv::toPolyData(*m.object.mesh);
  m.start(surface);
  std::int64_t i = 0;
  vtkIdType triangles = 0;
  for (auto _ : state) {
    m.plane->SetOrigin(0, 0, -0.3 + 0.6 * static_cast<double>(i++ % 97) / 97.0);
    m.plane->SetNormal(0.1, 0.2, 1.0);
    benchmark::DoNotOptimize(triangles = m.move());
  }
  state.counters["quads"] = static_cast<double>(surface->GetNumberOfPolys());
  state.counters["cap_triangles"] = static_cast<double>(triangles);
}

const bool registered = [] {
  for (const Size& s : kSizes) {
    const std::string base = std::string("section/") + s.name + "/";
    const int n = s.points;
    benchmark::RegisterBenchmark((base + "quatview").c_str(), BM_Quatview, n)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((base + "vtkCutter").c_str(), BM_Filter<vtkCutter>, n,
                                 &vtkCutter::SetCutFunction)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((base + "paraviewClip").c_str(),
                                 BM_Filter<vtkTableBasedClipDataSet>, n,
                                 &vtkTableBasedClipDataSet::SetClipFunction)
        ->Unit(benchmark::kMillisecond);
  }
  // around x around / 2 quads: 1M and 5M triangles.
  benchmark::RegisterBenchmark("cap/1M/quatview", BM_Cap, 1000)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("cap/5M/quatview", BM_Cap, 2236)->Unit(benchmark::kMillisecond);
  return true;
}();

} // namespace

BENCHMARK_MAIN();
