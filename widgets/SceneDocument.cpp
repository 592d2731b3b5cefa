#include "SceneDocument.h"

#include "SceneEditCommand.h"
#include "math/Transforms.h"
#include "mesh/MeshBridge.h"
#include "mesh/MeshTransform.h"
#include "mesh/Primitives.h"
#include "meshio/MeshLoadError.h"
#include "scene/GeometryEdit.h"
#include "scene/SceneColoring.h"

#include <vtkPolyData.h>

#include <QFileInfo>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <memory>
#include <optional>
#include <utility>

namespace qv {

SceneDocument::SceneDocument(QObject* parent)
    : QObject(parent), undo_(new QUndoStack(this)), buildPoll_(new QTimer(this)) {
  // A build takes a few hundred ms: looked at every 20 ms, its mesh is in
  // within a frame or two of being ready.
  buildPoll_->setInterval(20);
  connect(buildPoll_, &QTimer::timeout, this, &SceneDocument::pollBuilds);
}

void SceneDocument::watchBuilds() {
  for (std::size_t i = 0; i < scene_.size(); ++i) {
    if (meshBuildPending(scene_.at(i))) {
      buildPoll_->start();
      return;
    }
  }
  buildPoll_->stop();
}

void SceneDocument::pollBuilds() {
  for (std::size_t i = 0; i < scene_.size(); ++i) {
    const SceneObject& o = scene_.at(i);
    if (meshBuildPending(o) && o.build->ready()) {
      finishBuild(i);
      break; // the indices may have changed; the rest on the next tick
    }
  }
  watchBuilds();
}

bool SceneDocument::meshReady(std::size_t index) const {
  return index >= scene_.size() || !meshBuildPending(scene_.at(index));
}

bool SceneDocument::ensureMesh(std::size_t index) {
  return meshReady(index) || finishBuild(index);
}

bool SceneDocument::ensureAllMeshes() {
  bool ok = true;
  for (std::size_t i = scene_.size(); i-- > 0;) {
    ok = ensureMesh(i) && ok;
  }
  return ok;
}

bool SceneDocument::finishBuild(std::size_t index) {
  BuildFinish f;
  try {
    f = finishMeshBuild(scene_, index);
  } catch (const std::exception& e) { // MeshLoadError: names the file
    // Nothing half-loaded stays: the object goes, and with it the Open step
    // whose undo would count it.
    scene_.remove(index);
    undo_->clear();
    emit objectsChanged();
    emit buildFailed(QString::fromStdString(e.what()));
    watchBuilds();
    return false;
  }
  if (f.finished) {
    emit meshBuilt(static_cast<int>(index), f.polyDataReplaced);
    if (!f.warnings.empty()) {
      const QString file = QFileInfo(QString::fromStdString(scene_.at(index).file)).fileName();
      QStringList lines;
      for (const auto& w : f.warnings) {
        lines << QStringLiteral("%1: %2").arg(file, QString::fromStdString(w));
      }
      emit warnings(lines);
    }
  }
  watchBuilds();
  return true;
}

SceneDocument::~SceneDocument() = default;

QStringList SceneDocument::openFiles(const QStringList& files, bool undoable) {
  QStringList errors;
  LoadedMeshList loaded;
  for (const QString& file : files) {
    try {
      loaded.push_back(openMesh(file.toStdString()));
    } catch (const MeshLoadError& e) {
      errors << QString::fromStdString(e.what());
    }
  }
  addLoaded(std::move(loaded), {}, undoable);
  return errors;
}

void SceneDocument::clearScene() {
  undo_->clear();
  scene_.clear();
  emit objectsChanged();
}

void SceneDocument::addLoaded(LoadedMeshList meshes, const std::vector<std::string>& names,
                              bool undoable) {
  if (meshes.empty()) {
    return;
  }
  if (placeholderUntouched()) {
    // The start-up sample makes way for the user's file, as a viewer's
    // splash content does; the view frames what came instead (an empty
    // scene in between: a camera moved around the sample does not count).
    scene_.remove(0);
    emit objectsChanged();
  }
  const std::size_t first = scene_.size();
  QStringList warned;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const QFileInfo info(QString::fromStdString(fileOf(meshes[k])));
    const std::string name = k < names.size() ? names[k] : info.completeBaseName().toStdString();
    const std::size_t i =
        addOpened(scene_, name, info.absoluteFilePath().toStdString(), std::move(meshes[k]));
    for (const auto& w : scene_.at(i).loadWarnings) {
      warned << QStringLiteral("%1: %2").arg(info.fileName(), QString::fromStdString(w));
    }
  }
  watchBuilds();
  const std::size_t count = scene_.size() - first;
  emit objectsChanged();
  if (undoable) {
    // The objects are in the scene already; the command only moves them out
    // (undo) and back (redo), so no mesh is copied. Everything pushed after
    // the Open is undone before it, so its objects are the last ones again.
    auto held = std::make_shared<std::vector<std::unique_ptr<SceneObject>>>();
    auto redo = [this, held, first] {
      if (held->empty()) {
        return; // the push: already added above
      }
      for (std::size_t k = 0; k < held->size(); ++k) {
        scene_.insert(first + k, std::move((*held)[k]));
      }
      held->clear();
      emit objectsChanged();
    };
    auto undo = [this, held, first, count] {
      for (std::size_t k = 0; k < count && first < scene_.size(); ++k) {
        held->push_back(scene_.take(first));
      }
      emit objectsChanged();
    };
    const QString text = count == 1
                             ? tr("Open %1").arg(QString::fromStdString(scene_.at(first).name))
                             : tr("Open %1 Meshes").arg(count);
    const bool wasClean = undo_->isClean();
    undo_->push(new SceneEditCommand(text, redo, undo, SceneEditCommand::Kind::Open));
    if (wasClean) {
      undo_->setClean(); // opening a file is no unsaved change
    }
  }
  if (!warned.isEmpty()) {
    emit warnings(warned);
  }
}

