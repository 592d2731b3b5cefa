// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One scene object as one view draws it: the view's own copy of the object's
// surface (points and cells shared with the scene, arrays its own, so a
// view's colouring never writes into the scene's data or another view's) and
// the list of representations drawn from it (ObjectRepresentation.h).
// SceneRenderer keeps one per object; which stand-in a drag draws is decided
// here.
#include "FeatureSurface.h"
#include "ObjectRepresentation.h"
#include "view/ViewOptions.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <memory>
#include <vector>

class vtkActor;
class vtkProperty;
class vtkRenderer;

namespace qv {

class LodProxyRepresentation;
class PointCloudRepresentation;
class PointSampleRepresentation;
class SectionCutRepresentation;
class SurfaceColoring;
class SurfaceRepresentation;

// How a view draws big surfaces while dragging (SceneRenderer's settings).
struct LodSettings {
  vtkIdType threshold = 0;   // triangles above which a proxy is drawn; 0: never
  vtkIdType budget = 0;      // the proxy's triangles, about
  bool background = false;   // proxies are made on a worker after a frame (the window's views)
  vtkIdType pointBudget = 0; // points a drag draws of a point cloud, about; 0: all
};

// How a view shades and outlines surfaces and draws points (SceneRenderer's
// settings, from ViewOptions): the feature angle normals are split at, the
// edges drawn, the size of points.
struct FeatureSettings {
  double angle = kDefaultFeatureAngle;
  EdgeDisplay edges = EdgeDisplay::None;
  double pointSize = kDefaultPointSize;
  bool background = false; // big surfaces are split on a worker (the window's views)
};

class ObjectView {
public:
  ObjectView(vtkRenderer* renderer, const SceneObject& object, vtkProperty* inside);
  ~ObjectView();
  ObjectView(const ObjectView&) = delete;
  ObjectView& operator=(const ObjectView&) = delete;

  ObjectId id() const { return id_; }
  // The scene's polydata this view draws a copy of.
  vtkPolyData* source() const { return source_; }
  // This view's copy of it: what the full surface draws, its normals split
  // at the feature angle (FeatureSurface.h).
  vtkPolyData* surface() const { return features_.surface(); }
  // The object's vertex drawn as point `id` of surface().
  vtkIdType sourcePoint(vtkIdType id) const { return features_.sourcePoint(id); }
  vtkIdType sourceFace(vtkIdType cell) const { return features_.sourceFace(cell); }

  // Follows the object (placement, look, colouring, guides); its polydata
  // must be source().
  void update(const SceneObject& object, const FeatureSettings& features);
  // A split made on a worker is drawn from now on: true when it was taken
  // (the caller updates the object again, its colouring takes the copies).
  bool takeSplitIfReady();
  bool splitPending() const { return features_.pending(); }
  // The section plane's planes (null: off); the object's own flag (as of
  // its last update) says whether they cut it.
  void setClipping(vtkPlaneCollection* planes);
  // While `dragging`, a surface above the threshold draws its proxy, or its
  // point sample until a proxy being made is ready.
  void setDragging(bool dragging, const LodSettings& lod);
  // Starts the proxy's worker if the surface wants a proxy and has none.
  void prepareProxy(const LodSettings& lod);
  bool proxyPending() const;

  vtkActor* actor() const;
  // The actor of its free points (PointCloudRepresentation), or null.
  vtkActor* pointsActor() const;
  // The solid section of a volume (null: none drawn, no volume or no plane).
  vtkPolyData* sectionCut() const;
  // What the actor's mapper draws now: the surface, its proxy or a sample.
  vtkPolyData* drawn() const;
  bool visible() const;
  const SurfaceColoring& coloring() const;
  // The last update may have changed what a colour bar shows.
  bool colorBarMayHaveChanged() const;

private:
  bool wantsProxy(const LodSettings& lod) const;
  void applyClipping();

  ObjectId id_;
  vtkSmartPointer<vtkPolyData> source_;
  FeatureSurface features_;
  bool clipped_ = true;
  vtkPlaneCollection* planes_ = nullptr;
  std::vector<std::unique_ptr<ObjectRepresentation>> representations_;
  SurfaceRepresentation* surfaceRep_;
  LodProxyRepresentation* proxy_;
  PointSampleRepresentation* sample_;
  SectionCutRepresentation* cut_;
  PointCloudRepresentation* points_;
};

} // namespace qv
