// SPDX-License-Identifier: BSD-3-Clause
#include "scene/FileObjects.h"

#include "fileio/ContainedPath.h"
#include "fileio/FileBytes.h"
#include "meshio/MeshFormats.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "meshio/formats/VtkCollections.h"
#include "scene/SessionScene.h"

#include <filesystem>
#include <fstream>

namespace qv {
namespace fs = std::filesystem;

namespace {

// A .vtm lists files; one this large lists far more than kMaxCollectionEntries.
constexpr std::uintmax_t kMaxMultiBlockBytes = 16u << 20;

std::string readMultiBlock(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw MeshLoadError(path, fs::exists(path, ec) ? "is not a regular file" : "no such file");
  }
  try {
    const std::uintmax_t size = nonEmptyFileSize(path);
    if (size > kMaxMultiBlockBytes) {
      throw MeshLoadError(path, "is a multiblock file of " + std::to_string(size) +
                                    " bytes; quatview reads those up to " +
                                    std::to_string(kMaxMultiBlockBytes) + " bytes");
    }
    std::ifstream in = openForReading(path);
    return readBytes(in, size, path);
  } catch (const MeshLoadError&) {
    throw;
  } catch (const FileError& e) {
    throw MeshLoadError(e.file(), e.problem());
  }
}

} // namespace

std::vector<MeshEntry> objectsInFile(const std::string& path) {
  if (!isMultiBlockExtension(meshExtension(path))) {
    return {MeshEntry(objectNameForFile(path), path)};
  }
  const std::string bytes = readMultiBlock(path);
  std::vector<VtkBlockLeaf> leaves;
  try {
    leaves = parseVtkMultiBlock(bytes);
  } catch (const MeshFormatError& e) {
    throw MeshLoadError(path, e.what());
  }
  std::vector<MeshEntry> out;
  out.reserve(leaves.size());
  const std::string stem = objectNameForFile(path);
  for (const VtkBlockLeaf& leaf : leaves) {
    std::string file;
    try {
      file = resolveContainedPath(path, leaf.file);
    } catch (const ContainedPathError& e) {
      throw MeshLoadError(path, "block '" + leaf.name + "' " + e.what());
    }
    if (isMultiBlockExtension(meshExtension(file))) {
      throw MeshLoadError(path, "block '" + leaf.name + "' names another multiblock file ('" +
                                    leaf.file + "'); its blocks are datasets, not .vtm files");
    }
    out.emplace_back(stem + "/" + leaf.name, file);
  }
  return out;
}

OpenedFiles openFiles(const std::vector<std::string>& paths) {
  OpenedFiles out;
  for (const std::string& path : paths) {
    std::string file = path;
    bool any = false;
    try {
      for (const MeshEntry& object : objectsInFile(path)) {
        file = object.path;
        try {
          out.meshes.push_back(openMesh(object.path));
          out.names.push_back(object.name);
          any = true;
        } catch (const MeshLoadError& e) {
          out.errors.emplace_back(e.what());
        }
      }
    } catch (const MeshLoadError& e) {
      out.errors.emplace_back(e.what());
    } catch (const std::exception& e) {
      out.errors.push_back(file + ": " + e.what());
    }
    if (any) {
      out.files.push_back(path);
    }
  }
  return out;
}

} // namespace qv
