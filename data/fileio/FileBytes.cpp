// SPDX-License-Identifier: BSD-3-Clause
#include "fileio/FileBytes.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace qv {

std::ifstream openForReading(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw FileError(path,
                    std::string("cannot be opened for reading (") + std::strerror(errno) + ")");
  }
  return in;
}

std::uintmax_t nonEmptyFileSize(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    throw FileError(path, "cannot be examined (" + ec.message() + ")");
  }
  if (size == 0) {
    throw FileError(path, "is empty");
  }
  return size;
}

std::string readBytes(std::ifstream& in, std::uintmax_t size, const std::string& path) {
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) {
    throw FileError(path, "could not be read completely (it changed while loading?)");
  }
  return bytes;
}

std::string readFileBytes(const std::string& path) {
  std::ifstream in = openForReading(path);
  return readBytes(in, nonEmptyFileSize(path), path);
}

std::string readListingFile(const std::string& path, std::uintmax_t maxBytes,
                            const std::string& kind) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw FileError(path,
                    std::filesystem::exists(path, ec) ? "is not a regular file" : "no such file");
  }
  const std::uintmax_t size = nonEmptyFileSize(path);
  if (size > maxBytes) {
    throw FileError(path, "is " + kind + " of " + std::to_string(size) +
                              " bytes; quatview reads those up to " + std::to_string(maxBytes) +
                              " bytes");
  }
  std::ifstream in = openForReading(path);
  return readBytes(in, size, path);
}

} // namespace qv
