#pragma once
// The open scene as a Qt object: it owns qv::Scene and the undo stack, adds
// loaded meshes, and tells the views what changed. Every edit a user can make
// goes through here, as an undoable command where it changes the scene.
#include "LoadedMeshList.h"
#include "scene/Scene.h"

#include <QObject>
#include <QString>
#include <QStringList>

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
  // scene as it was and its one-line error is returned (the others still load).
  QStringList openFiles(const QStringList& files, bool undoable = true);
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

  // Edits. Matrix changes, visibility, colour, rename and removal are undoable.
  void setMatrix(std::size_t index, const Mat4& before, const Mat4& after, const QString& what);
  void resetTransform(std::size_t index);
  void setVisible(std::size_t index, bool visible);
  void setColor(std::size_t index, const Vec3& color);
  // Colours object `index` by a field (an inactive colouring: its solid
  // colour), one undo step; returns what is wrong instead (nothing changes).
  QString setColoring(std::size_t index, const Coloring& coloring);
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

  // For the undo commands: apply without recording.
  void applyMatrix(std::size_t index, const Mat4& m);
  void applyVisible(std::size_t index, bool visible);
  void applyColor(std::size_t index, const Vec3& color);
  void applyColoring(std::size_t index, const Coloring& coloring);
  // Fields computed from where the meshes are ("distance") after `moved`
  // moved or changed shape: made again, their objects redrawn.
  void refreshDistances(std::size_t moved);
  void applyName(std::size_t index, const std::string& name);
  std::size_t insertObject(std::size_t index, std::unique_ptr<SceneObject> object);
  std::unique_ptr<SceneObject> takeObject(std::size_t index);

  // Files open in two steps (scene/MeshBuild.h): an object is drawn from its
  // file's arrays while OpenMesh's mesh is built on a worker thread. Whatever
  // needs the mesh (statistics, Apply, save, colouring) calls ensureMesh(),
  // which waits for it; false when the build failed (the object is then
  // removed and buildFailed() says why).
  bool meshReady(std::size_t index) const;
  bool ensureMesh(std::size_t index);
  bool ensureAllMeshes();

  bool modified() const;
  // Undo steps since the last save that quitting would lose: every edit
  // (moves, bakes, colours, measurements, the plane), not opening files.
  int unsavedEdits() const;
  // For undo texts: "Hide bunny", not "Hide Object".
  QString objectName(std::size_t index) const;

signals:
  void objectsChanged();           // objects added or removed
  void objectChanged(int index);   // one object's matrix, visibility, colour or name
  void geometryChanged(int index); // its vertices moved (bake, reset)
  void inspectionChanged();        // the section plane or measurements, not by an edit
  void warnings(const QStringList& messages);
  // Object `index` got its mesh; polyDataReplaced: it is drawn from a new
  // polydata (the mesh differed from the file's arrays).
  void meshBuilt(int index, bool polyDataReplaced);
  void buildFailed(const QString& message);

private:
  // One undoable bake of x into object `index`, after which its `baked`
  // matrix is bakedAfter.
  void pushGeometryEdit(std::size_t index, const QString& text, const Mat4& x,
                        const Mat4& bakedAfter);
  void geometryEdited(std::size_t index);
  void watchBuilds();
  void pollBuilds();
  bool finishBuild(std::size_t index);

  Scene scene_;
  QUndoStack* undo_;
  QTimer* buildPoll_;
};

} // namespace qv
