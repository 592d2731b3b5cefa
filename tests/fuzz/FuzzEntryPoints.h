// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The three fuzzed entry points as plain functions, shared by the libFuzzer
// targets (fuzz_*.cpp) and by test_fuzz_regressions, which replays the kept
// inputs in every CI run without libFuzzer.
//
// Each function feeds one input to quatview's parser and catches only the
// exception that parser documents. Anything else escapes: any other
// exception, and FuzzInvariantError when a result breaks a documented
// promise (a message that is not one printable line, a parsed session that
// does not write back identically, ...). Under libFuzzer an escaping
// exception aborts, so it is reported and kept like a crash.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace qvfuzz {

// What the parser made of an input.
enum class Outcome { Accepted, Refused };

class FuzzInvariantError : public std::logic_error {
public:
  using std::logic_error::logic_error;
};

// The first byte picks the extension (byte % the format table's size, in its
// order: obj, off, ply, stl, om, vtp, vtk, vtu, ...); the rest goes to
// fuzzMeshFile.
Outcome fuzzMeshLoader(const std::uint8_t* data, std::size_t size);

// The bytes as a scratch file of extension `ext`, given to qv::loadMesh
// (a .vtm: to qv::objectsInFile, then each block to loadMesh), which may
// throw qv::MeshLoadError only. Beside it are piece_0.vtu, piece_1.vtu,
// piece_0.vtp and piece_0.vti for a parallel file or a multiblock to name.
// A .pvd or .series: to qv::objectsInFile, then each part opened as the
// window opens it (its first step that loads). One libFuzzer target per XML
// dataset type and series listing runs this (fuzz_format.cpp).
Outcome fuzzMeshFile(const std::string& ext, const std::uint8_t* data, std::size_t size);

// A legacy .vtk holding a STRUCTURED_POINTS, STRUCTURED_GRID or
// RECTILINEAR_GRID (any other dataset is Refused unread), to fuzzMeshFile.
Outcome fuzzLegacyStructured(const std::uint8_t* data, std::size_t size);

// The bytes as the text of a session file, to qv::sessionFromJson (which may
// throw qv::SessionError or qv::JsonFieldError). A session that parses must
// write back and parse again to the same text.
Outcome fuzzSessionParser(const std::uint8_t* data, std::size_t size);

// The bytes as an event log, to qv::parseEventLog (which may throw
// qv::EventLogError). Parsed events must format and parse back unchanged.
Outcome fuzzEventLog(const std::uint8_t* data, std::size_t size);

// The extension fuzzMeshLoader uses for a first byte.
std::string meshExtensionForByte(std::uint8_t first);
// The first byte that selects an extension ("obj" -> 0, ...); throws
// std::invalid_argument for an extension loadMesh does not read.
std::uint8_t byteForMeshExtension(const std::string& extension);

} // namespace qvfuzz
