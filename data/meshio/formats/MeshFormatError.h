// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <stdexcept>
#include <string>

namespace qv {

// A problem found in a file's bytes, thrown by the parsers. One line; the
// loader turns it into MeshLoadError("FILE", problem).
class MeshFormatError : public std::runtime_error {
public:
  explicit MeshFormatError(const std::string& problem) : std::runtime_error(problem) {}
};

} // namespace qv
