// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Polyhedron cells (VTK type 42) of a .vtu, checked before VTK reads them:
// VTK 9.1's reader follows their faces stream without a check (a stream
// that declares 2,000,000,000 faces for a 4-point cell made ReadFaceArray
// read far past its array: SIGSEGV).
#include <vtkDataCompressor.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>

class vtkXMLDataElement;
class vtkXMLDataParser;

namespace qv {

// Each polyhedron's part of `faces` is [faces, (points, ids...) per face]
// and ends at its `faceoffsets` value (-1: not a polyhedron); every count
// within the stream, every id below `points`. `cells` is the Piece's <Cells>,
// read through `parser` (any encoding); `limit` bounds the stream's length.
// Throws MeshFormatError naming the cell and the problem.
void checkPolyhedronFaces(vtkXMLDataParser* parser, vtkXMLDataElement* cells, long long points,
                          long long count, std::uint64_t limit, const std::string& where);

// The compressor VTK's reader would make for the root's `compressor`
// attribute (nullptr for none); the parser needs it for compressed arrays.
vtkSmartPointer<vtkDataCompressor> compressorNamed(const char* name);

} // namespace qv
