// SPDX-License-Identifier: BSD-3-Clause
#include "SceneRenderer.h"

#include "ColorBar.h"
#include "GroundGrid.h"
#include "LevelOfDetail.h"
#include "MeasurementActors.h"
#include "PointCloudRepresentation.h"
#include "SectionPlaneOutline.h"
#include "SurfaceColoring.h"
#include "SurfaceRepresentation.h"
#include "math/Transforms.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace qv {

SceneRenderer::SceneRenderer(vtkRenderer* renderer)
    : renderer_(renderer), clipPlane_(vtkSmartPointer<vtkPlane>::New()),
      clipPlanes_(vtkSmartPointer<vtkPlaneCollection>::New()), inside_(makeInsideProperty()),
      outline_(std::make_unique<SectionPlaneOutline>(renderer)),
      measurements_(std::make_unique<MeasurementActors>(renderer)),
      colorBar_(std::make_unique<ColorBar>(renderer)),
      grid_(std::make_unique<GroundGrid>(renderer)) {
  clipPlanes_->AddItem(clipPlane_);
  setBackground(kDefaultBackgroundBottom, kDefaultBackgroundTop);
  renderer_->AutomaticLightCreationOn(); // VTK's default light is a headlight
}

SceneRenderer::~SceneRenderer() {
  setBackgroundProxies(false);
  objects_.clear(); // their actors first, then the grid's
  grid_.reset();
}

LodSettings SceneRenderer::lod() const {
  return {lodThreshold_, lodBudget_, afterRender_ != nullptr, kDefaultPointBudget};
}

std::vector<vtkProp*> SceneRenderer::pointActors() const {
  std::vector<vtkProp*> out;
  for (const auto& v : objects_) {
    if (vtkActor* a = v->pointsActor(); a && a->GetVisibility()) {
      out.push_back(a);
    }
  }
  return out;
}

FeatureSettings SceneRenderer::features() const {
  FeatureSettings f = features_;
  f.background = afterRender_ != nullptr;
  return f;
}

void SceneRenderer::setFeatures(const Scene* scene, double degrees, EdgeDisplay edges,
                                double pointSize) {
  if (degrees == features_.angle && edges == features_.edges && pointSize == features_.pointSize) {
    return;
  }
  features_.angle = degrees;
  features_.edges = edges;
  features_.pointSize = pointSize;
  if (scene != nullptr) {
    for (std::size_t i = 0; i < objects_.size() && i < scene->size(); ++i) {
      updateObject(*scene, i);
    }
  }
}

bool SceneRenderer::splitsPending() const {
  return std::any_of(objects_.begin(), objects_.end(),
                     [](const auto& v) { return v->splitPending(); });
}

bool SceneRenderer::takeReadySplits(const Scene& scene) {
  bool any = false;
  for (std::size_t i = 0; i < objects_.size() && i < scene.size(); ++i) {
    if (objects_[i]->id() == scene.at(i).id && objects_[i]->takeSplitIfReady()) {
      updateObject(scene, i);
      any = true;
    }
  }
  if (any) {
    setInteracting(interacting_); // a drag under way draws the new copy's stand-ins
  }
  return any;
}

vtkIdType SceneRenderer::sourceFace(std::size_t index, vtkIdType cell) const {
  return index < objects_.size() ? objects_[index]->sourceFace(cell) : cell;
}

vtkIdType SceneRenderer::sourcePoint(std::size_t index, vtkIdType id) const {
  return index < objects_.size() ? objects_[index]->sourcePoint(id) : id;
}

void SceneRenderer::sync(const Scene& scene) {
  // Objects are matched by id, so removing one keeps the others' actors.
  std::vector<std::unique_ptr<ObjectView>> next;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const SceneObject& o = scene.at(i);
    auto it = std::find_if(objects_.begin(), objects_.end(),
                           [&](const auto& v) { return v && v->id() == o.id; });
    next.push_back(it != objects_.end() ? std::move(*it)
                                        : std::make_unique<ObjectView>(renderer_, o, inside_));
  }
  objects_ = std::move(next); // the ones left behind take their actors with them
  for (std::size_t i = 0; i < scene.size(); ++i) {
    updateObject(scene, i);
  }
  grid_->update();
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
  for (auto& v : objects_) {
    v->setClipping(clipOn_ ? clipPlanes_.Get() : nullptr);
  }
  outline_->update(p, outlineSize_);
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
  grid_->setVisible(on);
}

bool SceneRenderer::gridVisible() const {
  return grid_->visible();
}

void SceneRenderer::updateObject(const Scene& scene, std::size_t index) {
  if (index >= objects_.size()) {
    return;
  }
  const SceneObject& o = scene.at(index);
  std::unique_ptr<ObjectView>& v = objects_[index];
  if (v->id() != o.id || v->source() != o.polyData) {
    // Another object at this place (before the next sync), or a new
    // polydata (a mesh built behind its first frame that differed from it,
    // a mirroring bake): a new view of it.
    v.reset(); // its actors go before the new ones come
    v = std::make_unique<ObjectView>(renderer_, o, inside_);
    v->setClipping(clipOn_ ? clipPlanes_.Get() : nullptr);
  }
  v->update(o, features());
  if (v->colorBarMayHaveChanged()) {
    updateScalarBar(scene);
  }
}

ColorBar& SceneRenderer::colorBar() const {
  return *colorBar_;
}

void SceneRenderer::updateScalarBar(const Scene& scene) {
  const SurfaceColoring* shown = nullptr;
  const SceneObject* object = nullptr;
  for (std::size_t i = 0; i < objects_.size() && i < scene.size(); ++i) {
    const SceneObject& o = scene.at(i);
    if (o.visible && o.coloring.scalarBar && objects_[i]->coloring().active()) {
      shown = &objects_[i]->coloring();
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
  return index < objects_.size() ? objects_[index]->actor() : nullptr;
}

int SceneRenderer::indexOf(vtkProp* prop) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i]->actor() == prop || (prop && objects_[i]->pointsActor() == prop)) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

std::size_t SceneRenderer::triangleCount() const {
  std::size_t n = 0;
  for (const auto& v : objects_) {
    if (v->visible()) {
      n += static_cast<std::size_t>(drawnTriangles(v->surface()));
    }
  }
  return n;
}

vtkPolyData* SceneRenderer::drawn(std::size_t index) const {
  return index < objects_.size() ? objects_[index]->drawn() : nullptr;
}

vtkPolyData* SceneRenderer::surface(std::size_t index) const {
  return index < objects_.size() ? objects_[index]->surface() : nullptr;
}

vtkPolyData* SceneRenderer::sectionCut(std::size_t index) const {
  return index < objects_.size() ? objects_[index]->sectionCut() : nullptr;
}

bool SceneRenderer::drawsSurface(std::size_t index) const {
  return index < objects_.size() && objects_[index]->drawn() == objects_[index]->surface();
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
    auto* r = static_cast<SceneRenderer*>(self);
    for (auto& v : r->objects_) {
      v->prepareProxy(r->lod());
    }
  });
  renderer_->AddObserver(vtkCommand::EndEvent, afterRender_);
}

bool SceneRenderer::proxyPending(std::size_t index) const {
  return index < objects_.size() && objects_[index]->proxyPending();
}

void SceneRenderer::setInteracting(bool on) {
  interacting_ = on;
  for (auto& v : objects_) {
    v->setDragging(on, lod());
  }
}

void SceneRenderer::setLodThreshold(vtkIdType triangles) {
  lodThreshold_ = std::max<vtkIdType>(triangles, 0);
  setInteracting(interacting_);
}

} // namespace qv
