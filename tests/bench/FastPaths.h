#pragma once
// Prototypes of faster paths for the stages where quatview misses its
// targets, kept in the benchmark folder so their numbers can be measured next
// to the real code (bench_proto) before anyone changes data/. They produce the
// same mesh, normals and polydata as the real code (bench_proto checks that),
// but handle only the common case; real code would fall back to today's path
// whenever one of them returns false.
#include "MathTypes.h"
#include "Mesh.h"
#include "TriangleMeshBuilder.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace qvproto {

// Writable arrays of a mesh's standard properties.
inline float* pointData(qv::PolyMesh& m) {
  return m.property(m.points_pph()).data_vector()[0].data();
}
inline float* vertexNormalData(qv::PolyMesh& m) {
  return m.property(m.vertex_normals_pph()).data_vector()[0].data();
}
inline float* faceNormalData(qv::PolyMesh& m) {
  return m.property(m.face_normals_pph()).data_vector()[0].data();
}

// What a parser hands to the builder: flat arrays, file order.
struct Arrays {
  std::vector<float> points;       // 3 per vertex
  std::vector<std::uint32_t> tris; // 3 per kept triangle
  std::size_t droppedFaces = 0;    // repeated corner: OpenMesh drops them
};

inline std::uint32_t le32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4); // little-endian host (x86, arm64)
  return v;
}

// Binary little-endian PLY whose vertex is exactly "float x, y, z" and whose
// face is exactly "list uchar int|uint vertex_indices", every face a
// triangle. Validates what the real validator validates for such a file:
// sizes, counts, index range, finite coordinates. False for anything else.
inline bool parseSimplePly(std::string_view bytes, Arrays& out) {
  const std::size_t end = bytes.find("end_header\n");
  if (end == std::string_view::npos || bytes.substr(0, 4) != "ply\n") {
    return false;
  }
  std::size_t nv = 0, nf = 0;
  {
    // Expected header lines, in order (comments allowed).
    std::string_view h = bytes.substr(4, end - 4);
    std::vector<std::string_view> lines;
    while (!h.empty()) {
      const std::size_t nl = h.find('\n');
      const std::string_view line = h.substr(0, nl);
      if (line.substr(0, 8) != "comment " && line.substr(0, 9) != "obj_info ") {
        lines.push_back(line);
      }
      h = nl == std::string_view::npos ? std::string_view() : h.substr(nl + 1);
    }
    if (lines.size() != 7 || lines[0] != "format binary_little_endian 1.0" ||
        lines[1].substr(0, 15) != "element vertex " || lines[2] != "property float x" ||
        lines[3] != "property float y" || lines[4] != "property float z" ||
        lines[5].substr(0, 13) != "element face " ||
        (lines[6] != "property list uchar int vertex_indices" &&
         lines[6] != "property list uchar uint vertex_indices")) {
      return false;
    }
    nv = std::stoull(std::string(lines[1].substr(15)));
    nf = std::stoull(std::string(lines[5].substr(13)));
  }
  const std::size_t data = end + 11;
  if (nv > 0xffffffffu || bytes.size() != data + 12 * nv + 13 * nf) {
    return false; // the real validator explains what is wrong
  }
  out.points.resize(3 * nv);
  std::memcpy(out.points.data(), bytes.data() + data, 12 * nv);
  for (float f : out.points) {
    if (!std::isfinite(f)) {
      return false;
    }
  }
  out.tris.resize(3 * nf);
  const char* p = bytes.data() + data + 12 * nv;
  std::size_t kept = 0;
  for (std::size_t f = 0; f < nf; ++f, p += 13) {
    const std::uint32_t a = le32(p + 1), b = le32(p + 5), c = le32(p + 9);
    if (static_cast<unsigned char>(p[0]) != 3 || a >= nv || b >= nv || c >= nv) {
      return false;
    }
    if (a == b || b == c || a == c) {
      ++out.droppedFaces;
      continue;
    }
    out.tris[3 * kept] = a;
    out.tris[3 * kept + 1] = b;
    out.tris[3 * kept + 2] = c;
    ++kept;
  }
  out.tris.resize(3 * kept);
  return true;
}

