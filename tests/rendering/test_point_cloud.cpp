// SPDX-License-Identifier: BSD-3-Clause
// Point clouds drawn as points (rendering/PointCloudRepresentation.h, issue
// 30), from a binary PLY of vertices and an `intensity` property as a scan
// gives it: each point drawn in its property's colour, the probe and a
// measurement snap to the nearest point, the section plane clips the cloud,
// a drag draws a sample of a big one, and a file of faces and vertex cells
// draws both.
#include "InspectionTools.h"
#include "OffscreenView.h"
#include "SceneRenderer.h"
#include "SurfaceColoring.h"
#include "SurfaceProbe.h"
#include "ViewController.h"
#include "WindowPixels.h"
#include "fields/Coloring.h"
#include "inspect/SectionPlane.h"
#include "scene/MeshBuild.h"
#include "scene/Scene.h"
#include "scene/SceneColoring.h"
#include "scene/SceneThreshold.h"
#include "view/ViewOptions.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

namespace {

constexpr int kW = 320, kH = 240;
constexpr int kSide = 9; // points per side of the grid

struct TempFile {
  std::string path;
  explicit TempFile(const std::string& name)
      : path((std::filesystem::temp_directory_path() /
              (name + "-" + std::to_string(::getpid()) + ".ply"))
                 .string()) {}
  ~TempFile() { std::filesystem::remove(path); }
};

// A kSide x kSide grid of points in the z = 0 plane, intensity = x.
void writeGridCloud(const std::string& path) {
  std::ofstream f(path, std::ios::binary);
  f << "ply\nformat binary_little_endian 1.0\nelement vertex " << kSide * kSide
    << "\nproperty float x\nproperty float y\nproperty float z\nproperty float intensity\n"
       "end_header\n";
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) {
      const float v[4] = {float(i), float(j), 0.0f, float(i)};
      f.write(reinterpret_cast<const char*>(v), sizeof v);
    }
  }
}

struct CloudView {
  TempFile file{"quatview-cloud"};
  qv::Scene scene;
  qv::OffscreenView view{kW, kH};
  CloudView() {
    writeGridCloud(file.path);
    const std::size_t i = qv::addOpened(scene, "scan", file.path, qv::openMesh(file.path));
    qv::finishMeshBuild(scene, i);
    view.controller().syncScene(scene);
    qv::ViewOptions o;
    o.pointSize = 12.0; // big enough to sample a point's middle
    view.controller().applyViewOptions(o, true);
    view.render();
  }
  // Where vertex (i, j) is drawn.
  std::pair<int, int> pixelOf(int i, int j) const {
    vtkNew<vtkCoordinate> c;
    c->SetCoordinateSystemToWorld();
    c->SetValue(i, j, 0.0);
    const int* d = c->GetComputedDisplayValue(view.controller().renderer());
    return {d[0], d[1]};
  }
  const unsigned char* at(const std::vector<unsigned char>& px, std::pair<int, int> p) const {
    return px.data() + 3 * (std::size_t(p.second) * kW + std::size_t(p.first));
  }
};

int distance(const unsigned char* p, const double rgb[3]) {
  int d = 0;
  for (int c = 0; c < 3; ++c) {
    d = std::max(d, std::abs(int(p[c]) - int(std::lround(255.0 * rgb[c]))));
  }
  return d;
}

} // namespace

TEST(PointCloud, EachPointIsDrawnInItsPropertysColour) {
  CloudView v;
  qv::Coloring c;
  c.array = "intensity";
  ASSERT_EQ(qv::setColoring(v.scene, 0, c), "");
  v.view.controller().updateObject(0);
  v.view.render();
  const std::vector<unsigned char> px = qvtest::windowPixels(v.view.window());
  const qv::SceneObject& o = v.scene.at(0);
  auto lut = qv::makeTransferFunction(o.coloring, qv::colorScale(o.coloring, *o.colorField));
  for (const int i : {0, 4, 8}) {
    double rgb[3];
    lut->GetColor(double(i), rgb); // intensity = x
    // A sprite's middle faces the headlight: the map's own colour.
    EXPECT_LE(distance(v.at(px, v.pixelOf(i, 4)), rgb), 8) << "point " << i << ",4";
  }
  // Between points: the background.
  const auto a = v.pixelOf(0, 4), b = v.pixelOf(1, 4);
  const unsigned char* gap = v.at(px, {(a.first + b.first) / 2, a.second});
  const unsigned char* corner = v.at(px, {2, a.second});
  EXPECT_EQ(std::vector<unsigned char>(gap, gap + 3),
            std::vector<unsigned char>(corner, corner + 3))
      << "the points are drawn as points, nothing between them";
}

