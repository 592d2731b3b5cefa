// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/MeshLoader.h"

#include "fields/FieldStats.h"
#include "fileio/FileNames.h"
#include "fileio/ScratchFile.h"
#include "mesh/FlatNormals.h"
#include "mesh/OpenMeshQuiet.h"
#include "meshio/CanonicalCopy.h"
#include "meshio/DirectBuild.h"
#include "meshio/FieldTransfer.h"
#include "meshio/MeshFileBytes.h"
#include "meshio/MeshFormats.h"
#include "meshio/MeshLoadError.h"
#include "meshio/formats/ArrayFaceCounts.h"
#include "meshio/formats/OmTopologyCheck.h"
#include "meshio/formats/TextScan.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <new>

namespace qv {
namespace fs = std::filesystem;

namespace {

// ".obj, .off, ... and .vtu files", from the format table.
std::string supportedList() {
  return formatPhrase([](const MeshFormat&) { return true; }) + " files";
}

// "*.obj *.off ..." of the formats `keep` takes.
template <typename Keep> std::string filterOf(Keep keep) {
  std::string s;
  for (const MeshFormat& f : meshFormats()) {
    if (keep(f)) {
      s += (s.empty() ? "*." : " *.") + std::string(f.extension);
    }
  }
  return s;
}

// Path problems, before a byte is read.
void checkPath(const std::string& path) {
  if (path.empty()) {
    throw MeshLoadError(path, "no file name given");
  }
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status)) {
    if (ec && ec != std::errc::no_such_file_or_directory) {
      throw MeshLoadError(path, "cannot be examined (" + ec.message() + ")");
    }
    throw MeshLoadError(path, "no such file");
  }
  if (fs::is_directory(status)) {
    throw MeshLoadError(path, "is a directory, not a mesh file");
  }
  if (!fs::is_regular_file(status)) {
    throw MeshLoadError(path, "is not a regular file");
  }
  const std::string ext = meshExtension(path);
  if (ext.empty()) {
    throw MeshLoadError(path, "has no extension; quatview reads " + supportedList());
  }
  if (!isSupportedMeshExtension(ext)) {
    throw MeshLoadError(path, "has an unknown extension '." + ext + "'; quatview reads " +
                                  supportedList());
  }
}

std::size_t countMarked(const PolyMesh& mesh) {
  std::size_t n = 0;
  for (const auto fh : mesh.faces()) {
    n += mesh.status(fh).fixed_nonmanifold() ? 1 : 0;
  }
  return n;
}

// What both ways of settling a file's normals (a mesh's, a draft's) say
// when some used vertex has none worth using.
std::string unusableNormalsWarning(std::size_t unusable) {
  return counted(unusable, "vertex has", "vertices have") +
         " no usable normal in the file; all normals were computed instead";
}

bool filled(const std::vector<bool>& marks, std::size_t v) {
  return marks.empty() || marks[v];
}

// Gives every vertex defined attributes: readers leave some unset (OBJ
// vertices without a normal reference), and the copies OpenMesh makes for
// non-manifold faces get neither normal nor colour. Then normals from the file
// must cover every used vertex; otherwise all are computed.
void settleAttributes(const MeshFileScan& scan, const std::vector<int>& origins, LoadedMesh& out,
                      bool settleNormals) {
  PolyMesh& m = *out.mesh;
  const bool normals = out.normalsFromFile && settleNormals;
  const bool colors = out.colorsFromFile;
  const std::size_t fileVertices = std::min(scan.vertices, m.n_vertices());
  for (std::size_t i = 0; i < fileVertices; ++i) {
    const PolyMesh::VertexHandle vh(static_cast<int>(i));
    if (normals && !filled(scan.normalFilled, i)) {
      m.set_normal(vh, PolyMesh::Normal(0, 0, 0));
    }
    if (colors && !filled(scan.colorFilled, i)) {
      m.set_color(vh, PolyMesh::Color(0, 0, 0));
    }
  }
  if (m.n_vertices() > fileVertices && (normals || colors)) {
    for (std::size_t i = fileVertices; i < m.n_vertices(); ++i) {
      const PolyMesh::VertexHandle vh(static_cast<int>(i));
      const PolyMesh::VertexHandle from(origins[i - fileVertices]);
      if (normals) {
        m.set_normal(vh, from.is_valid() ? m.normal(from) : PolyMesh::Normal(0, 0, 0));
      }
      if (colors) {
        m.set_color(vh, from.is_valid() ? m.color(from) : PolyMesh::Color(0, 0, 0));
      }
    }
  }
  if (normals) {
    std::size_t unusable = 0;
    for (const auto vh : m.vertices()) {
      const auto n = m.normal(vh);
      const float len = n.norm();
      if (!std::isfinite(len) || len < 1e-12f) {
        unusable += m.is_isolated(vh) ? 0 : 1;
        continue;
      }
      m.set_normal(vh, n / len);
    }
    if (unusable > 0) {
      out.warnings.push_back(unusableNormalsWarning(unusable));
      out.normalsFromFile = false;
    }
  }
  if (!settleNormals) {
    return; // the caller has them
  }
  if (out.normalsFromFile) {
    m.request_face_normals();
    m.update_face_normals();
  } else {
    computeNormals(m);
  }
}

