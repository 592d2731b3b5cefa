// SPDX-License-Identifier: BSD-3-Clause
#include "scene/FileObjects.h"

#include "fileio/ContainedPath.h"
#include "fileio/FileBytes.h"
#include "meshio/MeshFormats.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "meshio/formats/VtkCollections.h"
#include "scene/SessionScene.h"
#include "series/SeriesFiles.h"

#include <filesystem>
#include <fstream>

namespace qv {
namespace fs = std::filesystem;

namespace {

// A .vtm lists files; one this large lists far more than kMaxCollectionEntries.
constexpr std::uintmax_t kMaxMultiBlockBytes = 16u << 20;

std::string readMultiBlock(const std::string& path) {
  try {
    return readListingFile(path, kMaxMultiBlockBytes, "a multiblock file");
  } catch (const FileError& e) {
    throw MeshLoadError(e.file(), e.problem());
  }
}

} // namespace

std::string seriesObjectName(const std::string& path) {
  std::string name = objectNameForFile(path); // "run.vtu" for run.vtu.series
  if (meshExtension(path) == "series") {
    name = objectNameForFile(name);
  }
  return name;
}

MeshEntry seriesEntryForFiles(const std::vector<std::string>& files) {
  MeshEntry e;
  const std::string first = fs::absolute(files.at(0)).lexically_normal().string();
  std::string stem = objectNameForFile(first);
  const std::size_t digits = stem.find_last_of("0123456789");
  if (digits != std::string::npos) {
    std::size_t start = stem.find_last_not_of("0123456789", digits);
    start = start == std::string::npos ? 0 : start + 1;
    std::string prefix = stem.substr(0, start);
    while (!prefix.empty() &&
           (prefix.back() == '_' || prefix.back() == '.' || prefix.back() == '-')) {
      prefix.pop_back();
    }
    stem = prefix.empty() ? stem : prefix;
  }
  e.name = stem;
  e.path = first;
  if (files.size() == 1) {
    e.series = SeriesSource::Numbered;
  } else {
    e.series = SeriesSource::Files;
    for (const std::string& f : files) {
      e.steps.push_back(fs::absolute(f).lexically_normal().string());
    }
  }
  return e;
}

std::vector<MeshEntry> objectsInFile(const std::string& path) {
  if (isSeriesListingExtension(meshExtension(path))) {
    // One object per part of a .pvd (ParaView shows a part as a block).
    std::vector<MeshEntry> out;
    const std::vector<SeriesListing> listings = seriesInFile(path);
    for (const SeriesListing& l : listings) {
      MeshEntry e(seriesObjectName(path) + (l.part.empty() ? "" : "/part " + l.part), path);
      e.series = SeriesSource::Listing;
      e.part = l.part;
      out.push_back(std::move(e));
    }
    return out;
  }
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

OpenedFiles openFiles(const std::vector<std::string>& paths, bool asSeries) {
  OpenedFiles out;
  if (asSeries && !paths.empty()) {
    const MeshEntry e = seriesEntryForFiles(paths);
    try {
      out.meshes.push_back(openSessionMesh(e));
      out.names.push_back(e.name);
      out.files.push_back(e.path);
    } catch (const std::exception& ex) { // MeshLoadError names the file
      out.errors.emplace_back(ex.what());
    }
    return out;
  }
  for (const std::string& path : paths) {
    std::string file = path;
    bool any = false;
    try {
      for (const MeshEntry& object : objectsInFile(path)) {
        file = object.path;
        try {
          out.meshes.push_back(openSessionMesh(object));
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
