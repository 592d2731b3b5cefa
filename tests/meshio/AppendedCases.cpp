// SPDX-License-Identifier: BSD-3-Clause
// Hostile .vtu files with raw appended data (issue 29): the shapes a minute
// of fuzzing from appended-raw voxel seeds found, where VTK 9.1 asked for
// 79 TB or leaked its cell types array. Every size word is held to the bytes
// left in the file after it.
#include "HostileCases.h"

#include <cstdint>

namespace qvtest {
namespace {

// Two voxels of a 3 x 2 x 2 lattice, appended raw: Points (Float32),
// connectivity and offsets (Int32), types (UInt8). `wordBytes` is the
// header_type (4: UInt32, 8: UInt64); `firstSize` replaces the Points array's
// size word; `cut` bytes are dropped from the end.
std::string voxels(int wordBytes, std::uint64_t firstSize, std::size_t cut,
                   std::size_t pointsOffsetShift = 0) {
  const std::size_t w = static_cast<std::size_t>(wordBytes);
  const std::size_t points = 12 * 3 * 4, conn = 16 * 4, offs = 2 * 4, types = 2;
  const std::size_t o1 = w + points, o2 = o1 + w + conn, o3 = o2 + w + offs;
  auto array = [](const std::string& attrs, std::size_t offset) {
    return "<DataArray " + attrs + " format=\"appended\" offset=\"" + std::to_string(offset) +
           "\"/>";
  };
  Bytes b;
  b.text(std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                     "byte_order=\"LittleEndian\" header_type=\"") +
         (w == 8 ? "UInt64" : "UInt32") +
         "\"><UnstructuredGrid><Piece NumberOfPoints=\"12\" NumberOfCells=\"2\"><Points>" +
         array("type=\"Float32\" NumberOfComponents=\"3\"", pointsOffsetShift) +
         "</Points><Cells>" + array("type=\"Int32\" Name=\"connectivity\"", o1) +
         array("type=\"Int32\" Name=\"offsets\"", o2) + array("type=\"UInt8\" Name=\"types\"", o3) +
         "</Cells></Piece></UnstructuredGrid><AppendedData encoding=\"raw\">\n_");
  b.raw(firstSize, wordBytes);
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 3; ++i) {
        b.f32(static_cast<float>(i)).f32(static_cast<float>(j)).f32(static_cast<float>(k));
      }
    }
  }
  b.raw(conn, wordBytes);
  for (int v = 0; v < 2; ++v) { // voxel v: points (i, j, k) with i in {v, v + 1}
    for (int k = 0; k < 2; ++k) {
      for (int j = 0; j < 2; ++j) {
        for (int i = v; i < v + 2; ++i) {
          b.i32(k * 6 + j * 3 + i);
        }
      }
    }
  }
  b.raw(offs, wordBytes).i32(8).i32(16);
  b.raw(types, wordBytes).u8(11).u8(11);
  b.text("\n</AppendedData></VTKFile>\n");
  std::string s = b.str();
  s.resize(s.size() - std::min(cut, s.size()));
  return s;
}

} // namespace

// A compressed image whose point array has no format attribute but an
// offset: VTK 9.1 reads it as appended data (fuzz_vti found it asking for
// 2 GB through such an array, which the checks had taken for ASCII).
std::string formatlessAppendedImage() {
  Bytes b;
  b.text("<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt32\" compressor=\"vtkZLibDataCompressor\"><ImageData "
         "WholeExtent=\"0 2 0 2 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\"><Piece Extent=\"0 2 0 "
         "2 0 1\"><PointData><DataArray type=\"Float64\" Name=\"t\" offset=\"0\"/></PointData>"
         "</Piece></ImageData><AppendedData encoding=\"raw\">_");
  b.u32(1).u32(0x80000000u).u32(0x80000000u).u32(10);
  b.text(std::string(10, 'x') + "</AppendedData></VTKFile>\n");
  return b.str();
}

std::string appendedVoxels(std::uint64_t pointsSize) {
  return voxels(4, pointsSize, 0);
}

std::vector<HostileCase> appendedRawCases() {
  constexpr std::size_t kTail = 27; // "\n</AppendedData></VTKFile>\n"
  return {
      {"vtu-appended-79-terabytes.vtu",
       "raw appended voxels (UInt64 header) whose Points claim 79 TB: VTK 9.1 allocates it",
       voxels(8, 79000000000000ull, 0), "a binary DataArray claims 79000000000000 bytes"},
      {"vtu-appended-types-cut.vtu",
       "raw appended voxels (Int32 connectivity) cut inside the cell types: VTK 9.1 leaks them",
       voxels(4, 144, kTail + 1), "a binary DataArray claims 2 bytes, more than the 1 left"},
      {"vtu-appended-size-one-past.vtu",
       "raw appended voxels whose Points claim one byte more than the file holds",
       voxels(4, 144 + 4 + 64 + 4 + 8 + 4 + 2 + kTail + 1, 0),
       "claims 258 bytes, more than the 257 left in the file after its size"},
      {"vtu-appended-offset-past-the-end.vtu",
       "raw appended voxels whose Points offset is one past the appended data",
       voxels(4, 144, 0, 4 + 144 + 4 + 64 + 4 + 8 + 4 + 2 + kTail + 1),
       "a binary DataArray's size lies past the end of the file"},
      {"vti-formatless-appended.vti",
       "compressed image whose array has an offset and no format (VTK reads it as appended)",
       formatlessAppendedImage(),
       "a compressed DataArray's blocks of 2147483648 bytes are more than the file could expand "
       "to"},
  };
}

} // namespace qvtest
