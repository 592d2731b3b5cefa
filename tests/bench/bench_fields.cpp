// SPDX-License-Identifier: BSD-3-Clause
// The computed fields of issue 15 against VTK's vtkCurvatures, on a smooth
// height field z = 0.1 sin(3x) cos(3y) over [-1, 1]^2 (a regular grid, each
// cell split into two triangles), of 1 000 000 and 5 000 000 vertices:
//   fields/<size>/mean-curvature/{ours,vtkCurvatures}
//   fields/<size>/gaussian-curvature/{ours,vtkCurvatures}
//   fields/<size>/triangle-quality/ours
// <size> is 1Mv (1000 x 1000 vertices, 1 996 002 triangles) or 5Mv (2500 x
// 2000 vertices, 9 990 002 triangles); QUATVIEW_BENCH_SIZES=1M and 5M pick
// them (the other programs' size names, which count triangles there).
// "ours" is qv::computeMeanCurvature (and friends) on the OpenMesh mesh,
// flattening its faces included; "vtkCurvatures" runs the filter (mean or
// Gaussian) on a vtkPolyData of the same points and triangles, built once
// outside the timing loop, with Modified() + Update() each iteration (so its
// cell links are rebuilt every time, as our flat triangle array is).
// Counters: vertices, triangles, and the page faults per iteration.
#include "BenchFaults.h"
#include "BenchInputs.h"
#include "compute/ComputedFields.h"
#include "mesh/Mesh.h"

#include <vtkCellArray.h>
#include <vtkCurvatures.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using qvbench::GridSize;

// The grids, by the name QUATVIEW_BENCH_SIZES selects them with.
struct FieldSize {
  const char* filter; // "1M", "5M"
  GridSize grid;      // name as the rows print it
};
const FieldSize kSizes[] = {{"1M", {"1Mv", 999, 999}}, {"5M", {"5Mv", 2499, 1999}}};

// Points (x, y, 0.1 sin(3x) cos(3y)) of the grid, x across [-a, a] (a =
// cols / rows) and y across [-1, 1]; triangles as the benchmark inputs split
// their cells (qvbench::gridTriangle).
struct Arrays {
  std::vector<float> points;
  std::vector<std::uint32_t> triangles;
};
Arrays heightField(const GridSize& g) {
  Arrays a;
  a.points.resize(3 * g.vertices());
  const double aspect = static_cast<double>(g.cols) / g.rows;
  for (int j = 0; j <= g.rows; ++j) {
    for (int i = 0; i <= g.cols; ++i) {
      const double x = (2.0 * i / g.cols - 1.0) * aspect;
      const double y = 2.0 * j / g.rows - 1.0;
      float* p = &a.points[3 * (static_cast<std::size_t>(j) * (g.cols + 1) + i)];
      p[0] = static_cast<float>(x);
      p[1] = static_cast<float>(y);
      p[2] = static_cast<float>(0.1 * std::sin(3.0 * x) * std::cos(3.0 * y));
    }
  }
  a.triangles.resize(3 * g.triangles());
  for (std::size_t t = 0; t < g.triangles(); ++t) {
    qvbench::gridTriangle(g, t, &a.triangles[3 * t]);
  }
  return a;
}

// The same surface twice: an OpenMesh mesh for ours, a vtkPolyData for VTK.
struct Surface {
  qv::PolyMesh mesh;
  vtkSmartPointer<vtkPolyData> poly;
};

