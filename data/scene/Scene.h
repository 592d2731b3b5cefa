// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The scene: its objects in the order they were opened, the section plane
// and the measurements. Every change goes through the edits below (and the
// scene/ functions that colour, bake and finish builds), each of which tells
// the observers what changed; the window's SceneDocument wraps them in undo
// steps and turns the notes into Qt signals, batch mode calls them directly.
// No rendering here.
#include "inspect/Measurement.h"
#include "inspect/SectionPlane.h"
#include "scene/SceneObject.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace qv {

struct BuildFinish;
struct GeometryRecord;

struct Bounds {
  Vec3 min{0.0};
  Vec3 max{0.0};
  bool valid = false;
  Vec3 center() const { return 0.5 * (min + max); }
  double radius() const { return 0.5 * glm::length(max - min); }
  void include(const Vec3& p);
  void include(const Bounds& b);
};

// What an edit changed, for the observers.
struct SceneChange {
  enum class Kind {
    Objects,      // objects added, removed or put back
    Placement,    // an object's matrix or preview (it moved, or a shear is previewed)
    Look,         // its visibility, colour, display style, name or clipping
    Coloring,     // its colouring or the field it is coloured by
    Geometry,     // its vertices (a bake, its undo)
    MeshBuilt,    // its halfedge mesh came (drawn from a new polydata when it differed)
    Section,      // the section plane
    Measurements, // the list of measurements
    Time,         // the data time (a series object then also reports Geometry)
  };
  Kind kind;
  ObjectId object = kNoObject; // for the kinds about one object
};

class Scene {
public:
  Scene();
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Observers are told of every change, in the order they were added.
  using Observer = std::function<void(const SceneChange&)>;
  std::size_t observe(Observer observer); // a token for unobserve
  void unobserve(std::size_t token);

  // Adds an object with a name unique in the scene ("bunny", "bunny (2)",
  // ...) and a new id; returns its index. A mesh is taken without copying
  // (a loaded mesh: LoadedMesh::mesh) and drawn from its polydata.
  std::size_t add(std::string name, std::string file, std::string format, PolyMesh mesh);
  std::size_t add(std::string name, std::string file, std::string format,
                  std::shared_ptr<PolyMesh> mesh);
  // An object made elsewhere (a loaded file with its arrays; scene/MeshBuild.h:
  // drawn before its mesh is built), drawn from its mesh when it brings no
  // polydata.
  std::size_t add(std::unique_ptr<SceneObject> object);
  void remove(std::size_t index);
  void clear(); // the objects, the plane and the measurements
  // Moves an object out of / back into the scene (undoable removal); it
  // keeps its id.
  std::unique_ptr<SceneObject> take(std::size_t index);
  std::size_t insert(std::size_t index, std::unique_ptr<SceneObject> object);

  std::size_t size() const { return objects_.size(); }
  bool empty() const { return objects_.empty(); }
  const SceneObject& at(std::size_t i) const { return *objects_.at(i); }
  std::optional<std::size_t> indexOf(ObjectId id) const;
  std::optional<std::size_t> find(const std::string& name) const;
  // The object's name, or "" for an id no object has.
  std::string nameOf(ObjectId id) const;
  std::string uniqueName(const std::string& base) const;

  // Edits of object `id`; an id no object has changes nothing.
  void setMatrix(ObjectId id, const Mat4& matrix);
  void setPreview(ObjectId id, const Mat4& preview);
  void setVisible(ObjectId id, bool visible);
  void setColor(ObjectId id, const Vec3& color);
  void setDisplay(ObjectId id, const DisplayStyle& style);
  void setClipped(ObjectId id, bool clipped);
  // Key frames and measurement ends hold the id: they keep the object.
  void setName(ObjectId id, const std::string& name);

  // Looking inside (issue 18). The plane cuts every object; measurements
  // hold their ends in their objects' coordinates.
  const SectionPlane& section() const { return section_; }
  void setSection(const SectionPlane& plane);
  const std::vector<Measurement>& measurements() const { return measurements_; }
  void setMeasurements(std::vector<Measurement> measurements);

  // World-space bounds of one object (its transform applied to its box
  // corners) and of all visible ones.
  Bounds objectBounds(std::size_t i) const;
  Bounds visibleBounds() const;
  // A measurement end in the world (its object drawn as matrix * preview),
  // unset when its object is not in the scene.
  std::optional<Vec3> worldPoint(const MeasureEnd& end) const;
  // The end for a world point on object i.
  MeasureEnd endAt(std::size_t i, const Vec3& world) const;
  // False when the plane is on and no vertex of a visible object it cuts
  // lies on its kept side, and no visible object is exempt: the view would
  // show nothing.
  bool sectionKeepsAnything() const;

  // The data time the series objects show (scene/SceneTime.h); unset until
  // one is set.
  std::optional<double> dataTime() const { return dataTime_; }

private:
  // The scene's own edits that live beside it, in scene/: colouring
  // (SceneColoring.h), bakes (GeometryEdit.h), finished builds (MeshBuild.h).
  friend std::string setColoring(Scene& scene, std::size_t index, const Coloring& coloring);
  friend void refreshColorField(Scene& scene, std::size_t index);
  friend std::string setThreshold(Scene& scene, std::size_t index, const Threshold& threshold);
  friend GeometryRecord bakeGeometry(Scene& scene, std::size_t index, const Mat4& x,
                                     const Mat4& bakedAfter);
  friend void restoreGeometry(Scene& scene, std::size_t index, const GeometryRecord& before);
  friend BuildFinish finishMeshBuild(Scene& scene, std::size_t index);
  friend std::vector<std::string> showStep(Scene& scene, std::size_t index, std::size_t step,
                                           std::shared_ptr<const StepData> data);
  friend void setSceneDataTime(Scene& scene, double time);
  friend std::vector<std::string> followArrays(Scene& scene, std::size_t index,
                                               const std::string& file);
  friend std::vector<std::string> reloadObject(Scene& scene, std::size_t index);
  SceneObject& editable(std::size_t index) { return *objects_.at(index); }
  void changed(SceneChange::Kind kind, ObjectId id = kNoObject);

  SceneObject* byId(ObjectId id);
  std::size_t adopt(std::unique_ptr<SceneObject> object);

  std::vector<std::unique_ptr<SceneObject>> objects_;
  SectionPlane section_;
  std::vector<Measurement> measurements_;
  std::optional<double> dataTime_;
  ObjectId nextId_ = 1;
  std::vector<std::pair<std::size_t, Observer>> observers_;
  std::size_t nextToken_ = 1;
};

// An object's local (untransformed) bounds: its mesh's, or its polydata's
// while the mesh is being built.
Bounds localBounds(const SceneObject& o);

} // namespace qv
