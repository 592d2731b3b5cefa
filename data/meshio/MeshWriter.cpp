// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/MeshWriter.h"

#include "fileio/FileOutBuf.h"
#include "fileio/ScratchFile.h"
#include "mesh/MeshBridge.h"
#include "mesh/OpenMeshQuiet.h"
#include "meshio/MeshFormats.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshSaveError.h"
#include "meshio/PlyWriter.h"
#include "meshio/VtkXmlBytes.h"

#include <vtkAppendFilter.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <cmath>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

namespace qv {
namespace fs = std::filesystem;

namespace {

// The process umask without changing it (umask() would, racily).
mode_t currentUmask() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "Umask:") {
      std::string value;
      status >> value;
      return static_cast<mode_t>(std::stoul(value, nullptr, 8));
    }
  }
  return 022;
}

void syncDirectory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd); // best effort: the rename is already atomic
    ::close(fd);
  }
}

bool hasPolygons(const PolyMesh& mesh) {
  for (const auto fh : mesh.faces()) {
    if (mesh.valence(fh) != 3) {
      return true;
    }
  }
  return false;
}

// The mesh and its fields as VTK XML polydata (.vtp) or an unstructured
// grid of its faces (.vtu): binary, zlib-compressed, every field a double
// array named as it is (ParaView reads them back).
std::string vtkXmlText(const PolyMesh& mesh, const SaveOptions& options, const FieldList& fields,
                       bool grid) {
  vtkSmartPointer<vtkPolyData> pd = toPolyData(mesh);
  if (!options.normals) {
    pd->GetPointData()->SetNormals(nullptr);
  }
  if (!options.colors) {
    pd->GetPointData()->SetScalars(nullptr);
  }
  for (const FieldArray& f : fields) {
    const std::size_t expected =
        f.association == FieldAssociation::Point ? mesh.n_vertices() : mesh.n_faces();
    if (f.tuples() != expected) {
      continue; // made for other geometry: not this mesh's
    }
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(f.name.c_str());
    a->SetNumberOfComponents(f.components);
    a->SetNumberOfTuples(static_cast<vtkIdType>(f.tuples()));
    std::copy(f.values.begin(), f.values.end(), a->GetPointer(0));
    (f.association == FieldAssociation::Point ? static_cast<vtkFieldData*>(pd->GetPointData())
                                              : pd->GetCellData())
        ->AddArray(a);
  }
  if (!grid) {
    return vtkXmlBytes(pd);
  }
  auto toGrid = vtkSmartPointer<vtkAppendFilter>::New();
  toGrid->SetInputData(pd);
  toGrid->Update();
  return vtkXmlBytes(toGrid->GetOutput());
}

void saveChecked(const PolyMesh& mesh, const std::string& path, const SaveOptions& options,
                 const FieldList& fields) {
  const std::string ext = meshExtension(path);
  if (!isWritableMeshExtension(ext)) {
    throw MeshSaveError(path, (ext.empty() ? std::string("has no extension")
                                           : "has an unknown extension '." + ext + "'") +
                                  "; quatview writes " +
                                  formatPhrase([](const MeshFormat& f) { return f.writable; }) +
                                  " files");
  }
  for (const auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      throw MeshSaveError(path, "vertex " + std::to_string(vh.idx()) +
                                    " has a non-finite coordinate; nothing was written");
    }
  }
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw MeshSaveError(path, "directory '" + dir.string() + "' does not exist");
  }
  const auto targetStatus = fs::status(target, ec);

  // STL holds triangles only; OpenMesh's writer skips anything else.
  std::optional<PolyMesh> triangulated;
  if (ext == "stl" && hasPolygons(mesh)) {
    triangulated.emplace(mesh);
    triangulated->triangulate();
  }
  const PolyMesh& source = triangulated ? *triangulated : mesh;

  OpenMesh::IO::Options opt;
  if (options.binary && (ext == "ply" || ext == "stl")) {
    opt += OpenMesh::IO::Options::Binary;
  }
  if (options.normals && mesh.has_vertex_normals() && ext != "stl") {
    opt += OpenMesh::IO::Options::VertexNormal;
  }
  // OpenMesh's OBJ writer refuses vertex colours; STL has none.
  if (options.colors && mesh.has_vertex_colors() && (ext == "ply" || ext == "off" || ext == "om")) {
    opt += OpenMesh::IO::Options::VertexColor;
  }

  ScratchFile scratch(dir, "." + target.filename().string() + ".tmp-", "." + ext);
  {
    // Through our own buffer: OpenMesh returns true even when its writes
    // fail (a full disk left a truncated file that then replaced the old one).
    FileOutBuf out(scratch.path());
    std::ostream stream(&out);
    bool ok = false;
    if (ext == "vtp" || ext == "vtu") {
      const std::string text = vtkXmlText(source, options, fields, ext == "vtu");
      stream.write(text.data(), static_cast<std::streamsize>(text.size()));
      ok = !text.empty() && static_cast<bool>(stream);
    } else if (ext == "ply") {
      ok = writePly(source, stream, {options.binary, options.normals, options.colors}, fields);
    } else {
      OpenMeshQuiet quiet;
      ok = OpenMesh::IO::write_mesh(source, stream, ext, opt, 9); // 9 digits: floats round-trip
    }
    try {
      out.finish();
    } catch (const std::system_error& e) {
      throw MeshSaveError(path, "cannot be written (" + e.code().message() +
                                    "); the old file, if any, is unchanged");
    }
    if (!ok || fs::file_size(scratch.path(), ec) == 0) {
      throw MeshSaveError(path, "OpenMesh could not write the mesh as ." + ext);
    }
  }
  const mode_t mode = fs::exists(targetStatus)
                          ? static_cast<mode_t>(targetStatus.permissions() & fs::perms::mask)
                          : static_cast<mode_t>(0666 & ~currentUmask());
  ::chmod(scratch.path().c_str(), mode);
  fs::rename(scratch.path(), target, ec);
  if (ec) {
    // The scratch file goes with `scratch`; the target is untouched.
    throw MeshSaveError(path, fs::is_directory(target)
                                  ? std::string("is a directory")
                                  : "cannot replace the file (" + ec.message() + ")");
  }
  scratch.release();
  syncDirectory(dir);
}

} // namespace

std::vector<std::string> fieldsNotKept(const std::string& extension, const FieldList& fields) {
  std::vector<std::string> out;
  for (const FieldArray& f : fields) {
    const bool kept = extension == "vtp" || extension == "vtu" ||
                      (extension == "ply" && !plyPropertyName(f).empty());
    if (!kept) {
      out.push_back(f.name);
    }
  }
  return out;
}

void saveMesh(const PolyMesh& mesh, const std::string& path) {
  saveMesh(mesh, path, {});
}

void saveMesh(const PolyMesh& mesh, const std::string& path, const SaveOptions& options) {
  saveMesh(mesh, path, options, {});
}

void saveMesh(const PolyMesh& mesh, const std::string& path, const SaveOptions& options,
              const FieldList& fields) {
  try {
    saveChecked(mesh, path, options, fields);
  } catch (const MeshSaveError&) {
    throw;
  } catch (const std::system_error& e) {
    throw MeshSaveError(path, e.what());
  } catch (const std::bad_alloc&) {
    throw MeshSaveError(path, "runs out of memory while saving");
  } catch (const std::exception& e) {
    throw MeshSaveError(path, std::string("cannot be saved: ") + e.what());
  }
}

} // namespace qv
