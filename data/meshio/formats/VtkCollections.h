// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The VTK XML files that hold no data themselves but name other files:
// a multiblock .vtm (a tree of blocks whose leaves are dataset files), a
// ParaView data collection .pvd (one dataset file per time step and part), and the
// parallel .pvtu, .pvtp, .pvts, .pvti and .pvtr (one dataset cut into piece
// files). Only their XML is read here, after the nesting check VTK's own
// parser needs (VtkPrecheck.h); the paths are as the file writes them, for
// resolveContainedPath (fileio/ContainedPath.h).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace qv {

// More blocks or pieces than this is not a dataset someone made but a file
// made to keep quatview opening files.
inline constexpr std::size_t kMaxCollectionEntries = 10000;

struct VtkBlockLeaf {
  std::string name; // the block path: names joined by '/' ("fluid/inlet"), "block N" unnamed
  std::string file; // as written in the file
};

// A .vtm's dataset leaves, depth first in the file's order; empty blocks
// (a DataSet without a file) are left out. Multipiece groups (<Piece>) are
// blocks like any other. Throws MeshFormatError.
std::vector<VtkBlockLeaf> parseVtkMultiBlock(std::string_view bytes);

// One <DataSet> of a .pvd's <Collection>, as ParaView's reader takes it:
// the time step it is (the timestep attribute; 0 when it has none, as
// ParaView reads one), the part it belongs to ("" none), and its file.
struct VtkCollectionDataSet {
  double timestep = 0.0;
  std::string part;
  std::string file; // as written in the file
};

// A .pvd's datasets in the file's order (datasets without a file are left
// out). Throws MeshFormatError: not a Collection, a timestep that is not a
// finite number, no dataset, more than kMaxCollectionEntries of them.
std::vector<VtkCollectionDataSet> parseVtkCollection(std::string_view bytes);

// The piece files (Source, as written) of a parallel file; `ext` is "pvtu",
// "pvtp", "pvts", "pvti" or "pvtr". Throws MeshFormatError.
std::vector<std::string> parseVtkParallelHeader(std::string_view bytes, const std::string& ext);

// "vtu" for "pvtu": the serial format of a parallel one's pieces ("" when
// `ext` is none).
std::string vtkPieceExtension(const std::string& ext);

} // namespace qv
