// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "meshio/formats/MeshFileScan.h"

#include <string_view>

namespace qv {

// Checks an ASCII OFF file ([C][N]OFF) and rewrites it with the header and the
// counts on their own lines, no comments and no face colours: OpenMesh 9.0
// trusts the counts blindly (bad_alloc, minutes of re-adding the last face),
// loses every face after a comment, and mis-parses counts on the OFF line.
// Numbers in messages are 0-based, as OFF face lists count.
MeshFileScan parseOff(std::string_view bytes);

} // namespace qv
