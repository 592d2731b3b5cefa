// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A guide drawn over an object in lines: its vertex normals (View > Show
// Normals) or its bounding box (View > Show Bounding Box), in the object's
// own coordinates so it turns with it. Made the first time the object's
// display style asks for it, hidden when it no longer does.
#include "ObjectRepresentation.h"

#include <vtkActor.h>
#include <vtkSmartPointer.h>

class vtkRenderer;

namespace qv {

class GuideRepresentation : public ObjectRepresentation {
public:
  enum class Kind { Normals, Bounds };
  GuideRepresentation(vtkRenderer* renderer, Kind kind);
  ~GuideRepresentation() override;

  void update(const DrawState& state) override;
  void setClipping(vtkPlaneCollection* planes) override;

private:
  bool wanted(const DisplayStyle& style) const;

  vtkRenderer* renderer_;
  Kind kind_;
  vtkSmartPointer<vtkActor> actor_;
  vtkPlaneCollection* planes_ = nullptr;
};

} // namespace qv
