// SPDX-License-Identifier: BSD-3-Clause
#include "SceneDocument.h"

#include "SceneEditCommand.h"
#include "math/Transforms.h"
#include "mesh/Primitives.h"
#include "meshio/MeshLoadError.h"
#include "scene/FileObjects.h"
#include "scene/GeometryEdit.h"
#include "scene/SceneColoring.h"
#include "scene/SceneReload.h"
#include "scene/SceneThreshold.h"
#include "scene/SceneTime.h"
#include "scene/SessionScene.h"

#include <QFileInfo>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <memory>
#include <optional>
#include <utility>

namespace qv {

SceneDocument::Batch::Batch(SceneDocument* d) : d_(d) {
  ++d_->batching_;
}

SceneDocument::Batch::~Batch() {
  if (--d_->batching_ == 0) {
    std::vector<SceneChange> notes;
    notes.swap(d_->pending_);
    for (const SceneChange& c : notes) {
      d_->emitChange(c);
    }
  }
}

SceneDocument::SceneDocument(QObject* parent)
    : QObject(parent), undo_(new QUndoStack(this)), buildPoll_(new QTimer(this)),
      stepPoll_(new QTimer(this)) {
  scene_.observe([this](const SceneChange& c) { onSceneChange(c); });
  // A build takes a few hundred ms: looked at every 20 ms, its mesh is in
  // within a frame or two of being ready.
  buildPoll_->setInterval(20);
  connect(buildPoll_, &QTimer::timeout, this, &SceneDocument::pollBuilds);
  stepPoll_->setInterval(15); // a loaded step is drawn within a frame of loading
  connect(stepPoll_, &QTimer::timeout, this, &SceneDocument::pollSteps);
}

void SceneDocument::setDataTime(double time, int direction) {
  QStringList lines;
  {
    const Batch batch(this);
    for (const std::string& m : showDataTime(scene_, time, false, direction).messages) {
      lines << QString::fromStdString(m);
    }
  }
  if (!lines.isEmpty()) {
    emit warnings(lines);
  }
}

QStringList SceneDocument::reload(const std::vector<std::size_t>& indices) {
  QStringList problems, notes;
  bool any = false;
  {
    const Batch batch(this);
    for (const std::size_t i : indices) {
      try {
        for (const std::string& m : reloadObject(scene_, i)) {
          notes << QString::fromStdString(m);
        }
        any = true;
      } catch (const std::exception& e) { // MeshLoadError: names the file
        problems << QString::fromStdString(e.what());
      }
    }
  }
  if (any) {
    undo_->clear();
    if (sceneHasSeries(scene_)) {
      stepPoll_->start();
    }
    emit objectsChanged(); // the docks and the time bar list what is there now
  }
  if (!notes.isEmpty()) {
    emit warnings(notes);
  }
  return problems;
}

void SceneDocument::pollSteps() {
  if (!sceneHasSeries(scene_)) {
    stepPoll_->stop();
    return;
  }
  QStringList lines;
  {
    const Batch batch(this);
    for (const std::string& m : showArrivedSteps(scene_).messages) {
      lines << QString::fromStdString(m);
    }
  }
  if (!lines.isEmpty()) {
    emit warnings(lines);
  }
}

SceneDocument::~SceneDocument() = default;

void SceneDocument::onSceneChange(const SceneChange& c) {
  if (batching_ == 0) {
    emitChange(c);
    return;
  }
  const bool seen = std::any_of(pending_.begin(), pending_.end(), [&](const SceneChange& p) {
    return p.kind == c.kind && p.object == c.object;
  });
  if (!seen) {
    pending_.push_back(c);
  }
}

void SceneDocument::emitChange(const SceneChange& c) {
  using Kind = SceneChange::Kind;
  const auto index = scene_.indexOf(c.object);
  const int i = index ? static_cast<int>(*index) : -1;
  switch (c.kind) {
  case Kind::Objects:
    if (sceneHasSeries(scene_)) {
      stepPoll_->start();
    }
    emit objectsChanged();
    break;
  case Kind::Placement:
    if (i >= 0) {
      emit objectMoved(i);
    }
    break;
  case Kind::Look:
  case Kind::Coloring:
    if (i >= 0) {
      emit objectChanged(i);
    }
    break;
  case Kind::Geometry:
    if (i >= 0) {
      emit geometryChanged(i);
      emit objectChanged(i);
    }
    break;
  case Kind::MeshBuilt:
    break; // finishBuild says it, with what the build changed
  case Kind::Section:
    emit sectionChanged();
    break;
  case Kind::Measurements:
    emit measurementsChanged();
    break;
  case Kind::Time:
    emit dataTimeChanged();
    break;
  }
}

void SceneDocument::watchBuilds() {
  for (std::size_t i = 0; i < scene_.size(); ++i) {
    if (scene_.at(i).meshState() == MeshState::Building) {
      buildPoll_->start();
      return;
    }
  }
  buildPoll_->stop();
}

void SceneDocument::pollBuilds() {
  for (std::size_t i = 0; i < scene_.size(); ++i) {
    const SceneObject& o = scene_.at(i);
    if (o.meshState() == MeshState::Building && o.build->ready()) {
      finishBuild(i);
      break; // the indices may have changed; the rest on the next tick
    }
  }
  watchBuilds();
}

bool SceneDocument::meshReady(std::size_t index) const {
  return index >= scene_.size() || scene_.at(index).meshState() != MeshState::Building;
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

QStringList SceneDocument::openFiles(const QStringList& files, bool undoable, QStringList* opened,
                                     bool asSeries) {
  std::vector<std::string> paths;
  for (const QString& file : files) {
    paths.push_back(file.toStdString());
  }
  OpenedFiles result = qv::openFiles(paths, asSeries);
  addLoaded(std::move(result.meshes), result.names, undoable);
  QStringList errors;
  for (const std::string& e : result.errors) {
    errors << QString::fromStdString(e);
  }
  for (const std::string& f : result.files) {
    if (opened != nullptr) {
      *opened << QString::fromStdString(f);
    }
  }
  return errors;
}

void SceneDocument::clearScene() {
  undo_->clear();
  const Batch batch(this);
  scene_.clear();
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
  }
  const std::size_t first = scene_.size();
  QStringList warned;
  std::vector<ObjectId> opened;
  {
    const Batch batch(this);
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      const std::string given = fileOf(meshes[k]);
      const QFileInfo info(QString::fromStdString(given));
      const std::string name = k < names.size() ? names[k] : objectNameForFile(given);
      // A made shape (a session's trefoil) has no file.
      const std::string file = given.empty() ? "" : info.absoluteFilePath().toStdString();
      const std::size_t i = addOpened(scene_, name, file, std::move(meshes[k]));
      opened.push_back(scene_.at(i).id);
      for (const auto& w : scene_.at(i).loadWarnings) {
        warned << QStringLiteral("%1: %2").arg(info.fileName(), QString::fromStdString(w));
      }
    }
    watchBuilds();
  }
  if (undoable) {
    // The objects are in the scene already; the command only moves them out
    // (undo) and back (redo), so no mesh is copied.
    auto held =
        std::make_shared<std::vector<std::pair<std::size_t, std::unique_ptr<SceneObject>>>>();
    auto redo = [this, held] {
      const Batch batch(this);
      for (auto& [index, object] : *held) { // back where they were, first one first
        scene_.insert(index, std::move(object));
      }
      held->clear();
    };
    auto undo = [this, held, opened] {
      const Batch batch(this);
      for (auto id = opened.rbegin(); id != opened.rend(); ++id) {
        if (const auto i = scene_.indexOf(*id)) {
          held->insert(held->begin(), {*i, scene_.take(*i)});
        }
      }
    };
    const QString text = opened.size() == 1
                             ? tr("Open %1").arg(QString::fromStdString(scene_.at(first).name))
                             : tr("Open %1 Meshes").arg(opened.size());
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
  auto o = std::make_unique<SceneObject>();
  o->name = "trefoil";
  o->format = kGeneratedFormat;
  o->mesh = std::make_shared<PolyMesh>(makeTrefoilKnot());
  o->placeholder = placeholder;
  scene_.add(std::move(o));
}

bool SceneDocument::placeholderUntouched() const {
  if (scene_.size() != 1 || !scene_.at(0).placeholder || undo_->count() > 0 ||
      !scene_.measurements().empty() || scene_.section() != SectionPlane{}) {
    return false; // another object, an edit, a measurement or a plane: it is the user's now
  }
  const SceneObject& o = scene_.at(0);
  const SceneObject fresh;
  return o.matrix == Mat4(1.0) && o.preview == Mat4(1.0) && o.baked == Mat4(1.0) && o.visible &&
         o.color == fresh.color && !o.coloring.active() && o.display == fresh.display &&
         o.name == "trefoil";
}

void SceneDocument::refreshDistances() {
  // A distance is between two placed meshes: moving either changes it.
  const auto isDistance = [this](std::size_t i) {
    const SceneObject& o = scene_.at(i);
    return o.coloring.active() && o.coloring.array == "distance" &&
           findField(o.fields, "distance") == nullptr;
  };
  bool any = false;
  for (std::size_t i = 0; i < scene_.size(); ++i) {
    any = any || isDistance(i);
  }
  if (!any || !ensureAllMeshes()) {
    return;
  }
  for (std::size_t i = 0; i < scene_.size(); ++i) {
    if (isDistance(i)) {
      refreshColorField(scene_, i);
    }
  }
}

void SceneDocument::pushObjectEdit(const QString& text, ObjectId id,
                                   std::function<void(ObjectId, bool)> apply) {
  undo_->push(new SceneEditCommand(
      text,
      [this, id, apply] {
        const Batch batch(this);
        apply(id, true);
      },
      [this, id, apply] {
        const Batch batch(this);
        apply(id, false);
      }));
}

void SceneDocument::setMatrix(std::size_t index, const Mat4& before, const Mat4& after,
                              const QString& what) {
  if (index >= scene_.size()) {
    return;
  }
  // The matrix is already `after` when a manipulation finishes; the first
  // redo re-applies it, which changes nothing.
  pushObjectEdit(what, scene_.at(index).id, [this, before, after](ObjectId id, bool redo) {
    scene_.setMatrix(id, redo ? after : before);
    refreshDistances();
  });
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
  pushObjectEdit(
      visible ? tr("Show %1").arg(objectName(index)) : tr("Hide %1").arg(objectName(index)),
      scene_.at(index).id,
      [this, visible](ObjectId id, bool redo) { scene_.setVisible(id, redo == visible); });
}

void SceneDocument::setColor(std::size_t index, const Vec3& color) {
  if (index >= scene_.size()) {
    return;
  }
  const Vec3 old = scene_.at(index).color;
  pushObjectEdit(
      tr("Colour %1").arg(objectName(index)), scene_.at(index).id,
      [this, color, old](ObjectId id, bool redo) { scene_.setColor(id, redo ? color : old); });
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
  const QString text =
      coloring.active()
          ? tr("Colour %1 by %2").arg(objectName(index)).arg(QString::fromStdString(coloring.array))
          : tr("Solid Colour for %1").arg(objectName(index));
  // Set above already: the first redo is the push's and changes nothing.
  auto first = std::make_shared<bool>(true);
  pushObjectEdit(text, scene_.at(index).id, [this, coloring, old, first](ObjectId id, bool redo) {
    const auto i = scene_.indexOf(id);
    if ((redo && std::exchange(*first, false)) || !i || !ensureMesh(*i)) {
      return;
    }
    qv::setColoring(scene_, *i, redo ? coloring : old); // checked when first set
  });
  return {};
}

QString SceneDocument::setThreshold(std::size_t index, const Threshold& threshold) {
  if (index >= scene_.size() || scene_.at(index).threshold == threshold) {
    return {};
  }
  const std::size_t before = scene_.size();
  if (!ensureMesh(index) || scene_.size() != before) {
    return tr("the mesh could not be built");
  }
  const Threshold old = scene_.at(index).threshold;
  const std::string problem = qv::setThreshold(scene_, index, threshold);
  if (!problem.empty()) {
    return QString::fromStdString(problem);
  }
  const QString text = threshold.active() ? tr("Show Only %1 of %2")
                                                .arg(QString::fromStdString(threshold.array))
                                                .arg(objectName(index))
                                          : tr("Show All of %1").arg(objectName(index));
  auto first = std::make_shared<bool>(true);
  pushObjectEdit(text, scene_.at(index).id, [this, threshold, old, first](ObjectId id, bool redo) {
    const auto i = scene_.indexOf(id);
    if ((redo && std::exchange(*first, false)) || !i || !ensureMesh(*i)) {
      return;
    }
    qv::setThreshold(scene_, *i, redo ? threshold : old); // checked when first set
  });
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
  pushObjectEdit(
      tr("Rename %1 to %2").arg(QString::fromStdString(old), QString::fromStdString(wanted)),
      scene_.at(index).id,
      [this, old, wanted](ObjectId id, bool redo) { scene_.setName(id, redo ? wanted : old); });
}

void SceneDocument::remove(std::size_t index) {
  if (index >= scene_.size()) {
    return;
  }
  // The removed object lives in the command until it is undone or dropped,
  // and goes back to the row it had.
  auto held = std::make_shared<std::pair<std::size_t, std::unique_ptr<SceneObject>>>();
  pushObjectEdit(tr("Remove %1").arg(objectName(index)), scene_.at(index).id,
                 [this, held](ObjectId id, bool redo) {
                   if (!redo) {
                     scene_.insert(held->first, std::move(held->second));
                   } else if (const auto i = scene_.indexOf(id)) {
                     *held = {*i, scene_.take(*i)};
                   }
                 });
}

void SceneDocument::setPreview(std::size_t index, const Mat4& preview) {
  if (index < scene_.size()) {
    scene_.setPreview(scene_.at(index).id, preview);
  }
}

void SceneDocument::setDisplay(std::size_t index, const DisplayStyle& style) {
  if (index < scene_.size()) {
    scene_.setDisplay(scene_.at(index).id, style);
  }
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
  pushObjectEdit(text, scene_.at(index).id, [this, before, x, bakedAfter](ObjectId id, bool redo) {
    const auto i = scene_.indexOf(id);
    if (!i) {
      return;
    }
    scene_.setPreview(id, Mat4(1.0));
    if (redo) {
      *before = bakeGeometry(scene_, *i, x, bakedAfter);
    } else if (*before) {
      restoreGeometry(scene_, *i, **before);
      before->reset();
    }
    refreshDistances();
  });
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
