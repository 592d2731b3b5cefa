// SPDX-License-Identifier: BSD-3-Clause
// Replays, without libFuzzer, every input kept in tests/fuzz/regressions/<target>/
// through the fuzz targets' entry points (FuzzEntryPoints.h), and the seed
// corpora too, so a fixed crash stays fixed in every CI run. Under the
// sanitizer build (./dev.sh test --sanitize) memory errors show here as well.
#include "CorpusSeeds.h"
#include "FuzzEntryPoints.h"
#include "meshio/MeshLoader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <sstream>

namespace {
namespace fs = std::filesystem;
using qvfuzz::Outcome;
using qvfuzz::Seed;
using Entry = std::function<Outcome(const std::uint8_t*, std::size_t)>;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs one input; a failure names it and says what escaped.
::testing::AssertionResult replay(const Entry& entry, const std::string& name,
                                  const std::string& bytes, Outcome* outcome = nullptr) {
  try {
    const Outcome o = entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    if (outcome) {
      *outcome = o;
    }
    return ::testing::AssertionSuccess();
  } catch (const qvfuzz::FuzzInvariantError& e) {
    return ::testing::AssertionFailure() << name << ": broken promise: " << e.what();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << name << ": exception escaped: " << e.what();
  } catch (...) {
    return ::testing::AssertionFailure() << name << ": a non-std exception escaped";
  }
}

std::vector<fs::path> regressionInputs(const std::string& target) {
  const fs::path dir = fs::path(QUATVIEW_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / target;
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return files;
  }
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && !name.empty() && name[0] != '.') {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

void replayRegressions(const std::string& target, const Entry& entry, bool mayBeEmpty = false) {
  const auto files = regressionInputs(target);
  // A replay of nothing passes whatever the parser does: a target keeps
  // inputs (what fuzzing found, and hostile shapes written by hand). The
  // dataset targets are young: their seeds are replayed below.
  ASSERT_TRUE(mayBeEmpty || !files.empty())
      << "no regression inputs in tests/fuzz/regressions/" << target;
  for (const fs::path& file : files) {
    EXPECT_TRUE(replay(entry, file.string(), readFile(file)));
  }
  std::cout << "[          ] " << files.size() << " regression inputs for " << target << "\n";
}

void replaySeeds(const std::vector<Seed>& seeds, const Entry& entry) {
  ASSERT_FALSE(seeds.empty());
  std::size_t accepted = 0;
  for (const Seed& s : seeds) {
    Outcome o = Outcome::Refused;
    ASSERT_TRUE(replay(entry, s.name, s.bytes, &o));
    accepted += o == Outcome::Accepted ? 1 : 0;
    if (s.expect == Seed::Expect::Accept) {
      EXPECT_EQ(o, Outcome::Accepted) << s.name << " should load";
    } else if (s.expect == Seed::Expect::Refuse) {
      EXPECT_EQ(o, Outcome::Refused) << s.name << " should be refused";
    }
  }
  std::cout << "[          ] " << seeds.size() << " seeds, " << accepted << " accepted\n";
}

const std::string kSessionsDoc = std::string(QUATVIEW_SOURCE_DIR) + "/docs/sessions.md";

TEST(FuzzRegressions, MeshLoader) {
  replayRegressions(qvfuzz::kMeshTarget, qvfuzz::fuzzMeshLoader);
}

TEST(FuzzRegressions, SessionParser) {
  replayRegressions(qvfuzz::kSessionTarget, qvfuzz::fuzzSessionParser);
}

TEST(FuzzRegressions, EventLog) {
  replayRegressions(qvfuzz::kEventLogTarget, qvfuzz::fuzzEventLog);
}

// Each dataset target's kept inputs and seeds, through its entry point.
TEST(FuzzRegressions, DatasetTargets) {
  for (const qvfuzz::FormatTarget& t : qvfuzz::formatTargets()) {
    const std::string ext = t.extension;
    replayRegressions(
        t.name,
        [ext](const std::uint8_t* d, std::size_t n) { return qvfuzz::fuzzMeshFile(ext, d, n); },
        true);
  }
  replayRegressions(qvfuzz::kLegacyStructuredTarget, qvfuzz::fuzzLegacyStructured, true);
}

TEST(FuzzSeeds, DatasetTargets) {
  for (const qvfuzz::FormatTarget& t : qvfuzz::formatTargets()) {
    SCOPED_TRACE(t.name);
    const std::string ext = t.extension;
    const auto seeds = qvfuzz::formatSeeds(ext);
    EXPECT_GE(seeds.size(), 3u) << "too few seeds for " << t.name;
    replaySeeds(seeds, [ext](const std::uint8_t* d, std::size_t n) {
      return qvfuzz::fuzzMeshFile(ext, d, n);
    });
  }
  const auto structured = qvfuzz::legacyStructuredSeeds();
  EXPECT_GE(structured.size(), 6u);
  replaySeeds(structured, qvfuzz::fuzzLegacyStructured);
}

TEST(FuzzSeeds, MeshLoader) {
  replaySeeds(qvfuzz::meshSeeds(), qvfuzz::fuzzMeshLoader);
}

TEST(FuzzSeeds, SessionParser) {
  replaySeeds(qvfuzz::sessionSeeds(kSessionsDoc), qvfuzz::fuzzSessionParser);
}

TEST(FuzzSeeds, EventLog) {
  replaySeeds(qvfuzz::eventLogSeeds(), qvfuzz::fuzzEventLog);
}

// The docs example is the valid session the broken variants start from.
TEST(FuzzSeeds, SessionDocExampleIsASeed) {
  const auto seeds = qvfuzz::sessionSeeds(kSessionsDoc);
  const auto it = std::find_if(seeds.begin(), seeds.end(),
                               [](const Seed& s) { return s.name == "doc-example.json"; });
  ASSERT_NE(it, seeds.end());
  EXPECT_NE(it->bytes.find("\"format\": \"quatview-session\""), std::string::npos);
}

// The first byte picks the extension, as the seeds assume.
TEST(FuzzSeeds, MeshExtensionByte) {
  const std::vector<std::string> all = qv::supportedMeshExtensions();
  ASSERT_EQ(all.size(), 17u) << "every format of the table has a byte";
  for (const std::string& ext : all) {
    EXPECT_EQ(qvfuzz::meshExtensionForByte(qvfuzz::byteForMeshExtension(ext)), ext);
    EXPECT_EQ(qvfuzz::meshExtensionForByte(
                  static_cast<std::uint8_t>(qvfuzz::byteForMeshExtension(ext) + all.size())),
              ext);
  }
  // The kept inputs' first bytes (0-4) still pick the formats they were found with.
  EXPECT_EQ(qvfuzz::meshExtensionForByte(2), "ply");
  EXPECT_EQ(qvfuzz::meshExtensionForByte(4), "om");
  EXPECT_THROW(qvfuzz::byteForMeshExtension("xyz"), std::invalid_argument);
}

} // namespace