void SceneDocument::addSample(bool placeholder) {
  const std::size_t i = scene_.add("trefoil", "", "generated", makeTrefoilKnot());
  scene_.at(i).placeholder = placeholder;
  emit objectsChanged();
}

bool SceneDocument::placeholderUntouched() const {
  if (scene_.size() != 1 || !scene_.at(0).placeholder || undo_->count() > 0 ||
      !scene_.measurements.empty() || scene_.section != SectionPlane{}) {
    return false; // another object, an edit, a measurement or a plane: it is the user's now
  }
  const SceneObject& o = scene_.at(0);
  const SceneObject fresh;
  return o.matrix == Mat4(1.0) && o.preview == Mat4(1.0) && o.baked == Mat4(1.0) && o.visible &&
         o.color == fresh.color && !o.coloring.active() &&
         o.representation == fresh.representation && o.flatShading == fresh.flatShading &&
         !o.showNormals && !o.showBounds && o.name == "trefoil";
}

void SceneDocument::applyMatrix(std::size_t index, const Mat4& m) {
  if (index < scene_.size()) {
    scene_.at(index).matrix = m;
    emit objectChanged(static_cast<int>(index));
    refreshDistances(index);
  }
}

void SceneDocument::refreshDistances(std::size_t moved) {
  // A distance is between two placed meshes: moving either changes it.
  bool any = false;
  for (std::size_t i = 0; i < scene_.size(); ++i) {
    any = any || (scene_.at(i).coloring.active() && scene_.at(i).coloring.array == "distance");
  }
  if (any && !ensureAllMeshes()) {
    return;
  }
  for (std::size_t i = 0; i < scene_.size(); ++i) {
    if (scene_.at(i).coloring.active() && scene_.at(i).coloring.array == "distance" &&
        findField(scene_.at(i).fields, "distance") == nullptr) {
      refreshColorField(scene_, i);
      if (i != moved) {
        emit objectChanged(static_cast<int>(i));
      }
    }
  }
}

void SceneDocument::applyVisible(std::size_t index, bool visible) {
  if (index < scene_.size()) {
    scene_.at(index).visible = visible;
    emit objectChanged(static_cast<int>(index));
  }
}

