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
// of the grid's arrays (a computed field lives on the surface only). A
// closed surface without a volume gets its cut capped instead: the loops
// the plane cuts from the surface, filled (vtkContourTriangulator), in the
// inside colour, so a cut of a closed mesh reads as a solid.
#include "ObjectRepresentation.h"

#include <vtkSmartPointer.h>

#include <memory>

class vtkActor;
class vtkContourTriangulator;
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

  // While a drag runs, the cap of a surface above `lodThreshold` triangles
  // is not made again each frame (a plane move costs ~75 ms at 1M and
  // ~360 ms at 5M triangles): it is hidden and made once the drag ends. A volume's cut is
  // fast enough to follow every frame (bench_section_cut).
  void setDragging(bool dragging, vtkIdType lodThreshold);

  vtkActor* actor() const { return actor_; }
  // The cut (or cap) as last made, in the volume's (or surface's) coordinates.
  vtkPolyData* cut() const;

private:
  void recut();
  // Whether the object's mesh is closed (a cap is then drawn).
  bool closedSurface();

  vtkRenderer* renderer_;
  const SurfaceColoring& coloring_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkCutter> cutter_;
  vtkSmartPointer<vtkContourTriangulator> cap_;
  vtkSmartPointer<vtkPlane> local_; // the section plane in the volume's coordinates
  vtkSmartPointer<vtkMatrix4x4> toWorld_;
  vtkDataSet* volume_ = nullptr;       // the object's (kept alive by the scene)
  vtkPolyData* surface_ = nullptr;     // the scene's surface (the cap cuts it)
  std::weak_ptr<PolyMesh> mesh_;       // the object's, as of the last update
  const PolyMesh* closedOf_ = nullptr; // the mesh `closed_` was found for
  bool closed_ = false;
  vtkPlane* plane_ = nullptr; // the section plane, in world coordinates (SceneRenderer's)
  bool visible_ = false;
  bool deferCap_ = false; // a drag runs over a big surface: no cap until it ends
  Coloring coloring_of_;
  bool pointField_ = true;
};

} // namespace qv
