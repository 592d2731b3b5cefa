// SPDX-License-Identifier: BSD-3-Clause
#include "scene/Scene.h"

#include "core/ObjectNames.h"
#include "math/Transforms.h"
#include "mesh/MeshBridge.h"

#include <vtkFloatArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>

namespace qv {

void Bounds::include(const Vec3& p) {
  if (!valid) {
    min = max = p;
    valid = true;
    return;
  }
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void Bounds::include(const Bounds& b) {
  if (b.valid) {
    include(b.min);
    include(b.max);
  }
}

namespace {

// The object's local points: its mesh's, or while that is built, the
// polydata's (the same values, float triples).
struct PointView {
  const float* data = nullptr;
  std::size_t count = 0;
};
PointView pointsOf(const SceneObject& o) {
  if (o.meshState() != MeshState::Built && o.polyData && o.polyData->GetPoints()) {
    auto* a = vtkFloatArray::SafeDownCast(o.polyData->GetPoints()->GetData());
    if (a && a->GetNumberOfTuples() > 0) {
      return {a->GetPointer(0), static_cast<std::size_t>(a->GetNumberOfTuples())};
    }
    return {};
  }
  if (!o.mesh || o.mesh->n_vertices() == 0) {
    return {};
  }
  return {o.mesh->points()[0].data(), o.mesh->n_vertices()};
}

} // namespace

Bounds localBounds(const SceneObject& o) {
  Bounds b;
  const PointView p = pointsOf(o);
  for (std::size_t i = 0; i < p.count; ++i) {
    b.include(Vec3(p.data[3 * i], p.data[3 * i + 1], p.data[3 * i + 2]));
  }
  return b;
}

Scene::Scene() = default;
Scene::~Scene() = default;

std::size_t Scene::observe(Observer observer) {
  observers_.emplace_back(nextToken_, std::move(observer));
  return nextToken_++;
}

void Scene::unobserve(std::size_t token) {
  observers_.erase(std::remove_if(observers_.begin(), observers_.end(),
                                  [token](const auto& o) { return o.first == token; }),
                   observers_.end());
}

void Scene::changed(SceneChange::Kind kind, ObjectId id) {
  const SceneChange change{kind, id};
  // A copy: an observer may add or remove observers.
  const auto observers = observers_;
  for (const auto& [token, observer] : observers) {
    observer(change);
  }
}

SceneObject* Scene::byId(ObjectId id) {
  const auto i = indexOf(id);
  return i ? objects_[*i].get() : nullptr;
}

std::optional<std::size_t> Scene::indexOf(ObjectId id) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i]->id == id) {
      return i;
    }
  }
  return std::nullopt;
}

std::size_t Scene::adopt(std::unique_ptr<SceneObject> object) {
  object->name = uniqueName(object->name);
  object->id = nextId_++;
  objects_.push_back(std::move(object));
  changed(SceneChange::Kind::Objects);
  return objects_.size() - 1;
}

std::size_t Scene::add(std::unique_ptr<SceneObject> object) {
  if (!object->polyData && object->mesh) {
    object->polyData = toPolyData(*object->mesh);
  }
  return adopt(std::move(object));
}

std::size_t Scene::add(std::string name, std::string file, std::string format, PolyMesh mesh) {
  // A generated mesh: the one copy OpenMesh's missing move constructor costs.
  return add(std::move(name), std::move(file), std::move(format), std::make_shared<PolyMesh>(mesh));
}

std::size_t Scene::add(std::string name, std::string file, std::string format,
                       std::shared_ptr<PolyMesh> mesh) {
  auto object = std::make_unique<SceneObject>();
  object->name = std::move(name);
  object->file = std::move(file);
  object->format = std::move(format);
  object->mesh = mesh ? std::move(mesh) : std::make_shared<PolyMesh>();
  object->polyData = toPolyData(*object->mesh);
  return adopt(std::move(object));
}

void Scene::remove(std::size_t index) {
  if (index < objects_.size()) {
    objects_.erase(objects_.begin() + static_cast<std::ptrdiff_t>(index));
    changed(SceneChange::Kind::Objects);
  }
}

void Scene::clear() {
  objects_.clear();
  dataTime_.reset();
  section_ = SectionPlane{};
  measurements_.clear();
  changed(SceneChange::Kind::Objects);
  changed(SceneChange::Kind::Section);
  changed(SceneChange::Kind::Measurements);
}

std::unique_ptr<SceneObject> Scene::take(std::size_t index) {
  if (index >= objects_.size()) {
    return nullptr;
  }
  std::unique_ptr<SceneObject> o = std::move(objects_[index]);
  objects_.erase(objects_.begin() + static_cast<std::ptrdiff_t>(index));
  changed(SceneChange::Kind::Objects);
  return o;
}

