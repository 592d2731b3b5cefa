// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One view's drawing of the scene: an ObjectView per object (its
// representations: surface, level-of-detail stand-ins, guides), the section
// plane's clipping and outline, the measurements, the colour bar, the ground
// grid and the background, with quatview's look (lit surfaces, a headlight,
// a soft gradient). Each view and each export has its own; none writes into
// the scene.
#include "ObjectView.h"
#include "VtkMatrix.h" // toVtkMatrix, for those who place actors
#include "scene/Scene.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <memory>
#include <optional>
#include <utility>
#include <vector>

class vtkActor;
class vtkCallbackCommand;
class vtkPlane;
class vtkPlaneCollection;
class vtkPolyData;
class vtkProp;
class vtkProperty;
class vtkRenderer;

namespace qv {

class ColorBar;
class GroundGrid;
class MeasurementActors;
class ObjectView;
class SectionPlaneOutline;

class SceneRenderer {
public:
  // At 800x600 on llvmpipe (2 cores, no MSAA) 1M triangles take ~76 ms a
  // frame and 200k well under 50 ms (tests/bench, orbit rows).
  static constexpr vtkIdType kDefaultLodThreshold = 400'000;
  static constexpr vtkIdType kDefaultLodBudget = 200'000;
  // Points a drag draws of a bigger point cloud. llvmpipe draws a lit round
  // point in 0.7-0.9 us at 800x600 (100k: 89 ms, 1M: 707 ms, 10M: 6.7 s a
  // frame; bench_cloud_orbit), so a drag draws 50k (~40 ms), within the
  // drag budget at any size.
  static constexpr vtkIdType kDefaultPointBudget = 50'000;

  explicit SceneRenderer(vtkRenderer* renderer);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Adds, removes or refreshes actors so they match the scene (its objects,
  // section plane and measurements).
  void sync(const Scene& scene);
  // The section plane only: every mapper clips by it (on the GPU, so a drag
  // of the plane costs one frame), back faces take kSectionInsideColor so
  // the inside of a cut reads as inside, and the outline follows.
  void updateSection(const Scene& scene);
  SectionPlaneOutline& sectionOutline() const { return *outline_; }
  // The measurements only, with the first end of one being placed (m
  // pressed once), which follows its object as the ends do.
  void updateMeasurements(const Scene& scene);
  void setPendingMeasurement(const std::optional<MeasureEnd>& end) { pending_ = end; }
  MeasurementActors& measurementActors() const { return *measurements_; }
  // Refreshes one object's transform, visibility, colour (or colouring by
  // a field) and display style.
  void updateObject(const Scene& scene, std::size_t index);
  // The colour bar of the first visible object whose colouring asks for one;
  // hidden when none does.
  ColorBar& colorBar() const;

  vtkActor* actor(std::size_t index) const;
  // The scene index of a picked prop, or -1.
  int indexOf(vtkProp* prop) const;
  vtkRenderer* renderer() const { return renderer_; }
  // Triangles drawn (quads count two), for the status bar.
  std::size_t triangleCount() const;

  // While `on` (a drag), objects of more than lodThreshold() triangles are
  // drawn with a proxy of about lodBudget() triangles (LevelOfDetail.h),
  // made on the first drag after the geometry changed. Off again: the full
  // meshes. A threshold of 0 turns level of detail off.
  void setInteracting(bool on);
  bool interacting() const { return interacting_; }
  void setLodThreshold(vtkIdType triangles);
  vtkIdType lodThreshold() const { return lodThreshold_; }
  vtkIdType lodBudget() const { return lodBudget_; }
  // The window's views: each big mesh's proxy is made on a worker thread
  // after a frame that drew it (not on the first drag, which took 0.4-0.6 s
  // at 1M-5M triangles), and a drag before it is ready draws the full mesh
  // instead of waiting. Off (batch): made on the drag that needs it.
  void setBackgroundProxies(bool on);
  // A proxy being made for object `index` (for tests).
  bool proxyPending(std::size_t index) const;
  // What the object's mapper draws now: this view's copy of its surface
  // (surface()), its proxy or a point sample.
  vtkPolyData* drawn(std::size_t index) const;
  // This view's copy of object `index`'s surface: the scene's points and
  // cells, this view's arrays (its colouring's values).
  vtkPolyData* surface(std::size_t index) const;
  // The solid section drawn of object `index` (its volume cut by the plane,
  // in the volume's coordinates), or null.
  vtkPolyData* sectionCut(std::size_t index) const;
  // The full surface is drawn (no proxy or sample: picks hit the mesh's
  // own cells).
  bool drawsSurface(std::size_t index) const;

  // Normals split where faces meet sharper than `degrees` (180: smooth),
  // and which edges are drawn as lines; every object follows at once.
  void setFeatures(const Scene* scene, double degrees, EdgeDisplay edges, double pointSize);
  double featureAngle() const { return features_.angle; }
  EdgeDisplay edgeDisplay() const { return features_.edges; }
  double pointSize() const { return features_.pointSize; }
  // The visible actors of free points (point clouds), for picking them.
  std::vector<vtkProp*> pointActors() const;
  // The window's views split big surfaces on a worker (with the background
  // proxies): pending until taken. Taking redraws the objects whose split is
  // done; true when one was (the caller renders).
  bool splitsPending() const;
  bool takeReadySplits(const Scene& scene);
  // The object's vertex that point `id` of surface(index) draws (a crease
  // vertex has copies past the vertex count).
  vtkIdType sourcePoint(std::size_t index, vtkIdType id) const;
  // The mesh face cell `cell` of surface(index) draws (a threshold draws
  // some); -1 when the surface is not the mesh's (a volume's threshold).
  vtkIdType sourceFace(std::size_t index, vtkIdType cell) const;

  // A ground grid under the visible objects: their world bounds' footprint
  // in the plane y = lowest y, 20 cells a side. It follows the objects on
  // sync() and counts for neither framing nor picking.
  void setGridVisible(bool on);
  bool gridVisible() const;

  // The background: a vertical gradient from `bottom` to `top`, or one colour
  // when they are equal. quatview's default is kDefaultBackgroundBottom/Top
  // (scene/SceneLook.h).
  void setBackground(const Vec3& bottom, const Vec3& top);
  // The background as set: {bottom, top}, equal for one colour.
  std::pair<Vec3, Vec3> background() const;

private:
  LodSettings lod() const;
  FeatureSettings features() const;
  void updateScalarBar(const Scene& scene);

  vtkRenderer* renderer_;
  std::vector<std::unique_ptr<ObjectView>> objects_;
  bool interacting_ = false;
  vtkIdType lodThreshold_ = kDefaultLodThreshold;
  vtkIdType lodBudget_ = kDefaultLodBudget;
  FeatureSettings features_;
  vtkSmartPointer<vtkCallbackCommand> afterRender_; // set while proxies are made in the background
  vtkSmartPointer<vtkPlane> clipPlane_;
  vtkSmartPointer<vtkPlaneCollection> clipPlanes_;
  vtkSmartPointer<vtkProperty> inside_;
  bool clipOn_ = false;
  double outlineSize_ = 1.0;
  std::unique_ptr<SectionPlaneOutline> outline_;
  std::unique_ptr<MeasurementActors> measurements_;
  std::optional<MeasureEnd> pending_;
  std::unique_ptr<ColorBar> colorBar_;
  std::unique_ptr<GroundGrid> grid_;
};

} // namespace qv