void SceneDocument::applyColor(std::size_t index, const Vec3& color) {
  if (index < scene_.size()) {
    scene_.at(index).color = color;
    emit objectChanged(static_cast<int>(index));
  }
}

void SceneDocument::applyColoring(std::size_t index, const Coloring& coloring) {
  if (index < scene_.size() && ensureMesh(index)) {
    qv::setColoring(scene_, index, coloring); // checked when it was first set
    emit objectChanged(static_cast<int>(index));
  }
}

void SceneDocument::applyName(std::size_t index, const std::string& name) {
  if (index < scene_.size()) {
    for (Measurement& m : scene_.measurements) { // their ends name the object
      for (MeasureEnd* end : {&m.a, &m.b}) {
        if (end->object == scene_.at(index).name) {
          end->object = name;
        }
      }
    }
    scene_.at(index).name = name;
    emit objectChanged(static_cast<int>(index));
  }
}

std::size_t SceneDocument::insertObject(std::size_t index, std::unique_ptr<SceneObject> object) {
  const std::size_t i = scene_.insert(index, std::move(object));
  emit objectsChanged();
  return i;
}

std::unique_ptr<SceneObject> SceneDocument::takeObject(std::size_t index) {
  auto o = scene_.take(index);
  emit objectsChanged();
  return o;
}

void SceneDocument::setMatrix(std::size_t index, const Mat4& before, const Mat4& after,
                              const QString& what) {
  // The matrix is already `after` when a manipulation finishes; the first
  // redo re-applies it, which changes nothing.
  undo_->push(new SceneEditCommand(
      what, [=] { applyMatrix(index, after); }, [=] { applyMatrix(index, before); }));
}

void SceneDocument::resetTransform(std::size_t index) {
  if (index >= scene_.size()) {
    return;
  }
  setMatrix(index, scene_.at(index).matrix, Mat4(1.0),
            tr("Reset Transform of %1").arg(objectName(index)));
}

void SceneDocument::setVisible(std::size_t index, bool visible) {
  if (index >= scene_.size() || scene_.at(index).visible == visible) {
    return;
  }
  undo_->push(new SceneEditCommand(
      visible ? tr("Show %1").arg(objectName(index)) : tr("Hide %1").arg(objectName(index)),
      [=] { applyVisible(index, visible); }, [=] { applyVisible(index, !visible); }));
}

void SceneDocument::setColor(std::size_t index, const Vec3& color) {
  if (index >= scene_.size()) {
    return;
  }
  const Vec3 old = scene_.at(index).color;
  undo_->push(new SceneEditCommand(
      tr("Colour %1").arg(objectName(index)), [=] { applyColor(index, color); },
      [=] { applyColor(index, old); }));
}

QString SceneDocument::setColoring(std::size_t index, const Coloring& coloring) {
  if (index >= scene_.size() || scene_.at(index).coloring == coloring) {
    return {};
  }
  // The arrays and computed fields need the mesh ("distance": every mesh).
  const std::size_t before = scene_.size();
  if (!(coloring.array == "distance" ? ensureAllMeshes() : ensureMesh(index)) ||
      scene_.size() != before) {
    return tr("the mesh could not be built");
  }
  const Coloring old = scene_.at(index).coloring;
  const std::string problem = qv::setColoring(scene_, index, coloring);
  if (!problem.empty()) {
    return QString::fromStdString(problem);
  }
  emit objectChanged(static_cast<int>(index));
  const QString text =
      coloring.active()
          ? tr("Colour %1 by %2").arg(objectName(index)).arg(QString::fromStdString(coloring.array))
          : tr("Solid Colour for %1").arg(objectName(index));
  // Set above already: the first redo is the push's and changes nothing.
  auto first = std::make_shared<bool>(true);
  undo_->push(new SceneEditCommand(
      text,
      [=] {
        if (!std::exchange(*first, false)) {
          applyColoring(index, coloring);
        }
      },
      [=] { applyColoring(index, old); }));
  return {};
}

