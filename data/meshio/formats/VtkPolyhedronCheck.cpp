// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/VtkPolyhedronCheck.h"

#include "meshio/formats/TextScan.h"
#include "meshio/formats/VtkXmlElements.h"

#include <vtkLZ4DataCompressor.h>
#include <vtkLZMADataCompressor.h>
#include <vtkType.h>
#include <vtkXMLDataParser.h>
#include <vtkZLibDataCompressor.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace qv {
namespace {

// The values of an integer DataArray as VTK's parser reads them (ascii,
// binary or appended, compressed or not; the headers were bounded above).
// False when the array holds fewer than n values or is not an integer type.
bool readIntegers(vtkXMLDataParser* parser, vtkXMLDataElement* a, std::size_t n,
                  std::vector<long long>& out) {
  static const std::pair<const char*, int> kIntegers[] = {
      {"Int8", VTK_TYPE_INT8},     {"UInt8", VTK_TYPE_UINT8},  {"Int16", VTK_TYPE_INT16},
      {"UInt16", VTK_TYPE_UINT16}, {"Int32", VTK_TYPE_INT32},  {"UInt32", VTK_TYPE_UINT32},
      {"Int64", VTK_TYPE_INT64},   {"UInt64", VTK_TYPE_UINT64}};
  const char* type = a->GetAttribute("type");
  int wordType = -1;
  for (const auto& [name, t] : kIntegers) {
    wordType = type != nullptr && std::strcmp(type, name) == 0 ? t : wordType;
  }
  if (wordType < 0) {
    return false;
  }
  const std::size_t size = parser->GetWordTypeSize(wordType);
  std::vector<unsigned char> raw(n * size + 8);
  const char* format = a->GetAttribute("format");
  std::size_t got = 0;
  if (n == 0) {
    got = 0;
  } else if (format != nullptr && std::strcmp(format, "appended") == 0) {
    long long offset = 0;
    if (!parseInteger(a->GetAttribute("offset"), offset) || offset < 0) {
      return false;
    }
    got = parser->ReadAppendedData(offset, raw.data(), 0, n, wordType);
  } else {
    const bool ascii = format != nullptr && std::strcmp(format, "ascii") == 0;
    got = parser->ReadInlineData(a, ascii ? 1 : 0, raw.data(), 0, n, wordType);
  }
  if (got != n) {
    return false;
  }
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char* p = raw.data() + i * size;
    switch (wordType) {
#define QV_WORD(T, C)                                                                              \
  case T: {                                                                                        \
    C v;                                                                                           \
    std::memcpy(&v, p, sizeof v);                                                                  \
    out[i] = static_cast<long long>(v);                                                            \
    break;                                                                                         \
  }
      QV_WORD(VTK_TYPE_INT8, std::int8_t)
      QV_WORD(VTK_TYPE_UINT8, std::uint8_t)
      QV_WORD(VTK_TYPE_INT16, std::int16_t)
      QV_WORD(VTK_TYPE_UINT16, std::uint16_t)
      QV_WORD(VTK_TYPE_INT32, std::int32_t)
      QV_WORD(VTK_TYPE_UINT32, std::uint32_t)
      QV_WORD(VTK_TYPE_INT64, std::int64_t)
#undef QV_WORD
    default: { // UInt64: beyond long long is no valid count, id or offset
      std::uint64_t v;
      std::memcpy(&v, p, sizeof v);
      out[i] = v > static_cast<std::uint64_t>(std::numeric_limits<long long>::max())
                   ? -2
                   : static_cast<long long>(v);
    }
    }
  }
  return true;
}

} // namespace

