// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceRepresentation.h"

#include "SurfaceColoring.h"
#include "scene/SceneLook.h"
#include "vtkQuatviewSurfaceMapper.h"

#include <vtkActor.h>
#include <vtkMatrix4x4.h>
#include <vtkPlaneCollection.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>

#include <cstdio>
#include <string>

namespace qv {
namespace {

// How the inside of a cut is lit (the back-face property and the shader).
constexpr double kInsideAmbient = 0.25, kInsideDiffuse = 0.75;

// GLSL after VTK's colour code (the pre-replacement keeps its tag first):
// back faces take kSectionInsideColor, lit as the inside property is.
std::string insideColorShader() {
  char code[512];
  std::snprintf(code, sizeof code,
                "//VTK::Color::Impl\n"
                "  if (!gl_FrontFacing) {\n"
                "    ambientColor = %.4f * vec3(%.4f, %.4f, %.4f);\n"
                "    diffuseColor = %.4f * vec3(%.4f, %.4f, %.4f);\n"
                "    specularColor = vec3(0.0);\n"
                "  }\n",
                kInsideAmbient, kSectionInsideColor.x, kSectionInsideColor.y, kSectionInsideColor.z,
                kInsideDiffuse, kSectionInsideColor.x, kSectionInsideColor.y,
                kSectionInsideColor.z);
  return code;
}

} // namespace

vtkSmartPointer<vtkProperty> makeInsideProperty() {
  auto p = vtkSmartPointer<vtkProperty>::New();
  p->SetColor(kSectionInsideColor.x, kSectionInsideColor.y, kSectionInsideColor.z);
  p->SetAmbient(kInsideAmbient);
  p->SetDiffuse(kInsideDiffuse);
  p->SetSpecular(0.0);
  return p;
}

SurfaceRepresentation::SurfaceRepresentation(vtkRenderer* renderer, vtkPolyData* surface,
                                             bool colorsFromFile, vtkProperty* inside)
    : renderer_(renderer), inside_(inside), coloring_(std::make_unique<SurfaceColoring>()) {
  auto mapper = vtkSmartPointer<vtkQuatviewSurfaceMapper>::New();
  mapper->SetInputData(surface);
  mapper->SetScalarVisibility(colorsFromFile);
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper);
  full_ = mapper;
  vtkProperty* p = actor_->GetProperty();
  p->SetAmbient(0.08);
  p->SetDiffuse(0.85);
  p->SetSpecular(0.25);
  p->SetSpecularPower(30.0);
  renderer_->AddActor(actor_);
}

SurfaceRepresentation::~SurfaceRepresentation() {
  renderer_->RemoveActor(actor_);
}

void SurfaceRepresentation::forgetColoring() {
  coloring_->forget();
}

void SurfaceRepresentation::update(const DrawState& s) {
  const SceneObject& o = s.object;
  vtkProperty* p = actor_->GetProperty();
  actor_->SetUserMatrix(s.placement);
  actor_->SetVisibility(o.visible);
  p->SetColor(o.color.x, o.color.y, o.color.z);
  const DisplayStyle& style = o.display;
  p->SetInterpolation(style.flatShading ? VTK_FLAT : VTK_PHONG);
  p->SetRepresentation(style.representation == Representation::Wireframe ? VTK_WIREFRAME
                       : style.representation == Representation::Points  ? VTK_POINTS
                                                                         : VTK_SURFACE);
  p->SetEdgeVisibility(style.representation == Representation::SurfaceWithEdges || s.allEdges);
  p->SetEdgeColor(0.15, 0.15, 0.18);
  p->SetPointSize(3.0);
  const bool wasColored = coloring_->active();
  coloring_->apply(o, s.surface, s.ids, full_);
  // Coloured by a field, a surface facing the light shows the map's own
  // colour (ambient + diffuse = 1, no highlight washing it out), as in
  // ParaView; solid surfaces keep their highlight.
  const bool field = coloring_->active();
  p->SetAmbient(field ? 0.15 : 0.08);
  p->SetSpecular(field ? 0.0 : 0.25);
  barMayHaveChanged_ = wasColored != field || field;
}

void SurfaceRepresentation::setClipping(vtkPlaneCollection* planes) {
  // The mapper keeps what the plane function is >= 0 on: the normal's side.
  full_->SetClippingPlanes(planes);
  actor_->GetMapper()->SetClippingPlanes(planes);
  const bool on = planes != nullptr;
  actor_->SetBackfaceProperty(on ? inside_.Get() : nullptr);
  // A back face VTK colours from scalars (a field's colouring, a file's
  // colours) ignores the backface property: the inside of a cut took the
  // data's colours and could not be told from the outside (issue 27). The
  // fragment shader gives back faces the inside colour after VTK's colour
  // code, whatever it took the colour from.
  vtkShaderProperty* shader = actor_->GetShaderProperty();
  if (on != insideShader_) {
    if (on) {
      shader->AddFragmentShaderReplacement("//VTK::Color::Impl", true, insideColorShader(), false);
    } else {
      shader->ClearFragmentShaderReplacement("//VTK::Color::Impl", true);
    }
    insideShader_ = on;
  }
}

void SurfaceRepresentation::show(vtkMapper* mapper) {
  if (actor_->GetMapper() != mapper) {
    actor_->SetMapper(mapper);
  }
}

} // namespace qv
