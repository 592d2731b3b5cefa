// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One way of drawing a scene object in one view. A view keeps, per object, an
// ObjectView holding a list of these: the surface, the stand-ins a drag draws
// instead of a big surface (the level-of-detail proxy, the point sample) and
// the guides (normals, bounding box). The next kinds (the points of a point
// cloud, the cut face of a volume) are further ObjectRepresentations: the
// ObjectView makes them, and SceneRenderer needs no change to draw them.
// (Not DisplayStyle's Representation, the style a user picks for a surface.)
#include "scene/SceneObject.h"

#include <cstdint>
#include <vector>

class vtkMatrix4x4;
class vtkPlaneCollection;
class vtkPolyData;

namespace qv {

// How the view's copy of a surface names the mesh's vertices and faces.
struct SurfaceIds {
  // The copy's points past the object's vertices repeat these vertices
  // (normals split at creases: FeatureSurface.h); empty when none do.
  const std::vector<std::uint32_t>& copies;
  // The copy's cell c is face faces[c] (a threshold keeps some faces);
  // empty: every face, in order.
  const std::vector<std::uint32_t>& faces;
  // False when the copy is not made of the mesh's vertices and faces at all
  // (a volume's thresholded surface): then nothing maps back.
  bool meshIds = true;
};

// What a representation is told of its object when the object changes.
struct DrawState {
  const SceneObject& object;
  vtkPolyData* surface;    // this view's copy of the object's surface (ObjectView)
  vtkMatrix4x4* placement; // its world matrix times its preview
  SurfaceIds ids;
  // The feature edges to draw as lines, or null (View > Show Edges).
  vtkPolyData* featureEdges = nullptr;
  bool allEdges = false;  // every edge drawn on the surface
  double pointSize = 3.0; // pixels, of points drawn as points (View > Point Size)
};

class ObjectRepresentation {
public:
  ObjectRepresentation() = default;
  virtual ~ObjectRepresentation() = default;
  ObjectRepresentation(const ObjectRepresentation&) = delete;
  ObjectRepresentation& operator=(const ObjectRepresentation&) = delete;

  // Follows the object: makes its props on first need, places, shows or
  // hides them and takes the object's look.
  virtual void update(const DrawState& state) = 0;
  // The section plane's planes, or null when the plane is off or does not
  // cut this object.
  virtual void setClipping(vtkPlaneCollection* planes) = 0;
};

} // namespace qv
