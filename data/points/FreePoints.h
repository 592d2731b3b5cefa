// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Points drawn as points (issue 30): a file with vertices and no faces is a
// point cloud (a scan, photogrammetry, particles), all of whose vertices are
// drawn; a surface file with vertex cells (VTK Verts) draws the vertices no
// face uses beside its faces. Plain arrays in, ids out: what a view draws of
// them, and the share of them a drag draws.
#include "mesh/FlatNormals.h" // FaceCorners

#include <cstddef>
#include <cstdint>
#include <vector>

namespace qv {

// The vertices of [0, nv) no face uses, in order (all of them with no face).
// Corners >= nv are skipped (validated before; never trusted as an index).
std::vector<std::uint32_t> freeVertices(std::size_t nv, const FaceCorners& faces);

// About `budget` of `points`, evenly through the list (every k-th, k the
// smallest step that fits): what a drag draws of a big cloud. All of them
// when they fit or the budget is 0.
std::vector<std::uint32_t> dragSample(const std::vector<std::uint32_t>& points, std::size_t budget);

} // namespace qv
