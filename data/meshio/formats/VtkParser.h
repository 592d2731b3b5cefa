// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// VTK files (.vtp XML polydata, .vtk legacy, .vtu XML unstructured grids),
// read by VTK's own readers from the bytes already in memory, after their
// counts were bounded (VtkPrecheck) and before anything walks their cells:
// every connectivity entry, cell type and array length is checked here, then
// the surface becomes flat arrays and the point and cell data fields.
#include "meshio/formats/MeshFileScan.h"

#include <string>
#include <string_view>

namespace qv {

// `ext` is "vtp", "vtk" or "vtu". Throws MeshFormatError naming the problem.
MeshFileScan parseVtk(std::string_view bytes, const std::string& ext);

} // namespace qv
