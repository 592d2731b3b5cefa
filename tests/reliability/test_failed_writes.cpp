// SPDX-License-Identifier: BSD-3-Clause
// Every file quatview writes goes through write-then-rename: a failed write
// (full disk, read-only folder, file size limit) must leave the old file byte
// for byte and throw an error that names the file. Meshes (qv::saveMesh) and
// sessions (qv::saveSession) here; screenshots and state dumps, written by the
// real executable, in test_failed_batch_writes.cpp.
#include "BatchHarness.h"
#include "FailingFolder.h"
#include "TestShapes.h"
#include "math/Quaternion.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshSaveError.h"
#include "meshio/MeshWriter.h"
#include "session/Session.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>
#include <map>

namespace {
namespace fs = std::filesystem;
using qvtest::fileBytes;
using qvtest::namesIn;
using qvtest::SmallTmpfs;

const std::vector<std::string> kFormats = {"obj", "off", "ply", "stl", "om"};

// Large enough that no format fits in the space a test leaves (> 200 KiB).
const qv::PolyMesh& bigMesh() {
  static const qv::PolyMesh mesh = [] {
    qv::PolyMesh m = qvtest::makeTorus(120, 60, 1.0, 0.3);
    qv::computeNormals(m);
    return m;
  }();
  return mesh;
}

// A session of ~2000 key frames: about 700 KB of JSON.
qv::Session bigSession() {
  qv::Session s;
  for (int i = 0; i < 2000; ++i) {
    qv::CameraState c;
    c.qRot = qv::quatFromAxisAngle(qv::Vec3(0.0, 1.0, 0.2), 0.01 * i);
    c.zEye = 5.0 + 0.001 * i;
    qv::Keyframe k;
    k.time = 0.5 * i;
    k.camera = c;
    k.objects[1] = qv::Mat4(1.0);
    qv::addKeyframe(s, k);
  }
  s.meshes.push_back({"cube", "cube.obj"});
  s.meshes.back().id = 1;
  return s;
}

qv::Session smallSession() {
  qv::Session s;
  qv::addKeyframe(s, 0.0, qv::CameraState{});
  s.meshes.push_back({"cube", "cube.obj"});
  s.meshes.back().id = 1;
  return s;
}

// The message of the error `save` throws, or a failure when it does not.
template <class Error, class Save>
::testing::AssertionResult throwsNaming(Save save, const std::string& path, std::string& message) {
  try {
    save();
  } catch (const Error& e) {
    message = e.what();
    if (message.find(path) == std::string::npos) {
      return ::testing::AssertionFailure() << "the error does not name " << path << ": " << message;
    }
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "unexpected exception type: " << e.what();
  }
  return ::testing::AssertionFailure() << "the write of " << path << " reported success";
}

// ---- meshes ----

// A full disk, and one with a little space left (so the new file is cut
// short rather than empty).
TEST(FailedWrites, MeshOnFullDisk) {
  qvtest::TempDir tmp;
  for (const std::string& ext : kFormats) {
    for (const int leaveKib : {0, 16}) {
      SCOPED_TRACE("." + ext + ", " + std::to_string(leaveKib) + " KiB left");
      SmallTmpfs disk(tmp.path() / ("disk-" + ext + "-" + std::to_string(leaveKib)), 256);
      QV_REQUIRE_MOUNT(disk);
      const std::string path = disk.file("model." + ext);
      qv::saveMesh(qvtest::makeCube(), path);
      const std::string old = fileBytes(path);
      ASSERT_FALSE(old.empty());
      ASSERT_TRUE(disk.fill(leaveKib));

      std::string message;
      EXPECT_TRUE(
          throwsNaming<qv::MeshSaveError>([&] { qv::saveMesh(bigMesh(), path); }, path, message));
      std::cout << "[          ] " << message << "\n";
      EXPECT_TRUE(qvtest::holdsExactly(path, old)) << "the old ." << ext << " file was changed";
      EXPECT_EQ(namesIn(disk.path()), (std::vector<std::string>{"filler", "model." + ext}))
          << "a temporary file was left behind";
      fs::remove(disk.file("filler"));
      try {
        EXPECT_EQ(qv::loadMesh(path).mesh->n_vertices(), 8u) << "the old cube is not there";
      } catch (const std::exception& e) {
        ADD_FAILURE() << "the old file no longer loads: " << e.what();
      }
    }
  }
}

TEST(FailedWrites, MeshInReadOnlyFolder) {
  qvtest::TempDir tmp;
  SmallTmpfs disk(tmp.path() / "readonly", 256);
  QV_REQUIRE_MOUNT(disk);
  std::map<std::string, std::string> old;
  for (const std::string& ext : kFormats) {
    qv::saveMesh(qvtest::makeCube(), disk.file("model." + ext));
    old[ext] = fileBytes(disk.file("model." + ext));
  }
  ASSERT_TRUE(disk.remountReadOnly());
  for (const std::string& ext : kFormats) {
    SCOPED_TRACE("." + ext);
    const std::string path = disk.file("model." + ext);
    std::string message;
    EXPECT_TRUE(
        throwsNaming<qv::MeshSaveError>([&] { qv::saveMesh(bigMesh(), path); }, path, message));
    std::cout << "[          ] " << message << "\n";
    EXPECT_TRUE(qvtest::holdsExactly(path, old[ext]));
  }
  EXPECT_EQ(namesIn(disk.path()).size(), kFormats.size());
}

// RLIMIT_FSIZE: the same as a full disk for the writer, and needs no root.
TEST(FailedWrites, MeshBeyondFileSizeLimit) {
  qvtest::TempDir tmp;
  for (const std::string& ext : kFormats) {
    SCOPED_TRACE("." + ext);
    const std::string path = tmp.file("model." + ext);
    qv::saveMesh(qvtest::makeCube(), path);
    const std::string old = fileBytes(path);
    ASSERT_LT(old.size(), 4096u);
    const qvtest::ChildResult r = qvtest::runWithFileSizeLimit(4096, [&](std::string& message) {
      try {
        qv::saveMesh(bigMesh(), path);
      } catch (const qv::MeshSaveError& e) {
        message = e.what();
        return message.find(path) != std::string::npos ? 0 : 2;
      }
      message = "saveMesh reported success";
      return 1;
    });
    EXPECT_EQ(r.exitCode, 0) << r.message;
    std::cout << "[          ] " << r.message << "\n";
    EXPECT_TRUE(qvtest::holdsExactly(path, old)) << "the old ." << ext << " file was changed";
    EXPECT_EQ(namesIn(tmp.path()), std::vector<std::string>{"model." + ext});
    fs::remove(path);
  }
}

// ---- sessions ----

TEST(FailedWrites, SessionOnFullDisk) {
  qvtest::TempDir tmp;
  const qv::Session big = bigSession();
  for (const int leaveKib : {0, 16}) {
    SCOPED_TRACE(std::to_string(leaveKib) + " KiB left");
    SmallTmpfs disk(tmp.path() / ("disk-" + std::to_string(leaveKib)), 256);
    QV_REQUIRE_MOUNT(disk);
    const std::string path = disk.file("camera.json");
    qv::saveSession(smallSession(), path);
    const std::string old = fileBytes(path);
    ASSERT_TRUE(disk.fill(leaveKib));

    std::string message;
    EXPECT_TRUE(
        throwsNaming<std::runtime_error>([&] { qv::saveSession(big, path); }, path, message));
    std::cout << "[          ] " << message << "\n";
    EXPECT_NE(message.find("old file is unchanged"), std::string::npos) << message;
    EXPECT_TRUE(qvtest::holdsExactly(path, old));
    EXPECT_EQ(namesIn(disk.path()), (std::vector<std::string>{"camera.json", "filler"}));
    EXPECT_EQ(qv::loadSession(path).keyframes.size(), 1u);
  }
}

TEST(FailedWrites, SessionInReadOnlyFolder) {
  qvtest::TempDir tmp;
  SmallTmpfs disk(tmp.path() / "readonly", 256);
  QV_REQUIRE_MOUNT(disk);
  const std::string path = disk.file("camera.json");
  qv::saveSession(smallSession(), path);
  const std::string old = fileBytes(path);
  ASSERT_TRUE(disk.remountReadOnly());

  std::string message;
  EXPECT_TRUE(throwsNaming<std::runtime_error>([&] { qv::saveSession(bigSession(), path); }, path,
                                               message));
  std::cout << "[          ] " << message << "\n";
  EXPECT_TRUE(qvtest::holdsExactly(path, old));
  EXPECT_EQ(namesIn(disk.path()), std::vector<std::string>{"camera.json"});
}

TEST(FailedWrites, SessionBeyondFileSizeLimit) {
  qvtest::TempDir tmp;
  const std::string path = tmp.file("camera.json");
  qv::saveSession(smallSession(), path);
  const std::string old = fileBytes(path);
  ASSERT_LT(old.size(), 4096u);
  const qv::Session big = bigSession();
  const qvtest::ChildResult r = qvtest::runWithFileSizeLimit(4096, [&](std::string& message) {
    try {
      qv::saveSession(big, path);
    } catch (const std::runtime_error& e) {
      message = e.what();
      return message.find(path) != std::string::npos ? 0 : 2;
    }
    message = "saveSession reported success";
    return 1;
  });
  EXPECT_EQ(r.exitCode, 0) << r.message;
  std::cout << "[          ] " << r.message << "\n";
  EXPECT_TRUE(qvtest::holdsExactly(path, old));
  EXPECT_EQ(namesIn(tmp.path()), std::vector<std::string>{"camera.json"});
}

// The control: the same saves succeed where there is room, so the failures
// above come from the folders.
TEST(FailedWrites, SavesSucceedWithRoom) {
  qvtest::TempDir tmp;
  SmallTmpfs disk(tmp.path() / "roomy", 4096);
  QV_REQUIRE_MOUNT(disk);
  for (const std::string& ext : kFormats) {
    const std::string path = disk.file("model." + ext);
    qv::saveMesh(qvtest::makeCube(), path);
    EXPECT_NO_THROW(qv::saveMesh(bigMesh(), path)) << ext;
    EXPECT_EQ(qv::loadMesh(path).mesh->n_faces(), bigMesh().n_faces() * (ext == "stl" ? 2 : 1));
    fs::remove(path);
  }
  const std::string session = disk.file("camera.json");
  EXPECT_NO_THROW(qv::saveSession(bigSession(), session));
  EXPECT_EQ(qv::loadSession(session).keyframes.size(), 2000u);
}

} // namespace
