// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The open scene as a Qt object: it owns qv::Scene and the undo stack, adds
// loaded meshes, and wraps the scene's edits (scene/Scene.h) in undo steps.
// It turns the scene's notes of what changed into the signals the views and
// docks follow, whoever made the change (an edit here, a drag in a view, a
// session playing): nothing else writes the scene behind its back. Undo
// steps hold object ids, so a step still finds its object after others were
// opened, removed or renamed.
#include "LoadedMeshList.h"
#include "scene/Scene.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <set>
#include <utility>

class QTimer;
class QUndoStack;

namespace qv {

class SceneDocument : public QObject {
  Q_OBJECT
public:
  explicit SceneDocument(QObject* parent = nullptr);
  ~SceneDocument() override;

  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }
  QUndoStack* undoStack() const { return undo_; }

  // Loads each file synchronously and adds it; a file that fails leaves the
  // scene as it was and its one-line error is returned (the others still
  // load). The files the user started with are no undo step (`undoable`).
  // `opened` (if given) gets the files that opened something.
  QStringList openFiles(const QStringList& files, bool undoable = true,
                        QStringList* opened = nullptr, bool asSeries = false);
  // Adds meshes already loaded (by a background loader), named after their
  // files unless `names` gives one per mesh: one undoable "Open" step, or
  // none when `undoable` is false (a session replacing the scene).
  void addLoaded(LoadedMeshList meshes, const std::vector<std::string>& names = {},
                 bool undoable = true);
  // Removes every object and forgets the undo history (a new scene).
  void clearScene();
  // Adds the generated sample mesh. As a placeholder (a start with no file)
  // the first file opened replaces it while it is untouched; tests that
  // need it beside other meshes add it as an ordinary object.
  void addSample(bool placeholder = true);
  // The scene is the placeholder sample alone, as it was added.
  bool placeholderUntouched() const;

  // Undoable edits of object `index` (its row now).
  void setMatrix(std::size_t index, const Mat4& before, const Mat4& after, const QString& what);
  void resetTransform(std::size_t index);
  void setVisible(std::size_t index, bool visible);
  void setColor(std::size_t index, const Vec3& color);
  // Colours object `index` by a field (an inactive colouring: its solid
  // colour), one undo step; returns what is wrong instead (nothing changes).
  QString setColoring(std::size_t index, const Coloring& coloring);
  // Show only the cells in a range (scene/SceneThreshold.h), one undo step;
  // "" or what is wrong.
  QString setThreshold(std::size_t index, const Threshold& threshold);
  void rename(std::size_t index, const QString& name);
  void remove(std::size_t index);
  // Shear/scale preview on the actor only (no vertex touched, not undoable);
  // bake applies it to OpenMesh's vertices (undoable: undo gives back the
  // geometry before it exactly, without the preview); resetGeometry undoes
  // every bake since loading (undoable), or drops a preview when nothing was
  // baked.
  void setPreview(std::size_t index, const Mat4& preview);
  void bakePreview(std::size_t index);
  void resetGeometry(std::size_t index);
  // How it is drawn (View > Display Style; not undoable, as a view setting).
  void setDisplay(std::size_t index, const DisplayStyle& style);

  // Files open in two steps (scene/MeshBuild.h): an object is drawn from its
  // file's arrays while OpenMesh's mesh is built on a worker thread. Whatever
  // needs the mesh (statistics, Apply, save, colouring) calls ensureMesh(),
  // which waits for it; false when the build failed (the object is then
  // removed and buildFailed() says why).
  bool meshReady(std::size_t index) const;
  bool ensureMesh(std::size_t index);
  bool ensureAllMeshes();

  // The data time the series show (scene/SceneTime.h), not an undo step
  // (as a session's time is not): a step already loaded is drawn at once,
  // one still loading when it has loaded; the next steps in `direction` are
  // prefetched. Steps that cannot be shown come out as warnings().
  void setDataTime(double time, int direction = 1);

  // Objects `indices` read again from disk (scene/SceneReload.h); the
  // undo history is forgotten when any was (its steps hold the old
  // geometry). Returns one "FILE: problem" line per object that could not
  // be read (it stays as it was).
  QStringList reload(const std::vector<std::size_t>& indices);

  bool modified() const;
  // Undo steps since the last save that quitting would lose: every edit
  // (moves, bakes, colours, measurements, the plane), not opening files.
  int unsavedEdits() const;
  // For undo texts: "Hide bunny", not "Hide Object".
  QString objectName(std::size_t index) const;

signals:
  void objectsChanged();           // objects added or removed
  void objectChanged(int index);   // one object's look, name or colouring
  void objectMoved(int index);     // its matrix or preview, also while a view drags it
  void geometryChanged(int index); // its vertices moved (bake, reset)
  void sectionChanged();           // the section plane
  void measurementsChanged();      // the measurements
  void warnings(const QStringList& messages);
  // Object `index` got its mesh; polyDataReplaced: it is drawn from a new
  // polydata (the mesh differed from the file's arrays).
  void meshBuilt(int index, bool polyDataReplaced);
  void buildFailed(const QString& message);
  void dataTimeChanged(); // the scene's data time (its series' steps follow)

public:
  // While one lives, the scene's notes wait and come out as one signal each,
  // in order, when the last one goes (an Open of five files: one
  // objectsChanged; a session's frame: one objectMoved per object).
  class Batch {
  public:
    explicit Batch(SceneDocument* document);
    ~Batch();
    Batch(const Batch&) = delete;
    Batch& operator=(const Batch&) = delete;

  private:
    SceneDocument* d_;
  };

private:
  void onSceneChange(const SceneChange& change);
  void emitChange(const SceneChange& change);

  // One undo step that edits object `id` by `apply(true)` and back by
  // `apply(false)` (first applied when pushed).
  void pushObjectEdit(const QString& text, ObjectId id, std::function<void(ObjectId, bool)> apply);
  // One undoable bake of x into object `index`, after which its `baked`
  // matrix is bakedAfter.
  void pushGeometryEdit(std::size_t index, const QString& text, const Mat4& x,
                        const Mat4& bakedAfter);
  // Fields computed from where the meshes are ("distance") after a move or
  // a bake: made again.
  void refreshDistances();
  void watchBuilds();
  void pollBuilds();
  bool finishBuild(std::size_t index);

  Scene scene_;
  QUndoStack* undo_;
  QTimer* buildPoll_;
  // While a series is open: steps that were loading are shown once loaded.
  QTimer* stepPoll_;
  void pollSteps();
  int batching_ = 0;
  std::vector<SceneChange> pending_;
};

} // namespace qv
