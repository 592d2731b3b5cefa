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
#include <string>

namespace {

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

void BM_Quatview(benchmark::State& state, int n) {
  const vtkSmartPointer<vtkUnstructuredGrid> g = tetGrid(n);
  qv::SceneObject o;
  o.volume = g;
  vtkNew<vtkRenderer> renderer;
  qv::SurfaceColoring coloring;
  qv::SectionCutRepresentation cut(renderer, coloring);
  vtkNew<vtkPolyData> surface;
  vtkNew<vtkMatrix4x4> placement;
  cut.update(qv::DrawState{o, surface, placement});
  vtkNew<vtkPlane> plane;
  vtkNew<vtkPlaneCollection> planes;
  planes->AddItem(plane);
  std::int64_t i = 0;
  for (auto _ : state) {
    movePlane(plane, i++);
    cut.setClipping(planes); // what a drag of the plane calls each frame
    benchmark::DoNotOptimize(cut.cut()->GetNumberOfCells());
  }
  counters(state, g, cut.cut()->GetNumberOfCells());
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
  return true;
}();

} // namespace

BENCHMARK_MAIN();
