// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Discrete curvature at the vertices (issue 15): the cotangent Laplace-Beltrami
// operator and the angle defect over mixed Voronoi areas (Meyer, Desbrun,
// Schroeder, Barr 2003, "Discrete Differential-Geometry Operators for
// Triangulated 2-Manifolds"). Polygons count as triangle fans.
#include "fields/FieldArray.h"
#include "mesh/Mesh.h"

namespace qv::compute {

enum class Curvature { Mean, Gaussian };

// The field of that curvature, one value per vertex, computed on `threads`
// threads (the result is bit for bit the same for any count). NaN at
// boundary and isolated vertices, and wherever the value is not finite.
FieldArray curvatureField(const PolyMesh& mesh, Curvature kind, int threads);

} // namespace qv::compute
