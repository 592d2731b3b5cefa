// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shapes whose properties are known by construction (counts, area, volume,
// Euler characteristic), for the tests only; the production library keeps
// just the sample (mesh/Primitives.h).
#include "mesh/Mesh.h"

namespace qvtest {

using qv::PolyMesh;

// The unit cube [0,1]^3 as 8 vertices and 6 outward quads.
PolyMesh makeCube();

// A torus of quads around the z axis: ring radius R, tube radius r.
PolyMesh makeTorus(int ringSegments, int tubeSegments, double R, double r);

// An open cylinder (no caps) of quads around the z axis from z=0 to z=height.
PolyMesh makeOpenCylinder(int segments, int stacks, double radius, double height);

// A UV sphere of triangles and quads with poles.
PolyMesh makeSphere(int slices, int stacks, double radius);

} // namespace qvtest
