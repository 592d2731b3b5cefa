// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A parallel VTK XML file (.pvtu, .pvtp, .pvts, .pvti, .pvtr): every piece
// it names read as the serial file it is (with that format's prechecks),
// then merged into one dataset, as ParaView's reader does when one process
// reads them all. Grid pieces are merged at the points they share, so the
// surface drawn is the whole grid's outer surface, not each piece's.
#include "meshio/formats/MeshFileScan.h"

#include <string>
#include <string_view>

namespace qv {

// `bytes` are the file at `path` (the pieces are found beside it, by
// resolveContainedPath); `ext` is its extension. Throws MeshFormatError
// naming the piece and its problem.
MeshFileScan parseVtkParallel(std::string_view bytes, const std::string& ext,
                              const std::string& path);

} // namespace qv
