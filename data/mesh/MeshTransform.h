// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Baking a modelling transform into a mesh's geometry.
#include "math/MathTypes.h"
#include "mesh/Mesh.h"

namespace qv {

// Moves every point by the affine matrix x and every normal (vertex and face,
// when present) by the inverse transpose of its linear part, renormalised.
// A mirroring matrix (negative determinant) also reverses every face, so the
// winding still agrees with the normals. Throws std::invalid_argument, leaving
// the mesh unchanged, for a matrix that is not finite, not affine or singular.
void applyTransform(PolyMesh& mesh, const Mat4& x);

// The same mesh with every face's vertex order reversed; vertex handles and
// the vertex and face properties quatview uses are kept. Twice gives the
// faces' first order back.
PolyMesh withFacesReversed(const PolyMesh& mesh);

} // namespace qv
