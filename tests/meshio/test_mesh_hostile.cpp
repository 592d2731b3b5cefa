// SPDX-License-Identifier: BSD-3-Clause
// Every malformed or hostile file must fail with MeshLoadError: one line,
// "FILE: problem", with a specific phrase; no crash, no hang, bounded memory.
#include "HostileCases.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"

#include <chrono>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

namespace {
using qvtest::HostileCase;

std::string groupOf(const std::string& file) {
  for (const char* g : {"pvtu-", "pvts-", "vtm-"}) {
    if (file.rfind(g, 0) == 0) {
      return "collection";
    }
  }
  for (const char* g : {"obj", "off", "ply", "stl", "om"}) {
    if (file.rfind(std::string(g) + "-", 0) == 0 ||
        (std::string(g) == "off" && file.rfind("coff-", 0) == 0)) {
      return g;
    }
  }
  return "path";
}

long maxRssMegabytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

// Loads each case of a group and checks the message.
void checkGroup(const std::string& group) {
  qvtest::TempDir dir;
  int checked = 0;
  for (const HostileCase& c : qvtest::hostileCases()) {
    if (groupOf(c.file) != group) {
      continue;
    }
    SCOPED_TRACE(c.file + " (" + c.what + ")");
    const std::string path = qvtest::materialize(c, dir);
    const auto start = std::chrono::steady_clock::now();
    try {
      qvtest::openAsTheAppDoes(path);
      ADD_FAILURE() << "loaded without an error";
    } catch (const qv::MeshLoadError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
      EXPECT_NE(e.problem().find(c.phrase), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      for (char ch : what) {
        EXPECT_TRUE(ch >= 0x20 && ch < 0x7f) << "unprintable byte in: " << what;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw something else: " << e.what();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 2.0);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}
} // namespace

TEST(MeshHostile, HasAtLeastFortyCasesAcrossAllFormats) {
  const auto cases = qvtest::hostileCases();
  EXPECT_GE(cases.size(), 40u);
  std::map<std::string, int> perGroup;
  for (const HostileCase& c : cases) {
    ++perGroup[groupOf(c.file)];
  }
  for (const char* g : {"path", "obj", "off", "ply", "stl", "om", "collection"}) {
    EXPECT_GE(perGroup[g], 5) << g;
  }
}

TEST(MeshHostile, PathProblems) {
  checkGroup("path");
}
TEST(MeshHostile, ParallelAndMultiBlockFiles) {
  checkGroup("collection");
}
TEST(MeshHostile, ObjFiles) {
  checkGroup("obj");
}
TEST(MeshHostile, OffFiles) {
  checkGroup("off");
}
TEST(MeshHostile, PlyFiles) {
  checkGroup("ply");
}
TEST(MeshHostile, StlFiles) {
  checkGroup("stl");
}
TEST(MeshHostile, OmFiles) {
  checkGroup("om");
}

TEST(MeshHostile, LyingHeadersFinishFastInBoundedMemory) {
  qvtest::TempDir dir;
  const long before = maxRssMegabytes();
  const auto start = std::chrono::steady_clock::now();
  int lying = 0;
  for (const HostileCase& c : qvtest::hostileCases()) {
    if (c.phrase.find("header declares") == std::string::npos &&
        c.phrase.find("end_header") == std::string::npos &&
        c.phrase.find("negative") == std::string::npos &&
        c.phrase.find("no properties") == std::string::npos) {
      continue;
    }
    ++lying;
    EXPECT_THROW(qv::loadMesh(qvtest::materialize(c, dir)), qv::MeshLoadError) << c.file;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(lying, 10);
  EXPECT_LT(seconds, 5.0);
  // A reader that trusted any of these counts would reserve gigabytes.
  EXPECT_LT(maxRssMegabytes() - before, 200) << "peak memory grew while reading lying headers";
}

TEST(MeshHostile, UnreadableFile) {
  if (::geteuid() == 0) {
    GTEST_SKIP() << "running as root: permissions cannot make a file unreadable";
  }
  qvtest::TempDir dir;
  const std::string path = dir.write("secret.obj", "v 0 0 0\n");
  std::filesystem::permissions(path, std::filesystem::perms::none);
  try {
    qv::loadMesh(path);
    ADD_FAILURE() << "loaded an unreadable file";
  } catch (const qv::MeshLoadError& e) {
    EXPECT_NE(e.problem().find("cannot be opened for reading"), std::string::npos) << e.what();
  }
}

TEST(MeshAccepted, FilesOpenMeshAloneMishandlesLoadWithTheRightCounts) {
  qvtest::TempDir dir;
  for (const qvtest::AcceptedCase& c : qvtest::acceptedCases()) {
    SCOPED_TRACE(c.file + " (" + c.what + ")");
    qv::LoadedMesh m;
    ASSERT_NO_THROW(m = qv::loadMesh(dir.write(c.file, c.bytes)));
    EXPECT_EQ(m.mesh->n_vertices(), c.vertices);
    EXPECT_EQ(m.mesh->n_faces(), c.faces);
    if (c.warning.empty()) {
      EXPECT_TRUE(m.warnings.empty()) << qvtest::describeLoad(m);
    } else {
      EXPECT_NE(qvtest::describeLoad(m).find(c.warning), std::string::npos)
          << qvtest::describeLoad(m);
    }
  }
}

// docs/reliability.md lists every case with the message quatview prints; it
// is generated by mesh_reliability_table and must not go stale.
TEST(MeshHostile, ReliabilityDocumentShowsTheRealMessages) {
  std::ifstream in(std::string(QUATVIEW_SOURCE_DIR) + "/docs/reliability.md");
  ASSERT_TRUE(in) << "docs/reliability.md is missing";
  std::stringstream doc;
  doc << in.rdbuf();
  qvtest::TempDir dir;
  for (const HostileCase& c : qvtest::hostileCases()) {
    const std::string path = qvtest::materialize(c, dir);
    try {
      qvtest::openAsTheAppDoes(path);
    } catch (const qv::MeshLoadError& e) {
      const std::string line = "`" + c.file + ": " + e.problem() + "`";
      EXPECT_NE(doc.str().find(line), std::string::npos)
          << "docs/reliability.md lacks " << line << " (regenerate with mesh_reliability_table)";
    }
  }
  for (const qvtest::AcceptedCase& c : qvtest::acceptedCases()) {
    const std::string line = "| " + c.file + " | ";
    const std::size_t at = doc.str().find(line);
    ASSERT_NE(at, std::string::npos) << "docs/reliability.md lacks " << c.file;
    const std::string row = doc.str().substr(at, doc.str().find('\n', at) - at);
    const std::string result = qvtest::describeLoad(qv::loadMesh(dir.write(c.file, c.bytes)));
    EXPECT_NE(row.find(result), std::string::npos) << row << "\nexpected: " << result;
  }
}
