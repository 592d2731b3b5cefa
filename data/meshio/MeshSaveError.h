// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "fileio/FileError.h"

namespace qv {

// A mesh that could not be saved. When it is thrown, any previous file at
// that path is unchanged.
class MeshSaveError : public FileError {
public:
  using FileError::FileError;
};

} // namespace qv
