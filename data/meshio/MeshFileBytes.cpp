// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/MeshFileBytes.h"

#include "fileio/FileBytes.h"
#include "meshio/MeshFormats.h"
#include "meshio/MeshLoadError.h"
#include "meshio/formats/StlParser.h"

#include <fstream>
#include <vector>

namespace qv {
namespace {

// The shared readers' FileError as the loader's own kind, same file and problem.
template <typename Body> auto asLoadError(Body&& body) {
  try {
    return body();
  } catch (const MeshLoadError&) {
    throw;
  } catch (const FileError& e) {
    throw MeshLoadError(e.file(), e.problem());
  }
}

} // namespace

MeshFileScan scanMeshFile(const std::string& path, const std::string& format) {
  std::ifstream in = asLoadError([&] { return openForReading(path); });
  const std::uintmax_t size = asLoadError([&] { return nonEmptyFileSize(path); });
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
          throw MeshLoadError(path, "could not be read completely (it changed while loading?)");
        }
        stream.add({chunk.data(), 50 * n});
        left -= n;
      }
      return stream.finish();
    }
    in.clear();  // (a file under 84 bytes ended the header read)
    in.seekg(0); // ASCII, or a broken binary one: read whole, as any other
  }
  const std::string bytes = asLoadError([&] { return readBytes(in, size, path); });
  return parseMeshBytes(format, bytes, path);
}

} // namespace qv
