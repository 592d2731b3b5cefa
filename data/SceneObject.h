#pragma once
// One mesh in the scene: its geometry (OpenMesh), the polydata VTK draws, and
// its modelling transform.
#include "MathTypes.h"
#include "Mesh.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <string>

class vtkPolyData;

namespace qv {

struct SceneObject {
  std::string name;
  std::string file; // empty for generated meshes
  std::string format;
  std::shared_ptr<PolyMesh> mesh;
  vtkSmartPointer<vtkPolyData> polyData;
  Mat4 matrix{1.0}; // world transform (row/column as GLM: column-major)
  bool visible = true;
  Vec3 color{0.78, 0.80, 0.86};
  bool normalsFromFile = false;
  bool colorsFromFile = false;
};

} // namespace qv
