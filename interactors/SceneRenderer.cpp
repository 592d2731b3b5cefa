#include "SceneRenderer.h"

#include "ColorBar.h"
#include "LevelOfDetail.h"
#include "MeasurementActors.h"
#include "SectionPlaneOutline.h"
#include "SurfaceColoring.h"
#include "math/Transforms.h"
#include "vtkQuatviewSurfaceMapper.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkHedgeHog.h>
#include <vtkMaskPoints.h>
#include <vtkMatrix4x4.h>
#include <vtkOutlineFilter.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace qv {
namespace {
constexpr double kInsideAmbient = 0.25, kInsideDiffuse = 0.75;

vtkSmartPointer<vtkActor> lineActor(vtkAlgorithm* source, double r, double g, double b) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(mapper);
  a->PickableOff();
  a->GetProperty()->SetColor(r, g, b);
  a->GetProperty()->LightingOff();
  return a;
}
} // namespace

// GLSL after VTK's colour code (the pre-replacement keeps its tag first):
// back faces take kSectionInsideColor, lit as the inside_ property is.
static std::string insideColorShader() {
  char code[512];
  std::snprintf(code, sizeof code,
                "//VTK::Color::Impl\n"
                "  if (!gl_FrontFacing) {\n"
                "    ambientColor = %.4f * vec3(%.4f, %.4f, %.4f);\n"
                "    diffuseColor = %.4f * vec3(%.4f, %.4f, %.4f);\n"
                "    specularColor = vec3(0.0);\n"
                "  }\n",
                kInsideAmbient, kSectionInsideColor.x, kSectionInsideColor.y, kSectionInsideColor.z,
                kInsideDiffuse, kSectionInsideColor.x, kSectionInsideColor.y,
                kSectionInsideColor.z);
  return code;
}

void toVtkMatrix(const Mat4& m, double out[16]) {
  const auto rows = toRowMajor(m);
  std::copy(rows.begin(), rows.end(), out);
}

SceneRenderer::SceneRenderer(vtkRenderer* renderer)
    : renderer_(renderer), clipPlane_(vtkSmartPointer<vtkPlane>::New()),
      clipPlanes_(vtkSmartPointer<vtkPlaneCollection>::New()),
      inside_(vtkSmartPointer<vtkProperty>::New()),
      outline_(std::make_unique<SectionPlaneOutline>(renderer)),
      measurements_(std::make_unique<MeasurementActors>(renderer)),
      colorBar_(std::make_unique<ColorBar>(renderer)) {
  clipPlanes_->AddItem(clipPlane_);
  inside_->SetColor(kSectionInsideColor.x, kSectionInsideColor.y, kSectionInsideColor.z);
  inside_->SetAmbient(kInsideAmbient);
  inside_->SetDiffuse(kInsideDiffuse);
  inside_->SetSpecular(0.0);
  setBackground(kDefaultBackgroundBottom, kDefaultBackgroundTop);
  renderer_->AutomaticLightCreationOn(); // VTK's default light is a headlight
}

SceneRenderer::~SceneRenderer() {
  setBackgroundProxies(false);
  for (auto& e : entries_) {
    removeEntry(e);
  }
  if (grid_) {
    renderer_->RemoveActor(grid_);
  }
}

SceneRenderer::Entry SceneRenderer::makeEntry(const SceneObject& o) {
  Entry e;
  e.id = o.id;
  e.polyData = o.polyData;
  auto mapper = vtkSmartPointer<vtkQuatviewSurfaceMapper>::New();
  mapper->SetInputData(o.polyData);
  mapper->SetScalarVisibility(o.colorsFromFile);
  e.surface = vtkSmartPointer<vtkActor>::New();
  e.surface->SetMapper(mapper);
  e.fullMapper = mapper;
  e.coloring = std::make_shared<SurfaceColoring>();
  vtkProperty* p = e.surface->GetProperty();
  p->SetAmbient(0.08);
  p->SetDiffuse(0.85);
  p->SetSpecular(0.25);
  p->SetSpecularPower(30.0);
  renderer_->AddActor(e.surface);
  return e;
}

void SceneRenderer::removeEntry(Entry& e) {
  for (vtkActor* a : {e.surface.Get(), e.normals.Get(), e.bounds.Get()}) {
    if (a) {
      renderer_->RemoveActor(a);
    }
  }
}

