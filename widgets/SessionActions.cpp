// SPDX-License-Identifier: BSD-3-Clause
#include "SessionActions.h"

#include "ExportDialog.h"
#include "FrameExporter.h"
#include "OffscreenView.h"
#include "OrbitDialog.h"
#include "RenderView.h"
#include "SceneDocument.h"
#include "SceneRenderer.h"
#include "SessionController.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "scene/SceneTime.h"
#include "scene/SessionScene.h"
#include "session/CameraJson.h"
#include "session/SessionJson.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkRenderWindow.h>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QUndoStack>

#include <algorithm>
#include <memory>

namespace qv {

SessionActions::SessionActions(QWidget* window, SceneDocument* document, SessionController* session,
                               ViewArea* area)
    : QObject(window), window_(window), document_(document), session_(session), area_(area) {
  connect(session_, &SessionController::changed, this, &SessionActions::rebuildBookmarks);
}

void SessionActions::error(const QString& title, const QString& message) {
  QMessageBox::warning(window_, title, message);
}

void SessionActions::populateFile(QMenu* file) {
  QAction* open = file->addAction(tr("Open &Session..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(window_, tr("Open Session"), QString(),
                                                   tr("Sessions (*.json *.qvsession)"));
    if (!p.isEmpty()) {
      openSession(p);
    }
  });
  open->setObjectName(QStringLiteral("actionOpenSession"));
  open->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  QAction* save = file->addAction(tr("Save Sessio&n..."), this, [this] { saveSessionAs(); });
  save->setObjectName(QStringLiteral("actionSaveSession"));
  save->setShortcut(QKeySequence::Save);
  QAction* frames = file->addAction(tr("Export &Frames..."), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(window_, tr("Export Frames To"));
    if (!dir.isEmpty()) { // cancelled: nothing more is asked
      askAndExport(dir, false);
    }
  });
  frames->setObjectName(QStringLiteral("actionExportFrames"));
  QAction* video = file->addAction(tr("Export &Video..."), this, [this] {
    const QString p = QFileDialog::getSaveFileName(
        window_, tr("Export Video"), QStringLiteral("session.ogv"), tr("Ogg/Theora video (*.ogv)"));
    if (!p.isEmpty()) {
      askAndExport(p, true);
    }
  });
  video->setObjectName(QStringLiteral("actionExportVideo"));
}

void SessionActions::askAndExport(const QString& target, bool isVideo) {
  const int* size = area_->activeView()->renderWindow()->GetSize();
  ExportDialog dialog(isVideo ? tr("Export Video") : tr("Export Frames"), session_->session().fps,
                      size[0], size[1], window_);
  if (dialog.exec() == QDialog::Accepted) {
    exportReplay(target, isVideo, dialog.fps(), dialog.imageWidth(), dialog.imageHeight());
  }
}

void SessionActions::populateEdit(QMenu* edit) {
  edit->addSeparator();
  QAction* copy = edit->addAction(tr("&Copy View"), this, &SessionActions::copyView);
  copy->setObjectName(QStringLiteral("actionCopyView"));
  copy->setShortcut(QKeySequence::Copy);
  QAction* paste = edit->addAction(tr("&Paste View"), this, [this] { pasteView(); });
  paste->setObjectName(QStringLiteral("actionPasteView"));
  paste->setShortcut(QKeySequence::Paste);
}

void SessionActions::populateSession(QMenu* menu) {
  // No shortcut on the action: k reaches the view, so recorded logs hold it.
  menu->addAction(tr("Add &Key Frame\tk"), this, [this] { session_->addKeyframeAtCursor(); })
      ->setObjectName(QStringLiteral("actionAddKeyframe"));
  QAction* record = menu->addAction(tr("&Record Camera"));
  record->setObjectName(QStringLiteral("actionRecord"));
  record->setCheckable(true);
  connect(record, &QAction::toggled, session_, &SessionController::setRecording);
  menu->addAction(tr("&Play / Pause"), this,
                  [this] { session_->playing() ? session_->pause() : session_->play(); })
      ->setObjectName(QStringLiteral("actionPlay"));
  menu->addAction(tr("&Stop"), session_, &SessionController::stop);
  menu->addAction(tr("New &Orbit..."), this,
                  [this] {
                    OrbitDialog dialog(window_);
                    if (dialog.exec() == QDialog::Accepted) {
                      newOrbit(dialog.seconds(), dialog.axis(), dialog.turns());
                    }
                  })
      ->setObjectName(QStringLiteral("actionNewOrbit"));
  connect(session_, &SessionController::recordingChanged, record, &QAction::setChecked);
  QMenu* cycle = menu->addMenu(tr("&Cycle"));
  cycles_ = new QActionGroup(this);
  const std::pair<const char*, CycleMode> modes[] = {{"Play &Once", CycleMode::Once},
                                                     {"&Repeat", CycleMode::Repeat},
                                                     {"&Ping-pong", CycleMode::PingPong}};
  for (const auto& [name, mode] : modes) {
    const CycleMode m = mode;
    QAction* a = cycle->addAction(tr(name), this, [this, m] { session_->setCycle(m); });
    a->setCheckable(true);
    cycles_->addAction(a);
  }
  connect(session_, &SessionController::changed, this, &SessionActions::syncCycle);
  syncCycle();
}

