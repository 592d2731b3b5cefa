// The prototypes of FastPaths.h next to what they would replace, in the same
// run, for the performance notes (not part of the table).
//   proto/<ply|stl>/<size>/{ours,vtk,parse,build_addface,build_direct,
//                           normals,normals_direct,load_direct,first_arrays}
//   proto/convert/<size>/{ours,direct}
// bench_proto --check [MESH...] instead compares every prototype's result
// with the real code's on the inputs (and the direct build on the meshes
// given), and exits non-zero on a difference.
#include "BenchFaults.h"
#include "BenchMesh.h"
#include "FastPaths.h"
#include "MeshBridge.h"
#include "MeshTransform.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>

namespace {

using qvbench::GridSize;

bool parse(const std::string& ext, std::string_view bytes, qvproto::Arrays& a) {
  return ext == "ply" ? qvproto::parseSimplePly(bytes, a) : qvproto::parseBinaryStl(bytes, a);
}

// The fast load: bytes, parse, direct build (add_face when it refuses), normals.
void loadDirect(const std::string& ext, const std::string& path, qv::PolyMesh& mesh) {
  qvproto::Arrays a;
  {
    const std::string bytes = qvbench::readBytes(path);
    if (!parse(ext, bytes, a)) {
      throw std::runtime_error("prototype parser refused " + path);
    }
  }
  if (!qvproto::buildDirect(a, mesh)) {
    qvproto::buildAddFace(a, mesh);
  }
  qvproto::normalsDirect(mesh);
}

const qvproto::Arrays& parsed(const std::string& ext, const std::string& path) {
  static std::map<std::string, std::unique_ptr<qvproto::Arrays>> cache;
  auto& slot = cache[path];
  if (!slot) {
    slot = std::make_unique<qvproto::Arrays>();
    parse(ext, qvbench::readBytes(path), *slot);
  }
  (void)ext;
  return *slot;
}

void registerAll() {
  const std::string dir = qvbench::inputDir();
  for (const GridSize& g : qvbench::enabledSizes()) {
    for (const std::string ext : {"ply", "stl"}) {
      const std::string path = qvbench::inputPath(dir, g, ext);
      const std::string base = "proto/" + ext + "/" + g.name + "/";
      qvbench::registerSizedCase(base + "ours", g, [path](benchmark::State& state) {
        for (auto _ : state) {
          auto m = qv::loadMesh(path);
          benchmark::DoNotOptimize(m.mesh->n_faces());
        }
      });
      qvbench::registerSizedCase(base + "vtk", g, [ext, path](benchmark::State& state) {
        for (auto _ : state) {
          vtkSmartPointer<vtkAbstractPolyDataReader> r;
          if (ext == "ply") {
            r = vtkSmartPointer<vtkPLYReader>::New();
          } else {
            r = vtkSmartPointer<vtkSTLReader>::New();
          }
          r->SetFileName(path.c_str());
          r->Update();
          benchmark::DoNotOptimize(r->GetOutput()->GetNumberOfCells());
        }
      });
      qvbench::registerSizedCase(base + "parse", g, [ext, path](benchmark::State& state) {
        for (auto _ : state) {
          qvproto::Arrays a;
          const std::string bytes = qvbench::readBytes(path);
          benchmark::DoNotOptimize(parse(ext, bytes, a));
        }
      });
      qvbench::registerSizedCase(base + "build_addface", g, [ext, path](benchmark::State& state) {
        const auto& a = parsed(ext, path);
        for (auto _ : state) {
          qv::PolyMesh m;
          qvproto::buildAddFace(a, m);
          benchmark::DoNotOptimize(m.n_faces());
        }
      });
      qvbench::registerSizedCase(base + "build_direct", g, [ext, path](benchmark::State& state) {
        const auto& a = parsed(ext, path);
        for (auto _ : state) {
          qv::PolyMesh m;
          benchmark::DoNotOptimize(qvproto::buildDirect(a, m));
        }
      });
      qvbench::registerSizedCase(base + "normals", g, [ext, path](benchmark::State& state) {
        qv::PolyMesh m;
        qvproto::buildDirect(parsed(ext, path), m);
        for (auto _ : state) {
          qv::computeNormals(m);
          benchmark::ClobberMemory();
        }
      });
      qvbench::registerSizedCase(base + "normals_direct", g, [ext, path](benchmark::State& state) {
        qv::PolyMesh m;
        qvproto::buildDirect(parsed(ext, path), m);
        for (auto _ : state) {
          qvproto::normalsDirect(m);
          benchmark::ClobberMemory();
        }
      });
      qvbench::registerSizedCase(base + "load_direct", g, [ext, path](benchmark::State& state) {
        for (auto _ : state) {
          qv::PolyMesh m;
          loadDirect(ext, path, m);
          benchmark::DoNotOptimize(m.n_faces());
        }
      });
      qvbench::registerSizedCase(base + "first_arrays", g, [ext, path](benchmark::State& state) {
        for (auto _ : state) {
          qvproto::Arrays a;
          {
            const std::string bytes = qvbench::readBytes(path);
            parse(ext, bytes, a);
          }
          auto pd = qvproto::polyDataFromArrays(a);
          benchmark::DoNotOptimize(pd.Get());
        }
      });
    }
    if (std::string(g.name) != "100k") {
      const std::string base = std::string("proto/convert/") + g.name + "/";
      qvbench::registerSizedCase(base + "ours", g, [g](benchmark::State& state) {
        const auto& m = qvbench::loadedPly(g);
        for (auto _ : state) {
          benchmark::DoNotOptimize(qv::toPolyData(m).Get());
        }
      });
      qvbench::registerSizedCase(base + "direct", g, [g](benchmark::State& state) {
        const auto& m = qvbench::loadedPly(g);
        for (auto _ : state) {
          benchmark::DoNotOptimize(qvproto::toPolyDataDirect(m).Get());
        }
      });
    }
  }
}

// --check --------------------------------------------------------------------

int failures = 0;
void expect(bool ok, const std::string& what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
  failures += ok ? 0 : 1;
}

template <typename A, typename B> float maxDiff(const A* a, const B* b, std::size_t n) {
  float d = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    d = std::max(d, std::fabs(static_cast<float>(a[i]) - static_cast<float>(b[i])));
  }
  return d;
}

