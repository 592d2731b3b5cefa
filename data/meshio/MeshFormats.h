// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Every mesh format quatview reads, in one table: its extension, its parser,
// whether saveMesh writes it and ParaView reads it, and its MIME type. The
// loader, the file dialogs' filters, the ParaView hand-off, the fuzzer's
// inputs and the desktop files (MIME types and their definitions) all take
// their lists from here, so a new format is one row.
#include "meshio/formats/MeshFileScan.h"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace qv {

struct MeshFormat {
  const char* extension; // lower case, without the dot
  const char* name;      // for a MIME comment: "PLY polygon mesh"
  // Parses and checks the whole file (meshio/formats); throws MeshFormatError.
  // `path` is where the bytes came from ("" when from elsewhere): the
  // formats that name other files (a parallel file's pieces) find them by it.
  MeshFileScan (*parse)(std::string_view bytes, const std::string& extension,
                        const std::string& path);
  bool writable;      // saveMesh writes it
  bool paraViewReads; // the ParaView hand-off's script reads the file as it is
  const char* mime;   // its MIME type
  // The type is quatview's to define (shared-mime-info 2.2 lacks it), with
  // the bytes that mark it ("" none) at an offset ("0", "0:256"), and the
  // type it refines ("" none).
  bool defineMime;
  const char* magic;
  const char* magicOffset;
  const char* subClassOf;
};

// In the order the fuzzer maps its inputs' first byte onto (FuzzEntryPoints):
// a new format goes last.
const std::vector<MeshFormat>& meshFormats();
const MeshFormat* findMeshFormat(std::string_view extension);

// ".obj, .off and .ply": the extensions of the formats `keep` takes, for a
// message.
std::string formatPhrase(const std::function<bool(const MeshFormat&)>& keep);

// Parses a whole file's bytes as the format of `extension` (lower case);
// throws MeshFormatError naming the problem. `path`: as MeshFormat::parse.
MeshFileScan parseMeshBytes(const std::string& extension, std::string_view bytes,
                            const std::string& path = {});

// A multiblock file (.vtm) is no mesh but a list of them: it opens as one
// object per block (scene/FileObjects.h), and parsing it as a mesh refuses it.
bool isMultiBlockExtension(std::string_view extension);

} // namespace qv
