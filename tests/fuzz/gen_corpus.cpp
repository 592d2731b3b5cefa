// SPDX-License-Identifier: BSD-3-Clause
// Writes the seed corpora of the fuzz targets (CorpusSeeds.h):
//   gen_corpus OUT_DIR [SESSIONS_DOC]
// makes OUT_DIR/fuzz_mesh_loader, OUT_DIR/fuzz_session_parser,
// OUT_DIR/fuzz_event_log and one folder per dataset target (fuzz_vtu, ...,
// fuzz_vtk_structured), one file per seed. SESSIONS_DOC defaults to the
// source tree's docs/sessions.md.
#include "CorpusSeeds.h"

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace {
namespace fs = std::filesystem;

void writeSeeds(const fs::path& dir, const std::vector<qvfuzz::Seed>& seeds) {
  fs::create_directories(dir);
  for (const qvfuzz::Seed& s : seeds) {
    std::ofstream out(dir / s.name, std::ios::binary | std::ios::trunc);
    out.write(s.bytes.data(), static_cast<std::streamsize>(s.bytes.size()));
    if (!out) {
      throw std::runtime_error((dir / s.name).string() + ": cannot be written");
    }
  }
  std::cout << "gen_corpus: " << seeds.size() << " seeds in " << dir.string() << "\n";
}
} // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: gen_corpus OUT_DIR [SESSIONS_DOC]\n";
    return 2;
  }
  try {
    const fs::path out(argv[1]);
    const std::string doc =
        argc == 3 ? argv[2] : std::string(QUATVIEW_SOURCE_DIR) + "/docs/sessions.md";
    writeSeeds(out / qvfuzz::kMeshTarget, qvfuzz::meshSeeds());
    writeSeeds(out / qvfuzz::kSessionTarget, qvfuzz::sessionSeeds(doc));
    writeSeeds(out / qvfuzz::kEventLogTarget, qvfuzz::eventLogSeeds());
    for (const qvfuzz::FormatTarget& t : qvfuzz::formatTargets()) {
      writeSeeds(out / t.name, qvfuzz::formatSeeds(t.extension));
    }
    writeSeeds(out / qvfuzz::kLegacyStructuredTarget, qvfuzz::legacyStructuredSeeds());
  } catch (const std::exception& e) {
    std::cerr << "gen_corpus: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