// Binary STL: corners merged by exact position (-0 == +0), vertices numbered
// in order of first appearance, as the real validator and OpenMesh do.
inline bool parseBinaryStl(std::string_view bytes, Arrays& out) {
  if (bytes.size() < 84) {
    return false;
  }
  const std::size_t nt = le32(bytes.data() + 80);
  if (bytes.size() != 84 + 50 * nt) {
    return false;
  }
  std::size_t cap = 16;
  while (cap < 2 * nt) {
    cap <<= 1;
  }
  struct Slot {
    std::uint32_t k[3];
    std::uint32_t id; // 0: empty, else index + 1
  };
  std::vector<Slot> table(cap, Slot{{0, 0, 0}, 0});
  out.points.clear();
  out.points.reserve(3 * nt / 2 + 3);
  out.tris.resize(3 * nt);
  std::size_t kept = 0;
  const char* rec = bytes.data() + 84;
  for (std::size_t t = 0; t < nt; ++t, rec += 50) {
    std::uint32_t v[3];
    for (int c = 0; c < 3; ++c) {
      std::uint32_t k[3];
      for (int a = 0; a < 3; ++a) {
        std::uint32_t bits = le32(rec + 12 + 12 * c + 4 * a);
        if ((bits & 0x7f800000u) == 0x7f800000u) {
          return false; // inf or nan
        }
        if (bits == 0x80000000u) {
          bits = 0; // -0 is +0
        }
        k[a] = bits;
      }
      std::uint64_t h = (k[0] * 0x9e3779b97f4a7c15ull) ^ (k[1] * 0xc2b2ae3d27d4eb4full) ^
                        (k[2] * 0x165667b19e3779f9ull);
      h ^= h >> 29;
      std::size_t i = static_cast<std::size_t>(h) & (cap - 1);
      for (;; i = (i + 1) & (cap - 1)) {
        Slot& s = table[i];
        if (s.id == 0) {
          s = Slot{{k[0], k[1], k[2]}, static_cast<std::uint32_t>(out.points.size() / 3 + 1)};
          for (int a = 0; a < 3; ++a) {
            float f;
            std::memcpy(&f, &k[a], 4);
            out.points.push_back(f);
          }
          break;
        }
        if (s.k[0] == k[0] && s.k[1] == k[1] && s.k[2] == k[2]) {
          break;
        }
      }
      v[c] = table[i].id - 1;
    }
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      ++out.droppedFaces;
      continue;
    }
    std::memcpy(&out.tris[3 * kept], v, sizeof v);
    ++kept;
  }
  out.tris.resize(3 * kept);
  return true;
}

// The direct halfedge build, now quatview's own (data/TriangleMeshBuilder.h,
// used by the loader for plain triangle meshes).
inline bool buildDirect(const Arrays& in, qv::PolyMesh& mesh) {
  return qv::buildTriangleMesh(in.points.data(), in.points.size() / 3, in.tris.data(),
                               in.tris.size() / 3, mesh);
}

// The same mesh through add_face (today's way, the fallback).
inline void buildAddFace(const Arrays& in, qv::PolyMesh& mesh) {
  const std::size_t nv = in.points.size() / 3, nf = in.tris.size() / 3;
  mesh.clear();
  mesh.reserve(nv, nv + nf, nf);
  for (std::size_t i = 0; i < nv; ++i) {
    mesh.add_vertex(
        qv::PolyMesh::Point(in.points[3 * i], in.points[3 * i + 1], in.points[3 * i + 2]));
  }
  for (std::size_t f = 0; f < nf; ++f) {
    using VH = qv::PolyMesh::VertexHandle;
    mesh.add_face(VH(static_cast<int>(in.tris[3 * f])), VH(static_cast<int>(in.tris[3 * f + 1])),
                  VH(static_cast<int>(in.tris[3 * f + 2])));
  }
}

