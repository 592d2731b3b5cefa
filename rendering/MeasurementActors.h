// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How a view draws the scene's measurements: a line between the two ends,
// a dot at each, and a label at the middle with the name and the distance,
// all as overlays placed by world coordinates, so the surface never hides
// them (a line between two points of a tube runs through its inside).
// A measurement whose object is gone is not drawn. The first end of one
// being placed (m pressed once) shows as a dot. Labels are laid out before
// every frame so none covers another (two lines crossing at their middles):
// each takes the first place along its line, from the middle outwards, that
// is free.
#include "scene/Scene.h"

#include <vtkSmartPointer.h>

#include <array>
#include <optional>
#include <vector>

class vtkActor2D;
class vtkCallbackCommand;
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
  // A label's box in the view's pixels as last laid out: x0, y0, x1, y1.
  std::array<double, 4> labelBox(std::size_t i) const;
  void layoutLabels();

private:
  void clear();
  struct Label {
    vtkSmartPointer<vtkTextActor> actor;
    Vec3 a{0.0}, b{0.0}; // the line's ends in the world
    std::array<double, 4> box{};
  };

  vtkRenderer* renderer_;
  vtkSmartPointer<vtkActor2D> lines_;
  vtkSmartPointer<vtkActor2D> dots_;
  std::vector<Label> labels_;
  vtkSmartPointer<vtkCallbackCommand> beforeRender_;
};

} // namespace qv