bool SessionActions::newOrbit(double seconds, OrbitAxis axis, int turns, bool ask) {
  const Session& old = session_->session();
  if (ask && session_->modified() && !old.keyframes.empty() &&
      QMessageBox::question(
          window_, tr("New Orbit"),
          tr("The session's %1 key frames are not saved. Replace them with the orbit?")
              .arg(old.keyframes.size())) != QMessageBox::Yes) {
    return false;
  }
  Session s = makeOrbitSession(area_->activeView()->controller().style()->GetCameraState(), seconds,
                               axis, turns);
  if (const std::vector<double> times = sceneTimes(document_->scene()); times.size() > 1) {
    playDataTime(s, times.front(), times.back()); // the orbit plays the series, as in batch
  }
  s.bookmarks = old.bookmarks;
  s.fps = old.fps;
  s.size = old.size;
  session_->setSession(std::move(s));
  session_->setModified(true);
  emit message((turns == 1 ? tr("Orbit: one turn in %1 s; Play shows it")
                           : tr("Orbit: %1 turns in %2 s; Play shows it").arg(turns))
                   .arg(seconds));
  return true;
}

void SessionActions::syncCycle() {
  if (cycles_) {
    cycles_->actions().value(static_cast<int>(session_->session().cycle))->setChecked(true);
  }
}

QAction* SessionActions::cycleAction(CycleMode mode) const {
  return cycles_ ? cycles_->actions().value(static_cast<int>(mode)) : nullptr;
}

void SessionActions::populateBookmarks(QMenu* menu) {
  bookmarks_ = menu;
  rebuildBookmarks();
}

void SessionActions::rebuildBookmarks() {
  if (!bookmarks_) {
    return;
  }
  bookmarks_->clear();
  bookmarks_->addAction(tr("&Add Bookmark..."), this, [this] {
    bool ok = false;
    const QString name = QInputDialog::getText(window_, tr("Add Bookmark"), tr("Name of this view"),
                                               QLineEdit::Normal, QString(), &ok);
    if (ok && !name.trimmed().isEmpty()) {
      session_->addBookmark(name.trimmed().toStdString());
    }
  });
  bookmarks_->addSeparator();
  for (const auto& [name, state] : session_->session().bookmarks) {
    const std::string n = name;
    bookmarks_->addAction(QString::fromStdString(name), this,
                          [this, n] { session_->goToBookmark(n); });
  }
}

bool SessionActions::openSession(const QString& path) {
  try {
    Session s = loadSession(path.toStdString());
    LoadedMeshList meshes;
    std::vector<std::string> names;
    for (const MeshEntry& m : resolveMeshPaths(s, path.toStdString())) {
      meshes.push_back(openSessionMesh(m));
      names.push_back(m.name);
    }
    // Only now, with everything read, is the open scene replaced.
    if (!s.meshes.empty()) {
      const SceneDocument::Batch batch(document_); // one signal each for the new scene
      document_->clearScene();
      document_->addLoaded(std::move(meshes), names, false); // a new scene, no step
      Scene& scene = document_->scene();
      std::vector<ObjectId> ids;
      for (std::size_t i = 0; i < scene.size(); ++i) {
        ids.push_back(scene.at(i).id);
      }
      bindSession(scene, s, ids); // which objects the plane cuts, the measurements
      if (std::any_of(s.meshes.begin(), s.meshes.end(), [](const MeshEntry& m) {
            return m.coloring.active() || m.threshold.active();
          })) {
        document_->ensureAllMeshes(); // colouring needs the built meshes' arrays
      }
      std::vector<std::string> problems = colorAsSession(scene, s, std::nullopt);
      for (std::string& p : thresholdAsSession(scene, s, std::nullopt)) {
        problems.push_back(std::move(p));
      }
      if (!problems.empty()) {
        QStringList lines;
        for (const std::string& p : problems) {
          lines << QString::fromStdString(p);
        }
        error(tr("Could not colour"), lines.join(QLatin1Char('\n')));
      }
    }
    session_->setSession(std::move(s));
    path_ = path;
    emit pathChanged();
    return true;
  } catch (const std::exception& e) {
    error(tr("Could not open session"), QString::fromStdString(e.what()));
    return false;
  }
}