// computeNormals for a triangle mesh without circulators: Newell's face
// normal (what OpenMesh computes), summed into the corners, normalised.
inline void normalsDirect(qv::PolyMesh& mesh) {
  mesh.request_face_normals();
  mesh.request_vertex_normals();
  const std::size_t nv = mesh.n_vertices();
  std::vector<float> acc(3 * nv, 0.0f);
  const auto* p = mesh.points();
  for (const auto fh : mesh.faces()) {
    const auto h0 = mesh.halfedge_handle(fh);
    const auto h1 = mesh.next_halfedge_handle(h0);
    const auto h2 = mesh.next_halfedge_handle(h1);
    if (mesh.next_halfedge_handle(h2) != h0) { // not a triangle
      const auto n = mesh.calc_face_normal(fh);
      mesh.set_normal(fh, n);
      for (const auto vh : mesh.fv_range(fh)) {
        float* a = &acc[3 * static_cast<std::size_t>(vh.idx())];
        a[0] += n[0];
        a[1] += n[1];
        a[2] += n[2];
      }
    } else {
      const int v[3] = {mesh.to_vertex_handle(h0).idx(), mesh.to_vertex_handle(h1).idx(),
                        mesh.to_vertex_handle(h2).idx()};
      qv::PolyMesh::Normal n(0, 0, 0);
      for (int k = 0; k < 3; ++k) {
        const auto& a0 = p[v[k]];
        const auto& b0 = p[v[(k + 1) % 3]];
        const auto a = a0 - b0, b = a0 + b0;
        n[0] += a[1] * b[2];
        n[1] += a[2] * b[0];
        n[2] += a[0] * b[1];
      }
      const float len = n.norm();
      n = len != 0.0f ? n * (1.0f / len) : qv::PolyMesh::Normal(0, 0, 0);
      mesh.set_normal(fh, n);
      for (int k = 0; k < 3; ++k) {
        float* a = &acc[3 * static_cast<std::size_t>(v[k])];
        a[0] += n[0];
        a[1] += n[1];
        a[2] += n[2];
      }
    }
  }
  float* out = nv > 0 ? vertexNormalData(mesh) : nullptr;
  for (std::size_t i = 0; i < nv; ++i) {
    qv::PolyMesh::Normal n(acc[3 * i], acc[3 * i + 1], acc[3 * i + 2]);
    const float len = n.norm();
    if (len != 0.0f) {
      n *= 1.0f / len;
    }
    std::memcpy(out + 3 * i, n.data(), 12);
  }
}

// toPolyData with the connectivity read off the halfedge arrays directly.
inline vtkSmartPointer<vtkPolyData> toPolyDataDirect(const qv::PolyMesh& mesh) {
  const auto nv = static_cast<vtkIdType>(mesh.n_vertices());
  const auto nf = static_cast<vtkIdType>(mesh.n_faces());
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  auto pts = vtkSmartPointer<vtkFloatArray>::New();
  pts->SetNumberOfComponents(3);
  pts->SetNumberOfTuples(nv);
  std::memcpy(pts->GetPointer(0), mesh.points()[0].data(), 12 * static_cast<std::size_t>(nv));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(pts);
  polyData->SetPoints(points);
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  auto conn = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(nf + 1);
  conn->SetNumberOfValues(static_cast<vtkIdType>(mesh.n_halfedges()));
  std::int32_t* off = offsets->GetPointer(0);
  std::int32_t* con = conn->GetPointer(0);
  std::int32_t at = 0;
  off[0] = 0;
  for (vtkIdType f = 0; f < nf; ++f) {
    const auto h0 = mesh.halfedge_handle(qv::PolyMesh::FaceHandle(static_cast<int>(f)));
    auto h = h0;
    do {
      con[at++] = mesh.to_vertex_handle(h).idx();
      h = mesh.next_halfedge_handle(h);
    } while (h != h0);
    off[f + 1] = at;
  }
  conn->SetNumberOfValues(at);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, conn);
  polyData->SetPolys(polys);
  if (mesh.has_vertex_normals()) {
    auto n = vtkSmartPointer<vtkFloatArray>::New();
    n->SetName("Normals");
    n->SetNumberOfComponents(3);
    n->SetNumberOfTuples(nv);
    std::memcpy(n->GetPointer(0), mesh.vertex_normals()[0].data(),
                12 * static_cast<std::size_t>(nv));
    polyData->GetPointData()->SetNormals(n);
  }
  return polyData;
}

