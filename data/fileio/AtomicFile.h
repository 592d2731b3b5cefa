// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>

namespace qv {

// Writes bytes to path through a temporary file in the same folder and a
// rename, so a failed write (no space, no permission) leaves any old file as
// it was. Throws std::runtime_error naming the file.
void writeFileAtomically(const std::string& path, const std::string& bytes);

// A temporary path beside `path` that keeps its extension (some writers,
// OpenMesh's among them, choose the format by extension).
std::string temporarySibling(const std::string& path);

} // namespace qv