// Compares what the file declared with what OpenMesh built.
void compareCounts(const MeshFileScan& scan, LoadedMesh& out) {
  const PolyMesh& m = *out.mesh;
  if (m.n_vertices() < scan.vertices) {
    throw MeshFormatError("OpenMesh read only " + std::to_string(m.n_vertices()) + " of its " +
                          counted(scan.vertices, "vertex", "vertices"));
  }
  for (const auto vh : m.vertices()) {
    const auto& p = m.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      throw MeshFormatError("vertex " + std::to_string(vh.idx()) + " has a non-finite coordinate");
    }
  }
  if (m.n_faces() == 0 && scan.faces > 0) {
    if (scan.degenerateFaces == scan.faces) {
      throw MeshFormatError("none of its " + counted(scan.faces, "face", "faces") +
                            " can be loaded: each has fewer than 3 distinct vertices");
    }
    throw MeshFormatError("none of its " + counted(scan.faces, "face", "faces") +
                          " could be loaded by OpenMesh");
  }
  out.fileVertices = scan.vertices;
  out.fileFaces = scan.faces;
  out.fileNonManifoldEdges = scan.nonManifoldEdges;
  out.duplicatedVertices = m.n_vertices() - scan.vertices;
  out.droppedFaces = m.n_faces() < scan.faces ? scan.faces - m.n_faces() : 0;
  out.nonManifoldFaces = countMarked(m);

  if (out.droppedFaces > 0) {
    std::string why =
        out.droppedFaces == scan.degenerateFaces
            ? "they have fewer than 3 distinct vertices"
            : std::to_string(scan.degenerateFaces) + " of them have fewer than 3 distinct vertices";
    out.warnings.push_back(counted(out.droppedFaces, "face was", "faces were") +
                           " dropped: " + why);
  }
  if (out.nonManifoldFaces > 0 || out.duplicatedVertices > 0) {
    const bool one = out.nonManifoldFaces == 1;
    out.warnings.push_back(
        counted(out.nonManifoldFaces,
                "face was non-manifold and could not be attached to its neighbours",
                "faces were non-manifold and could not be attached to their neighbours") +
        " (an edge of more than two faces, or against the orientation); OpenMesh re-added " +
        (one ? "it" : "them") + " on " +
        counted(out.duplicatedVertices, "duplicated vertex", "duplicated vertices"));
  }
  if (scan.nonManifoldEdges > 0) {
    out.warnings.push_back(counted(scan.nonManifoldEdges, "edge is", "edges are") +
                           " shared by more than two faces in the file");
  }
  // No faces at all: a point cloud (drawn as points, points/FreePoints.h),
  // nothing to warn about.
  if (m.n_faces() > 0) {
    std::size_t isolated = 0;
    for (const auto vh : m.vertices()) {
      isolated += m.is_isolated(vh) ? 1 : 0;
    }
    // Those the file never used, and those whose faces moved to copies.
    const std::size_t unused = std::min(isolated, scan.unreferencedVertices.value_or(isolated));
    if (unused > 0) {
      out.warnings.push_back(counted(unused, "vertex is", "vertices are") +
                             " not used by any face");
    }
    if (isolated > unused) {
      out.warnings.push_back(counted(isolated - unused, "vertex was", "vertices were") +
                             " left without faces when those were re-added on copies");
    }
  }
}

