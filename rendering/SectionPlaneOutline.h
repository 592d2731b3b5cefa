// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How a view shows the section plane: a square outline through its origin
// with a short stroke along the normal (the side that is kept), yellow while
// picked. It keeps the plane's turn about its normal, which the plane value
// does not hold, so a picked plane's square turns with the mouse instead of
// snapping back to the shortest rotation from +z.
#include "inspect/SectionPlane.h"

#include <vtkSmartPointer.h>

class vtkActor;
class vtkPoints;
class vtkRenderer;

namespace qv {

class SectionPlaneOutline {
public:
  explicit SectionPlaneOutline(vtkRenderer* renderer);
  ~SectionPlaneOutline();
  SectionPlaneOutline(const SectionPlaneOutline&) = delete;
  SectionPlaneOutline& operator=(const SectionPlaneOutline&) = delete;

  // Shows `plane` (hidden when it is off) as a square `size` wide. A normal
  // other than the kept spin's image of +z resets the spin (9.4).
  void update(const SectionPlane& plane, double size);
  void setPicked(bool picked);
  // Frame exports draw the cut, not the handle that moves it.
  void setHidden(bool hidden);
  // The frame object mode moves: the spin about the origin.
  Mat4 frame() const;
  // After a manipulation: the frame's rotation becomes the spin.
  void setSpin(const Quat& spin) { spin_ = spin; }

  // Whether display point (x, y) lies within `pixels` of the drawn square.
  bool near(vtkRenderer* renderer, int x, int y, double pixels = 8.0) const;
  bool visible() const;

private:
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkPoints> points_;
  SectionPlane plane_;
  Quat spin_{1.0, 0.0, 0.0, 0.0};
  double size_ = 1.0;
  bool hidden_ = false;
};

} // namespace qv
