// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The binary PLY layout nearly every writer uses (MeshLab, Blender, Open3D,
// VTK, trimesh): little-endian, a vertex element of float x y z [nx ny nz]
// [uchar red green blue [alpha]], then a face element of one uchar-counted
// list of int or uint indices, every face a triangle. Read with plain loads
// rather than PlyValueReader's value by value: the general reader spent most
// of a big file's validation dispatching on types.
#include "meshio/formats/MeshArrays.h"
#include "meshio/formats/PlyHeader.h"

#include <optional>
#include <string_view>

namespace qv {

// The arrays of a file in that layout, checked as the general reader checks
// them (finite coordinates and normals, indices below the vertex count, the
// data long enough). nullopt for any other layout and for any file the checks
// refuse: the general reader then reads it, and names the problem.
// `data`: the bytes after the header.
std::optional<MeshArrays> readCommonBinaryPly(const PlyHeader& header, std::string_view data);

} // namespace qv
