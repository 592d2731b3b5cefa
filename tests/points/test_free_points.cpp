// SPDX-License-Identifier: BSD-3-Clause
// Free points (points/FreePoints.h, issue 30): which vertices are drawn as
// points, a drag's sample of a big cloud, and point-cloud files as other
// tools write them (PLY, OBJ `v` only, OFF, .vtp with Verts or no cells, a
// .vtp of faces and vertex cells): loaded whole, their arrays kept, and
// `--info`'s kind.
#include "MeshFiles.h"
#include "meshio/MeshInfo.h"
#include "meshio/MeshInfoJson.h"
#include "meshio/MeshLoader.h"
#include "points/FreePoints.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <set>

using namespace qvtest;

TEST(FreePoints, TheVerticesNoFaceUses) {
  const std::vector<std::uint32_t> tris{0, 1, 2, 2, 1, 4};
  EXPECT_EQ(qv::freeVertices(6, {tris.data(), nullptr, 2}), (std::vector<std::uint32_t>{3, 5}));
  EXPECT_EQ(qv::freeVertices(3, {nullptr, nullptr, 0}), (std::vector<std::uint32_t>{0, 1, 2}))
      << "no faces: every vertex";
  const std::vector<std::uint32_t> quad{0, 1, 7, 2}; // 7 is out of range: skipped
  const std::vector<std::size_t> offsets{0, 4};
  EXPECT_EQ(qv::freeVertices(4, {quad.data(), offsets.data(), 1}), (std::vector<std::uint32_t>{3}));
}

TEST(FreePoints, ADragSamplesEvenlyWithinTheBudget) {
  std::vector<std::uint32_t> all(10'000'000);
  for (std::size_t i = 0; i < all.size(); ++i) {
    all[i] = static_cast<std::uint32_t>(i);
  }
  const std::vector<std::uint32_t> s = qv::dragSample(all, 1'000'000);
  EXPECT_LE(s.size(), 1'000'000u);
  EXPECT_GE(s.size(), 999'000u);
  EXPECT_EQ(s[1] - s[0], 10u);
  EXPECT_EQ(qv::dragSample(all, 0).size(), all.size()) << "0: no sample";
  const std::vector<std::uint32_t> few{4, 8, 9};
  EXPECT_EQ(qv::dragSample(few, 5), few);
}

namespace {

void writeCloudVtp(const std::string& path, bool verts, bool face) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> intensity;
  intensity->SetName("intensity");
  for (int i = 0; i < 5; ++i) {
    pts->InsertNextPoint(i, i % 2, 0);
    intensity->InsertNextValue(0.5f * float(i));
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->GetPointData()->AddArray(intensity);
  if (verts) {
    vtkNew<vtkCellArray> v;
    for (vtkIdType i = face ? 3 : 0; i < 5; ++i) {
      v->InsertNextCell(1, &i);
    }
    pd->SetVerts(v);
  }
  if (face) {
    vtkNew<vtkCellArray> polys;
    const vtkIdType tri[3] = {0, 1, 2};
    polys->InsertNextCell(3, tri);
    pd->SetPolys(polys);
  }
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(pd);
  w->SetFileName(path.c_str());
  ASSERT_EQ(w->Write(), 1);
}

} // namespace

TEST(FreePoints, PointCloudFilesLoadWholeWithTheirArrays) {
  TempDir dir;
  const std::string ply = dir.file("scan.ply");
  {
    std::ofstream f(ply, std::ios::binary);
    f << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
         "property float y\nproperty float z\nproperty float intensity\nend_header\n";
    const float v[12] = {0, 0, 0, 1, 1, 0, 0, 2, 0, 1, 0, 3};
    f.write(reinterpret_cast<const char*>(v), sizeof v);
  }
  dir.write("cloud.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n");
  dir.write("cloud.off", "OFF\n4 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  writeCloudVtp(dir.file("verts.vtp"), true, false);
  writeCloudVtp(dir.file("nocells.vtp"), false, false);
  for (const auto& [file, vertices] :
       std::vector<std::pair<std::string, std::size_t>>{{"scan.ply", 3},
                                                        {"cloud.obj", 4},
                                                        {"cloud.off", 4},
                                                        {"verts.vtp", 5},
                                                        {"nocells.vtp", 5}}) {
    SCOPED_TRACE(file);
    const qv::LoadedMesh m = qv::loadMesh(dir.file(file));
    EXPECT_EQ(m.mesh->n_vertices(), vertices);
    EXPECT_EQ(m.mesh->n_faces(), 0u);
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
    const qv::MeshInfo info = qv::computeMeshInfo(m);
    EXPECT_EQ(info.kind(), "point cloud");
    EXPECT_EQ(info.freePoints, vertices);
    EXPECT_EQ(qv::meshInfoToJson(info)["kind"], "point cloud");
  }
  const qv::LoadedMesh scan = qv::loadMesh(ply);
  ASSERT_EQ(scan.fields.size(), 1u);
  EXPECT_EQ(scan.fields[0].name, "intensity");
  EXPECT_EQ(scan.fields[0].values, (std::vector<double>{1, 2, 3}));
}

TEST(FreePoints, AVtpOfFacesAndVertexCellsIsASurfaceAndPoints) {
  TempDir dir;
  writeCloudVtp(dir.file("mixed.vtp"), true, true);
  const qv::LoadedMesh m = qv::loadMesh(dir.file("mixed.vtp"));
  EXPECT_EQ(m.mesh->n_faces(), 1u);
  EXPECT_TRUE(m.vertexCells);
  const qv::MeshInfo info = qv::computeMeshInfo(m);
  EXPECT_EQ(info.kind(), "surface and points");
  EXPECT_EQ(info.freePoints, 2u) << "vertices 3 and 4, which no face uses";
  for (const std::string& w : m.warnings) {
    EXPECT_EQ(w.find("vertex cell"), std::string::npos) << "the points are drawn, not left out";
  }
  const qv::LoadedMesh surface = qv::loadMesh(dir.file("mixed.vtp"));
  EXPECT_EQ(qv::meshInfoToJson(qv::computeMeshInfo(surface))["free_points"], 2);
}
