// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An object's surface in one view: one actor, lit as quatview lights
// surfaces, coloured by the object's colour or, through this view's
// SurfaceColoring, by a field. Cut by the section plane, its back faces take
// the inside colour. While a drag draws a stand-in (LodProxyRepresentation,
// PointSampleRepresentation) the actor shows the stand-in's mapper instead
// of its own: the actor, and so picking, stays the same.
#include "ObjectRepresentation.h"

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkSmartPointer.h>

#include <memory>

class vtkProperty;
class vtkRenderer;

namespace qv {

class SurfaceColoring;

// The back-face property of cut surfaces: kSectionInsideColor, lit softly.
vtkSmartPointer<vtkProperty> makeInsideProperty();

class SurfaceRepresentation : public ObjectRepresentation {
public:
  // `inside` is the back-face property of cut surfaces, shared by a view's
  // objects.
  SurfaceRepresentation(vtkRenderer* renderer, vtkPolyData* surface, bool colorsFromFile,
                        vtkProperty* inside);
  ~SurfaceRepresentation() override;

  void update(const DrawState& state) override;
  void setClipping(vtkPlaneCollection* planes) override;

  vtkActor* actor() const { return actor_; }
  vtkMapper* fullMapper() const { return full_; }
  const SurfaceColoring& coloring() const { return *coloring_; }
  // The view's copy of the surface was made again (its arrays replaced).
  void forgetColoring();
  // The last update turned a colouring on or off or may have changed one:
  // the view's colour bar is worth a look.
  bool colorBarMayHaveChanged() const { return barMayHaveChanged_; }
  // What the actor draws: the full surface's mapper or a stand-in's.
  void show(vtkMapper* mapper);

private:
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkMapper> full_;
  vtkSmartPointer<vtkProperty> inside_;
  std::unique_ptr<SurfaceColoring> coloring_;
  bool insideShader_ = false; // back faces take the inside colour in the shader
  bool barMayHaveChanged_ = false;
};

} // namespace qv
