#include "MeshLoader.h"

#include "MeshLoadError.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <new>

namespace qv {
namespace fs = std::filesystem;

namespace {
std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') {
    ext.erase(0, 1);
  }
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}
} // namespace

bool isSupportedMeshExtension(const std::string& extension) {
  static const char* kKnown[] = {"obj", "off", "ply", "stl", "om"};
  return std::any_of(std::begin(kKnown), std::end(kKnown), [&](const char* k) { return extension == k; });
}

std::string meshFileFilter() { return "*.obj *.off *.ply *.stl *.om"; }

LoadedMesh loadMesh(const std::string& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    throw MeshLoadError(path, "no such file");
  }
  if (fs::is_directory(status)) {
    throw MeshLoadError(path, "is a directory, not a mesh file");
  }
  if (!fs::is_regular_file(status)) {
    throw MeshLoadError(path, "is not a regular file");
  }
  const std::string ext = lowerExtension(path);
  if (!isSupportedMeshExtension(ext)) {
    throw MeshLoadError(path, "unknown extension '" + ext + "' (quatview reads " + meshFileFilter() + ")");
  }
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) {
      throw MeshLoadError(path, "cannot be opened for reading");
    }
  }
  if (fs::file_size(path, ec) == 0) {
    throw MeshLoadError(path, "is empty");
  }

  LoadedMesh out;
  out.file = path;
  out.format = ext;
  out.mesh.request_vertex_normals();
  out.mesh.request_vertex_colors();
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexColor;
  bool ok = false;
  try {
    ok = OpenMesh::IO::read_mesh(out.mesh, path, opt);
  } catch (const std::bad_alloc&) {
    throw MeshLoadError(path, "runs out of memory while reading (a header count is too large?)");
  } catch (const std::exception& e) {
    throw MeshLoadError(path, std::string("reader failed: ") + e.what());
  }
  if (!ok) {
    throw MeshLoadError(path, "OpenMesh could not read the file as " + ext);
  }
  out.normalsFromFile = opt.check(OpenMesh::IO::Options::VertexNormal);
  out.colorsFromFile = opt.check(OpenMesh::IO::Options::VertexColor);
  if (!out.colorsFromFile) {
    out.mesh.release_vertex_colors();
  }
  if (!out.normalsFromFile) {
    // Readers may leave requested normals unfilled (zeros, even NaN).
    computeNormals(out.mesh);
  } else {
    out.mesh.request_face_normals();
    out.mesh.update_face_normals();
  }
  return out;
}

} // namespace qv
