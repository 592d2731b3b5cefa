// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Fields computed from a mesh's geometry (issue 15), for --color-by and the
// field panel: curvature at the vertices, quality and area of the faces, and
// the distance from one mesh to another. Each is a FieldArray like the ones a
// file brings, so colouring and statistics treat them alike.
#include "fields/FieldArray.h"
#include "math/MathTypes.h"
#include "mesh/Mesh.h"

#include <string>
#include <string_view>
#include <vector>

namespace qv {

// Names users type for --color-by: "mean-curvature", "gaussian-curvature",
// "triangle-quality", "area", "distance".
std::vector<std::string> computedFieldNames();

// Whether `name` is one of computedFieldNames() (exact match).
bool isComputedFieldName(std::string_view name);

// Mean curvature H per vertex (cotangent Laplace-Beltrami over mixed Voronoi
// areas, Meyer et al. 2003; polygons as triangle fans), signed: positive where
// the surface bends away from the faces' normals (1/R on an outward sphere).
// NaN at boundary and isolated vertices. Point field "mean-curvature".
FieldArray computeMeanCurvature(const PolyMesh& mesh);

// Gaussian curvature K per vertex: angle defect over mixed area (1/R^2 on a
// sphere). NaN at boundary and isolated vertices. Point field "gaussian-curvature".
FieldArray computeGaussianCurvature(const PolyMesh& mesh);

// Radius ratio 2r/R of each face (1 equilateral, 0 degenerate); a polygon
// gets the worst of its fan triangles. Cell field "triangle-quality".
FieldArray computeTriangleQuality(const PolyMesh& mesh);

// Each face's area (a polygon: the sum of its fan triangles). Cell field "area".
FieldArray computeFaceArea(const PolyMesh& mesh);

// Per-vertex distance from each vertex of `from` (placed by fromMatrix) to the
// surface of `to` (placed by toMatrix), in world units; unsigned, like
// MeshLab's Hausdorff distance. Point field "distance" on `from`.
// Throws std::invalid_argument when `to` has no faces.
FieldArray computeDistance(const PolyMesh& from, const Mat4& fromMatrix, const PolyMesh& to,
                           const Mat4& toMatrix);

} // namespace qv
