#pragma once
// The objects on screen, in the order they were opened. No rendering here.
#include "inspect/Measurement.h"
#include "inspect/SectionPlane.h"
#include "scene/SceneObject.h"

#include <array>
#include <optional>
#include <vector>

namespace qv {

struct Bounds {
  Vec3 min{0.0};
  Vec3 max{0.0};
  bool valid = false;
  Vec3 center() const { return 0.5 * (min + max); }
  double radius() const { return 0.5 * glm::length(max - min); }
  void include(const Vec3& p);
  void include(const Bounds& b);
};

class Scene {
public:
  // Takes the mesh, makes its polydata, and gives it a name unique in the
  // scene ("bunny", "bunny (2)", ...). Returns the new object's index.
  std::size_t add(std::string name, std::string file, std::string format, PolyMesh mesh);
  // Takes the mesh without copying it (a loaded mesh: LoadedMesh::mesh).
  std::size_t add(std::string name, std::string file, std::string format,
                  std::shared_ptr<PolyMesh> mesh);
  // An object drawn before its mesh exists (scene/MeshBuild.h): the
  // polydata as given, the mesh empty until its build finishes.
  std::size_t addDrawn(std::string name, std::string file, std::string format,
                       vtkSmartPointer<vtkPolyData> polyData);
  void remove(std::size_t index);
  void clear();
  // Moves an object out of / back into the scene (undoable removal).
  std::unique_ptr<SceneObject> take(std::size_t index);
  std::size_t insert(std::size_t index, std::unique_ptr<SceneObject> object);

  std::size_t size() const { return objects_.size(); }
  bool empty() const { return objects_.empty(); }
  SceneObject& at(std::size_t i) { return *objects_.at(i); }
  const SceneObject& at(std::size_t i) const { return *objects_.at(i); }
  std::optional<std::size_t> find(const std::string& name) const;

  std::string uniqueName(const std::string& base) const;

  // World-space bounds of one object (its transform applied to its box
  // corners) and of all visible ones.
  Bounds objectBounds(std::size_t i) const;
  Bounds visibleBounds() const;

  // Looking inside (issue 18). The plane cuts every object; measurements
  // hold their ends in their objects' coordinates.
  SectionPlane section;
  std::vector<Measurement> measurements;
  // A measurement end in the world (its object drawn as matrix * preview),
  // unset when no object of that name is in the scene.
  std::optional<Vec3> worldPoint(const MeasureEnd& end) const;
  // The end for a world point on object i.
  MeasureEnd endAt(std::size_t i, const Vec3& world) const;
  // False when the plane is on and no vertex of a visible object it cuts
  // lies on its kept side, and no visible object is exempt: the view would
  // show nothing.
  bool sectionKeepsAnything() const;

private:
  std::vector<std::unique_ptr<SceneObject>> objects_;
};

// An object's local (untransformed) bounds: its mesh's, or its polydata's
// while the mesh is being built.
Bounds localBounds(const SceneObject& o);

} // namespace qv
