// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Seed inputs for the fuzz targets, made by code: the mesh cases of
// tests/meshio (hostile and accepted files, the hand-written binaries, and what
// saveMesh writes), sessions from docs/sessions.md's example and the writer
// with broken variants, and event logs written with qv::formatEvent with
// broken variants. gen_corpus writes them to folders; test_fuzz_regressions
// replays them too.
#include <string>
#include <vector>

namespace qvfuzz {

struct Seed {
  enum class Expect { Accept, Refuse, Either };
  std::string name;               // a file name, unique within its target
  std::string bytes;              // the input as the fuzz target receives it
  Expect expect = Expect::Either; // what the parser should make of it
};

// Inputs for fuzz_mesh_loader: first byte = extension (byteForMeshExtension).
std::vector<Seed> meshSeeds();
// Inputs for fuzz_session_parser. `sessionsDoc` is docs/sessions.md; its JSON
// example is the valid session the broken variants start from (a built
// session is used when the file cannot be read).
std::vector<Seed> sessionSeeds(const std::string& sessionsDoc);
// Inputs for fuzz_event_log.
std::vector<Seed> eventLogSeeds();

// A target per XML dataset type (fuzz_format.cpp, fuzzMeshFile), and its
// seeds: meshSeeds() of that extension, without the byte that picks it.
struct FormatTarget {
  const char* name; // "fuzz_vtu"
  const char* extension;
};
const std::vector<FormatTarget>& formatTargets();
std::vector<Seed> formatSeeds(const std::string& extension);
// Inputs for fuzz_vtk_structured: the legacy structured datasets among them.
std::vector<Seed> legacyStructuredSeeds();

// The target names, as scripts/run-fuzzers.sh and the regression folders spell them.
constexpr const char* kLegacyStructuredTarget = "fuzz_vtk_structured";
constexpr const char* kMeshTarget = "fuzz_mesh_loader";
constexpr const char* kSessionTarget = "fuzz_session_parser";
constexpr const char* kEventLogTarget = "fuzz_event_log";

} // namespace qvfuzz