TEST(PointCloud, TheProbeSnapsToTheNearestPoint) {
  CloudView v;
  const auto p = v.pixelOf(6, 2);
  // Three pixels off the point's middle (a person never hits it exactly).
  const auto r = qv::probeAt(v.view.controller().renderer(), v.view.controller().sceneRenderer(),
                             v.scene, p.first + 3, p.second - 2);
  ASSERT_TRUE(r.has_value()) << "no reading near a point";
  EXPECT_EQ(r->face, -1);
  EXPECT_EQ(r->vertex, 2 * kSide + 6);
  EXPECT_NEAR(r->world.x, 6.0, 1e-6) << "snapped onto the point itself";
  EXPECT_NEAR(r->world.y, 2.0, 1e-6);
  const auto it = std::find_if(r->values.begin(), r->values.end(),
                               [](const qv::ProbeValue& x) { return x.name == "intensity"; });
  ASSERT_NE(it, r->values.end());
  EXPECT_EQ(it->components, std::vector<double>{6.0});
  EXPECT_NE(qv::probeText(*r, false).find("point 24"), std::string::npos)
      << qv::probeText(*r, false);
  // Far from every point: nothing.
  const auto gap = v.pixelOf(0, 0);
  EXPECT_FALSE(qv::probeAt(v.view.controller().renderer(), v.view.controller().sceneRenderer(),
                           v.scene, gap.first - 40, gap.second - 40)
                   .has_value());
}

TEST(PointCloud, TheSectionPlaneClipsTheCloud) {
  CloudView v;
  const std::vector<unsigned char> whole = qvtest::windowPixels(v.view.window());
  // Keep x >= 4.5: the left half goes.
  v.scene.setSection(qv::makeSectionPlane(qv::Vec3(4.5, 4, 0), qv::Vec3(1, 0, 0)));
  v.view.controller().sceneRenderer().updateSection(v.scene);
  v.view.render();
  const std::vector<unsigned char> cut = qvtest::windowPixels(v.view.window());
  const auto left = v.pixelOf(1, 4), right = v.pixelOf(7, 4);
  const auto same = [&](std::pair<int, int> p) {
    return std::equal(v.at(whole, p), v.at(whole, p) + 3, v.at(cut, p));
  };
  EXPECT_FALSE(same(left)) << "a point on the removed side is still drawn";
  EXPECT_TRUE(same(right)) << "a point on the kept side changed";
}

TEST(PointCloud, ADragDrawsASampleOfABigCloud) {
  // 250k points, straight into the scene (no file: the sample is the view's).
  const int n = 500;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToFloat();
  pts->SetNumberOfPoints(n * n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      pts->SetPoint(j * n + i, i, j, 0.0);
    }
  }
  auto o = std::make_unique<qv::SceneObject>();
  o->name = "big";
  o->polyData = vtkSmartPointer<vtkPolyData>::New();
  o->polyData->SetPoints(pts);
  o->polyData->SetPolys(vtkSmartPointer<vtkCellArray>::New());
  qv::Scene scene;
  scene.add(std::move(o));
  qv::OffscreenView view(kW, kH);
  view.controller().syncScene(scene);
  view.render();
  qv::SceneRenderer& r = view.controller().sceneRenderer();
  ASSERT_EQ(r.pointActors().size(), 1u);
  auto drawn = [&] {
    auto* actor = vtkActor::SafeDownCast(r.pointActors()[0]);
    return vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput())->GetNumberOfVerts();
  };
  EXPECT_EQ(drawn(), n * n);
  r.setInteracting(true);
  EXPECT_LE(drawn(), qv::SceneRenderer::kDefaultPointBudget);
  EXPECT_GE(drawn(), qv::SceneRenderer::kDefaultPointBudget / 2);
  r.setInteracting(false);
  EXPECT_EQ(drawn(), n * n) << "every point again when the drag ends";
}