Surface& surface(const GridSize& g) {
  static std::map<std::string, std::unique_ptr<Surface>> cache;
  auto& slot = cache[g.name];
  if (slot) {
    return *slot;
  }
  slot = std::make_unique<Surface>();
  const Arrays a = heightField(g);
  qv::PolyMesh& mesh = slot->mesh;
  mesh.reserve(g.vertices(), g.vertices() + g.triangles(), g.triangles());
  for (std::size_t i = 0; i < g.vertices(); ++i) {
    mesh.add_vertex(qv::PolyMesh::Point(a.points[3 * i], a.points[3 * i + 1], a.points[3 * i + 2]));
  }
  for (std::size_t t = 0; t < g.triangles(); ++t) {
    mesh.add_face(qv::PolyMesh::VertexHandle(static_cast<int>(a.triangles[3 * t])),
                  qv::PolyMesh::VertexHandle(static_cast<int>(a.triangles[3 * t + 1])),
                  qv::PolyMesh::VertexHandle(static_cast<int>(a.triangles[3 * t + 2])));
  }
  vtkNew<vtkFloatArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(static_cast<vtkIdType>(g.vertices()));
  std::copy(a.points.begin(), a.points.end(), coords->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coords);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(g.triangles() + 1));
  for (vtkIdType t = 0; t <= static_cast<vtkIdType>(g.triangles()); ++t) {
    offsets->SetValue(t, 3 * t);
  }
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(a.triangles.size()));
  for (std::size_t k = 0; k < a.triangles.size(); ++k) {
    connectivity->SetValue(static_cast<vtkIdType>(k), a.triangles[k]);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  slot->poly = vtkSmartPointer<vtkPolyData>::New();
  slot->poly->SetPoints(points);
  slot->poly->SetPolys(cells);
  return *slot;
}

void setCounters(benchmark::State& state, const GridSize& g) {
  state.counters["vertices"] = static_cast<double>(g.vertices());
  state.counters["triangles"] = static_cast<double>(g.triangles());
}

template <qv::FieldArray (*Compute)(const qv::PolyMesh&)>
void ours(benchmark::State& state, const GridSize& g) {
  const qv::PolyMesh& mesh = surface(g).mesh;
  const qvbench::FaultCounter faults;
  for (auto _ : state) {
    qv::FieldArray field = Compute(mesh);
    benchmark::DoNotOptimize(field.values.data());
    benchmark::ClobberMemory();
  }
  faults.report(state);
  setCounters(state, g);
}

void vtk(benchmark::State& state, const GridSize& g, int curvatureType) {
  vtkNew<vtkCurvatures> filter;
  filter->SetInputData(surface(g).poly);
  filter->SetCurvatureType(curvatureType);
  const qvbench::FaultCounter faults;
  for (auto _ : state) {
    filter->Modified();
    filter->Update();
    benchmark::DoNotOptimize(filter->GetOutput()->GetPointData()->GetScalars());
    benchmark::ClobberMemory();
  }
  faults.report(state);
  setCounters(state, g);
}

void oursMean(benchmark::State& s, const GridSize& g) {
  ours<qv::computeMeanCurvature>(s, g);
}
void oursGaussian(benchmark::State& s, const GridSize& g) {
  ours<qv::computeGaussianCurvature>(s, g);
}
void oursQuality(benchmark::State& s, const GridSize& g) {
  ours<qv::computeTriangleQuality>(s, g);
}
void vtkMean(benchmark::State& s, const GridSize& g) {
  vtk(s, g, VTK_CURVATURE_MEAN);
}
void vtkGaussian(benchmark::State& s, const GridSize& g) {
  vtk(s, g, VTK_CURVATURE_GAUSS);
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (const GridSize& enabled : qvbench::enabledSizes()) {
    for (const FieldSize& size : kSizes) {
      if (std::string(enabled.name) != size.filter) {
        continue;
      }
      const GridSize& g = size.grid;
      struct Case {
        const char* name;
        void (*fn)(benchmark::State&, const GridSize&);
      };
      for (const Case& c :
           {Case{"mean-curvature/ours", oursMean}, Case{"mean-curvature/vtkCurvatures", vtkMean},
            Case{"gaussian-curvature/ours", oursGaussian},
            Case{"gaussian-curvature/vtkCurvatures", vtkGaussian},
            Case{"triangle-quality/ours", oursQuality}}) {
        const std::string name = std::string("fields/") + g.name + "/" + c.name;
        benchmark::RegisterBenchmark(name.c_str(), c.fn, g)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
