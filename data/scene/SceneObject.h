#pragma once
// One mesh in the scene: its geometry (OpenMesh), the polydata VTK draws, and
// its modelling transform.
#include "fields/Coloring.h"
#include "math/MathTypes.h"
#include "mesh/Mesh.h"
#include "scene/SceneLook.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <string>
#include <vector>

class vtkPolyData;

namespace qv {

class MeshBuild;

enum class Representation { Surface, Wireframe, SurfaceWithEdges, Points };

struct SceneObject {
  std::string name;
  std::string file; // empty for generated meshes
  std::string format;
  std::shared_ptr<PolyMesh> mesh;
  vtkSmartPointer<vtkPolyData> polyData;
  // Set while OpenMesh's mesh is built behind a first frame drawn from the
  // file's arrays (scene/MeshBuild.h): `mesh` is empty and `fields` not yet
  // known until finishMeshBuild(); polyData is the file's geometry.
  std::shared_ptr<MeshBuild> build;
  Mat4 matrix{1.0}; // world transform (row/column as GLM: column-major)
  bool visible = true;
  Vec3 color = kDefaultSurfaceColor;
  bool normalsFromFile = false;
  bool colorsFromFile = false;
  // How it is drawn.
  Representation representation = Representation::Surface;
  bool flatShading = false;
  bool showNormals = false;
  bool showBounds = false;
  bool clipped = true; // the section plane cuts it (Inspect > Cut Current Object)
  // Geometry previewed on the actor before it is baked into the vertices
  // (the transform dock's shear and scale): drawn as matrix * preview.
  Mat4 preview{1.0};
  // Everything applied into the vertices since loading, so Reset can undo it.
  Mat4 baked{1.0};
  // What loading reported (shown in the mesh-info dock, never hidden).
  std::vector<std::string> loadWarnings;
  // The sample shown at a start with no file: the first file the user opens
  // replaces it, as long as nothing was done to it (SceneDocument).
  bool placeholder = false;
  // The file's arrays, one tuple per vertex or face of `mesh`.
  FieldList fields;
  // Colouring by a field (inactive: `color`); colorField is the field it
  // names, resolved by setColoring() (scene/SceneColoring.h).
  Coloring coloring;
  std::shared_ptr<const FieldArray> colorField;
};

} // namespace qv
