// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/VtkPieces.h"

#include "fileio/ContainedPath.h"
#include "fileio/FileBytes.h"
#include "meshio/formats/TextScan.h"
#include "meshio/formats/VtkCollections.h"
#include "meshio/formats/VtkMessageCapture.h"
#include "meshio/formats/VtkParser.h"

#include <vtkAppendFilter.h>
#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkDataSet.h>
#include <vtkExtractCells.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

namespace qv {
namespace {

// "name" of every array of one kind (point or cell data) in a dataset.
std::set<std::string> arrayNames(vtkFieldData* data) {
  std::set<std::string> out;
  for (int i = 0; data != nullptr && i < data->GetNumberOfArrays(); ++i) {
    if (const char* n = data->GetArrayName(i)) {
      out.insert(n);
    }
  }
  return out;
}

// The arrays some piece has and the merged dataset lacks: VTK's append keeps
// only the arrays every piece has.
void warnDropped(const std::vector<vtkSmartPointer<vtkDataSet>>& pieces, vtkDataSet* merged,
                 std::vector<std::string>& warnings) {
  for (const bool point : {true, false}) {
    std::set<std::string> some;
    for (const auto& p : pieces) {
      const auto names =
          arrayNames(point ? static_cast<vtkFieldData*>(p->GetPointData()) : p->GetCellData());
      some.insert(names.begin(), names.end());
    }
    const auto kept = arrayNames(point ? static_cast<vtkFieldData*>(merged->GetPointData())
                                       : merged->GetCellData());
    for (const std::string& n : some) {
      if (kept.count(n) == 0) {
        warnings.push_back(std::string(point ? "point" : "cell") + " array '" + n +
                           "' is not in every piece (or not alike in all); it was left out");
      }
    }
  }
}

vtkSmartPointer<vtkDataObject> merge(const std::vector<vtkSmartPointer<vtkDataSet>>& pieces,
                                     bool polyData) {
  VtkMessageCapture messages;
  vtkSmartPointer<vtkDataObject> out;
  if (polyData) {
    // Surfaces are joined as they are, as ParaView's reader joins them.
    auto append = vtkSmartPointer<vtkAppendPolyData>::New();
    for (const auto& p : pieces) {
      append->AddInputData(vtkPolyData::SafeDownCast(p));
    }
    append->Update();
    out = append->GetOutput();
  } else {
    // Exactly coincident points become one, so the faces between pieces are
    // inner faces and the surface filter leaves them out.
    auto append = vtkSmartPointer<vtkAppendFilter>::New();
    append->MergePointsOn();
    append->SetTolerance(0.0);
    for (const auto& p : pieces) {
      append->AddInputData(p);
    }
    append->Update();
    out = append->GetOutput();
  }
  if (messages.failed()) {
    throw MeshFormatError("VTK could not join its pieces: " + messages.error());
  }
  return out;
}

// Pieces that overlap (a writer fed the whole grid for every piece, as VTK's
// parallel writers are without a pipeline that splits it) give the merged grid
// each shared cell twice, and a face of two equal cells counts as inner: the
// surface would vanish. Every cell after its first copy (same type, same
// points) is left out.
vtkSmartPointer<vtkDataObject> withoutRepeatedCells(vtkUnstructuredGrid* grid,
                                                    std::vector<std::string>& warnings) {
  // A cell's key: its type and sorted point ids. Cells are sorted by a hash
  // of the key (16 bytes a cell, where a set of keys cost ~150 bytes), and
  // only cells of equal hash are compared by their keys.
  const vtkIdType n = grid->GetNumberOfCells();
  auto key = [grid, ids = vtkSmartPointer<vtkIdList>::New()](vtkIdType c) {
    grid->GetCellPoints(c, ids);
    std::vector<vtkIdType> k(ids->begin(), ids->end());
    std::sort(k.begin(), k.end());
    k.push_back(grid->GetCellType(c));
    return k;
  };
  std::vector<std::pair<std::uint64_t, vtkIdType>> hashed(static_cast<std::size_t>(n));
  for (vtkIdType c = 0; c < n; ++c) {
    std::uint64_t h = 1469598103934665603ull; // FNV-1a over the key's numbers
    for (const vtkIdType v : key(c)) {
      h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    }
    hashed[static_cast<std::size_t>(c)] = {h, c};
  }
  std::sort(hashed.begin(), hashed.end());
  std::vector<bool> repeated(static_cast<std::size_t>(n), false);
  for (std::size_t i = 0; i < hashed.size();) {
    std::size_t j = i + 1;
    while (j < hashed.size() && hashed[j].first == hashed[i].first) {
      ++j;
    }
    // Within a run of equal hashes (cell order kept: the first copy stays).
    for (std::size_t a = i; a + 1 < j; ++a) {
      if (repeated[static_cast<std::size_t>(hashed[a].second)]) {
        continue;
      }
      const std::vector<vtkIdType> first = key(hashed[a].second);
      for (std::size_t b = a + 1; b < j; ++b) {
        if (key(hashed[b].second) == first) {
          repeated[static_cast<std::size_t>(hashed[b].second)] = true;
        }
      }
    }
    i = j;
  }
  auto keep = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType c = 0; c < n; ++c) {
    if (!repeated[static_cast<std::size_t>(c)]) {
      keep->InsertNextId(c);
    }
  }
  if (keep->GetNumberOfIds() == n) {
    return grid;
  }
  warnings.push_back(
      counted(static_cast<std::size_t>(n - keep->GetNumberOfIds()), "cell is", "cells are") +
      " in more than one piece; each is drawn once");
  auto extract = vtkSmartPointer<vtkExtractCells>::New();
  extract->SetInputData(grid);
  extract->SetCellList(keep);
  extract->Update();
  vtkUnstructuredGrid* out = extract->GetOutput();
  out->GetCellData()->RemoveArray("vtkOriginalCellIds"); // the extraction's, not the file's
  out->GetPointData()->RemoveArray("vtkOriginalPointIds");
  return out;
}

} // namespace

