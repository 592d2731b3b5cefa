// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The distance field of computeDistance with the thread count chosen by the
// caller (the tests compare counts). Internal to compute/.
#include "fields/FieldArray.h"
#include "math/MathTypes.h"
#include "mesh/Mesh.h"

namespace qv::compute {

// computeDistance on `threads` threads: each vertex's query is independent,
// so the result is the same for any count.
FieldArray distanceField(const PolyMesh& from, const Mat4& fromMatrix, const PolyMesh& to,
                         const Mat4& toMatrix, int threads);

} // namespace qv::compute
