#pragma once
// How a view draws the scene's measurements: a line between the two ends,
// a dot at each, and a label at the middle with the name and the distance,
// all as overlays placed by world coordinates, so the surface never hides
// them (a line between two points of a tube runs through its inside).
// A measurement whose object is gone is not drawn. The first end of one
// being placed (m pressed once) shows as a dot.
#include "scene/Scene.h"

#include <vtkSmartPointer.h>

#include <optional>
#include <vector>

class vtkActor2D;
class vtkTextActor;
class vtkRenderer;

namespace qv {

class MeasurementActors {
public:
  explicit MeasurementActors(vtkRenderer* renderer);
  ~MeasurementActors();
  MeasurementActors(const MeasurementActors&) = delete;
  MeasurementActors& operator=(const MeasurementActors&) = delete;

  // Matches the drawing to the scene's measurements and `pending` (world).
  void sync(const Scene& scene, const std::optional<Vec3>& pending);
  // Labels drawn (for tests).
  std::size_t labelCount() const { return labels_.size(); }

private:
  void clear();

  vtkRenderer* renderer_;
  vtkSmartPointer<vtkActor2D> lines_;
  vtkSmartPointer<vtkActor2D> dots_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
};

} // namespace qv
