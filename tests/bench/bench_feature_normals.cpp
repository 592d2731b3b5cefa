// SPDX-License-Identifier: BSD-3-Clause
// Normals split at the feature angle (issue 30), at 1M and 5M triangles, side
// by side with the smooth normals drawn today and with VTK's own splitting
// filter (vtkPolyDataNormals, as ParaView's Generate Surface Normals):
//   normals/<size>/<surface>/smooth            computeFlatNormals (no split)
//   normals/<size>/<surface>/feature30         splitAtFeatures at 30 degrees
//   normals/<size>/<surface>/feature30+edges   the same and the feature edges
//   normals/<size>/<surface>/vtkPolyDataNormals splitting at 30, no reorientation
// Surfaces: `sheet`, a flat grid (nothing splits: the cost of looking), and
// `folds`, the grid folded at right angles every 8 columns (one vertex in 8
// copied). Counters: copies (vertices added), edges (feature edges).
#include "mesh/FeatureNormals.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>

#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace {

struct Surface {
  std::vector<float> points;
  std::vector<std::uint32_t> triangles;
  vtkSmartPointer<vtkPolyData> poly;
};

// n x n quads, two triangles each; `folds`: z goes up and down in steps of
// eight columns (a square wave), so every eighth column is a 90-degree crease.
const Surface& surface(int n, bool folds) {
  static std::map<std::pair<int, bool>, Surface> made;
  Surface& s = made[{n, folds}];
  if (!s.points.empty()) {
    return s;
  }
  const float step = 1.0f / float(n);
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      float x = float(i) * step, z = 0.0f;
      if (folds) { // x climbs a wall every 8 columns: flat, up, flat, down
        const int phase = i % 16;
        const int base = i / 16;
        x = float(base * 8 + (phase < 8 ? phase : 8)) * step;
        z = phase < 8 ? 0.0f : float(phase - 8) * step;
        if (phase >= 8) {
          x = float(base * 8 + 8) * step;
        }
      }
      s.points.insert(s.points.end(), {x, float(j) * step, z});
    }
  }
  const auto id = [n](int i, int j) {
    return std::uint32_t(j * (n + 1) + i);
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      s.triangles.insert(s.triangles.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.insert(s.triangles.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  s.poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkFloatArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetArray(s.points.data(), static_cast<vtkIdType>(s.points.size()), 1);
  vtkNew<vtkPoints> pts;
  pts->SetData(xyz);
  s.poly->SetPoints(pts);
  vtkNew<vtkCellArray> polys;
  for (std::size_t t = 0; t < s.triangles.size(); t += 3) {
    const vtkIdType tri[3] = {s.triangles[t], s.triangles[t + 1], s.triangles[t + 2]};
    polys->InsertNextCell(3, tri);
  }
  s.poly->SetPolys(polys);
  return s;
}

qv::FaceCorners corners(const Surface& s) {
  return {s.triangles.data(), nullptr, s.triangles.size() / 3};
}

void smooth(benchmark::State& state, int n, bool folds) {
  const Surface& s = surface(n, folds);
  for (auto _ : state) {
    auto r = qv::computeFlatNormals(s.points.data(), s.points.size() / 3, corners(s), false);
    benchmark::DoNotOptimize(r.vertex.data());
  }
}

void feature(benchmark::State& state, int n, bool folds, bool edges) {
  const Surface& s = surface(n, folds);
  std::size_t copies = 0, lines = 0;
  for (auto _ : state) {
    auto r = qv::splitAtFeatures(s.points.data(), s.points.size() / 3, corners(s), 30.0, edges);
    benchmark::DoNotOptimize(r.normals.data());
    copies = r.copies.size();
    lines = r.edges.size() / 2;
  }
  state.counters["copies"] = double(copies);
  state.counters["edges"] = double(lines);
}

void vtkNormals(benchmark::State& state, int n, bool folds) {
  const Surface& s = surface(n, folds);
  vtkIdType points = 0;
  for (auto _ : state) {
    vtkNew<vtkPolyDataNormals> f;
    f->SetInputData(s.poly);
    f->SplittingOn();
    f->SetFeatureAngle(30.0);
    f->ConsistencyOff();
    f->AutoOrientNormalsOff();
    f->Update();
    points = f->GetOutput()->GetNumberOfPoints();
  }
  state.counters["copies"] = double(points - s.poly->GetNumberOfPoints());
}

const int kRegistered = [] {
  // 2 n^2 triangles: 708^2 * 2 = 1.0M, 1582^2 * 2 = 5.0M.
  for (const auto& [size, n] : {std::pair<const char*, int>{"1M", 708}, {"5M", 1582}}) {
    for (const bool folds : {false, true}) {
      const std::string base =
          std::string("normals/") + size + "/" + (folds ? "folds" : "sheet") + "/";
      benchmark::RegisterBenchmark((base + "smooth").c_str(), smooth, n, folds)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark((base + "feature30").c_str(), feature, n, folds, false)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark((base + "feature30+edges").c_str(), feature, n, folds, true)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark((base + "vtkPolyDataNormals").c_str(), vtkNormals, n, folds)
          ->Unit(benchmark::kMillisecond);
    }
  }
  return 0;
}();

} // namespace

BENCHMARK_MAIN();
