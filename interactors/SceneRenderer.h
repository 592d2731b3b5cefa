#pragma once
// Keeps one vtkActor per scene object in a renderer, with quatview's look:
// lit surfaces, a headlight, a soft gradient background. It also draws each
// object's optional normals and bounding box.
#include "scene/Scene.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <future>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

class vtkActor;
class vtkCallbackCommand;
class vtkMapper;
class vtkPolyDataMapper;
class vtkPlane;
class vtkPlaneCollection;
class vtkPolyData;
class vtkProp;
class vtkProperty;
class vtkRenderer;

namespace qv {

class ColorBar;
class MeasurementActors;
class SectionPlaneOutline;
class SurfaceColoring;

class SceneRenderer {
public:
  // At 800x600 on llvmpipe (2 cores, no MSAA) 1M triangles take ~76 ms a
  // frame and 200k well under 50 ms (tests/bench, orbit rows).
  static constexpr vtkIdType kDefaultLodThreshold = 400'000;
  static constexpr vtkIdType kDefaultLodBudget = 200'000;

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
  // What the object's mapper draws now: its polydata or its proxy.
  vtkPolyData* drawn(std::size_t index) const;

  // A ground grid under the visible objects: their world bounds' footprint
  // in the plane y = lowest y, 20 cells a side. It follows the objects on
  // sync() and counts for neither framing nor picking.
  void setGridVisible(bool on);
  bool gridVisible() const { return gridVisible_; }

  // The background: a vertical gradient from `bottom` to `top`, or one colour
  // when they are equal. quatview's default is kDefaultBackgroundBottom/Top
  // (scene/SceneLook.h).
  void setBackground(const Vec3& bottom, const Vec3& top);
  // The background as set: {bottom, top}, equal for one colour.
  std::pair<Vec3, Vec3> background() const;

private:
  struct Entry {
    ObjectId id = kNoObject;               // the object drawn (kNoObject: gone, or taken by a sync)
    vtkSmartPointer<vtkPolyData> polyData; // its surface as of its last update
    vtkSmartPointer<vtkActor> surface;
    vtkSmartPointer<vtkActor> normals; // made on first use
    vtkSmartPointer<vtkActor> bounds;
    vtkSmartPointer<vtkPolyData> proxy;
    vtkSmartPointer<vtkMapper> fullMapper;
    vtkSmartPointer<vtkPolyDataMapper> proxyMapper;
    vtkMTimeType proxyOf = 0; // the polydata's MTime the proxy was made from
    // Drawn by a drag while the proxy is still being made (makePointSample).
    vtkSmartPointer<vtkPolyDataMapper> sampleMapper;
    vtkMTimeType sampleOf = 0;
    // A proxy being made in the background, of the polydata at proxyBuildOf.
    std::shared_ptr<std::future<vtkSmartPointer<vtkPolyData>>> proxyBuild;
    vtkMTimeType proxyBuildOf = 0;
    bool clipped = true;       // the object's flag as of its last updateObject()
    bool insideShader = false; // back faces take the inside colour in the shader
    std::shared_ptr<SurfaceColoring> coloring;
  };
  Entry makeEntry(const SceneObject& o);
  void removeEntry(Entry& e);

  void showProxy(Entry& e, bool on);
  bool wantsProxy(const Entry& e) const;
  void startProxyBuild(Entry& e);
  void prepareProxy(Entry& e);
  void prepareProxies();
  void applyClip(Entry& e);
  void updateGrid();
  void updateScalarBar(const Scene& scene);

  vtkRenderer* renderer_;
  std::vector<Entry> entries_;
  bool interacting_ = false;
  bool gridVisible_ = false;
  vtkSmartPointer<vtkActor> grid_;
  vtkIdType lodThreshold_ = kDefaultLodThreshold;
  vtkIdType lodBudget_ = kDefaultLodBudget;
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
};

// Copies a GLM matrix into VTK's row-major vtkMatrix4x4 layout.
void toVtkMatrix(const Mat4& m, double out[16]);

} // namespace qv
