#include "SceneRenderer.h"

#include "Transforms.h"

#include <vtkActor.h>
#include <algorithm>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace qv {

void toVtkMatrix(const Mat4& m, double out[16]) {
  const auto rows = toRowMajor(m);
  std::copy(rows.begin(), rows.end(), out);
}

SceneRenderer::SceneRenderer(vtkRenderer* renderer) : renderer_(renderer) {
  renderer_->GradientBackgroundOn();
  renderer_->SetBackground(0.16, 0.17, 0.20);
  renderer_->SetBackground2(0.38, 0.40, 0.46);
  renderer_->AutomaticLightCreationOn(); // VTK's default light is a headlight
}

SceneRenderer::~SceneRenderer() {
  for (auto& a : actors_) {
    renderer_->RemoveActor(a);
  }
}

void SceneRenderer::sync(const Scene& scene) {
  // Objects are matched by identity, so removing one keeps the others' actors.
  std::vector<vtkSmartPointer<vtkActor>> actors;
  std::vector<const SceneObject*> objects;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const SceneObject* o = &scene.at(i);
    vtkSmartPointer<vtkActor> a;
    for (std::size_t j = 0; j < objects_.size(); ++j) {
      if (objects_[j] == o) {
        a = actors_[j];
      }
    }
    if (!a) {
      auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
      mapper->SetInputData(o->polyData);
      mapper->SetScalarVisibility(o->colorsFromFile);
      a = vtkSmartPointer<vtkActor>::New();
      a->SetMapper(mapper);
      vtkProperty* p = a->GetProperty();
      p->SetInterpolationToPhong();
      p->SetAmbient(0.08);
      p->SetDiffuse(0.85);
      p->SetSpecular(0.25);
      p->SetSpecularPower(30.0);
      renderer_->AddActor(a);
    }
    actors.push_back(a);
    objects.push_back(o);
  }
  for (std::size_t j = 0; j < objects_.size(); ++j) {
    bool kept = false;
    for (const auto* o : objects) {
      kept = kept || (o == objects_[j]);
    }
    if (!kept) {
      renderer_->RemoveActor(actors_[j]);
    }
  }
  actors_ = std::move(actors);
  objects_ = std::move(objects);
  for (std::size_t i = 0; i < scene.size(); ++i) {
    updateObject(scene, i);
  }
}

void SceneRenderer::updateObject(const Scene& scene, std::size_t index) {
  if (index >= actors_.size()) {
    return;
  }
  const SceneObject& o = scene.at(index);
  vtkActor* a = actors_[index];
  double m[16];
  toVtkMatrix(o.matrix, m);
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  matrix->DeepCopy(m);
  a->SetUserMatrix(matrix);
  a->SetVisibility(o.visible);
  a->GetProperty()->SetColor(o.color.x, o.color.y, o.color.z);
}

vtkActor* SceneRenderer::actor(std::size_t index) const {
  return index < actors_.size() ? actors_[index].Get() : nullptr;
}

int SceneRenderer::indexOf(vtkProp* prop) const {
  for (std::size_t i = 0; i < actors_.size(); ++i) {
    if (actors_[i].Get() == prop) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

} // namespace qv