void SceneRenderer::sync(const Scene& scene) {
  // Objects are matched by id, so removing one keeps the others' actors.
  std::vector<Entry> next;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const SceneObject& o = scene.at(i);
    auto it = std::find_if(entries_.begin(), entries_.end(),
                           [&](const Entry& e) { return e.id == o.id; });
    if (it != entries_.end()) {
      next.push_back(*it);
      it->id = kNoObject; // taken
    } else {
      next.push_back(makeEntry(o));
    }
  }
  for (auto& e : entries_) {
    if (e.id != kNoObject) {
      removeEntry(e);
    }
  }
  entries_ = std::move(next);
  for (std::size_t i = 0; i < scene.size(); ++i) {
    updateObject(scene, i);
  }
  updateGrid();
  updateScalarBar(scene);
  // The outline's size follows the objects at a sync, not while the plane
  // moves (a square that grew and shrank under the mouse would look unsteady).
  const Bounds b = scene.visibleBounds();
  outlineSize_ = b.valid ? std::max(2.2 * b.radius(), 1e-9) : 1.0;
  updateSection(scene);
  updateMeasurements(scene);
}

void SceneRenderer::updateSection(const Scene& scene) {
  const SectionPlane& p = scene.section();
  clipOn_ = p.enabled;
  clipPlane_->SetOrigin(p.origin.x, p.origin.y, p.origin.z);
  clipPlane_->SetNormal(p.normal.x, p.normal.y, p.normal.z);
  clipPlane_->Modified();
  for (auto& e : entries_) {
    applyClip(e);
  }
  outline_->update(p, outlineSize_);
}

void SceneRenderer::applyClip(Entry& e) {
  // The mapper keeps what the plane function is >= 0 on: the normal's side.
  // e.clipped, the object's flag as of its last update (the object itself
  // may be gone until the next sync()).
  const bool on = clipOn_ && e.clipped;
  vtkPlaneCollection* planes = on ? clipPlanes_.Get() : nullptr;
  for (vtkActor* a : {e.surface.Get(), e.normals.Get(), e.bounds.Get()}) {
    if (a && a->GetMapper()) {
      a->GetMapper()->SetClippingPlanes(planes);
    }
  }
  for (vtkMapper* m : {e.fullMapper.Get(), static_cast<vtkMapper*>(e.proxyMapper.Get()),
                       static_cast<vtkMapper*>(e.sampleMapper.Get())}) {
    if (m) {
      m->SetClippingPlanes(planes);
    }
  }
  e.surface->SetBackfaceProperty(on ? inside_.Get() : nullptr);
  // A back face VTK colours from scalars (a field's colouring, a file's
  // colours) ignores the backface property: the inside of a cut took the
  // data's colours and could not be told from the outside (issue 27). The
  // fragment shader gives back faces the inside colour after VTK's colour
  // code, whatever it took the colour from.
  vtkShaderProperty* shader = e.surface->GetShaderProperty();
  if (on != e.insideShader) {
    if (on) {
      shader->AddFragmentShaderReplacement("//VTK::Color::Impl", true, insideColorShader(), false);
    } else {
      shader->ClearFragmentShaderReplacement("//VTK::Color::Impl", true);
    }
    e.insideShader = on;
  }
}

void SceneRenderer::updateMeasurements(const Scene& scene) {
  measurements_->sync(scene, pending_ ? scene.worldPoint(*pending_) : std::nullopt);
}

void SceneRenderer::setBackground(const Vec3& bottom, const Vec3& top) {
  renderer_->SetGradientBackground(bottom != top);
  renderer_->SetBackground(bottom.x, bottom.y, bottom.z);
  renderer_->SetBackground2(top.x, top.y, top.z);
}

std::pair<Vec3, Vec3> SceneRenderer::background() const {
  const double* b = renderer_->GetBackground();
  const double* t = renderer_->GetGradientBackground() ? renderer_->GetBackground2() : b;
  return {Vec3(b[0], b[1], b[2]), Vec3(t[0], t[1], t[2])};
}

void SceneRenderer::setGridVisible(bool on) {
  gridVisible_ = on;
  updateGrid();
}

