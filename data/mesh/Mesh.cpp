#include "mesh/Mesh.h"

namespace qv {

void computeNormals(PolyMesh& mesh) {
  if (!mesh.has_face_normals()) {
    mesh.request_face_normals();
  }
  if (!mesh.has_vertex_normals()) {
    mesh.request_vertex_normals();
  }
  mesh.update_normals();
}

} // namespace qv