void SceneDocument::rename(std::size_t index, const QString& name) {
  if (index >= scene_.size() || name.trimmed().isEmpty()) {
    return;
  }
  const std::string old = scene_.at(index).name;
  std::string wanted = name.trimmed().toStdString();
  if (wanted == old) {
    return;
  }
  wanted = scene_.uniqueName(wanted);
  undo_->push(new SceneEditCommand(
      tr("Rename %1 to %2").arg(QString::fromStdString(old), QString::fromStdString(wanted)),
      [=] { applyName(index, wanted); }, [=] { applyName(index, old); }));
}

void SceneDocument::remove(std::size_t index) {
  if (index >= scene_.size()) {
    return;
  }
  // The removed object lives in the command until it is undone or dropped.
  auto held = std::make_shared<std::unique_ptr<SceneObject>>();
  undo_->push(new SceneEditCommand(
      tr("Remove %1").arg(objectName(index)), [=] { *held = takeObject(index); },
      [=] { insertObject(index, std::move(*held)); }));
}

void SceneDocument::setPreview(std::size_t index, const Mat4& preview) {
  if (index < scene_.size()) {
    scene_.at(index).preview = preview;
    emit objectChanged(static_cast<int>(index));
  }
}

void SceneDocument::geometryEdited(std::size_t index) {
  emit geometryChanged(static_cast<int>(index));
  emit objectChanged(static_cast<int>(index));
  refreshDistances(index);
}

void SceneDocument::pushGeometryEdit(std::size_t index, const QString& text, const Mat4& x,
                                     const Mat4& bakedAfter) {
  if (!ensureMesh(index)) {
    return; // its build failed, and said so
  }
  // The first redo bakes and keeps what it replaced; undo puts that back
  // exactly, and a redo after it bakes the same numbers again. The preview
  // is the dock's uncommitted edit: neither side of the step keeps it.
  auto before = std::make_shared<std::optional<GeometryRecord>>();
  undo_->push(new SceneEditCommand(
      text,
      [=] {
        scene_.at(index).preview = Mat4(1.0);
        *before = bakeGeometry(scene_, index, x);
        scene_.at(index).baked = bakedAfter;
        geometryEdited(index);
      },
      [=] {
        scene_.at(index).preview = Mat4(1.0);
        if (*before) {
          restoreGeometry(scene_, index, **before);
          before->reset();
        }
        geometryEdited(index);
      }));
}

void SceneDocument::bakePreview(std::size_t index) {
  if (index >= scene_.size() || maxAbsDifference(scene_.at(index).preview, Mat4(1.0)) == 0.0) {
    return;
  }
  const Mat4 p = scene_.at(index).preview;
  pushGeometryEdit(index, tr("Apply Shear/Scale to %1").arg(objectName(index)), p,
                   p * scene_.at(index).baked);
}

void SceneDocument::resetGeometry(std::size_t index) {
  if (index >= scene_.size()) {
    return;
  }
  const Mat4 baked = scene_.at(index).baked;
  if (maxAbsDifference(baked, Mat4(1.0)) == 0.0) {
    setPreview(index, Mat4(1.0)); // only a preview to drop: no step
    return;
  }
  // baked is Mat4(1.0) after it: exactly the loaded state again.
  pushGeometryEdit(index, tr("Reset Geometry of %1").arg(objectName(index)), inverseGeneral(baked),
                   Mat4(1.0));
}

QString SceneDocument::objectName(std::size_t index) const {
  return index < scene_.size() ? QString::fromStdString(scene_.at(index).name) : QString();
}

bool SceneDocument::modified() const {
  return !undo_->isClean();
}

int SceneDocument::unsavedEdits() const {
  if (undo_->isClean()) {
    return 0;
  }
  // The steps between the saved state and now, either way (undone ones
  // count too: the saved state had them). Opening files is no work to lose.
  const int clean = undo_->cleanIndex();
  const int from = clean < 0 ? 0 : std::min(clean, undo_->index());
  const int to = clean < 0 ? undo_->count() : std::max(clean, undo_->index());
  int n = 0;
  for (int i = from; i < to; ++i) {
    const auto* c = dynamic_cast<const SceneEditCommand*>(undo_->command(i));
    n += c == nullptr || c->kind() != SceneEditCommand::Kind::Open ? 1 : 0;
  }
  return n;
}

} // namespace qv
