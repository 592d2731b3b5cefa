// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// VTK files (.vtp XML polydata, .vtk legacy, .vtu XML unstructured grids),
// read by VTK's own readers from the bytes already in memory, after their
// counts were bounded (VtkPrecheck) and before anything walks their cells:
// every connectivity entry, cell type and array length is checked here, then
// the surface becomes flat arrays and the point and cell data fields.
#include "meshio/formats/MeshFileScan.h"

#include <vtkSmartPointer.h>

#include <string>
#include <string_view>

class vtkDataObject;

namespace qv {

// `ext` is "vtp", "vtk", "vtu", "vti", "vts" or "vtr". Throws
// MeshFormatError naming the problem. The same as scanVtkDataObject of
// readVtkDataObject.
MeshFileScan parseVtk(std::string_view bytes, const std::string& ext);

// The dataset the file holds, read by VTK's reader after the prechecks;
// `scan.detail` says what it is ("ASCII legacy VTK unstructured grid").
vtkSmartPointer<vtkDataObject> readVtkDataObject(std::string_view bytes, const std::string& ext,
                                                 MeshFileScan& scan);
// Its cells checked (ids in range, known types, as many points as the type
// has: what VTK's filters take for granted). Throws MeshFormatError.
void checkVtkDataObject(vtkDataObject* data);
// Its cells checked and its surface (a grid's outer surface, as ParaView's
// Extract Surface) into `scan`'s arrays and fields.
void scanVtkDataObject(vtkDataObject* data, MeshFileScan& scan);

} // namespace qv
