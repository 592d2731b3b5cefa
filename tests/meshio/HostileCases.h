// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Malformed and hostile mesh files, each with the phrase quatview's message
// must contain. Shared by test_mesh_hostile.cpp and the program that prints
// the table of docs/reliability.md, so the document shows real messages.
#include "MeshFiles.h"
#include "meshio/MeshLoader.h"

#include <cstdint>
#include <string>
#include <vector>

namespace qvtest {

// A file written beside a case's file (a .vtm's block, a .pvtu's piece), or
// a symbolic link to `linkTo`.
struct CompanionFile {
  std::string name;
  std::string bytes;
  std::string linkTo;
};

struct HostileCase {
  enum class Kind { File, Missing, Directory };
  std::string file;   // name inside the scratch directory
  std::string what;   // what the file is, for the table
  std::string bytes;  // content (Kind::File)
  std::string phrase; // the message must contain this
  Kind kind = Kind::File;
  std::vector<CompanionFile> companions = {};
};

std::vector<HostileCase> hostileCases();
// The files that name other files (.pvtu, .vtm: CollectionCases.cpp).
std::vector<HostileCase> collectionCases();
// .vtu files with raw appended data whose size words lie (AppendedCases.cpp).
std::vector<HostileCase> appendedRawCases();
// Every format's exact boundaries (BoundaryCases.cpp).
std::vector<HostileCase> boundaryCases();
// Their valid file: two voxels, raw appended, UInt32 sizes (the Points'
// size word is `pointsSize`, 144 in the valid file; 257 bytes follow it).
std::string appendedVoxels(std::uint64_t pointsSize);

// Opens `path` as `quatview FILE` does: every object it holds (a .vtm's
// blocks one by one). Throws the first MeshLoadError.
void openAsTheAppDoes(const std::string& path);

// Files that load: most of them OpenMesh 9.0 alone mishandles (loses faces,
// misreads, or changes the topology silently); quatview reports what changed.
struct AcceptedCase {
  std::string file;
  std::string what;
  std::string bytes;
  std::size_t vertices = 0; // after loading
  std::size_t faces = 0;
  std::string warning; // a phrase one warning must contain ("" for none at all)
};

std::vector<AcceptedCase> acceptedCases();

// "8 vertices, 6 faces; warnings: ..." for the table and its test.
std::string describeLoad(const qv::LoadedMesh& loaded);

// Creates the case inside dir (writes the file, makes the directory, or
// nothing for a missing file) and returns its path.
std::string materialize(const HostileCase& c, const TempDir& dir);

} // namespace qvtest
