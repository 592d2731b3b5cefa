// SPDX-License-Identifier: BSD-3-Clause
#include "ObjectView.h"

#include "EdgeLinesRepresentation.h"
#include "GuideRepresentation.h"
#include "LevelOfDetail.h"
#include "LodProxyRepresentation.h"
#include "PointCloudRepresentation.h"
#include "PointSampleRepresentation.h"
#include "SectionCutRepresentation.h"
#include "SurfaceColoring.h"
#include "SurfaceRepresentation.h"
#include "VtkMatrix.h"

#include <vtkActor.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>

#include <algorithm>

namespace qv {

ObjectView::ObjectView(vtkRenderer* renderer, const SceneObject& o, vtkProperty* inside)
    : id_(o.id), source_(o.polyData) {
  features_.update(o, kSmoothFeatureAngle, false); // as the scene has it
  auto surface = std::make_unique<SurfaceRepresentation>(renderer, features_.surface(),
                                                         o.colorsFromFile, inside);
  auto proxy = std::make_unique<LodProxyRepresentation>();
  auto sample = std::make_unique<PointSampleRepresentation>();
  surfaceRep_ = surface.get();
  proxy_ = proxy.get();
  sample_ = sample.get();
  representations_.push_back(std::move(surface));
  representations_.push_back(std::move(proxy));
  representations_.push_back(std::move(sample));
  // After the surface: it colours by the surface's transfer function.
  auto cut = std::make_unique<SectionCutRepresentation>(renderer, surfaceRep_->coloring());
  cut_ = cut.get();
  representations_.push_back(std::move(cut));
  auto points = std::make_unique<PointCloudRepresentation>(renderer, surfaceRep_->coloring());
  points_ = points.get();
  representations_.push_back(std::move(points));
  representations_.push_back(
      std::make_unique<GuideRepresentation>(renderer, GuideRepresentation::Kind::Normals));
  representations_.push_back(
      std::make_unique<GuideRepresentation>(renderer, GuideRepresentation::Kind::Bounds));
  representations_.push_back(std::make_unique<EdgeLinesRepresentation>(renderer));
}

ObjectView::~ObjectView() = default;

void ObjectView::update(const SceneObject& o, const FeatureSettings& f) {
  if (features_.update(o, f.angle, f.background)) {
    // A new copy (the scene changed the surface, a bake moved its points,
    // or another angle): the colouring takes its values again.
    surfaceRep_->forgetColoring();
  }
  double m[16];
  toVtkMatrix(o.matrix * o.preview, m);
  auto placement = vtkSmartPointer<vtkMatrix4x4>::New();
  placement->DeepCopy(m);
  clipped_ = o.clipped;
  const DrawState state{o,
                        surface(),
                        placement,
                        {features_.copies(), features_.faces(), features_.meshIds()},
                        f.edges == EdgeDisplay::Feature ? features_.featureEdges() : nullptr,
                        f.edges == EdgeDisplay::All,
                        f.pointSize};
  for (auto& r : representations_) {
    r->update(state);
  }
  applyClipping();
}

bool ObjectView::takeSplitIfReady() {
  if (!features_.takeIfReady()) {
    return false;
  }
  surfaceRep_->forgetColoring();
  return true;
}

void ObjectView::setClipping(vtkPlaneCollection* planes) {
  planes_ = planes;
  applyClipping();
}

void ObjectView::applyClipping() {
  vtkPlaneCollection* planes = clipped_ ? planes_ : nullptr;
  for (auto& r : representations_) {
    r->setClipping(planes);
  }
}

bool ObjectView::wantsProxy(const LodSettings& lod) const {
  return lod.threshold > 0 && visible() && drawnTriangles(surface()) > lod.threshold;
}

void ObjectView::prepareProxy(const LodSettings& lod) {
  // Not of the smooth copy a split on its way replaces.
  if (wantsProxy(lod) && !features_.pending()) {
    proxy_->prepare(surface(), surfaceRep_->coloring(), lod.budget);
  }
}

bool ObjectView::proxyPending() const {
  return proxy_->pending();
}

void ObjectView::setDragging(bool dragging, const LodSettings& lod) {
  cut_->setDragging(dragging, lod.threshold);
  points_->setDragging(dragging, lod.threshold > 0 ? lod.pointBudget : 0);
  bool on = dragging && wantsProxy(lod);
  bool sample = false; // the point sample, while the proxy is made
  if (on && !proxy_->freshFor(surface()) && proxy_->buildingFor(surface())) {
    // Made in the background: taken when ready; until then this drag draws
    // a point sample rather than wait (or draw full frames).
    if (!proxy_->takeIfReady()) {
      on = false;
      sample = true;
    }
  } else if (on && !proxy_->freshFor(surface()) && lod.background) {
    // Used from a later drag; but not of the smooth copy a split on its way
    // replaces (a first drag right after opening a 5M-triangle mesh spent
    // 0.2 s here copying what the split then threw away).
    if (!features_.pending()) {
      proxy_->prepare(surface(), surfaceRep_->coloring(), lod.budget);
    }
    on = false;
    sample = true;
  }
  if (on && !proxy_->freshFor(surface())) {
    proxy_->make(surface(), surfaceRep_->coloring(), lod.budget);
  }
  // A quarter of the proxy's budget: llvmpipe draws a point as a quad.
  vtkMapper* sampleMapper = sample ? sample_->mapperFor(surface(), lod.budget / 4) : nullptr;
  vtkMapper* proxyMapper = proxy_->mapper(surfaceRep_->coloring());
  // The mappers (full, proxy, point sample) are swapped on the actor: each
  // keeps its uploaded buffers, so the frame after a release does not upload
  // the full mesh again.
  applyClipping();
  surfaceRep_->show(on ? proxyMapper : sample ? sampleMapper : surfaceRep_->fullMapper());
}

vtkActor* ObjectView::actor() const {
  return surfaceRep_->actor();
}

vtkActor* ObjectView::pointsActor() const {
  return points_->actor();
}

vtkPolyData* ObjectView::sectionCut() const {
  return cut_->actor()->GetVisibility() ? cut_->cut() : nullptr;
}

vtkPolyData* ObjectView::drawn() const {
  return vtkPolyData::SafeDownCast(surfaceRep_->actor()->GetMapper()->GetInput());
}

bool ObjectView::visible() const {
  return surfaceRep_->actor()->GetVisibility() != 0;
}

const SurfaceColoring& ObjectView::coloring() const {
  return surfaceRep_->coloring();
}

bool ObjectView::colorBarMayHaveChanged() const {
  return surfaceRep_->colorBarMayHaveChanged();
}

} // namespace qv
