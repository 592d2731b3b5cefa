// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A ground grid under the visible objects (View > Grid): their world bounds'
// footprint in the plane y = lowest y, 20 cells a side. It counts for
// neither framing nor picking.
#include <vtkSmartPointer.h>

class vtkActor;
class vtkRenderer;

namespace qv {

class GroundGrid {
public:
  explicit GroundGrid(vtkRenderer* renderer);
  ~GroundGrid();
  GroundGrid(const GroundGrid&) = delete;
  GroundGrid& operator=(const GroundGrid&) = delete;

  void setVisible(bool on);
  bool visible() const { return visible_; }
  // Follows the renderer's visible props (call after they changed).
  void update();

private:
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkActor> actor_;
  bool visible_ = false;
};

} // namespace qv
