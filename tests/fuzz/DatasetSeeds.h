// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Seed files for the dataset kinds of issue 29, written by VTK's own writers
// (structured points, grids and rectilinear grids, legacy and XML in every
// encoding) and by hand (parallel files and multiblocks naming the
// companions fuzzMeshFile keeps beside every input: piece_0.vtu, ...).
#include <string>
#include <utility>
#include <vector>

namespace qvfuzz {

// (file name with its extension, bytes), every one a file quatview loads.
std::vector<std::pair<std::string, std::string>> datasetSeedFiles();

struct Seed;
// Time-series listings (a .pvd for "pvd", a .series for "series") naming
// those companions, in time order or not, with a missing step or one
// outside the folder: each opens (its first step that loads).
std::vector<Seed> seriesSeeds(const std::string& extension);

} // namespace qvfuzz
