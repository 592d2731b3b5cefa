#include "scene/Scene.h"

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
  if (o.build && o.polyData && o.polyData->GetPoints()) {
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

std::size_t Scene::addDrawn(std::string name, std::string file, std::string format,
                            vtkSmartPointer<vtkPolyData> polyData) {
  auto object = std::make_unique<SceneObject>();
  object->name = uniqueName(name);
  object->file = std::move(file);
  object->format = std::move(format);
  object->mesh = std::make_shared<PolyMesh>();
  object->polyData = std::move(polyData);
  objects_.push_back(std::move(object));
  return objects_.size() - 1;
}

std::size_t Scene::add(std::string name, std::string file, std::string format, PolyMesh mesh) {
  // A generated mesh: the one copy OpenMesh's missing move constructor costs.
  return add(std::move(name), std::move(file), std::move(format), std::make_shared<PolyMesh>(mesh));
}

std::size_t Scene::add(std::string name, std::string file, std::string format,
                       std::shared_ptr<PolyMesh> mesh) {
  auto object = std::make_unique<SceneObject>();
  object->name = uniqueName(name);
  object->file = std::move(file);
  object->format = std::move(format);
  object->mesh = mesh ? std::move(mesh) : std::make_shared<PolyMesh>();
  object->polyData = toPolyData(*object->mesh);
  objects_.push_back(std::move(object));
  return objects_.size() - 1;
}

void Scene::remove(std::size_t index) {
  if (index < objects_.size()) {
    objects_.erase(objects_.begin() + static_cast<std::ptrdiff_t>(index));
  }
}

void Scene::clear() {
  objects_.clear();
  section = SectionPlane{};
  measurements.clear();
}

std::unique_ptr<SceneObject> Scene::take(std::size_t index) {
  if (index >= objects_.size()) {
    return nullptr;
  }
  std::unique_ptr<SceneObject> o = std::move(objects_[index]);
  objects_.erase(objects_.begin() + static_cast<std::ptrdiff_t>(index));
  return o;
}

std::size_t Scene::insert(std::size_t index, std::unique_ptr<SceneObject> object) {
  index = std::min(index, objects_.size());
  objects_.insert(objects_.begin() + static_cast<std::ptrdiff_t>(index), std::move(object));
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

std::string uniqueSceneName(const std::string& base,
                            const std::function<bool(const std::string&)>& taken) {
  const std::string stem = base.empty() ? std::string("mesh") : base;
  std::string name = stem;
  for (int n = 2; taken(name); ++n) {
    name = stem + " (" + std::to_string(n) + ")";
  }
  return name;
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
  const auto i = find(end.object);
  if (!i) {
    return std::nullopt;
  }
  const SceneObject& o = at(*i);
  return transformPoint(o.matrix * o.preview, end.point);
}

MeasureEnd Scene::endAt(std::size_t i, const Vec3& world) const {
  const SceneObject& o = at(i);
  return {o.name, transformPoint(inverseAffine(o.matrix * o.preview), world)};
}

bool Scene::sectionKeepsAnything() const {
  if (!section.enabled) {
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
      if (signedDistance(section, transformPoint(m, v)) >= 0.0) {
        return true; // the first kept vertex ends the search
      }
    }
  }
  return false;
}

} // namespace qv
