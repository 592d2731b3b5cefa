// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reading a file for a parser: opened, sized (an empty file is refused),
// read whole, and refused if it changed size while it was read. Every
// problem is a FileError naming the file; callers that throw their own kind
// (MeshLoadError) rethrow its file() and problem().
#include "fileio/FileError.h"

#include <cstdint>
#include <fstream>
#include <string>

namespace qv {

// Throws FileError: "cannot be opened for reading (reason)".
std::ifstream openForReading(const std::string& path);
// The file's size in bytes; throws FileError: "cannot be examined (reason)", "is empty".
std::uintmax_t nonEmptyFileSize(const std::string& path);
// The next `size` bytes of `in` (opened on `path`); throws FileError when
// fewer arrive ("could not be read completely (it changed while loading?)").
std::string readBytes(std::ifstream& in, std::uintmax_t size, const std::string& path);
// All three: the whole file.
std::string readFileBytes(const std::string& path);
// A file that names other files (a .vtm, a .pvd, a .series): a regular file
// ("no such file", "is not a regular file") of at most `maxBytes`, read
// whole ("is a KIND of N bytes; quatview reads those up to M bytes").
// Throws FileError.
std::string readListingFile(const std::string& path, std::uintmax_t maxBytes,
                            const std::string& kind);

} // namespace qv