bool sameCells(vtkPolyData* a, vtkPolyData* b) {
  auto* ca = a->GetPolys();
  auto* cb = b->GetPolys();
  if (ca->GetNumberOfCells() != cb->GetNumberOfCells() ||
      ca->GetNumberOfConnectivityIds() != cb->GetNumberOfConnectivityIds()) {
    return false;
  }
  for (vtkIdType i = 0; i < ca->GetNumberOfConnectivityIds(); ++i) {
    if (ca->GetConnectivityArray()->GetComponent(i, 0) !=
        cb->GetConnectivityArray()->GetComponent(i, 0)) {
      return false;
    }
  }
  return true;
}

std::size_t boundaryHalfedges(const qv::PolyMesh& m) {
  std::size_t n = 0;
  for (const auto h : m.halfedges()) {
    n += m.is_boundary(h) ? 1 : 0;
  }
  return n;
}

// A real mesh through VTK's reader (raw, unmerged file arrays) and the direct
// build, against loadMesh. Refusing is fine (the fallback is today's path);
// building something different is not.
void checkFile(const std::string& path) {
  const qv::LoadedMesh real = qv::loadMesh(path);
  vtkSmartPointer<vtkAbstractPolyDataReader> reader;
  if (qv::meshExtension(path) == "obj") {
    reader = vtkSmartPointer<vtkOBJReader>::New();
  } else if (qv::meshExtension(path) == "ply") {
    reader = vtkSmartPointer<vtkPLYReader>::New();
  } else {
    std::printf("skip %s: not OBJ or PLY\n", path.c_str());
    return;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  if (static_cast<std::size_t>(pd->GetNumberOfPoints()) != real.fileVertices ||
      pd->GetNumberOfPolys() == 0) {
    std::printf("skip %s: VTK's reader splits or drops vertices\n", path.c_str());
    return;
  }
  qvproto::Arrays a;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
    double p[3];
    pd->GetPoint(i, p);
    for (double c : p) {
      a.points.push_back(static_cast<float>(c));
    }
  }
  auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n != 3) {
      std::printf("skip %s: not all triangles\n", path.c_str());
      return;
    }
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2]) {
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      a.tris.push_back(static_cast<std::uint32_t>(ids[k]));
    }
  }
  qv::PolyMesh fast;
  if (!qvproto::buildDirect(a, fast)) {
    std::printf("ok   %s: direct build refuses (non-manifold edges %zu, re-added faces %zu): "
                "falls back to add_face\n",
                path.c_str(), real.fileNonManifoldEdges, real.nonManifoldFaces);
    return;
  }
  const qv::PolyMesh& r = *real.mesh;
  expect(fast.n_vertices() == r.n_vertices() && fast.n_faces() == r.n_faces() &&
             fast.n_edges() == r.n_edges() && boundaryHalfedges(fast) == boundaryHalfedges(r),
         path + ": direct build has the same counts and boundary");
  expect(sameCells(qv::toPolyData(r), qvproto::toPolyDataDirect(fast)),
         path + ": direct build has the same faces");
  std::size_t vr = 0, vf = 0;
  for (const auto vh : r.vertices()) {
    vr += r.valence(vh) * static_cast<std::size_t>(vh.idx() % 7 + 1) + (r.is_boundary(vh) ? 3 : 0);
  }
  for (const auto vh : fast.vertices()) {
    vf += fast.valence(vh) * static_cast<std::size_t>(vh.idx() % 7 + 1) +
          (fast.is_boundary(vh) ? 3 : 0);
  }
  expect(vr == vf, path + ": same valences and boundary vertices");
}