bool SessionActions::saveSessionAs() {
  const QString p = QFileDialog::getSaveFileName(window_, tr("Save Session"), path_,
                                                 tr("Sessions (*.json *.qvsession)"));
  return !p.isEmpty() && saveSession(p);
}

bool SessionActions::saveSession(const QString& path) {
  const Session s = sessionForFile(session_->session(), document_->scene());
  try {
    qv::saveSession(withRelativeMeshPaths(s, path.toStdString()),
                    path.toStdString()); // write, then rename
    session_->setModified(false);
    // The file holds the scene's edits (measurements, colourings, the plane)
    // with the key frames: none is unsaved any more.
    document_->undoStack()->setClean();
    path_ = path;
    emit pathChanged();
    return true;
  } catch (const std::exception& e) {
    error(tr("Could not save session"), QString::fromStdString(e.what()));
    return false;
  }
}

bool SessionActions::exportReplay(const QString& target, bool isVideo, double fps, int width,
                                  int height) {
  if (session_->session().keyframes.empty()) {
    error(tr("Export"), tr("The session has no key frames yet: add some with k."));
    return false;
  }
  RenderView* active = area_->activeView();
  const int* viewSize = active->renderWindow()->GetSize();
  const int size[2] = {ExportDialog::evenSize(width > 0 ? width : viewSize[0]),
                       ExportDialog::evenSize(height > 0 ? height : viewSize[1])};
  Scene& scene = document_->scene();
  const SectionPlane section = scene.section(); // the export plays the plane as well
  std::vector<Mat4> matrices;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    matrices.push_back(scene.at(i).matrix);
  }
  // The export plays the session on the scene: the window hears of it once, at the end.
  auto quiet = std::make_unique<SceneDocument::Batch>(document_);
  QProgressDialog progress(tr("Exporting..."), tr("Cancel"), 0, 100, window_);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(0);
  int result = 0;
  QString failure;
  try {
    OffscreenView view(size[0], size[1]);
    view.controller().syncScene(scene);
    view.controller().style()->SetCameraState(active->controller().style()->GetCameraState());
    // The export looks like the view: its background and grid.
    view.controller().applyViewOptions(active->controller().viewOptions());
    auto onFrame = [&](int done, int total) {
      progress.setMaximum(total);
      progress.setValue(done);
      QCoreApplication::processEvents(); // responsive, and Cancel works
      return !progress.wasCanceled();
    };
    result =
        isVideo
            ? exportVideo(view, scene, session_->session(), target.toStdString(), fps, onFrame)
            : exportPngFrames(view, scene, session_->session(), target.toStdString(), fps, onFrame);
  } catch (const std::exception& e) {
    failure = QString::fromStdString(e.what());
  }
  for (std::size_t i = 0; i < scene.size() && i < matrices.size(); ++i) {
    scene.setMatrix(scene.at(i).id, matrices[i]); // the export played the objects too
  }
  scene.setSection(section);
  quiet.reset(); // the views hear once that the objects are back where they were
  if (!failure.isEmpty()) {
    error(tr("Export failed"), failure);
    return false;
  }
  if (result < 0) {
    emit message(tr("Export cancelled"));
    return false;
  }
  emit message(isVideo ? tr("Wrote %1: %2 frames, %3×%4 at %5 fps")
                             .arg(target)
                             .arg(result)
                             .arg(size[0])
                             .arg(size[1])
                             .arg(fps)
                       : tr("Wrote %1 frames (%2×%3, frame_00000.png ...) to %4")
                             .arg(result)
                             .arg(size[0])
                             .arg(size[1])
                             .arg(target));
  return true;
}

void SessionActions::copyView() {
  const CameraState s = area_->activeView()->controller().style()->GetCameraState();
  QApplication::clipboard()->setText(QString::fromStdString(cameraStateToJson(s).dump(2)));
}

bool SessionActions::pasteView() {
  try {
    const auto j = nlohmann::json::parse(QApplication::clipboard()->text().toStdString());
    area_->activeView()->controller().style()->SetCameraState(cameraStateFromJson(j, "clipboard"));
    return true;
  } catch (const std::exception& e) {
    error(tr("Paste View"), tr("The clipboard does not hold a quatview view: %1").arg(e.what()));
    return false;
  }
}

} // namespace qv
