// SPDX-License-Identifier: BSD-3-Clause
// Shading with normals split at the feature angle (issue 30), in offscreen
// views: a box's faces are each one shade at the default 30 degrees (and
// not at 180, where smooth normals bend across them), the probe reads a
// unit normal on a flat face, and fandisk at 30 degrees is the picture VTK's
// own vtkPolyDataNormals (splitting at 30) gives.
#include "OffscreenView.h"
#include "SceneMeshes.h"
#include "SceneRenderer.h"
#include "SurfaceProbe.h"
#include "TestShapes.h"
#include "ViewController.h"
#include "WindowPixels.h"
#include "meshio/MeshLoader.h"
#include "scene/Scene.h"
#include "view/ViewOptions.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <memory>

namespace {

constexpr int kW = 320, kH = 240;

void look(qv::OffscreenView& view, double featureAngle) {
  qv::ViewOptions o;
  o.featureAngle = featureAngle;
  view.controller().applyViewOptions(o, true);
  ASSERT_TRUE(view.controller().style()->GetCommands().run("view iso"));
  view.render();
}

// The brightest minus the darkest grey level in a 9 x 9 window around the
// point `world` is drawn at.
int spreadAround(qv::OffscreenView& view, const qv::Vec3& world) {
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(world.x, world.y, world.z);
  const int* d = c->GetComputedDisplayValue(view.controller().renderer());
  const std::vector<unsigned char> px = qvtest::windowPixels(view.window());
  int lo = 255, hi = 0;
  for (int y = d[1] - 4; y <= d[1] + 4; ++y) {
    for (int x = d[0] - 4; x <= d[0] + 4; ++x) {
      const std::size_t i = 3 * (std::size_t(y) * kW + std::size_t(x));
      const int grey = (px[i] + px[i + 1] + px[i + 2]) / 3;
      lo = std::min(lo, grey);
      hi = std::max(hi, grey);
    }
  }
  return hi - lo;
}

} // namespace

TEST(FeatureShading, ABoxsFacesAreEachOneShadeAtTheDefaultAngle) {
  qv::Scene scene;
  scene.add("box", "", "generated", qvtest::makeCube());
  const qv::Bounds b = scene.visibleBounds();
  const qv::Vec3 lo = b.min, hi = b.max, mid = 0.5 * (lo + hi);
  // The centres of the three faces the isometric view sees.
  const qv::Vec3 faces[3] = {{hi.x, mid.y, mid.z}, {mid.x, hi.y, mid.z}, {mid.x, mid.y, hi.z}};
  qv::OffscreenView view(kW, kH);
  view.controller().syncScene(scene);
  look(view, qv::kDefaultFeatureAngle);
  for (const qv::Vec3& f : faces) {
    // One shade up to the highlight's drift with the perspective's view ray.
    EXPECT_LE(spreadAround(view, f), 2) << "face at " << f.x << " " << f.y << " " << f.z;
  }
  // The probe at the middle of the view (a face's inside): a unit normal.
  const int* size = view.controller().renderer()->GetSize();
  const std::optional<qv::ProbeReading> r =
      qv::probeAt(view.controller().renderer(), view.controller().sceneRenderer(), scene,
                  size[0] / 2 + 20, size[1] / 2 + 20);
  ASSERT_TRUE(r.has_value());
  const auto normals = std::find_if(r->values.begin(), r->values.end(),
                                    [](const qv::ProbeValue& v) { return v.name == "Normals"; });
  ASSERT_NE(normals, r->values.end());
  const auto& n = normals->components;
  EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-6);

  // Smooth everywhere, each corner's normal points out of the corner: the
  // faces' shades bend across them.
  look(view, qv::kSmoothFeatureAngle);
  int bent = 0;
  for (const qv::Vec3& f : faces) {
    bent = std::max(bent, spreadAround(view, f));
  }
  EXPECT_GE(bent, 20) << "the smooth box was expected to show its normals bending";
}

TEST(FeatureShading, FandiskAtThirtyDegreesIsVtkPolyDataNormalsPicture) {
  const std::filesystem::path file =
      std::filesystem::path(QUATVIEW_SHARED_DIR) / "meshes" / "fandisk.obj";
  if (!std::filesystem::exists(file)) {
    GTEST_SKIP() << "no " << file << " (../shared is absent)";
  }
  qv::LoadedMesh m = qv::loadMesh(file.string());
  auto mesh = std::make_shared<qv::PolyMesh>(*m.mesh);
  qv::Scene ours;
  ours.add("fandisk", file.string(), "obj", mesh);

  // The same surface with VTK's split normals, drawn as a file's normals.
  qv::Scene theirs;
  vtkNew<vtkPolyDataNormals> vtk;
  vtk->SetInputData(ours.at(0).polyData);
  vtk->SplittingOn();
  vtk->SetFeatureAngle(30.0);
  vtk->ConsistencyOff();
  vtk->AutoOrientNormalsOff();
  vtk->Update();
  auto o = std::make_unique<qv::SceneObject>();
  o->name = "fandisk";
  o->mesh = mesh;
  o->polyData = vtk->GetOutput();
  o->normalsFromFile = true;
  theirs.add(std::move(o));

  auto frame = [](qv::Scene& scene, double angle) {
    qv::OffscreenView view(kW, kH);
    view.controller().syncScene(scene);
    look(view, angle);
    return qvtest::windowPixels(view.window());
  };
  const std::vector<unsigned char> reference = frame(theirs, 30.0);
  auto differing = [&](const std::vector<unsigned char>& px) {
    std::size_t n = 0;
    for (std::size_t i = 0; i + 2 < px.size(); i += 3) {
      n += std::abs(px[i] - reference[i]) + std::abs(px[i + 1] - reference[i + 1]) +
               std::abs(px[i + 2] - reference[i + 2]) >
           12;
    }
    return n;
  };
  const std::size_t split = differing(frame(ours, 30.0));
  const std::size_t smooth = differing(frame(ours, 180.0));
  EXPECT_LE(split, std::size_t(kW * kH / 1000)) << "pixels unlike VTK's split normals";
  EXPECT_GE(smooth, 20 * std::max<std::size_t>(split, 50))
      << "smooth normals were expected to look unlike VTK's split ones";
}