// applyTransform for a matrix with a positive determinant, in flat loops
// over the point and normal arrays (same double arithmetic per value).
inline void applyDirect(qv::PolyMesh& mesh, const qv::Mat4& x) {
  const qv::Mat3 a(x);
  const qv::Mat3 nm = glm::transpose(glm::inverse(a));
  double m[12], n[9];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      m[4 * r + c] = x[c][r];
      n[3 * r + c] = nm[c][r];
    }
    m[4 * r + 3] = x[3][r];
  }
  const std::size_t nv = mesh.n_vertices();
  if (nv == 0) {
    return;
  }
  float* p = pointData(mesh);
  for (std::size_t i = 0; i < nv; ++i, p += 3) {
    const double px = p[0], py = p[1], pz = p[2];
    p[0] = static_cast<float>(m[0] * px + m[1] * py + m[2] * pz + m[3]);
    p[1] = static_cast<float>(m[4] * px + m[5] * py + m[6] * pz + m[7]);
    p[2] = static_cast<float>(m[8] * px + m[9] * py + m[10] * pz + m[11]);
  }
  auto normals = [&n](float* q, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i, q += 3) {
      const double qx = q[0], qy = q[1], qz = q[2];
      const double ux = n[0] * qx + n[1] * qy + n[2] * qz;
      const double uy = n[3] * qx + n[4] * qy + n[5] * qz;
      const double uz = n[6] * qx + n[7] * qy + n[8] * qz;
      const double len2 = ux * ux + uy * uy + uz * uz;
      if (len2 > 0.0 && std::isfinite(len2)) {
        const double inv = 1.0 / std::sqrt(len2);
        q[0] = static_cast<float>(ux * inv);
        q[1] = static_cast<float>(uy * inv);
        q[2] = static_cast<float>(uz * inv);
      }
    }
  };
  if (mesh.has_vertex_normals()) {
    normals(vertexNormalData(mesh), nv);
  }
  if (mesh.has_face_normals() && mesh.n_faces() > 0) {
    normals(faceNormalData(mesh), mesh.n_faces());
  }
}

// The polydata straight from the parsed arrays, with normals computed on
// them: what a first frame needs, before any OpenMesh mesh exists.
inline vtkSmartPointer<vtkPolyData> polyDataFromArrays(const Arrays& in) {
  const auto nv = static_cast<vtkIdType>(in.points.size() / 3);
  const auto nf = static_cast<vtkIdType>(in.tris.size() / 3);
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  auto pts = vtkSmartPointer<vtkFloatArray>::New();
  pts->SetNumberOfComponents(3);
  pts->SetNumberOfTuples(nv);
  std::memcpy(pts->GetPointer(0), in.points.data(), 12 * static_cast<std::size_t>(nv));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(pts);
  polyData->SetPoints(points);
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  auto conn = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(nf + 1);
  conn->SetNumberOfValues(3 * nf);
  for (vtkIdType f = 0; f <= nf; ++f) {
    offsets->SetValue(f, static_cast<std::int32_t>(3 * f));
  }
  std::memcpy(conn->GetPointer(0), in.tris.data(), 12 * static_cast<std::size_t>(nf));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, conn);
  polyData->SetPolys(polys);
  auto n = vtkSmartPointer<vtkFloatArray>::New();
  n->SetName("Normals");
  n->SetNumberOfComponents(3);
  n->SetNumberOfTuples(nv);
  float* acc = n->GetPointer(0);
  std::fill(acc, acc + 3 * nv, 0.0f);
  const float* p = in.points.data();
  for (vtkIdType f = 0; f < nf; ++f) {
    const std::uint32_t* t = &in.tris[3 * static_cast<std::size_t>(f)];
    float fn[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      const float* a0 = p + 3 * t[k];
      const float* b0 = p + 3 * t[(k + 1) % 3];
      fn[0] += (a0[1] - b0[1]) * (a0[2] + b0[2]);
      fn[1] += (a0[2] - b0[2]) * (a0[0] + b0[0]);
      fn[2] += (a0[0] - b0[0]) * (a0[1] + b0[1]);
    }
    const float len = std::sqrt(fn[0] * fn[0] + fn[1] * fn[1] + fn[2] * fn[2]);
    if (len != 0.0f) {
      for (int k = 0; k < 3; ++k) {
        for (int c = 0; c < 3; ++c) {
          acc[3 * t[k] + c] += fn[c] / len;
        }
      }
    }
  }
  for (vtkIdType i = 0; i < nv; ++i) {
    float* q = acc + 3 * i;
    const float len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    if (len != 0.0f) {
      q[0] /= len;
      q[1] /= len;
      q[2] /= len;
    }
  }
  polyData->GetPointData()->SetNormals(n);
  return polyData;
}

} // namespace qvproto
