#pragma once
// Keeps one vtkActor per scene object in a renderer, with quatview's look:
// lit surfaces, a headlight, a soft gradient background. It also draws each
// object's optional normals and bounding box.
#include "Scene.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkActor;
class vtkProp;
class vtkRenderer;

namespace qv {

class SceneRenderer {
public:
  explicit SceneRenderer(vtkRenderer* renderer);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Adds, removes or refreshes actors so they match the scene.
  void sync(const Scene& scene);
  // Refreshes one object's transform, visibility, colour and display style.
  void updateObject(const Scene& scene, std::size_t index);

  vtkActor* actor(std::size_t index) const;
  // The scene index of a picked prop, or -1.
  int indexOf(vtkProp* prop) const;
  vtkRenderer* renderer() const { return renderer_; }
  // Triangles drawn (quads count two), for the status bar.
  std::size_t triangleCount() const;

private:
  struct Entry {
    const SceneObject* object = nullptr;
    vtkSmartPointer<vtkActor> surface;
    vtkSmartPointer<vtkActor> normals; // made on first use
    vtkSmartPointer<vtkActor> bounds;
  };
  Entry makeEntry(const SceneObject& o);
  void removeEntry(Entry& e);

  vtkRenderer* renderer_;
  std::vector<Entry> entries_;
};

// Copies a GLM matrix into VTK's row-major vtkMatrix4x4 layout.
void toVtkMatrix(const Mat4& m, double out[16]);

} // namespace qv