int check(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    checkFile(argv[i]);
  }
  const std::string dir = qvbench::inputDir();
  for (const GridSize& g : qvbench::enabledSizes()) {
    for (const std::string ext : {"ply", "stl"}) {
      const std::string path = qvbench::inputPath(dir, g, ext);
      const std::string what = ext + " " + g.name + ": ";
      const qv::LoadedMesh real = qv::loadMesh(path);
      qv::PolyMesh fast;
      qvproto::Arrays a;
      expect(parse(ext, qvbench::readBytes(path), a), what + "prototype parser accepts the file");
      expect(qvproto::buildDirect(a, fast), what + "direct build succeeds (manifold)");
      qvproto::normalsDirect(fast);
      const qv::PolyMesh& r = *real.mesh;
      expect(fast.n_vertices() == r.n_vertices() && fast.n_faces() == r.n_faces() &&
                 fast.n_edges() == r.n_edges(),
             what + "same vertex, face and edge counts");
      expect(boundaryHalfedges(fast) == boundaryHalfedges(r), what + "same boundary");
      expect(maxDiff(fast.points()[0].data(), r.points()[0].data(), 3 * r.n_vertices()) == 0.0f,
             what + "same points");
      const float fn = maxDiff(fast.normal(qv::PolyMesh::FaceHandle(0)).data(),
                               r.normal(qv::PolyMesh::FaceHandle(0)).data(), 3 * r.n_faces());
      const float vn = maxDiff(fast.vertex_normals()[0].data(), r.vertex_normals()[0].data(),
                               3 * r.n_vertices());
      expect(fn == 0.0f, what + "identical face normals (max diff " + std::to_string(fn) + ")");
      expect(vn < 1e-5f, what + "vertex normals within 1e-5 (max diff " + std::to_string(vn) + ")");
      expect(fast.is_valid_handle(fast.halfedge_handle(qv::PolyMesh::VertexHandle(0))),
             what + "vertex halfedges set");
      const auto pdReal = qv::toPolyData(r);
      const auto pdFast = qvproto::toPolyDataDirect(fast);
      const auto pdDirect = qvproto::toPolyDataDirect(r);
      expect(sameCells(pdReal, pdFast), what + "same polydata cells from the direct build");
      expect(sameCells(pdReal, pdDirect), what + "toPolyDataDirect == toPolyData");
      // Topology queries on the direct build agree with the real mesh.
      std::size_t valenceReal = 0, valenceFast = 0;
      for (const auto vh : r.vertices()) {
        valenceReal += r.valence(vh) * static_cast<std::size_t>(vh.idx() % 7 + 1);
      }
      for (const auto vh : fast.vertices()) {
        valenceFast += fast.valence(vh) * static_cast<std::size_t>(vh.idx() % 7 + 1);
      }
      expect(valenceReal == valenceFast, what + "same vertex valences");
      if (std::string(g.name) == "100k" && ext == "ply") {
        qv::PolyMesh x = r, y = r;
        qv::Mat4 m(1.0);
        m[1][0] = 0.3;
        m[2][1] = 0.2;
        m[0][0] = 1.5;
        qv::applyTransform(x, m);
        qvproto::applyDirect(y, m);
        const float dp = maxDiff(x.points()[0].data(), y.points()[0].data(), 3 * x.n_vertices());
        const float dn =
            maxDiff(x.vertex_normals()[0].data(), y.vertex_normals()[0].data(), 3 * x.n_vertices());
        expect(dp <= 1e-6f && dn <= 1e-6f,
               "applyDirect == applyTransform (max diff " + std::to_string(std::max(dp, dn)) + ")");
      }
    }
  }
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--check") {
    return check(argc, argv);
  }
  benchmark::Initialize(&argc, argv);
  registerAll();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