void SceneRenderer::updateGrid() {
  if (!grid_) {
    auto plane = vtkSmartPointer<vtkPlaneSource>::New();
    plane->SetResolution(20, 20);
    grid_ = lineActor(plane, 0.55, 0.57, 0.62);
    grid_->GetProperty()->SetRepresentationToWireframe();
    grid_->GetProperty()->SetOpacity(0.6);
    grid_->UseBoundsOff(); // not part of "frame all" nor of the clipping range
    renderer_->AddActor(grid_);
  }
  grid_->SetVisibility(0);
  double b[6];
  renderer_->ComputeVisiblePropBounds(b);
  if (!gridVisible_ || !(b[0] <= b[1])) {
    return; // hidden, or nothing to stand on
  }
  // Exactly the objects' footprint: inside their bounds, so the clipping
  // range (which ignores the grid, like framing does) never cuts it.
  const double pad = 1e-6 * std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4], 1.0});
  auto* plane = vtkPlaneSource::SafeDownCast(grid_->GetMapper()->GetInputAlgorithm());
  plane->SetOrigin(b[0], b[2], b[4]);
  plane->SetPoint1(std::max(b[1], b[0] + pad), b[2], b[4]);
  plane->SetPoint2(b[0], b[2], std::max(b[5], b[4] + pad));
  grid_->SetVisibility(1);
}

void SceneRenderer::updateObject(const Scene& scene, std::size_t index) {
  if (index >= entries_.size()) {
    return;
  }
  const SceneObject& o = scene.at(index);
  Entry& e = entries_[index];
  if (e.id != o.id || e.polyData != o.polyData) {
    // Another object at this place (before the next sync), or a new
    // polydata (a mesh built behind its first frame that differed from it,
    // a mirroring bake): new actors, since the normals and bounds pipelines
    // and the colouring hold the old one.
    removeEntry(e);
    e = makeEntry(o);
  }
  double m[16];
  toVtkMatrix(o.matrix * o.preview, m);
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  matrix->DeepCopy(m);
  vtkProperty* p = e.surface->GetProperty();
  e.clipped = o.clipped;
  e.surface->SetUserMatrix(matrix);
  e.surface->SetVisibility(o.visible);
  p->SetColor(o.color.x, o.color.y, o.color.z);
  const DisplayStyle& style = o.display;
  p->SetInterpolation(style.flatShading ? VTK_FLAT : VTK_PHONG);
  p->SetRepresentation(style.representation == Representation::Wireframe ? VTK_WIREFRAME
                       : style.representation == Representation::Points  ? VTK_POINTS
                                                                         : VTK_SURFACE);
  p->SetEdgeVisibility(style.representation == Representation::SurfaceWithEdges);
  p->SetEdgeColor(0.15, 0.15, 0.18);
  p->SetPointSize(3.0);
  const bool wasColored = e.coloring->active();
  e.coloring->apply(o, e.fullMapper);
  // Coloured by a field, a surface facing the light shows the map's own
  // colour (ambient + diffuse = 1, no highlight washing it out), as in
  // ParaView; solid surfaces keep their highlight.
  const bool field = e.coloring->active();
  p->SetAmbient(field ? 0.15 : 0.08);
  p->SetSpecular(field ? 0.0 : 0.25);
  if (wasColored != e.coloring->active() || e.coloring->active()) {
    updateScalarBar(scene);
  }

  if (o.display.showNormals && !e.normals && o.polyData->GetPointData()) {
    // At most ~20k arrows, so a big mesh stays interactive.
    auto mask = vtkSmartPointer<vtkMaskPoints>::New();
    mask->SetInputData(o.polyData);
    mask->SetMaximumNumberOfPoints(20000);
    mask->RandomModeOff();
    mask->SetOnRatio(std::max<vtkIdType>(1, o.polyData->GetNumberOfPoints() / 20000));
    auto hedgehog = vtkSmartPointer<vtkHedgeHog>::New();
    hedgehog->SetInputConnection(mask->GetOutputPort());
    hedgehog->SetVectorModeToUseNormal();
    double b[6];
    o.polyData->GetBounds(b);
    hedgehog->SetScaleFactor(0.03 * std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-12}));
    e.normals = lineActor(hedgehog, 0.3, 0.9, 0.4);
    renderer_->AddActor(e.normals);
  }
  if (o.display.showBounds && !e.bounds) {
    auto outline = vtkSmartPointer<vtkOutlineFilter>::New();
    outline->SetInputData(o.polyData);
    e.bounds = lineActor(outline, 0.9, 0.9, 0.9);
    renderer_->AddActor(e.bounds);
  }
  if (e.normals) {
    e.normals->SetUserMatrix(matrix);
    e.normals->SetVisibility(o.visible && o.display.showNormals);
  }
  if (e.bounds) {
    e.bounds->SetUserMatrix(matrix);
    e.bounds->SetVisibility(o.visible && o.display.showBounds);
  }
  applyClip(e);
}

