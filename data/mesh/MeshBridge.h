#pragma once
// OpenMesh -> vtkPolyData. VTK only draws; OpenMesh owns the geometry.
#include "mesh/Mesh.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace qv {

// Builds a vtkPolyData in one pass over the mesh: points as one float block,
// polygons as offsets + connectivity (32-bit ids when they fit), and the
// vertex normals and colours when the mesh has them.
vtkSmartPointer<vtkPolyData> toPolyData(const PolyMesh& mesh);

// Copies the mesh's current points (and normals) into an existing polydata
// made by toPolyData, after OpenMesh changed the geometry but not the topology.
void updatePolyDataGeometry(const PolyMesh& mesh, vtkPolyData* polyData);

} // namespace qv
