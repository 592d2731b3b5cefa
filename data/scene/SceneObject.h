// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One object in the scene: its id and names, the pieces of geometry it is
// made of, how it is placed and drawn, and the arrays it carries. Read it
// anywhere; change it only through Scene's edits (scene/Scene.h), which tell
// the views.
#include "core/ObjectId.h"
#include "fields/Coloring.h"
#include "fields/Threshold.h"
#include "math/MathTypes.h"
#include "mesh/Mesh.h"
#include "scene/SceneLook.h"
#include "series/SeriesTrack.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class vtkDataSet;
class vtkPolyData;

namespace qv {

class MeshBuild;

// The format of the shape quatview makes itself (the trefoil knot a start
// with no file shows): a session file lists such an object as that shape.
inline constexpr const char* kGeneratedFormat = "generated";

enum class Representation { Surface, Wireframe, SurfaceWithEdges, Points };

// How an object is drawn (View > Display Style).
struct DisplayStyle {
  Representation representation = Representation::Surface;
  bool flatShading = false;
  bool showNormals = false;
  bool showBounds = false;
  bool operator==(const DisplayStyle& o) const {
    return representation == o.representation && flatShading == o.flatShading &&
           showNormals == o.showNormals && showBounds == o.showBounds;
  }
  bool operator!=(const DisplayStyle& o) const { return !(*this == o); }
};

// Where an object's halfedge mesh is: it has none (nothing needed one yet),
// it is being built behind a first frame drawn from the file's arrays, or it
// is there.
enum class MeshState { None, Building, Built };

struct SceneObject {
  ObjectId id = kNoObject;
  std::string name;
  std::string file; // empty for generated meshes
  std::string format;

  // Geometry, each piece optional. `polyData` is the surface drawn (from
  // the file's arrays at first, or from the mesh). `mesh` is OpenMesh's
  // halfedge mesh: null while `build` makes it on a worker thread
  // (scene/MeshBuild.h), which statistics, computed fields, a bake and a
  // save wait for. `volume` is a volume file's 3-D cells, in the file's
  // coordinates (what the baked matrix moved the mesh from): the section
  // plane cuts through it. A point set is the next piece.
  std::shared_ptr<PolyMesh> mesh;
  vtkSmartPointer<vtkPolyData> polyData;
  vtkSmartPointer<vtkDataSet> volume;
  std::shared_ptr<MeshBuild> build;
  // Free points (vertices no face uses) are drawn as points when there are
  // no faces (a point cloud) or the file made them vertex cells (VTK Verts:
  // points/FreePoints.h).
  bool vertexCells = false;
  // A time series (series/SeriesTrack.h): the geometry and arrays above are
  // the step shown, and the scene's data time picks it (scene/SceneTime.h).
  // Null for a file of one time.
  std::shared_ptr<SeriesTrack> series;
  MeshState meshState() const {
    return build ? MeshState::Building : mesh ? MeshState::Built : MeshState::None;
  }

  Mat4 matrix{1.0}; // world transform (row/column as GLM: column-major)
  bool visible = true;
  Vec3 color = kDefaultSurfaceColor;
  bool normalsFromFile = false;
  bool colorsFromFile = false;
  DisplayStyle display;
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
  // Only the cells whose value of a field is in a range are drawn (inactive:
  // all); thresholdField is the field, resolved by setThreshold()
  // (scene/SceneThreshold.h).
  Threshold threshold;
  std::shared_ptr<const FieldArray> thresholdField;
};

} // namespace qv