MeshFileScan parseVtkParallel(std::string_view bytes, const std::string& ext,
                              const std::string& path) {
  if (path.empty()) {
    throw MeshFormatError("is a parallel file: its pieces are read from beside it on disk");
  }
  const std::string serial = vtkPieceExtension(ext);
  const std::vector<std::string> sources = parseVtkParallelHeader(bytes, ext);
  std::vector<vtkSmartPointer<vtkDataSet>> pieces;
  std::set<std::string> seen;
  MeshFileScan scan;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const std::string where = "piece " + std::to_string(i) + " ('" + sources[i] + "')";
    std::string file;
    try {
      file = resolveContainedPath(path, sources[i]);
    } catch (const ContainedPathError& e) {
      throw MeshFormatError("piece " + std::to_string(i) + " " + e.what());
    }
    if (!seen.insert(file).second) {
      throw MeshFormatError(where + " is named twice");
    }
    MeshFileScan pieceScan;
    vtkSmartPointer<vtkDataObject> data;
    try {
      std::string bytes;
      try {
        bytes = readFileBytes(file);
      } catch (const FileError& e) {
        throw MeshFormatError(e.problem());
      }
      data = readVtkDataObject(bytes, serial, pieceScan);
      checkVtkDataObject(data); // before the merge walks its cells
    } catch (const MeshFormatError& e) {
      throw MeshFormatError(where + ": " + e.what());
    }
    auto* set = vtkDataSet::SafeDownCast(data);
    if (set == nullptr || (serial == "vtp") != (vtkPolyData::SafeDownCast(data) != nullptr)) {
      throw MeshFormatError(where + " is not the ." + serial + " data the file says");
    }
    for (const std::string& w : pieceScan.warnings) {
      scan.warnings.push_back(where + ": " + w);
    }
    pieces.emplace_back(set);
  }
  vtkSmartPointer<vtkDataObject> merged = merge(pieces, serial == "vtp");
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(merged); grid && pieces.size() > 1) {
    merged = withoutRepeatedCells(grid, scan.warnings);
  }
  warnDropped(pieces, vtkDataSet::SafeDownCast(merged), scan.warnings);
  static const std::map<std::string, std::string> kKinds = {{"vtu", "unstructured grid"},
                                                            {"vtp", "polydata"},
                                                            {"vts", "structured grid"},
                                                            {"vti", "image data"},
                                                            {"vtr", "rectilinear grid"}};
  scan.detail =
      "VTK XML parallel " + kKinds.at(serial) + " of " + counted(pieces.size(), "piece", "pieces");
  scanVtkDataObject(merged, scan);
  return scan;
}

} // namespace qv
