// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The common OBJ, read once in parallel chunks straight into the flat arrays
// the PLY path uses (MeshArrays), so a triangle OBJ is drawn before its
// halfedge build and never goes through OpenMesh's reader.
//
// Common means: only v, vn, vt and f/fo lines (and the statements quatview
// ignores silently: o, g, s, mtllib, usemtl, ...), every number valid, every
// reference in range, no face that lists a vertex twice, vertex colours on
// every vertex or none. Anything else (an error, a warning, a repeated
// corner) makes this return nothing, and the caller runs the line-by-line
// reader (ObjParser.cpp), which names the line and the problem: the messages
// and the mesh stay that reader's, this path only gets there sooner.
#include "meshio/formats/MeshFileScan.h"

#include <optional>
#include <string_view>

namespace qv {

// `text` has passed checkedText. `threads` 0: the machine's cores (at most 8),
// fewer for a small file. Face corners that reference a normal set that
// vertex's normal, the last such corner winning, as OpenMesh's OBJ reader
// does; colours are cast to bytes as OpenMesh casts them (x * 255 + 0.5).
std::optional<MeshFileScan> parseObjChunks(std::string_view text, int threads = 0);

// The statements that carry no surface geometry quatview shows (o, g, s,
// mtllib, usemtl, vp, ...): both readers skip them without a word.
bool isIgnorableObjStatement(std::string_view keyword);

// "v", "v/t", "v//n" or "v/t/n" into (v, t, n), 0 for an absent part; false
// when it is none of them or a part is not an integer. Both readers split so.
bool splitObjReference(std::string_view token, long long ref[3]);

} // namespace qv
