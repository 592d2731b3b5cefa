#pragma once
// Meshes made by code: the bundled sample, and shapes whose properties are
// known by construction for the tests.
#include "mesh/Mesh.h"

namespace qv {

// A tube around a trefoil knot: the sample shown when no file is given.
// Asymmetric enough that a turn of the trackball is easy to see.
PolyMesh makeTrefoilKnot(int segments = 240, int sides = 24, double tubeRadius = 0.35);

// The unit cube [0,1]^3 as 8 vertices and 6 outward quads.
PolyMesh makeCube();

// A torus of quads around the z axis: ring radius R, tube radius r.
PolyMesh makeTorus(int ringSegments, int tubeSegments, double R, double r);

// An open cylinder (no caps) of quads around the z axis from z=0 to z=height.
PolyMesh makeOpenCylinder(int segments, int stacks, double radius, double height);

// A UV sphere of triangles and quads with poles.
PolyMesh makeSphere(int slices, int stacks, double radius);

} // namespace qv
