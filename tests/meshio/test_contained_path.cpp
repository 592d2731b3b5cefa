// SPDX-License-Identifier: BSD-3-Clause
// The rule for files a collection names (fileio/ContainedPath.h): relative to
// the naming file, inside its folder, a regular file.
#include "MeshFiles.h"
#include "fileio/ContainedPath.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using qvtest::TempDir;

std::string refusal(const std::string& naming, const std::string& written) {
  try {
    return "accepted " + qv::resolveContainedPath(naming, written);
  } catch (const qv::ContainedPathError& e) {
    return e.what();
  }
}

} // namespace

TEST(ContainedPath, ResolvesRelativeToTheNamingFilesFolder) {
  TempDir dir;
  fs::create_directories(dir.path() / "case" / "deep");
  const std::string piece = dir.write("case/deep/p.vtu", "x");
  const std::string naming = dir.file("case/run.pvtu");
  EXPECT_EQ(qv::resolveContainedPath(naming, "deep/p.vtu"), piece);
  EXPECT_EQ(qv::resolveContainedPath(naming, "./deep/../deep/p.vtu"), piece);
  EXPECT_EQ(qv::resolveContainedPath(naming, piece), piece) << "absolute, but inside";
}

TEST(ContainedPath, RefusesWhatLeavesTheFolderOrIsNoRegularFile) {
  TempDir dir;
  fs::create_directories(dir.path() / "case");
  dir.write("outside.vtu", "x");
  dir.write("case/in.vtu", "x");
  fs::create_symlink("/dev/zero", dir.path() / "case" / "zero.vtu");
  const std::string naming = dir.file("case/run.pvtu");
  EXPECT_EQ(refusal(naming, "../outside.vtu"),
            "names '../outside.vtu', which is outside its folder (the files it names must be in "
            "its folder or below)");
  EXPECT_EQ(refusal(naming, "in.vtu/../../outside.vtu").find("is outside its folder") !=
                std::string::npos,
            true);
  EXPECT_NE(refusal(naming, "/etc/passwd").find("is outside its folder"), std::string::npos);
  EXPECT_EQ(refusal(naming, "zero.vtu"), "names 'zero.vtu', which is a device");
  EXPECT_EQ(refusal(naming, "gone.vtu"), "names 'gone.vtu', which does not exist");
  EXPECT_EQ(refusal(naming, "."),
            "names '.', which is outside its folder (the files it names must be in its folder "
            "or below)");
  EXPECT_EQ(refusal(naming, ""), "names a file with an empty path");
  EXPECT_EQ(refusal(naming, "a\nb.vtu"), "names a file whose path holds control characters");
  fs::create_directories(dir.path() / "case" / "sub");
  EXPECT_EQ(refusal(naming, "sub"), "names 'sub', which is a folder");
}
