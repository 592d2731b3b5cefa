// SPDX-License-Identifier: BSD-3-Clause
// Loading a file: qv::loadMesh (validation, canonical copy, OpenMesh, normals)
// against VTK's reader for the same file and against only reading its bytes.
//   load/<format>/<size>/{ours,vtk,bytes}
// With QUATVIEW_BENCH_STAGES=1 also the loader's stages one by one, and what
// app/BatchRunner does next (stage/<format>/<size>/...: validate,
// openmesh_read, normals, scene_add), which the performance notes analyse.
#include "BenchFaults.h"
#include "BenchInputs.h"
#include "mesh/Mesh.h"
#include "mesh/MeshBridge.h"
#include "meshio/MeshFormats.h"
#include "meshio/MeshLoader.h"
#include "scene/Scene.h"

#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <benchmark/benchmark.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace {

template <typename Reader> vtkIdType vtkRead(const std::string& path) {
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput()->GetNumberOfCells();
}

vtkIdType vtkLoad(const std::string& ext, const std::string& path) {
  if (ext == "ply") {
    return vtkRead<vtkPLYReader>(path);
  }
  if (ext == "stl") {
    return vtkRead<vtkSTLReader>(path);
  }
  return vtkRead<vtkOBJReader>(path);
}

void registerStages(const std::string& ext, const std::string& path, const qvbench::GridSize& g) {
  const std::string base = "stage/" + ext + "/" + g.name + "/";
  qvbench::registerSizedCase(base + "validate", g, [ext, path](benchmark::State& state) {
    for (auto _ : state) {
      const std::string bytes = qvbench::readBytes(path);
      auto scan = qv::parseMeshBytes(ext, bytes);
      benchmark::DoNotOptimize(scan.faces);
    }
  });
  qvbench::registerSizedCase(base + "openmesh_read", g, [path](benchmark::State& state) {
    for (auto _ : state) {
      qv::PolyMesh mesh;
      mesh.request_vertex_status();
      mesh.request_face_status();
      OpenMesh::IO::Options opt;
      if (!OpenMesh::IO::read_mesh(mesh, path, opt)) {
        state.SkipWithError("read_mesh failed");
        return;
      }
      benchmark::DoNotOptimize(mesh.n_faces());
    }
  });
  qvbench::registerSizedCase(base + "scene_add", g, [path](benchmark::State& state) {
    // Scene::add of a loaded mesh, as app/BatchRunner does it. PolyMesh has
    // no move constructor, so its std::move copies (the argument, then
    // make_shared); the copy prepared for each iteration is not timed.
    const qv::LoadedMesh loaded = qv::loadMesh(path);
    for (auto _ : state) {
      state.PauseTiming();
      qv::LoadedMesh copy = loaded;
      qv::Scene scene;
      state.ResumeTiming();
      scene.add("x", path, copy.format, std::move(copy.mesh));
      benchmark::DoNotOptimize(scene.size());
      state.PauseTiming(); // not the destruction either
      scene.clear();
      state.ResumeTiming();
    }
  });
  qvbench::registerSizedCase(base + "normals", g, [path](benchmark::State& state) {
    qv::PolyMesh mesh;
    OpenMesh::IO::read_mesh(mesh, path);
    for (auto _ : state) {
      qv::computeNormals(mesh);
      benchmark::ClobberMemory();
    }
  });
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const std::string dir = qvbench::inputDir();
  const bool stages = std::getenv("QUATVIEW_BENCH_STAGES") != nullptr;
  for (const auto& g : qvbench::enabledSizes()) {
    for (const std::string ext : {"ply", "stl", "obj", "off"}) {
      const std::string path = qvbench::inputPath(dir, g, ext);
      if (!std::filesystem::exists(path)) {
        std::fprintf(stderr, "bench_load: %s is missing (run make_inputs)\n", path.c_str());
        continue;
      }
      const std::string base = "load/" + ext + "/" + g.name + "/";
      qvbench::registerSizedCase(base + "ours", g, [path](benchmark::State& state) {
        for (auto _ : state) {
          qv::LoadedMesh m = qv::loadMesh(path);
          benchmark::DoNotOptimize(m.mesh->n_faces());
        }
      });
      if (ext != "off") { // VTK has no OFF reader
        qvbench::registerSizedCase(base + "vtk", g, [ext, path](benchmark::State& state) {
          for (auto _ : state) {
            benchmark::DoNotOptimize(vtkLoad(ext, path));
          }
        });
      }
      qvbench::registerSizedCase(base + "bytes", g, [path](benchmark::State& state) {
        for (auto _ : state) {
          const std::string bytes = qvbench::readBytes(path);
          benchmark::DoNotOptimize(bytes.data());
        }
      });
      if (stages) {
        registerStages(ext, path, g);
      }
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
