// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The solid section of a volume (issue 30): where the section plane cuts an
// object that keeps its 3-D cells (SceneObject::volume), the plane's cut
// through those cells is drawn beside the clipped outer surface, so the cut
// looks like ParaView's Clip of the grid rather than the inside of an empty
// skin. VTK's vtkCutter makes it (for linear cells its threaded
// vtk3DLinearGridPlaneCutter): point arrays interpolated across each cut
// cell, cell arrays carried per cut cell, coloured through the surface's own
// transfer function, or in the inside colour when the colouring is not one
// of the grid's arrays (a computed field lives on the surface only).
#include "ObjectRepresentation.h"

#include <vtkSmartPointer.h>

class vtkActor;
class vtkCutter;
class vtkPlane;
class vtkPolyDataMapper;
class vtkRenderer;

namespace qv {

class SurfaceColoring;

class SectionCutRepresentation : public ObjectRepresentation {
public:
  // `coloring` is the surface's (SurfaceRepresentation), applied before this
  // one's update in the ObjectView's order.
  SectionCutRepresentation(vtkRenderer* renderer, const SurfaceColoring& coloring);
  ~SectionCutRepresentation() override;

  void update(const DrawState& state) override;
  void setClipping(vtkPlaneCollection* planes) override;

  vtkActor* actor() const { return actor_; }
  // The cut as last made (empty when nothing is cut), in the volume's coordinates.
  vtkPolyData* cut() const;

private:
  void recut();

  vtkRenderer* renderer_;
  const SurfaceColoring& coloring_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkCutter> cutter_;
  vtkSmartPointer<vtkPlane> local_; // the section plane in the volume's coordinates
  vtkSmartPointer<vtkMatrix4x4> toWorld_;
  vtkDataSet* volume_ = nullptr; // the object's (kept alive by the scene)
  vtkPlane* plane_ = nullptr;    // the section plane, in world coordinates (SceneRenderer's)
  bool visible_ = false;
  Coloring coloring_of_;
  bool pointField_ = true;
};

} // namespace qv
