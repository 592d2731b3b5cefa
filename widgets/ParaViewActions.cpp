// SPDX-License-Identifier: BSD-3-Clause
#include "ParaViewActions.h"

#include "MainWindow.h"
#include "RenderView.h"
#include "SceneDocument.h"
#include "SceneRenderer.h"
#include "SessionController.h"
#include "SessionPlayback.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "fileio/FileNames.h"
#include "meshio/MeshWriter.h"
#include "paraview/ParaViewExport.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkRenderWindow.h>

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>

#include <filesystem>

namespace qv {
namespace fs = std::filesystem;

ParaViewActions::ParaViewActions(QWidget* window, SceneDocument* document,
                                 SessionController* session, ViewArea* area)
    : QObject(window), window_(window), document_(document), session_(session), area_(area) {}

void ParaViewActions::populate(QMenu* menu) {
  QAction* script = menu->addAction(tr("ParaView &Script..."), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(window_, tr("Export ParaView Script To"));
    if (!dir.isEmpty()) {
      exportScript(dir);
    }
  });
  script->setObjectName(QStringLiteral("actionExportParaViewScript"));
  QAction* camera = menu->addAction(tr("ParaView &Camera..."), this, [this] {
    const QString p =
        QFileDialog::getSaveFileName(window_, tr("Export ParaView Camera"),
                                     QStringLiteral("view.pvcc"), tr("ParaView cameras (*.pvcc)"));
    if (!p.isEmpty()) {
      exportCamera(p);
    }
  });
  camera->setObjectName(QStringLiteral("actionExportParaViewCamera"));
}

bool ParaViewActions::exportScript(const QString& dir) {
  Session s = session_->session();
  if (s.keyframes.empty()) {
    // No key frames: the view as it is now, as a session of one frame (what
    // ParaView users export most: the picture in front of them).
    s.keyframes.push_back(
        captureKeyframe(0.0, area_->activeView()->controller(), document_->scene()));
  }
  const std::string out = dir.toStdString();
  ParaViewExportOptions opts = paraViewExportOptionsFor(s);
  const int* size = area_->activeView()->renderWindow()->GetSize();
  opts.width = size[0];
  opts.height = size[1];
  // As the view shows it.
  const Background& background = area_->activeView()->controller().viewOptions().background;
  opts.backgroundBottom = background.bottom;
  opts.backgroundTop = background.top;
  s.meshes.clear();
  if (document_->scene().section() != SectionPlane{}) {
    opts.clip = document_->scene().section(); // as the view shows it, where the session keys none
  }
  if (!document_->ensureAllMeshes()) {
    return false; // a build failed, and said so
  }
  try {
    const Scene& scene = document_->scene();
    for (std::size_t i = 0; i < scene.size(); ++i) {
      const SceneObject& o = scene.at(i);
      if (!o.visible) {
        continue; // what the view shows
      }
      if (!o.file.empty() && paraViewReadsFile(o.file)) {
        s.meshes.push_back({o.name, o.file});
        opts.geometry[o.id] = o.preview * o.baked; // the file holds neither
      } else if (o.volume) {
        // The grid, so ParaView's Clip of it is solid as quatview's section.
        const fs::path stem = fs::path(out) / "meshes" / (safeFileStem(o.name) + ".vtu");
        fs::create_directories(stem.parent_path());
        s.meshes.push_back({o.name, writeParaViewVolume(o.volume, stem.string())});
        opts.geometry[o.id] = o.preview * o.baked; // the grid is as the file has it
      } else {
        const fs::path copy = fs::path(out) / "meshes" / (safeFileStem(o.name) + ".ply");
        fs::create_directories(copy.parent_path());
        saveMesh(*o.mesh, copy.string()); // as it is now: baked geometry included
        s.meshes.push_back({o.name, copy.string()});
        opts.geometry[o.id] = o.preview;
      }
      s.meshes.back().id = o.id; // the key frames name the scene's objects
      if (!o.clipped) {
        opts.unclipped.insert(o.id); // Inspect > Cut Current Object, unticked
      }
      if (o.coloring.active() && o.colorField) {
        // ParaView reads this .vtp instead: the mesh as it is now (baked
        // geometry included) with the values it is coloured by.
        const fs::path vtp = fs::path(out) / "meshes" / (safeFileStem(o.name) + "-colouring.vtp");
        fs::create_directories(vtp.parent_path());
        opts.coloring[o.id] = writeParaViewColoring(scene, i, vtp.string());
        opts.geometry[o.id] = paraViewColorsTheVolume(o) ? o.preview * o.baked : o.preview;
      }
    }
    // The mesh paths are absolute; the script gets them relative to `out`.
    exportParaViewScript(s, (fs::path(out) / "session.json").string(), out, opts);
  } catch (const std::exception& e) {
    QMessageBox::warning(window_, tr("Export to ParaView failed"),
                         QString::fromStdString(e.what()));
    return false;
  }
  if (auto* main = qobject_cast<QMainWindow*>(window_)) {
    const QString text = tr("Wrote %1: render it with xvfb-run -a pvbatch %1")
                             .arg(QDir(dir).filePath(QString::fromLatin1(kParaViewScriptName)));
    if (auto* quatview = qobject_cast<MainWindow*>(main)) {
      quatview->showStatus(text, 10000);
    } else {
      main->statusBar()->showMessage(text, 10000);
    }
  }
  return true;
}

bool ParaViewActions::exportCamera(const QString& pvccPath) {
  try {
    exportParaViewCamera(area_->activeView()->controller().style()->GetCameraState(),
                         pvccPath.toStdString());
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(window_, tr("Export ParaView Camera failed"),
                         QString::fromStdString(e.what()));
    return false;
  }
}

} // namespace qv
