// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An object's free points drawn as points (issue 30): all vertices of a
// point cloud, the unused vertices of a file with vertex cells
// (points/FreePoints.h). Round sprites of the view's point size, lit,
// coloured as the surface is (its colouring's values on the same vertices,
// or the file's colours), clipped by the section plane. While a drag moves
// a cloud bigger than the budget, every k-th point of it is drawn instead.
// Picked by a point picker (SurfacePick.h), which snaps to the nearest one.
#include "ObjectRepresentation.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <cstdint>
#include <memory>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace qv {

class SurfaceColoring;

class PointCloudRepresentation : public ObjectRepresentation {
public:
  // `coloring` is the surface's, applied to the same vertices before this.
  PointCloudRepresentation(vtkRenderer* renderer, const SurfaceColoring& coloring);
  ~PointCloudRepresentation() override;

  void update(const DrawState& state) override;
  void setClipping(vtkPlaneCollection* planes) override;
  // While `dragging`, a cloud of more than `budget` points draws a sample.
  void setDragging(bool dragging, vtkIdType budget);

  // Null until the object has free points.
  vtkActor* actor() const { return actor_; }
  // The points drawn when still: ids of the object's vertices.
  const std::vector<std::uint32_t>& points() const { return points_; }
  // What the actor draws now: all the points or a drag's sample.
  vtkPolyData* drawn() const;

private:
  void colour(const DrawState& s, vtkPolyDataMapper* mapper);

  vtkRenderer* renderer_;
  const SurfaceColoring& coloring_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkPolyData> cloud_, sample_;
  vtkSmartPointer<vtkPolyDataMapper> full_, sampled_;
  std::vector<std::uint32_t> points_;
  vtkPolyData* surfaceOf_ = nullptr; // the surface copy the ids were found in
  vtkMTimeType surfaceAt_ = 0;
  vtkMTimeType pointDataAt_ = 0;
  Threshold threshold_; // the object's, as the points were kept by
  std::shared_ptr<const FieldArray> thresholdField_;
  vtkPlaneCollection* planes_ = nullptr;
};

} // namespace qv