void checkPolyhedronFaces(vtkXMLDataParser* parser, vtkXMLDataElement* cells, long long points,
                          long long count, std::uint64_t limit, const std::string& where) {
  vtkXMLDataElement* faces = arrayNamed(cells, "faces");
  vtkXMLDataElement* offsets = arrayNamed(cells, "faceoffsets");
  std::vector<long long> types;
  if (!readIntegers(parser, arrayNamed(cells, "types"), static_cast<std::size_t>(count), types)) {
    broken(where + ": its cell types hold fewer than its " + std::to_string(count) + " cells");
  }
  const bool anyPolyhedron = std::find(types.begin(), types.end(), 42) != types.end();
  if (faces == nullptr || offsets == nullptr) {
    if (anyPolyhedron) {
      broken(where + " has polyhedron cells (type 42) but no faces and faceoffsets arrays");
    }
    return;
  }
  std::vector<long long> ends, stream;
  if (!readIntegers(parser, offsets, static_cast<std::size_t>(count), ends)) {
    broken(where + ": its faceoffsets hold fewer than its " + std::to_string(count) +
           " cells, or are not integers");
  }
  long long size = 0;
  for (long long e : ends) {
    size = std::max(size, e);
  }
  if (static_cast<std::uint64_t>(size) > limit) {
    broken(where + ": a faceoffsets value of " + std::to_string(size) +
           " is more than the file can hold");
  }
  if (!readIntegers(parser, faces, static_cast<std::size_t>(size), stream)) {
    broken(where + ": its faces stream holds fewer than the " + std::to_string(size) +
           " values its faceoffsets name, or is not integers");
  }
  long long start = 0;
  for (std::size_t c = 0; c < ends.size(); ++c) {
    const std::string cell = where + ": polyhedron cell " + std::to_string(c);
    if (ends[c] < 0 || types[c] != 42) {
      if (types[c] == 42 || ends[c] != -1) {
        broken(cell + " has type " + std::to_string(types[c]) + " and faceoffset " +
               std::to_string(ends[c]) + " (a polyhedron has an offset, other cells -1)");
      }
      continue;
    }
    const long long end = ends[c];
    if (end <= start) {
      broken(cell + "'s faces end at " + std::to_string(end) + ", before they start at " +
             std::to_string(start));
    }
    long long at = start;
    const long long nFaces = stream[static_cast<std::size_t>(at++)];
    if (nFaces < 1 || nFaces > end - at) {
      broken(cell + " declares " + std::to_string(nFaces) + " faces, more than its " +
             std::to_string(end - at) + " values of the faces stream hold");
    }
    for (long long f = 0; f < nFaces; ++f) {
      const long long k = at < end ? stream[static_cast<std::size_t>(at++)] : -1;
      if (k < 3 || k > end - at) {
        broken(cell + " face " + std::to_string(f) + " declares " + std::to_string(k) +
               " points, not 3 or more within its stream");
      }
      for (long long j = 0; j < k; ++j) {
        const long long id = stream[static_cast<std::size_t>(at++)];
        if (id < 0 || id >= points) {
          broken(cell + " face " + std::to_string(f) + " refers to point " + std::to_string(id) +
                 " of " + std::to_string(points));
        }
      }
    }
    if (at != end) {
      broken(cell + "'s faces take " + std::to_string(at - start) +
             " values but its faceoffset leaves " + std::to_string(end - start));
    }
    start = end;
  }
}

vtkSmartPointer<vtkDataCompressor> compressorNamed(const char* name) {
  if (name == nullptr || name[0] == '\0') {
    return nullptr;
  }
  if (std::strcmp(name, "vtkZLibDataCompressor") == 0) {
    return vtkSmartPointer<vtkZLibDataCompressor>::New();
  }
  if (std::strcmp(name, "vtkLZ4DataCompressor") == 0) {
    return vtkSmartPointer<vtkLZ4DataCompressor>::New();
  }
  if (std::strcmp(name, "vtkLZMADataCompressor") == 0) {
    return vtkSmartPointer<vtkLZMADataCompressor>::New();
  }
  broken(std::string("its compressor ") + quoted(name) + " is not one VTK has");
}

} // namespace qv