ColorBar& SceneRenderer::colorBar() const {
  return *colorBar_;
}

void SceneRenderer::updateScalarBar(const Scene& scene) {
  const SurfaceColoring* shown = nullptr;
  const SceneObject* object = nullptr;
  for (std::size_t i = 0; i < entries_.size() && i < scene.size(); ++i) {
    const SceneObject& o = scene.at(i);
    if (o.visible && o.coloring.scalarBar && entries_[i].coloring->active()) {
      shown = entries_[i].coloring.get();
      object = &o;
      break;
    }
  }
  if (shown == nullptr) {
    colorBar_->hide();
    return;
  }
  ColorBar::Content c;
  c.title =
      colorBarTitle(object->coloring, object->colorField ? object->colorField->components : 1);
  c.scale = shown->scale();
  c.colors = shown->transferFunction();
  c.nanSwatch = shown->hasNonFinite(); // the NaN swatch only when there are such values
  colorBar_->show(std::move(c));
}

vtkActor* SceneRenderer::actor(std::size_t index) const {
  return index < entries_.size() ? entries_[index].surface.Get() : nullptr;
}

int SceneRenderer::indexOf(vtkProp* prop) const {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].surface.Get() == prop) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

std::size_t SceneRenderer::triangleCount() const {
  std::size_t n = 0;
  for (const auto& e : entries_) {
    if (e.id != kNoObject && e.surface->GetVisibility()) {
      n += static_cast<std::size_t>(drawnTriangles(e.polyData));
    }
  }
  return n;
}

vtkPolyData* SceneRenderer::drawn(std::size_t index) const {
  if (index >= entries_.size()) {
    return nullptr;
  }
  return vtkPolyData::SafeDownCast(entries_[index].surface->GetMapper()->GetInput());
}

bool SceneRenderer::wantsProxy(const Entry& e) const {
  return e.id != kNoObject && lodThreshold_ > 0 && e.surface->GetVisibility() &&
         drawnTriangles(e.polyData) > lodThreshold_;
}

void SceneRenderer::startProxyBuild(Entry& e) {
  vtkPolyData* full = e.polyData;
  const bool colored = e.coloring->active();
  // The worker gets a copy: VTK's lazily built caches (bounds, cell links,
  // traversal state) would otherwise be written by two threads. A plain
  // mesh's points and polygons as flat arrays (LodSource); a coloured one,
  // or one with double points, as a deep copy of what its proxy is made of.
  auto flat = std::make_shared<const LodSource>(colored ? LodSource{} : lodSourceOf(full));
  vtkSmartPointer<vtkPolyData> source;
  if (flat->empty()) {
    vtkSmartPointer<vtkPolyData> from =
        colored ? e.coloring->proxySource(full) : vtkSmartPointer<vtkPolyData>(full);
    source = vtkSmartPointer<vtkPolyData>::New();
    source->DeepCopy(from);
  }
  const vtkIdType budget = lodBudget_;
  e.proxyBuildOf = full->GetMTime();
  e.proxyBuild = std::make_shared<std::future<vtkSmartPointer<vtkPolyData>>>(
      std::async(std::launch::async, [flat, source, budget, colored] {
        return source ? makeLodProxy(source, budget, colored) : makeLodProxy(*flat, budget);
      }));
}

void SceneRenderer::prepareProxy(Entry& e) {
  const vtkMTimeType now = e.polyData->GetMTime();
  if (e.proxy && e.proxyOf == now) {
    return;
  }
  if (e.proxyBuild) {
    if (e.proxyBuildOf == now) {
      return; // on its way
    }
    if (e.proxyBuild->wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      return; // a stale one still running: dropping it now would wait for it
    }
    e.proxyBuild.reset();
  }
  startProxyBuild(e);
}