// Faces with at least 3 distinct corners: those every reader keeps.
std::vector<bool> keptFaces(const MeshArrays& a) {
  std::vector<bool> kept(a.faceCount());
  for (std::size_t f = 0; f < kept.size(); ++f) {
    const std::uint32_t* c = a.face(f);
    const std::size_t n = a.faceSize(f);
    std::size_t distinct = 0;
    for (std::size_t i = 0; i < n && distinct < 3; ++i) {
      distinct += std::find(c, c + i, c[i]) == c + i ? 1 : 0;
    }
    kept[f] = distinct >= 3;
  }
  return kept;
}

// Every vertex coordinate finite: checked before anything is drawn.
void checkFinite(const MeshArrays& a) {
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    if (!std::isfinite(a.points[i])) {
      throw MeshFormatError("vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
    }
  }
}

// A drawable draft's normals, settled as settleAttributes settles a mesh's:
// the file's normalized when every used vertex has a usable one, else all
// computed (mesh/FlatNormals.h).
void settleDraftNormals(MeshDraft& d) {
  const MeshArrays& a = d.scan.arrays;
  const std::size_t nv = a.vertexCount();
  d.normalsFromFile = d.scan.normals && a.normals.size() == 3 * nv;
  if (d.normalsFromFile) {
    std::vector<bool> used(nv, false);
    for (const std::uint32_t v : a.faceIndices) {
      if (v < nv) { // (validated already; never trusted for an index)
        used[v] = true;
      }
    }
    std::vector<float> n = a.normals;
    std::size_t unusable = 0;
    for (std::size_t v = 0; v < nv; ++v) {
      float* p = n.data() + 3 * v;
      const float len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      if (!std::isfinite(len) || len < 1e-12f) {
        unusable += used[v] ? 1 : 0;
        continue;
      }
      p[0] /= len;
      p[1] /= len;
      p[2] /= len;
    }
    if (unusable == 0) {
      d.vertexNormals = std::move(n);
      return;
    }
    d.normalWarnings.push_back(unusableNormalsWarning(unusable));
    d.normalsFromFile = false;
  }
  d.vertexNormals =
      computeFlatNormals(a.points.data(), nv, {a.faceIndices.data(), nullptr, a.faceCount()}, false)
          .vertex;
}

// The draft's normals into a mesh built from it in its order.
void takeDraftNormals(MeshDraft& d, PolyMesh& m) {
  m.request_vertex_normals();
  m.request_face_normals();
  if (m.n_vertices() > 0) {
    std::memcpy(m.property(m.vertex_normals_pph()).data_vector()[0].data(), d.vertexNormals.data(),
                d.vertexNormals.size() * sizeof(float));
  }
  m.update_face_normals();
  d.vertexNormals = std::vector<float>(); // in the mesh now
}

MeshDraft readChecked(const std::string& path) {
  checkPath(path);
  MeshDraft d;
  d.file = path;
  d.format = meshExtension(path);
  d.scan = scanMeshFile(path, d.format);
  if (d.scan.vertices > static_cast<std::size_t>(INT_MAX)) {
    throw MeshFormatError("has more vertices than OpenMesh can index");
  }
  checkFinite(d.scan.arrays);
  if (d.drawable()) {
    settleDraftNormals(d);
  }
  return d;
}

