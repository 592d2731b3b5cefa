// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "meshio/formats/MeshFileScan.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

namespace qv {

// Checks an STL file, ASCII or binary, and rewrites it as a binary STL whose
// size is exactly 84 + 50 * triangles: OpenMesh 9.0 takes any other size for
// ASCII and silently returns 0 faces. Vertices are merged by exact position,
// as OpenMesh's reader does, so the counts can be compared after loading.
// Numbers in messages are 0-based.
MeshFileScan parseStl(std::string_view bytes);

// The triangle count of a binary STL: the count its header (the file's first
// 84 bytes, or fewer) declares when the file's size is exactly 84 + 50 per
// triangle, else nullopt (ASCII, or broken: parseStl says which).
std::optional<std::size_t> binaryStlTriangles(std::string_view header, std::uint64_t fileSize);

// A binary STL whose triangle records arrive in pieces, for a loader that
// reads a big file in chunks rather than holding it whole: 50 bytes a
// triangle is 50 MB of fresh memory at 1M triangles, which cost more than
// reading it. The scan is the one parseStl gives for the whole file.
class BinaryStlStream {
public:
  explicit BinaryStlStream(std::size_t triangles); // binaryStlTriangles' count
  ~BinaryStlStream();
  BinaryStlStream(const BinaryStlStream&) = delete;
  BinaryStlStream& operator=(const BinaryStlStream&) = delete;

  // The next records: whole ones (a multiple of 50 bytes), in file order.
  // Throws MeshFormatError at a non-finite coordinate or past the count.
  void add(std::string_view records);
  // After every record: throws if some are missing.
  MeshFileScan finish();

private:
  class Merger;
  std::unique_ptr<Merger> merger_;
  std::size_t triangles_;
  std::size_t seen_ = 0;
};

} // namespace qv
