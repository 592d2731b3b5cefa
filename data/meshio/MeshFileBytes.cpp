// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/MeshFileBytes.h"

#include "meshio/MeshFormats.h"
#include "meshio/MeshLoadError.h"
#include "meshio/formats/StlParser.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace qv {
namespace {

namespace fs = std::filesystem;

std::ifstream openForReading(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw MeshLoadError(path,
                        std::string("cannot be opened for reading (") + std::strerror(errno) + ")");
  }
  return in;
}

std::uintmax_t sizeOf(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) {
    throw MeshLoadError(path, "cannot be examined (" + ec.message() + ")");
  }
  if (size == 0) {
    throw MeshLoadError(path, "is empty");
  }
  return size;
}

[[noreturn]] void changedWhileRead(const std::string& path) {
  throw MeshLoadError(path, "could not be read completely (it changed while loading?)");
}

// The rest of an open file of `size` bytes, from its start.
std::string readWhole(std::ifstream& in, std::uintmax_t size, const std::string& path) {
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) {
    changedWhileRead(path);
  }
  return bytes;
}

} // namespace

MeshFileScan scanMeshFile(const std::string& path, const std::string& format) {
  std::ifstream in = openForReading(path);
  const std::uintmax_t size = sizeOf(path);
  if (format == "stl") {
    char header[84];
    in.read(header, sizeof header);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (const auto triangles = binaryStlTriangles({header, got}, size)) {
      // 20,000 records (1 MB) at a time, into one buffer used over and over.
      constexpr std::size_t kRecords = 20000;
      std::vector<char> chunk(50 * kRecords);
      BinaryStlStream stream(*triangles);
      for (std::size_t left = *triangles; left > 0;) {
        const std::size_t n = std::min(left, kRecords);
        in.read(chunk.data(), static_cast<std::streamsize>(50 * n));
        if (static_cast<std::size_t>(in.gcount()) != 50 * n) {
          changedWhileRead(path);
        }
        stream.add({chunk.data(), 50 * n});
        left -= n;
      }
      return stream.finish();
    }
    in.clear();  // (a file under 84 bytes ended the header read)
    in.seekg(0); // ASCII, or a broken binary one: read whole, as any other
  }
  const std::string bytes = readWhole(in, size, path);
  return parseMeshBytes(format, bytes, path);
}

} // namespace qv