LoadedMesh buildChecked(MeshDraft d) {
  MeshFileScan& scan = d.scan;
  LoadedMesh out;
  out.file = d.file;
  out.format = d.format;
  out.formatDetail = scan.detail;
  out.volume = scan.volume;
  out.vertexCells = scan.vertexCells;
  out.warnings = scan.warnings;
  // Status bits let the importer mark the faces it had to re-add.
  out.mesh->request_vertex_status();
  out.mesh->request_face_status();
  OpenMesh::IO::Options opt;
  if (scan.normals) {
    out.mesh->request_vertex_normals();
    opt += OpenMesh::IO::Options::VertexNormal;
  }
  if (scan.colors) {
    out.mesh->request_vertex_colors();
    opt += OpenMesh::IO::Options::VertexColor;
  }
  // Which of the file's faces a reader keeps, for its cell arrays: the
  // arrays go before OpenMesh reads.
  std::vector<bool> faceKept;
  const bool cellFields =
      std::any_of(scan.fields.begin(), scan.fields.end(),
                  [](const FieldArray& f) { return f.association == FieldAssociation::Cell; });
  if (cellFields) {
    faceKept = keptFaces(scan.arrays);
  }
  // Plain triangle meshes (PLY, STL) skip OpenMesh's reader: the arrays the
  // parser read go straight into the halfedge structure. Everything
  // else, and anything that path refuses, is read by OpenMesh from a
  // canonical copy, written only now.
  bool ok = buildDirect(scan, *out.mesh);
  out.matchesDraft = ok && d.drawable();
  if (ok) {
    scan.nonManifoldEdges = 0; // the direct build allows no edge of more than two faces
  } else {
    if (scan.nonManifoldFromArrays) {
      scan.nonManifoldEdges = countNonManifoldEdges(scan.arrays); // before the copy takes them
    }
    ScratchFile copy(fs::temp_directory_path(), "quatview-load-", "." + scan.canonicalExtension);
    {
      std::string bytes = takeCanonicalCopy(scan);
      scan.arrays = MeshArrays(); // the copy holds them now
      copy.write(bytes);
    } // and OpenMesh's mesh is about to take the memory
    OpenMeshQuiet quiet;
    ok = OpenMesh::IO::read_mesh(*out.mesh, copy.path(), opt);
  }
  scan.arrays = MeshArrays();
  if (!ok) {
    throw MeshFormatError("OpenMesh could not read it as " + scan.detail);
  }
  if (d.format == "om") {
    checkOmTopology(*out.mesh); // before anything circulates
  }
  compareCounts(scan, out);
  out.mesh->release_vertex_status();
  out.mesh->release_face_status();

  out.normalsFromFile = scan.normals && opt.check(OpenMesh::IO::Options::VertexNormal);
  out.colorsFromFile = scan.colors && opt.check(OpenMesh::IO::Options::VertexColor);
  if (!out.colorsFromFile && out.mesh->has_vertex_colors()) {
    out.mesh->release_vertex_colors();
  }
  const std::vector<int> origins = duplicateOrigins(*out.mesh, scan.vertices);
  if (out.matchesDraft) {
    // The normals the first frame was drawn with, settled the same way.
    out.normalsFromFile = d.normalsFromFile;
    settleAttributes(scan, origins, out, false);
    takeDraftNormals(d, *out.mesh);
    out.warnings.insert(out.warnings.end(), d.normalWarnings.begin(), d.normalWarnings.end());
  } else {
    settleAttributes(scan, origins, out, true);
  }
  out.fields = transferFields(std::move(scan.fields), faceKept, scan.vertices, *out.mesh, origins,
                              out.warnings);
  for (std::string& w : nonFiniteWarnings(out.fields)) {
    out.warnings.push_back(std::move(w));
  }
  return out;
}

// Runs `body` with every failure turned into a MeshLoadError naming `path`.
template <typename Body> auto namingErrors(const std::string& path, Body&& body) {
  try {
    return body();
  } catch (const MeshLoadError&) {
    throw;
  } catch (const MeshFormatError& e) {
    throw MeshLoadError(path, e.what());
  } catch (const std::bad_alloc&) {
    throw MeshLoadError(path, "runs out of memory while loading");
  } catch (const std::exception& e) {
    throw MeshLoadError(path, std::string("cannot be loaded: ") + e.what());
  } catch (...) {
    throw MeshLoadError(path, "cannot be loaded: unknown error");
  }
}

} // namespace

bool isSupportedMeshExtension(const std::string& extension) {
  return findMeshFormat(extension) != nullptr;
}

std::vector<std::string> supportedMeshExtensions() {
  std::vector<std::string> out;
  for (const MeshFormat& f : meshFormats()) {
    out.emplace_back(f.extension);
  }
  return out;
}

std::string meshFileFilter() {
  return filterOf([](const MeshFormat&) { return true; });
}

bool isWritableMeshExtension(const std::string& extension) {
  const MeshFormat* f = findMeshFormat(extension);
  return f != nullptr && f->writable;
}

std::string writableMeshFileFilter() {
  return filterOf([](const MeshFormat& f) { return f.writable; });
}

std::string meshExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') {
    ext.erase(0, 1);
  }
  return lowerAscii(ext);
}

bool MeshDraft::drawable() const {
  return directCandidate(scan);
}

MeshDraft readMeshDraft(const std::string& path) {
  return namingErrors(path, [&] { return readChecked(path); });
}

LoadedMesh buildLoadedMesh(MeshDraft draft) {
  const std::string path = draft.file;
  return namingErrors(path, [&] { return buildChecked(std::move(draft)); });
}

LoadedMesh loadMesh(const std::string& path) {
  return buildLoadedMesh(readMeshDraft(path));
}

} // namespace qv
