// SPDX-License-Identifier: BSD-3-Clause
// A tiny load program for peak-memory measurement under /usr/bin/time -v:
// loads FILE the way quatview does (qv::loadMesh, then Scene::add, which
// makes the vtkPolyData), and prints what that result needs at least:
//   vertices triangles openmesh_bytes array_bytes
// openmesh_bytes: the OpenMesh mesh (connectivity and every property);
// array_bytes: one copy of the vertex and index arrays as VTK holds them
// (points, vertex normals, 32-bit connectivity and offsets).
// Without FILE it only starts up, for the baseline RSS of the process.
//   bench_peak --handover FILE   the same load, but the polydata is made from
//                                LoadedMesh::mesh in place instead of through
//                                Scene::add (OpenMesh 9 meshes have no move
//                                constructor: std::move copies them).
//   bench_peak --fault-probe     microseconds per first touch of a 4 KiB page.
#include "BenchMesh.h"
#include "mesh/MeshBridge.h"
#include "meshio/MeshLoadError.h"
#include "scene/Scene.h"

#include <vtkCellArray.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <sys/mman.h>

namespace {

int faultProbe() {
  constexpr std::size_t kBytes = 64u << 20;
  double best = 1e30;
  for (int round = 0; round < 3; ++round) {
    void* p = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) {
      return 1;
    }
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < kBytes; i += 4096) {
      static_cast<volatile char*>(p)[i] = 1;
    }
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    munmap(p, kBytes);
    best = std::min(best, us / (kBytes / 4096));
  }
  std::printf("%.2f\n", best);
  return 0;
}

std::size_t arrayBytes(const qv::PolyMesh& mesh, vtkPolyData* pd) {
  const std::size_t corners =
      static_cast<std::size_t>(pd->GetPolys()->GetNumberOfConnectivityIds());
  return 2 * 3 * sizeof(float) * mesh.n_vertices() +
         sizeof(std::int32_t) * (corners + mesh.n_faces() + 1);
}

} // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--fault-probe") {
    return faultProbe();
  }
  if (argc == 3 && std::string(argv[1]) == "--handover") {
    try {
      qv::LoadedMesh loaded = qv::loadMesh(argv[2]);
      auto pd = qv::toPolyData(*loaded.mesh);
      std::printf("%zu %zu %zu %zu\n", loaded.mesh->n_vertices(), loaded.mesh->n_faces(),
                  qvbench::openMeshBytes(*loaded.mesh), arrayBytes(*loaded.mesh, pd));
    } catch (const qv::MeshLoadError& e) {
      std::fprintf(stderr, "bench_peak: %s\n", e.what());
      return 1;
    }
    return 0;
  }
  if (argc > 2) {
    std::fprintf(stderr, "usage: bench_peak [FILE] | --handover FILE | --fault-probe\n");
    return 2;
  }
  if (argc == 1) {
    auto pd = vtkSmartPointer<vtkPolyData>::New(); // the same libraries, loaded
    qv::PolyMesh m;
    std::printf("0 0 0 0\n");
    return pd->GetNumberOfPoints() == 0 && m.n_vertices() == 0 ? 0 : 1;
  }
  try {
    qv::Scene scene;
    qv::LoadedMesh loaded = qv::loadMesh(argv[1]);
    scene.add("peak", argv[1], loaded.format, std::move(loaded.mesh));
    const qv::SceneObject& o = scene.at(0);
    std::printf("%zu %zu %zu %zu\n", o.mesh->n_vertices(), o.mesh->n_faces(),
                qvbench::openMeshBytes(*o.mesh), arrayBytes(*o.mesh, o.polyData));
  } catch (const qv::MeshLoadError& e) {
    std::fprintf(stderr, "bench_peak: %s\n", e.what());
    return 1;
  }
  return 0;
}
