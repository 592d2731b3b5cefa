// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Baking a matrix into an object's vertices (the Transform dock's Apply and
// Reset), and taking it back exactly. Undo restores the very numbers the bake
// replaced rather than applying the inverse matrix: a float mesh moved by x
// and then by x^-1 is only close to where it was, and an undo of Apply must
// give back the same geometry, bounds and computed colouring (issue 27).
#include "inspect/Measurement.h"
#include "scene/Scene.h"

#include <vector>

namespace qv {

// What one bake replaced on one object.
struct GeometryRecord {
  std::vector<PolyMesh::Point> points;
  std::vector<PolyMesh::Normal> vertexNormals;
  std::vector<PolyMesh::Normal> faceNormals;
  bool reversedFaces = false; // the bake mirrored the mesh, so it turned every face
  Mat4 baked{1.0};
  std::vector<Measurement> measurements; // the scene's, before their ends moved
};

// Applies x to object `index`: its mesh (points, normals, and the winding
// of its faces when x mirrors), the polydata it is drawn from, the ends of
// measurements on it, its `baked` matrix and a computed colouring (curvature
// of the new shape); the observers hear of it. The mesh must be built.
// Throws std::invalid_argument (nothing changed) for a matrix
// applyTransform refuses.
GeometryRecord bakeGeometry(Scene& scene, std::size_t index, const Mat4& x);
// The same, `baked` set to bakedAfter (Reset makes it exactly the identity,
// which x * baked only comes close to).
GeometryRecord bakeGeometry(Scene& scene, std::size_t index, const Mat4& x, const Mat4& bakedAfter);

// Puts back what bakeGeometry replaced, bit for bit.
void restoreGeometry(Scene& scene, std::size_t index, const GeometryRecord& before);

} // namespace qv
