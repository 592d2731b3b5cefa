// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "fileio/FileError.h"

namespace qv {

// A mesh file that cannot be loaded.
class MeshLoadError : public FileError {
public:
  using FileError::FileError;
};

} // namespace qv
