// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Meshes made by code: the bundled sample. The tests' shapes, whose
// properties are known by construction, are in tests/support/TestShapes.h.
#include "math/MathTypes.h"
#include "mesh/Mesh.h"

#include <vector>

namespace qv {

// A tube around a trefoil knot: the sample shown when no file is given.
// Asymmetric enough that a turn of the trackball is easy to see.
PolyMesh makeTrefoilKnot(int segments = 240, int sides = 24, double tubeRadius = 0.35);

// A grid of nu x nv quads from its points (nu x nv, or nu x (nv + 1) when
// v does not wrap); u always wraps around. The sample's and the test shapes'
// common construction. Quads run (i, j), (i+1, j), (i+1, j+1), (i, j+1), or
// the other way round when `reversed` (the same diagonals, the other side out).
PolyMesh quadGridMesh(int nu, int nv, bool wrapV, const std::vector<Vec3>& points,
                      bool reversed = false);

} // namespace qv
