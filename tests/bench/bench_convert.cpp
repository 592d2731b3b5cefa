// SPDX-License-Identifier: BSD-3-Clause
// OpenMesh -> vtkPolyData (qv::toPolyData) and normals (qv::computeNormals),
// reported per vertex, against a plain memcpy of the same bytes and, for the
// normals, vtkPolyDataNormals.
//   convert/<size>/{ours,memcpy}   normals/<size>/{ours,vtk,memcpy}
#include "BenchFaults.h"
#include "BenchMesh.h"
#include "mesh/MeshBridge.h"

#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSmartPointer.h>

#include <benchmark/benchmark.h>
#include <cstring>
#include <memory>

namespace {

using qvbench::GridSize;

void setCounters(benchmark::State& state, const qv::PolyMesh& m) {
  state.counters["vertices"] = static_cast<double>(m.n_vertices());
  state.counters["triangles"] = static_cast<double>(m.n_faces());
}

// The bytes toPolyData writes: points, vertex normals, 32-bit connectivity
// and offsets. Copied into freshly allocated blocks, as toPolyData does.
void convertMemcpy(benchmark::State& state, const GridSize& g) {
  const qv::PolyMesh& m = qvbench::loadedPly(g);
  const std::size_t pointBytes = 3 * sizeof(float) * m.n_vertices();
  const std::size_t cellBytes = sizeof(std::int32_t) * (3 * m.n_faces() + m.n_faces() + 1);
  const std::vector<char> cells(cellBytes, 1);
  const qvbench::FaultCounter faults;
  for (auto _ : state) {
    std::unique_ptr<char[]> p(new char[pointBytes]);
    std::unique_ptr<char[]> n(new char[pointBytes]);
    std::unique_ptr<char[]> c(new char[cellBytes]);
    std::memcpy(p.get(), m.points()[0].data(), pointBytes);
    std::memcpy(n.get(), m.vertex_normals()[0].data(), pointBytes);
    std::memcpy(c.get(), cells.data(), cellBytes);
    benchmark::DoNotOptimize(p.get());
    benchmark::DoNotOptimize(n.get());
    benchmark::DoNotOptimize(c.get());
    benchmark::ClobberMemory();
  }
  faults.report(state);
  setCounters(state, m);
}

void convertOurs(benchmark::State& state, const GridSize& g) {
  const qv::PolyMesh& m = qvbench::loadedPly(g);
  const qvbench::FaultCounter faults;
  for (auto _ : state) {
    auto pd = qv::toPolyData(m);
    benchmark::DoNotOptimize(pd.Get());
  }
  faults.report(state);
  setCounters(state, m);
}

void normalsOurs(benchmark::State& state, const GridSize& g) {
  qv::PolyMesh& m = qvbench::loadedPly(g); // recomputing gives the same normals
  const qvbench::FaultCounter faults;
  for (auto _ : state) {
    qv::computeNormals(m);
    benchmark::ClobberMemory();
  }
  faults.report(state);
  setCounters(state, m);
}

// vtkPolyDataNormals doing what computeNormals does: face and vertex normals,
// no splitting at sharp edges, no reorientation.
void normalsVtk(benchmark::State& state, const GridSize& g) {
  const qv::PolyMesh& m = qvbench::loadedPly(g);
  auto input = qv::toPolyData(m);
  input->GetPointData()->SetNormals(nullptr);
  const qvbench::FaultCounter faults;
  for (auto _ : state) {
    auto f = vtkSmartPointer<vtkPolyDataNormals>::New();
    f->SetInputData(input);
    f->SplittingOff();
    f->ConsistencyOff();
    f->AutoOrientNormalsOff();
    f->ComputePointNormalsOn();
    f->ComputeCellNormalsOn();
    f->Update();
    benchmark::DoNotOptimize(f->GetOutput()->GetPointData()->GetNormals());
  }
  faults.report(state);
  setCounters(state, m);
}

// The bytes computeNormals writes (face and vertex normals), copied in place.
void normalsMemcpy(benchmark::State& state, const GridSize& g) {
  const qv::PolyMesh& m = qvbench::loadedPly(g);
  const std::size_t bytes = 3 * sizeof(float) * (m.n_vertices() + m.n_faces());
  const std::vector<char> src(bytes, 1);
  std::vector<char> dst(bytes, 0);
  const qvbench::FaultCounter faults;
  for (auto _ : state) {
    std::memcpy(dst.data(), src.data(), bytes);
    benchmark::DoNotOptimize(dst.data());
    benchmark::ClobberMemory();
  }
  faults.report(state);
  setCounters(state, m);
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (const GridSize& g : qvbench::enabledSizes()) {
    const std::string size = g.name;
    struct Case {
      const char* name;
      void (*fn)(benchmark::State&, const GridSize&);
    };
    for (const Case& c :
         {Case{"convert/%s/ours", convertOurs}, Case{"convert/%s/memcpy", convertMemcpy},
          Case{"normals/%s/ours", normalsOurs}, Case{"normals/%s/vtk", normalsVtk},
          Case{"normals/%s/memcpy", normalsMemcpy}}) {
      std::string name = c.name;
      name.replace(name.find("%s"), 2, size);
      benchmark::RegisterBenchmark(name.c_str(), c.fn, g)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
