// SPDX-License-Identifier: BSD-3-Clause
// Baking a 4x4 matrix into a mesh: points by the matrix, normals by the
// inverse transpose.
#include "MeshFiles.h"
#include "TestShapes.h"
#include "math/Transforms.h"
#include "mesh/MeshTransform.h"
#include "mesh/Primitives.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace {
qv::Vec3 toVec(const OpenMesh::Vec3f& v) {
  return {v[0], v[1], v[2]};
}

// The face of qvtest::makeCube() whose normal is closest to `n`.
qv::PolyMesh::FaceHandle faceFacing(const qv::PolyMesh& mesh, const qv::Vec3& n) {
  qv::PolyMesh::FaceHandle best;
  double bestDot = -2.0;
  for (const auto fh : mesh.faces()) {
    const double d = glm::dot(toVec(mesh.normal(fh)), n);
    if (d > bestDot) {
      bestDot = d;
      best = fh;
    }
  }
  return best;
}
} // namespace

TEST(MeshTransform, ShearThenInverseRestoresVertices) {
  const qv::PolyMesh original = qv::makeTrefoilKnot(60, 8, 0.35);
  qv::PolyMesh mesh = original;
  const qv::Mat4 shear = qv::shearing(qv::ShearPair::XZ, 0.8);
  qv::applyTransform(mesh, shear);
  EXPECT_GT(
      (mesh.point(qv::PolyMesh::VertexHandle(5)) - original.point(qv::PolyMesh::VertexHandle(5)))
          .norm(),
      1e-3f);
  qv::applyTransform(mesh, qv::inverseGeneral(shear));
  for (const auto vh : original.vertices()) {
    EXPECT_LT((mesh.point(vh) - original.point(vh)).norm(), 1e-6f) << vh.idx();
    EXPECT_LT((mesh.normal(vh) - original.normal(vh)).norm(), 1e-5f) << vh.idx();
  }
}

TEST(MeshTransform, ShearTiltsTheNormalsByTheInverseTranspose) {
  // z' = z + k x tilts the top face z = 1 into z = 1 + k x: normal (-k, 0, 1).
  qv::PolyMesh cube = qvtest::makeCube();
  const double k = 0.5;
  const auto top = faceFacing(cube, {0, 0, 1});
  qv::applyTransform(cube, qv::shearing(qv::ShearPair::ZX, k));
  const qv::Vec3 expected = glm::normalize(qv::Vec3(-k, 0, 1));
  EXPECT_LT(glm::length(toVec(cube.normal(top)) - expected), 1e-6);
  cube.update_face_normals(); // the transformed normals agree with the new geometry
  EXPECT_LT(glm::length(toVec(cube.normal(top)) - expected), 1e-6);
}

TEST(MeshTransform, ScaleMovesPointsAndKeepsUnitNormals) {
  qv::PolyMesh sphere = qvtest::makeSphere(16, 8, 1.0);
  qv::applyTransform(sphere, qv::scaling({2.0, 3.0, 4.0}));
  for (const auto vh : sphere.vertices()) {
    const qv::Vec3 p = toVec(sphere.point(vh));
    // On the ellipsoid (x/2)^2 + (y/3)^2 + (z/4)^2 = 1, with unit normals.
    EXPECT_NEAR(p.x * p.x / 4 + p.y * p.y / 9 + p.z * p.z / 16, 1.0, 1e-5);
    EXPECT_NEAR(sphere.normal(vh).norm(), 1.0f, 1e-6f);
    // The gradient of the ellipsoid is the true normal: (x/4, y/9, z/16).
    const qv::Vec3 g = glm::normalize(qv::Vec3(p.x / 4, p.y / 9, p.z / 16));
    EXPECT_GT(glm::dot(g, toVec(sphere.normal(vh))), 0.9);
  }
}

TEST(MeshTransform, MirrorReversesFacesSoWindingAgreesWithNormals) {
  qv::PolyMesh cube = qvtest::makeCube();
  qv::applyTransform(cube, qv::scaling({-1.0, 1.0, 1.0}));
  std::vector<qv::Vec3> stored;
  for (const auto fh : cube.faces()) {
    stored.push_back(toVec(cube.normal(fh)));
  }
  cube.update_face_normals();
  for (const auto fh : cube.faces()) {
    EXPECT_LT(glm::length(toVec(cube.normal(fh)) - stored[static_cast<std::size_t>(fh.idx())]),
              1e-6);
  }
  EXPECT_EQ(cube.n_faces(), 6u);
}

TEST(MeshTransform, SavedAndReloadedEqualsTransformed) {
  qvtest::TempDir dir;
  qv::PolyMesh torus = qvtest::makeTorus(12, 6, 2.0, 0.5);
  const qv::Mat4 x =
      qv::compose(qv::translation({1, -2, 3}),
                  qv::compose(qv::rotationZ(0.3), qv::shearing(qv::ShearPair::YX, 0.2)));
  qv::applyTransform(torus, x);
  const std::string path = dir.file("baked.ply");
  qv::saveMesh(torus, path);
  const qv::LoadedMesh back = qv::loadMesh(path);
  ASSERT_EQ(back.mesh->n_vertices(), torus.n_vertices());
  for (const auto vh : torus.vertices()) {
    EXPECT_EQ(back.mesh->point(vh), torus.point(vh));
    EXPECT_LT((back.mesh->normal(vh) - torus.normal(vh)).norm(), 1e-6f);
  }
}

TEST(MeshTransform, RejectsSingularAndNonAffineMatricesWithoutChangingTheMesh) {
  qv::PolyMesh cube = qvtest::makeCube();
  const qv::PolyMesh before = cube;
  EXPECT_THROW(qv::applyTransform(cube, qv::scaling({1.0, 0.0, 1.0})), std::invalid_argument);
  qv::Mat4 projective(1.0);
  projective[0][3] = 0.5; // bottom row (0.5, 0, 0, 1)
  EXPECT_THROW(qv::applyTransform(cube, projective), std::invalid_argument);
  qv::Mat4 nan(1.0);
  nan[3][0] = std::nan("");
  EXPECT_THROW(qv::applyTransform(cube, nan), std::invalid_argument);
  for (const auto vh : before.vertices()) {
    EXPECT_EQ(cube.point(vh), before.point(vh));
  }
}