TEST(PointCloud, AMeasurementSnapsToPoints) {
  CloudView v;
  const auto a = v.pixelOf(1, 1), b = v.pixelOf(7, 5);
  v.view.controller().inspection().measureAt(a.first + 2, a.second + 3);
  v.view.controller().inspection().measureAt(b.first - 3, b.second + 1);
  ASSERT_EQ(v.scene.measurements().size(), 1u) << "two m's over points make a measurement";
  EXPECT_NEAR(v.scene.measurements()[0].distance, std::hypot(6.0, 4.0), 1e-6)
      << "from point to point exactly";
}

TEST(PointCloud, AFileOfFacesAndVertexCellsDrawsBoth) {
  // A triangle and two points no face uses, as a .vtp with Polys and Verts.
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("quatview-mixed-" + std::to_string(::getpid()) + ".vtp"))
                               .string();
  {
    std::ofstream f(path);
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\"><PolyData>"
         "<Piece NumberOfPoints=\"5\" NumberOfVerts=\"2\" NumberOfPolys=\"1\"><Points>"
         "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
         "0 0 0 1 0 0 0 1 0 2 2 0 -1 2 0</DataArray></Points>"
         "<Verts><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">3 4</DataArray>"
         "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">1 2</DataArray></Verts>"
         "<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2</DataArray>"
         "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray></Polys>"
         "</Piece></PolyData></VTKFile>\n";
  }
  qv::Scene scene;
  const std::size_t i = qv::addOpened(scene, "mixed", path, qv::openMesh(path));
  qv::finishMeshBuild(scene, i);
  std::filesystem::remove(path);
  qv::OffscreenView view(kW, kH);
  view.controller().syncScene(scene);
  view.render();
  qv::SceneRenderer& r = view.controller().sceneRenderer();
  EXPECT_EQ(r.surface(0)->GetNumberOfPolys(), 1);
  ASSERT_EQ(r.pointActors().size(), 1u) << "the free points are drawn beside the face";
  auto* points = vtkPolyData::SafeDownCast(
      vtkActor::SafeDownCast(r.pointActors()[0])->GetMapper()->GetInput());
  EXPECT_EQ(points->GetNumberOfVerts(), 2);
}

TEST(PointCloud, AThresholdThatKeepsNoFaceOfASurfaceDrawsNoPoints) {
  // A cube whose vertex property t is 0..7: no face has all its corners at 0.
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("quatview-cube-" + std::to_string(::getpid()) + ".ply"))
                               .string();
  {
    std::ofstream f(path);
    f << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
         "property float z\nproperty float t\nelement face 6\n"
         "property list uchar int vertex_indices\nend_header\n";
    for (int i = 0; i < 8; ++i) {
      f << (i & 1) << " " << ((i >> 1) & 1) << " " << ((i >> 2) & 1) << " " << i << "\n";
    }
    f << "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  }
  qv::Scene scene;
  const std::size_t i = qv::addOpened(scene, "cube", path, qv::openMesh(path));
  qv::finishMeshBuild(scene, i);
  std::filesystem::remove(path);
  qv::Threshold t;
  t.array = "t";
  t.min = 0.0;
  t.max = 0.0;
  ASSERT_EQ(qv::setThreshold(scene, 0, t), "");
  qv::OffscreenView view(kW, kH);
  view.controller().syncScene(scene);
  view.render();
  qv::SceneRenderer& r = view.controller().sceneRenderer();
  EXPECT_EQ(r.surface(0)->GetNumberOfPolys(), 0) << "no face has every corner in range";
  EXPECT_TRUE(r.pointActors().empty()) << "the surface's vertices are not a point cloud";
}
