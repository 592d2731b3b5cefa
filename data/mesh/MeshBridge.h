// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The vtkPolyData VTK draws, made from OpenMesh's mesh or, before that mesh
// exists, from a file's flat arrays (a first frame drawn while the halfedge
// build runs); and a bake's new points copied back into it.
#include "mesh/Mesh.h"

#include <vtkSmartPointer.h>

#include <cstddef>
#include <cstdint>

class vtkPolyData;

namespace qv {

// Builds a vtkPolyData in one pass over the mesh: points as one float block,
// polygons as offsets + connectivity (32-bit ids when they fit), and the
// vertex normals and colours when the mesh has them.
vtkSmartPointer<vtkPolyData> toPolyData(const PolyMesh& mesh);

// The same layout from flat arrays (a file's, before OpenMesh's build: see
// MeshDraft): nv packed float points, nf triangles as vertex-index triples,
// and optionally nv normals and nv RGB colours. For a mesh built from these
// arrays in their order, with these normals and colours, the result equals
// toPolyData(mesh) value for value.
vtkSmartPointer<vtkPolyData> toPolyData(const float* points, std::size_t nv,
                                        const std::uint32_t* triangles, std::size_t nf,
                                        const float* normals, const unsigned char* colors);

// Copies the mesh's current points (and normals) into an existing polydata
// made by toPolyData, after OpenMesh changed the geometry but not the topology.
void updatePolyDataGeometry(const PolyMesh& mesh, vtkPolyData* polyData);

} // namespace qv
