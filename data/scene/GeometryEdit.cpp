// SPDX-License-Identifier: BSD-3-Clause
#include "scene/GeometryEdit.h"

#include "math/Transforms.h"
#include "mesh/MeshBridge.h"
#include "mesh/MeshTransform.h"
#include "scene/SceneColoring.h"

#include <vtkPolyData.h>

#include <stdexcept>

namespace qv {
namespace {

template <typename T> std::vector<T> copyOf(const T* data, std::size_t n) {
  return n == 0 ? std::vector<T>{} : std::vector<T>(data, data + n);
}

// The drawn polydata after the mesh changed: the points (and normals) copied
// over when the faces are as they were, else a new one (the winding turned).
void redraw(SceneObject& o, bool facesChanged) {
  if (facesChanged) {
    o.polyData = toPolyData(*o.mesh);
  } else {
    updatePolyDataGeometry(*o.mesh, o.polyData);
  }
}

} // namespace

GeometryRecord bakeGeometry(Scene& scene, std::size_t index, const Mat4& x) {
  return bakeGeometry(scene, index, x, x * scene.at(index).baked);
}

GeometryRecord bakeGeometry(Scene& scene, std::size_t index, const Mat4& x,
                            const Mat4& bakedAfter) {
  SceneObject& o = scene.editable(index);
  if (o.meshState() != MeshState::Built) {
    throw std::logic_error("bakeGeometry: the mesh is not built");
  }
  if (o.series && o.series->sharesCachedMesh) {
    // The step shown is its cache's (scene/SceneTime.h): baked on a copy,
    // so the next time it is shown it is the file's and gets the bake once.
    o.mesh = std::make_shared<PolyMesh>(*o.mesh);
    o.polyData = toPolyData(*o.mesh);
    o.series->sharesCachedMesh = false;
  }
  PolyMesh& mesh = *o.mesh;
  GeometryRecord r;
  r.points = copyOf(mesh.points(), mesh.n_vertices());
  if (mesh.has_vertex_normals()) {
    r.vertexNormals = copyOf(mesh.vertex_normals(), mesh.n_vertices());
  }
  if (mesh.has_face_normals()) {
    r.faceNormals = mesh.property(mesh.face_normals_pph()).data_vector();
  }
  r.reversedFaces = glm::determinant(linearPart(x)) < 0.0;
  r.baked = o.baked;
  r.measurements = scene.measurements_;
  applyTransform(mesh, x); // points by x, normals by its inverse transpose; throws first
  o.baked = bakedAfter;
  for (Measurement& m : scene.measurements_) { // ends lie on the vertices: they move too
    for (MeasureEnd* end : {&m.a, &m.b}) {
      if (end->object == o.id) {
        end->point = transformPoint(x, end->point);
      }
    }
  }
  redraw(o, r.reversedFaces);
  scene.changed(SceneChange::Kind::Geometry, o.id);
  if (!r.measurements.empty()) {
    scene.changed(SceneChange::Kind::Measurements);
  }
  refreshColorField(scene, index); // curvature, quality, area of the new geometry
  return r;
}

void restoreGeometry(Scene& scene, std::size_t index, const GeometryRecord& before) {
  SceneObject& o = scene.editable(index);
  if (o.series) {
    // The step shown may not be the one baked (the data time moved since):
    // its geometry before is this step with the bake before, so the bake
    // since is taken back as a transform rather than by the points kept.
    const Mat4 back = before.baked * inverseGeneral(o.baked);
    if (o.series->sharesCachedMesh) {
      o.mesh = std::make_shared<PolyMesh>(*o.mesh);
      o.series->sharesCachedMesh = false;
    }
    applyTransform(*o.mesh, back);
    o.baked = before.baked;
    const bool measured = !scene.measurements_.empty() || !before.measurements.empty();
    scene.measurements_ = before.measurements;
    o.polyData = toPolyData(*o.mesh); // a new one: the cache's stays the file's
    scene.changed(SceneChange::Kind::Geometry, o.id);
    if (measured) {
      scene.changed(SceneChange::Kind::Measurements);
    }
    refreshColorField(scene, index);
    return;
  }
  PolyMesh& mesh = *o.mesh;
  if (before.points.size() != mesh.n_vertices()) {
    throw std::logic_error("restoreGeometry: the mesh is not the one that was baked");
  }
  if (before.reversedFaces) {
    mesh = withFacesReversed(mesh); // turned back: the winding as before the bake
  }
  auto& points = mesh.property(mesh.points_pph()).data_vector();
  std::copy(before.points.begin(), before.points.end(), points.begin());
  if (mesh.has_vertex_normals() && before.vertexNormals.size() == mesh.n_vertices()) {
    auto& n = mesh.property(mesh.vertex_normals_pph()).data_vector();
    std::copy(before.vertexNormals.begin(), before.vertexNormals.end(), n.begin());
  }
  if (mesh.has_face_normals() && before.faceNormals.size() == mesh.n_faces()) {
    auto& n = mesh.property(mesh.face_normals_pph()).data_vector();
    std::copy(before.faceNormals.begin(), before.faceNormals.end(), n.begin());
  }
  o.baked = before.baked;
  const bool measured = !scene.measurements_.empty() || !before.measurements.empty();
  scene.measurements_ = before.measurements;
  redraw(o, before.reversedFaces);
  scene.changed(SceneChange::Kind::Geometry, o.id);
  if (measured) {
    scene.changed(SceneChange::Kind::Measurements);
  }
  refreshColorField(scene, index);
}

} // namespace qv