void SceneRenderer::prepareProxies() {
  for (auto& e : entries_) {
    if (wantsProxy(e)) {
      prepareProxy(e);
    }
  }
}

void SceneRenderer::setBackgroundProxies(bool on) {
  if (on == (afterRender_ != nullptr)) {
    return;
  }
  if (!on) {
    renderer_->RemoveObserver(afterRender_);
    afterRender_ = nullptr;
    return;
  }
  afterRender_ = vtkSmartPointer<vtkCallbackCommand>::New();
  afterRender_->SetClientData(this);
  afterRender_->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<SceneRenderer*>(self)->prepareProxies();
  });
  renderer_->AddObserver(vtkCommand::EndEvent, afterRender_);
}

bool SceneRenderer::proxyPending(std::size_t index) const {
  return index < entries_.size() && entries_[index].proxyBuild != nullptr;
}

void SceneRenderer::showProxy(Entry& e, bool on) {
  vtkPolyData* full = e.polyData;
  on = on && wantsProxy(e);
  bool sample = false; // the point sample, while the proxy is made
  if (on && (!e.proxy || e.proxyOf != full->GetMTime()) && e.proxyBuild &&
      e.proxyBuildOf == full->GetMTime()) {
    // Made in the background: taken when ready; until then this drag draws
    // a point sample rather than wait (or draw full frames).
    if (e.proxyBuild->wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      e.proxy = e.proxyBuild->get();
      e.proxyOf = e.proxyBuildOf;
      e.proxyBuild.reset();
      if (!e.proxyMapper) {
        e.proxyMapper = vtkSmartPointer<vtkQuatviewSurfaceMapper>::New();
      }
      e.proxyMapper->SetInputData(e.proxy);
    } else {
      on = false;
      sample = true;
    }
  } else if (on && (!e.proxy || e.proxyOf != full->GetMTime()) && afterRender_) {
    prepareProxy(e); // stale or none: made behind, used from a later drag
    on = false;
    sample = true;
  }
  if (sample && (!e.sampleMapper || e.sampleOf != full->GetMTime())) {
    if (!e.sampleMapper) {
      e.sampleMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
      e.sampleMapper->ScalarVisibilityOff(); // the surface's colour, for half a second
    }
    // A quarter of the proxy's budget: llvmpipe draws a point as a quad.
    e.sampleMapper->SetInputData(makePointSample(full, lodBudget_ / 4));
    e.sampleOf = full->GetMTime();
  }
  if (on && (!e.proxy || e.proxyOf != full->GetMTime())) {
    // After a bake, or a new colouring (its values are on `full`), the old
    // proxy is stale; a coloured one carries the values as cell data.
    const bool colored = e.coloring->active();
    e.proxy =
        makeLodProxy(colored ? e.coloring->proxySource(full).Get() : full, lodBudget_, colored);
    e.proxyOf = full->GetMTime();
    if (!e.proxyMapper) {
      e.proxyMapper = vtkSmartPointer<vtkQuatviewSurfaceMapper>::New();
    }
    e.proxyMapper->SetInputData(e.proxy);
  }
  if (e.proxyMapper) {
    e.coloring->applyToProxy(e.proxyMapper);
  }
  if (!e.fullMapper) {
    e.fullMapper = e.surface->GetMapper();
  }
  // The mappers (full, proxy, point sample) are swapped on the actor: each
  // keeps its uploaded buffers, so the frame after a release does not upload
  // the full mesh again.
  applyClip(e);
  vtkMapper* want = on       ? static_cast<vtkMapper*>(e.proxyMapper)
                    : sample ? static_cast<vtkMapper*>(e.sampleMapper)
                             : e.fullMapper.Get();
  if (e.surface->GetMapper() != want) {
    e.surface->SetMapper(want);
  }
}

void SceneRenderer::setInteracting(bool on) {
  interacting_ = on;
  for (auto& e : entries_) {
    if (e.id != kNoObject) {
      showProxy(e, on);
    }
  }
}

void SceneRenderer::setLodThreshold(vtkIdType triangles) {
  lodThreshold_ = std::max<vtkIdType>(triangles, 0);
  setInteracting(interacting_);
}

} // namespace qv
