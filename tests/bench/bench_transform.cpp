// SPDX-License-Identifier: BSD-3-Clause
// qv::applyTransform (baking a shear or a scale into the vertices) on a mesh
// of 5 000 000 vertices with vertex and face normals, against a plain memcpy
// of the bytes it reads and writes (points, vertex normals, face normals).
//   apply/5Mv/{shear,scale,memcpy}
// Each iteration alternates the matrix and its inverse, so the coordinates
// stay where they are. With QUATVIEW_BENCH_EXTRA=1 also a mirror (which
// rebuilds the mesh with reversed faces).
#include "BenchFaults.h"
#include "BenchMesh.h"
#include "mesh/MeshTransform.h"

#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

// 2500 x 2000 vertices: 5 000 000 vertices, 9 990 002 triangles.
const qvbench::GridSize kGrid{"5Mv", 2499, 1999};

qv::PolyMesh& mesh() {
  static qv::PolyMesh* m = [] {
    auto* p = new qv::PolyMesh;
    qvbench::buildGrid(kGrid, *p);
    qv::computeNormals(*p);
    return p;
  }();
  return *m;
}

void setCounters(benchmark::State& state, const qv::PolyMesh& m) {
  state.counters["vertices"] = static_cast<double>(m.n_vertices());
  state.counters["triangles"] = static_cast<double>(m.n_faces());
}

void apply(benchmark::State& state, qv::Mat4 forward) {
  qv::PolyMesh& m = mesh();
  const qv::Mat4 backward = glm::inverse(forward);
  bool there = true;
  const qvbench::FaultCounter faults;
  for (auto _ : state) {
    qv::applyTransform(m, there ? forward : backward);
    there = !there;
    benchmark::ClobberMemory();
  }
  if (!there) {
    qv::applyTransform(m, backward);
  }
  faults.report(state);
  setCounters(state, m);
}

void shear(benchmark::State& state) {
  qv::Mat4 x(1.0);
  x[1][0] = 0.3; // x += 0.3 y (GLM: column 1, row 0)
  x[2][1] = 0.2; // y += 0.2 z
  apply(state, x);
}

void scale(benchmark::State& state) {
  qv::Mat4 x(1.0);
  x[0][0] = 1.5;
  x[1][1] = 0.8;
  x[2][2] = 1.25;
  apply(state, x);
}

void mirror(benchmark::State& state) {
  qv::Mat4 x(1.0);
  x[0][0] = -1.0;
  apply(state, x);
}

void copyFloor(benchmark::State& state) {
  qv::PolyMesh& m = mesh();
  const std::size_t vbytes = 3 * sizeof(float) * m.n_vertices();
  const std::size_t fbytes = 3 * sizeof(float) * m.n_faces();
  std::vector<char> p(vbytes), n(vbytes), f(fbytes);
  const qvbench::FaultCounter faults;
  for (auto _ : state) {
    std::memcpy(p.data(), m.points()[0].data(), vbytes);
    std::memcpy(n.data(), m.vertex_normals()[0].data(), vbytes);
    std::memcpy(f.data(), m.normal(qv::PolyMesh::FaceHandle(0)).data(), fbytes);
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(n.data());
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  faults.report(state);
  setCounters(state, m);
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (auto [name, fn] : {std::pair{"apply/5Mv/shear", shear}, std::pair{"apply/5Mv/scale", scale},
                          std::pair{"apply/5Mv/memcpy", copyFloor}}) {
    benchmark::RegisterBenchmark(name, fn)->Unit(benchmark::kMillisecond)->UseRealTime();
  }
  if (std::getenv("QUATVIEW_BENCH_EXTRA")) {
    benchmark::RegisterBenchmark("apply/5Mv/mirror", mirror)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(2);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
