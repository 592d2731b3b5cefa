// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An object's feature edges drawn as dark lines over its surface (View >
// Show Edges > Feature Edges, --edges feature): the creases sharper than the
// feature angle, its open boundaries and non-manifold edges, as ParaView's
// Feature Edges filter draws them. Hidden when the view draws no edges.
#include "ObjectRepresentation.h"

#include <vtkActor.h>
#include <vtkSmartPointer.h>

class vtkPolyDataMapper;
class vtkRenderer;

namespace qv {

class EdgeLinesRepresentation : public ObjectRepresentation {
public:
  explicit EdgeLinesRepresentation(vtkRenderer* renderer);
  ~EdgeLinesRepresentation() override;

  void update(const DrawState& state) override;
  void setClipping(vtkPlaneCollection* planes) override;

  vtkActor* actor() const { return actor_; }

private:
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
  vtkPlaneCollection* planes_ = nullptr;
};

} // namespace qv