std::size_t Scene::insert(std::size_t index, std::unique_ptr<SceneObject> object) {
  index = std::min(index, objects_.size());
  objects_.insert(objects_.begin() + static_cast<std::ptrdiff_t>(index), std::move(object));
  changed(SceneChange::Kind::Objects);
  return index;
}

std::optional<std::size_t> Scene::find(const std::string& name) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i]->name == name) {
      return i;
    }
  }
  return std::nullopt;
}

void Scene::setMatrix(ObjectId id, const Mat4& matrix) {
  if (SceneObject* o = byId(id)) {
    o->matrix = matrix;
    changed(SceneChange::Kind::Placement, id);
  }
}

void Scene::setPreview(ObjectId id, const Mat4& preview) {
  if (SceneObject* o = byId(id)) {
    o->preview = preview;
    changed(SceneChange::Kind::Placement, id);
  }
}

void Scene::setVisible(ObjectId id, bool visible) {
  if (SceneObject* o = byId(id)) {
    o->visible = visible;
    changed(SceneChange::Kind::Look, id);
  }
}

void Scene::setColor(ObjectId id, const Vec3& color) {
  if (SceneObject* o = byId(id)) {
    o->color = color;
    changed(SceneChange::Kind::Look, id);
  }
}

void Scene::setDisplay(ObjectId id, const DisplayStyle& style) {
  if (SceneObject* o = byId(id)) {
    o->display = style;
    changed(SceneChange::Kind::Look, id);
  }
}

void Scene::setClipped(ObjectId id, bool clipped) {
  if (SceneObject* o = byId(id)) {
    o->clipped = clipped;
    changed(SceneChange::Kind::Look, id);
  }
}

void Scene::setName(ObjectId id, const std::string& name) {
  SceneObject* o = byId(id);
  if (o == nullptr) {
    return;
  }
  o->name = name;
  changed(SceneChange::Kind::Look, id);
  // The ends hold the id and stay on it; the lists that show them by name
  // (the measurements dock) are told.
  if (std::any_of(measurements_.begin(), measurements_.end(),
                  [id](const Measurement& m) { return m.a.object == id || m.b.object == id; })) {
    changed(SceneChange::Kind::Measurements);
  }
}

void Scene::setSection(const SectionPlane& plane) {
  section_ = plane;
  changed(SceneChange::Kind::Section);
}

void Scene::setMeasurements(std::vector<Measurement> measurements) {
  measurements_ = std::move(measurements);
  changed(SceneChange::Kind::Measurements);
}

std::string Scene::nameOf(ObjectId id) const {
  const auto i = indexOf(id);
  return i ? at(*i).name : std::string();
}

std::string Scene::uniqueName(const std::string& base) const {
  return uniqueSceneName(base, [this](const std::string& n) { return find(n).has_value(); });
}

Bounds Scene::objectBounds(std::size_t i) const {
  const SceneObject& o = at(i);
  const Bounds local = localBounds(o);
  Bounds world;
  if (!local.valid) {
    return world;
  }
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? local.max.x : local.min.x, (c & 2) ? local.max.y : local.min.y,
                      (c & 4) ? local.max.z : local.min.z);
    world.include(transformPoint(o.matrix, corner));
  }
  return world;
}

Bounds Scene::visibleBounds() const {
  Bounds b;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i]->visible) {
      b.include(objectBounds(i));
    }
  }
  return b;
}

std::optional<Vec3> Scene::worldPoint(const MeasureEnd& end) const {
  const auto i = indexOf(end.object);
  if (!i) {
    return std::nullopt;
  }
  const SceneObject& o = at(*i);
  return transformPoint(o.matrix * o.preview, end.point);
}

MeasureEnd Scene::endAt(std::size_t i, const Vec3& world) const {
  const SceneObject& o = at(i);
  return {o.id, transformPoint(inverseAffine(o.matrix * o.preview), world)};
}

bool Scene::sectionKeepsAnything() const {
  if (!section_.enabled) {
    return true;
  }
  for (const auto& o : objects_) {
    if (!o->visible) {
      continue;
    }
    const PointView p = pointsOf(*o);
    if (!o->clipped && p.count > 0) {
      return true; // drawn whole
    }
    const Mat4 m = o->matrix * o->preview;
    for (std::size_t i = 0; i < p.count; ++i) {
      const Vec3 v(p.data[3 * i], p.data[3 * i + 1], p.data[3 * i + 2]);
      if (signedDistance(section_, transformPoint(m, v)) >= 0.0) {
        return true; // the first kept vertex ends the search
      }
    }
  }
  return false;
}

} // namespace qv
