// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Normals over flat arrays (points and face corners as a file lists them),
// with no halfedge structure: what the first frame of a file is drawn with,
// and what computeNormals() gives an OpenMesh mesh (from its own arrays), so
// a mesh drawn before and after OpenMesh's build has bitwise the same normals.
//
// A face's normal is its unit normal (Newell's method, which for a triangle
// is the cross product of two edges); a vertex's is the normalized sum of its
// faces' unit normals, as OpenMesh's update_normals does. A degenerate face
// has a zero normal and adds nothing; a vertex on no face (or whose faces
// cancel) gets a zero normal.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace qv {

// The faces: corners back to back; face f is corners[offsets[f] ..
// offsets[f + 1]) when `offsets` is given, else corners[3f .. 3f + 3) (all
// triangles). Every corner must be < the vertex count (checked by the
// caller's validation; corners out of range are skipped here, not read).
struct FaceCorners {
  const std::uint32_t* corners = nullptr;
  const std::size_t* offsets = nullptr; // nullptr: all triangles
  std::size_t faces = 0;
};

struct FlatNormals {
  std::vector<float> vertex; // nx ny nz per vertex
  std::vector<float> face;   // per face, when asked for, else empty
};

// `points`: nv packed float triples. The sum runs over fixed halves of the
// faces on two threads above a size (one below it) and adds the halves in a
// fixed order, so the result never depends on the machine's cores.
FlatNormals computeFlatNormals(const float* points, std::size_t nv, const FaceCorners& faces,
                               bool faceNormals);

} // namespace qv
