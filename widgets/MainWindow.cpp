// SPDX-License-Identifier: BSD-3-Clause
#include "MainWindow.h"

#include "ColorDock.h"
#include "DataTimeBar.h"
#include "EventPlayer.h"
#include "FileReload.h"
#include "InspectionActions.h"
#include "InspectionEdits.h"
#include "MeasurementsDock.h"
#include "MeshInfoDock.h"
#include "MeshLoadJob.h"
#include "ObjectActions.h"
#include "ObjectMode.h"
#include "ParaViewActions.h"
#include "QuitQuestion.h"
#include "RecentFiles.h"
#include "RenderView.h"
#include "SceneDock.h"
#include "SceneDocument.h"
#include "SceneRenderer.h"
#include "Screenshot.h"
#include "SessionActions.h"
#include "SessionController.h"
#include "SessionDock.h"
#include "TransformDock.h"
#include "ViewActions.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "ViewKeyForwarder.h"
#include "WindowStatusBar.h"
#include "batch/EventLog.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"
#include "session/SessionJson.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <cstdio>

namespace qv {
namespace {
constexpr int kLayoutVersion = 5; // docks as in createDocks() (4: Colour, 5: Measurements tabbed)
constexpr int kDockColumnWidth = 280;
// The platform's redo keys and Ctrl+Shift+Z, each once: a sequence bound
// twice to one action is "ambiguous" to Qt, which then triggers nothing (on
// X11 QKeySequence::Redo is Ctrl+Shift+Z already).
QList<QKeySequence> redoShortcuts() {
  QList<QKeySequence> keys = QKeySequence::keyBindings(QKeySequence::Redo);
  const QKeySequence ctrlShiftZ(Qt::CTRL | Qt::SHIFT | Qt::Key_Z);
  if (!keys.contains(ctrlShiftZ)) {
    keys << ctrlShiftZ;
  }
  return keys;
}
bool isMeshPath(const QString& path) {
  return isSupportedMeshExtension(QFileInfo(path).suffix().toLower().toStdString());
}
} // namespace

MainWindow::MainWindow(SceneDocument* document, QWidget* parent)
    : QMainWindow(parent), document_(document), area_(new ViewArea(this)) {
  setWindowTitle(QStringLiteral("quatview[*]"));
  setObjectName(QStringLiteral("MainWindow"));
  setCentralWidget(area_);
  setAcceptDrops(true);
  session_ = new SessionController(document_, this);
  session_->setView(area_->activeView());
  sessionActions_ = new SessionActions(this, document_, session_, area_);
  paraViewActions_ = new ParaViewActions(this, document_, session_, area_);
  inspection_ = new InspectionActions(this, document_, area_, [this] { return currentObject(); });
  createDocks();
  createMenus();
  status_ = new WindowStatusBar(statusBar());
  for (int i = 0; i < area_->viewCount(); ++i) {
    connectView(area_->view(i));
  }
  connect(area_, &ViewArea::viewsRecreated, this, [this] {
    for (int i = 0; i < area_->viewCount(); ++i) {
      connectView(area_->view(i));
    }
    updateStatus();
  });
  connect(area_, &ViewArea::activeViewChanged, this, [this](RenderView* v) {
    session_->setView(v);
    viewActions_->syncFromView();
    updateStatus();
  });
  connect(document_, &SceneDocument::objectsChanged, this, &MainWindow::onObjectsChanged);
  connect(document_, &SceneDocument::objectChanged, this, [this](int i) {
    area_->updateObject(i);
    updateStatus();
    if (i == currentObject()) {
      viewActions_->syncDisplayStyle();
    }
    updateTitle();
  });
  // A move, live in a view or played by a session: every view follows.
  connect(document_, &SceneDocument::objectMoved, this, [this](int i) {
    area_->objectMoved(i);
    updateStatus();
  });
  connect(document_, &SceneDocument::warnings, this,
          [this](const QStringList& w) { showStatus(w.join(QStringLiteral("; ")), 10000); });
  // A mesh built behind its first frame: drawn again only when it differs
  // from the file's arrays (its polydata is new).
  connect(document_, &SceneDocument::meshBuilt, this, [this](int i, bool replaced) {
    if (replaced) {
      area_->syncScene(document_->scene());
    } else {
      area_->updateObject(i);
    }
    updateStatus();
  });
  connect(document_, &SceneDocument::buildFailed, this,
          [this](const QString& error) { showErrors(tr("Could not open"), {error}); });
  connect(document_->undoStack(), &QUndoStack::cleanChanged, this,
          [this](bool clean) { setWindowModified(!clean); });
  connect(sessionActions_, &SessionActions::pathChanged, this, &MainWindow::updateTitle);
  connect(sessionActions_, &SessionActions::message, this,
          [this](const QString& text) { showStatus(text, 15000); });
  connect(inspection_, &InspectionActions::message, this,
          [this](const QString& text, int ms) { showStatus(text, ms); });
  // Single keys reach the view under the pointer whatever has the focus.
  keys_ = new ViewKeyForwarder(area_, this);
  qApp->installEventFilter(keys_);
  resize(1280, 860);
  readSettings();
  updateStatus();
}

MainWindow::~MainWindow() = default;

RenderView* MainWindow::activeView() const {
  return area_->activeView();
}

QAction* MainWindow::action(const QString& objectName) const {
  return findChild<QAction*>(objectName);
}

int MainWindow::currentObject() const {
  return sceneDock_->currentIndex();
}

void MainWindow::createDocks() {
  // The view gets most of the window (as in f3d, ParaView, MeshLab): one
  // column on the left, the scene over tabbed info and transform, and the
  // session as a strip along the bottom.
  sceneDock_ = new SceneDock(document_, this);
  infoDock_ = new MeshInfoDock(document_, this);
  transformDock_ = new TransformDock(document_, this);
  colorDock_ = new ColorDock(document_, this);
  addDockWidget(Qt::LeftDockWidgetArea, sceneDock_);
  addDockWidget(Qt::LeftDockWidgetArea, infoDock_);
  tabifyDockWidget(infoDock_, transformDock_);
  tabifyDockWidget(transformDock_, colorDock_);
  // A tab beside the Scene list, there from the start: the first
  // measurement raises it without resizing the view (a dock appearing beside
  // the view made the model jump).
  tabifyDockWidget(sceneDock_, inspection_->measurementsDock());
  sceneDock_->raise();
  infoDock_->raise();
  connect(inspection_->edits(), &InspectionEdits::sectionChanged, sceneDock_,
          &SceneDock::refreshSectionRow);
  connect(sceneDock_, &SceneDock::sectionToggled, inspection_->edits(),
          &InspectionEdits::setSectionEnabled);
  connect(sceneDock_, &SceneDock::sectionChosen, inspection_, &InspectionActions::pickSectionPlane);
  dataTime_ = new DataTimeBar(document_, this);
  connect(dataTime_, &DataTimeBar::openSeriesRequested, this,
          [this](const QStringList& files) { openFiles(files, true); });
  connect(document_, &SceneDocument::dataTimeChanged, this, &MainWindow::updateStatus);
  connect(dataTime_, &DataTimeBar::message, this, &MainWindow::showStatus);
  sessionDock_ = new SessionDock(session_, this, dataTime_);
  addDockWidget(Qt::BottomDockWidgetArea, sessionDock_);
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  resizeDocks({sceneDock_}, {kDockColumnWidth}, Qt::Horizontal);
  resizeDocks({sceneDock_, infoDock_}, {170, 400}, Qt::Vertical);
  connect(sceneDock_, &SceneDock::currentChanged, this, [this](int i) {
    infoDock_->showObject(i);
    transformDock_->setObject(i);
    colorDock_->setObject(i);
    if (viewActions_) {
      viewActions_->syncDisplayStyle();
    }
  });
  connect(document_, &SceneDocument::geometryChanged, infoDock_, [this](int i) {
    if (i == currentObject()) {
      infoDock_->showObject(i);
    }
  });
}

void MainWindow::createMenus() {
  auto named = [](QAction* a, const char* name) {
    a->setObjectName(QString::fromLatin1(name));
    return a;
  };
  QMenu* file = menuBar()->addMenu(tr("&File"));
  named(file->addAction(tr("&Open..."), this, &MainWindow::showOpenDialog), "actionOpen")
      ->setShortcut(QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  recentMenu_->setObjectName(QStringLiteral("menuRecent"));
  file->addSeparator();
  dataTime_->populateFile(file);
  reload_ = new FileReload(document_, this);
  reload_->populateFile(file);
  connect(reload_, &FileReload::message, this, &MainWindow::showStatus);
  connect(reload_, &FileReload::errors, this,
          [this](const QStringList& e) { showErrors(tr("Could not reload"), e); });
  sessionActions_->populateFile(file);
  QMenu* paraview = file->addMenu(tr("Export to &ParaView"));
  paraview->setObjectName(QStringLiteral("menuExportParaView"));
  paraViewActions_->populate(paraview);
  file->addSeparator();
  // Qt's SaveAs binding is empty on a desktop without a platform theme.
  named(file->addAction(tr("Save Mesh &As..."), this, &MainWindow::saveMeshAs), "actionSaveMeshAs")
      ->setShortcut(QKeySequence::keyBindings(QKeySequence::SaveAs)
                        .value(0, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)));
  file->addSeparator();
  named(file->addAction(tr("Save Scree&nshot..."), this, &MainWindow::saveScreenshot),
        "actionScreenshot")
      ->setShortcut(QKeySequence(Qt::Key_F12));
  file->addSeparator();
  named(file->addAction(tr("&Quit"), this, &QWidget::close), "actionQuit")
      ->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = named(document_->undoStack()->createUndoAction(this, tr("&Undo")), "actionUndo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = named(document_->undoStack()->createRedoAction(this, tr("&Redo")), "actionRedo");
  redo->setShortcuts(redoShortcuts());
  edit->addAction(undo);
  edit->addAction(redo);
  sessionActions_->populateEdit(edit);

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  viewActions_ = new ViewActions(
      area_, document_, [this] { return currentObject(); }, this);
  viewActions_->populate(viewMenu_);
  named(viewActions_->resetAction(), "actionResetView");
  named(viewActions_->spinAction(), "actionSpin");
  named(viewActions_->lodAction(), "actionLevelOfDetail");
  named(viewActions_->gridAction(), "actionGrid");
  named(viewActions_->linkAction(), "actionLinkCameras");
  QMenu* docks = viewMenu_->addMenu(tr("Doc&ks"));
  for (QDockWidget* d :
       std::initializer_list<QDockWidget*>{sceneDock_, infoDock_, transformDock_, colorDock_,
                                           sessionDock_, inspection_->measurementsDock()}) {
    docks->addAction(d->toggleViewAction());
  }

  QMenu* object = menuBar()->addMenu(tr("&Object"));
  objectActions_ = new ObjectActions(
      document_, area_, [this] { return currentObject(); }, this);
  objectActions_->populate(object);
  object->addAction(transformDock_->toggleViewAction());
  object->addAction(colorDock_->toggleViewAction());

  inspection_->populate(menuBar()->addMenu(tr("&Inspect")));
  sessionActions_->populateSession(menuBar()->addMenu(tr("&Session")));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  named(help->addAction(tr("&Keyboard and Mouse..."), this, &MainWindow::showShortcuts),
        "actionShortcuts")
      ->setShortcut(QKeySequence::HelpContents);
  named(help->addAction(tr("&About quatview"), this, &MainWindow::showAbout), "actionAbout");
  recent_ = new RecentFiles(
      recentMenu_, [this](const QStringList& files) { openFiles(files); }, this);
}

void MainWindow::connectView(RenderView* view) {
  if (view->property("qvConnected").toBool()) {
    return;
  }
  view->setProperty("qvConnected", true);
  inspection_->connectView(view);
  view->controller().setStepCallback([this](const ManipulationStep& step) {
    if (!step.index) {
      inspection_->recordPlaneMove(step);
      return;
    }
    document_->setMatrix(*step.index, step.before, step.after,
                         tr("Move %1").arg(document_->objectName(*step.index)));
  });
  connect(view, &RenderView::pickModeChanged, this, [this, view] {
    // What p picked is the current object everywhere: the Scene dock's row,
    // and with it the Transform, Colour and Mesh Info docks.
    ObjectMode& mode = view->controller().objectMode();
    if (const auto sel = mode.selected()) {
      sceneDock_->setCurrentIndex(static_cast<int>(*sel));
    } else if (mode.sectionPlaneSelected()) {
      sceneDock_->setSectionCurrent();
    }
    updateStatus();
  });
  connect(view, &RenderView::keyframeRequested, this, [this, view] {
    session_->setView(view);
    session_->addKeyframeAtCursor();
  });
  connect(view, &RenderView::cameraChanged, session_, &SessionController::onCameraChanged);
  connect(view, &RenderView::cameraChanged, this, [this, view] {
    if (view == activeView()) {
      viewActions_->syncFromView();
    }
  });
  connect(view, &RenderView::interactionEnded, this, &MainWindow::updateStatus);
}

void MainWindow::showStatus(const QString& text, int ms) {
  status_->showMessage(text, ms);
}

QString MainWindow::statusMode() const {
  return status_->mode();
}

QString MainWindow::statusTriangles() const {
  return status_->triangles();
}

void MainWindow::updateStatus() {
  status_->update(activeView(), document_->scene());
}

void MainWindow::onObjectsChanged() {
  for (int i = 0; i < area_->viewCount(); ++i) {
    area_->view(i)->controller().objectMode().release(); // indices may have moved
  }
  area_->syncScene(document_->scene());
  updateStatus();
  updateTitle();
}

void MainWindow::openFiles(const QStringList& files, bool asSeries) {
  ++loadsRunning_;
  status_->setLoading(true);
  auto* job = new MeshLoadJob(files, this, asSeries);
  connect(job, &MeshLoadJob::finished, this, &MainWindow::onLoaded);
}

QStringList MainWindow::openFilesNow(const QStringList& files, bool undoable, bool asSeries) {
  QStringList opened; // a file that failed is no recent file
  const QStringList errors = document_->openFiles(files, undoable, &opened, asSeries);
  recent_->add(opened);
  return errors;
}

void MainWindow::onLoaded(MeshLoadResult* result, bool cancelled) {
  if (--loadsRunning_ == 0) {
    status_->setLoading(false);
  }
  if (cancelled) {
    statusBar()->showMessage(tr("Loading cancelled"), 5000);
  } else {
    QStringList opened; // a file that failed is no recent file
    for (const std::string& f : result->files) {
      opened << QString::fromStdString(f);
    }
    document_->addLoaded(std::move(result->meshes), result->names);
    recent_->add(opened);
    showErrors(tr("Could not open"), result->errors);
  }
  emit loadFinished();
}

void MainWindow::showErrors(const QString& title, const QStringList& errors) {
  if (!errors.isEmpty()) {
    for (const QString& e : errors) {
      std::fprintf(stderr, "quatview: %s\n", qPrintable(e)); // whole, for a terminal or a log
    }
    QMessageBox::warning(this, title, errors.join(QLatin1Char('\n')));
  }
}

bool MainWindow::playEventLog(const QString& path, QString* error) {
  try {
    const auto events = readEventLog(path.toStdString());
    playEvents(activeView()->renderWindow()->GetInteractor(), events);
    return true;
  } catch (const EventLogError& e) {
    if (error) {
      *error = QString::fromStdString(e.what());
    }
    return false;
  }
}

void MainWindow::showOpenDialog() {
  // open(), not exec(): the window keeps running (renders, loads) meanwhile.
  // In the folder of the last file opened, not the working directory.
  const QString folder = RecentFiles::lastDirectory();
  auto* dialog = new QFileDialog(this, tr("Open Meshes"), folder,
                                 tr("Meshes and time series (%1 *.pvd *.series);;All files (*)")
                                     .arg(QString::fromStdString(meshFileFilter())));
  dialog->setObjectName(QStringLiteral("openDialog"));
  dialog->setFileMode(QFileDialog::ExistingFiles);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QFileDialog::filesSelected, this,
          [this](const QStringList& files) { openFiles(files); });
  dialog->open();
}

void MainWindow::saveMeshAs() {
  const int i = currentObject();
  if (i < 0) {
    showErrors(tr("Save Mesh"), {tr("Select an object in the Scene dock first.")});
    return;
  }
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save Mesh As"), QString(),
      tr("Meshes (%1)").arg(QString::fromStdString(writableMeshFileFilter())));
  if (path.isEmpty()) {
    return;
  }
  if (!document_->ensureMesh(static_cast<std::size_t>(i))) {
    return; // its build failed, and said so
  }
  try {
    // A .vtp keeps the arrays, and a computed field the object is coloured by.
    const SceneObject& o = document_->scene().at(static_cast<std::size_t>(i));
    FieldList fields = o.fields;
    if (o.colorField && findField(fields, o.colorField->name) == nullptr) {
      fields.push_back(*o.colorField);
    }
    saveMesh(*o.mesh, path.toStdString(), {}, fields);
    statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
  } catch (const std::exception& e) {
    showErrors(tr("Save Mesh"), {QString::fromStdString(e.what())});
  }
}

void MainWindow::saveScreenshot() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save Screenshot"), QStringLiteral("quatview.png"), tr("PNG images (*.png)"));
  if (path.isEmpty()) {
    return;
  }
  try {
    qv::saveScreenshot(activeView()->renderWindow(), path.toStdString());
  } catch (const std::exception& e) {
    showErrors(tr("Save Screenshot"), {QString::fromStdString(e.what())});
  }
}

void MainWindow::showShortcuts() {
  QMessageBox box(this);
  box.setWindowTitle(tr("Keyboard and Mouse"));
  box.setText(QStringLiteral("<pre>%1</pre>").arg(RenderView::shortcutsText().toHtmlEscaped()));
  box.exec();
}

void MainWindow::showAbout() {
  QMessageBox::about(
      this, tr("About quatview"),
      tr("<b>quatview %1</b><p>A mesh inspector with a quaternion virtual trackball.</p>"
         "<p>Qt %2, VTK 9.1, OpenMesh, GLM.</p>")
          .arg(QCoreApplication::applicationVersion(), QString::fromLatin1(qVersion())));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) {
    for (const QUrl& url : event->mimeData()->urls()) {
      if (url.isLocalFile() &&
          (isMeshPath(url.toLocalFile()) || isSessionPath(url.toLocalFile().toStdString()))) {
        event->acceptProposedAction();
        return;
      }
    }
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList files;
  for (const QUrl& url : event->mimeData()->urls()) {
    if (!url.isLocalFile()) {
      continue;
    }
    if (isSessionPath(url.toLocalFile().toStdString())) {
      sessionActions_->openSession(url.toLocalFile());
    } else {
      files << url.toLocalFile();
    }
  }
  event->acceptProposedAction();
  if (!files.isEmpty()) {
    openFiles(files);
  }
}

void MainWindow::readSettings() {
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  // A layout saved by an older version (other docks) is not restored.
  layoutRestored_ =
      restoreState(settings.value(QStringLiteral("window/state")).toByteArray(), kLayoutVersion);
  viewActions_->readSettings(settings);
}

void MainWindow::writeSettings() {
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState(kLayoutVersion));
  viewActions_->writeSettings(settings);
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  // After the layout has placed the docks for the new size.
  QTimer::singleShot(0, this, &MainWindow::keepViewsLarge);
}

void MainWindow::keepViewsLarge() {
  // The views keep at least half of the window's width and height (issue
  // 27): docked columns and the session strip give way, their contents
  // scroll (DockScroll.h). Only what is larger than its share shrinks, so
  // a column the user narrowed stays as it is.
  const int halfWidth = width() / 2,
            halfHeight = (centralWidget()->height() + sessionDock_->height()) / 2;
  if (!layoutRestored_ && !firstLayoutDone_ && isVisible()) {
    // The first time the window is shown small, the column gets what it
    // would have up to the views' half, not the bare minimum Qt leaves it.
    firstLayoutDone_ = true;
    resizeDocks({sceneDock_}, {std::min(kDockColumnWidth, halfWidth - 8)}, Qt::Horizontal);
  }
  for (Qt::DockWidgetArea area : {Qt::LeftDockWidgetArea, Qt::RightDockWidgetArea}) {
    QList<QDockWidget*> column;
    QList<int> widths;
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
      if (dockWidgetArea(d) == area && d->isVisible() && !d->isFloating()) {
        column << d;
        widths << std::min(d->width(), std::max(80, halfWidth - 8));
      }
    }
    if (!column.isEmpty() && column.first()->width() > halfWidth - 8) {
      resizeDocks(column, widths, Qt::Horizontal);
    }
  }
  if (sessionDock_->isVisible() && !sessionDock_->isFloating() &&
      sessionDock_->height() > halfHeight - 8) {
    resizeDocks({sessionDock_}, {std::max(60, halfHeight / 2)}, Qt::Vertical);
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!QuitQuestion(this, *document_, *session_, *sessionActions_).mayClose()) {
    event->ignore(); // cancelled, or the save did not happen
    return;
  }
  writeSettings();
  event->accept();
}

void MainWindow::updateTitle() {
  // "name — quatview", the session's file or the first object's; [*] is
  // Qt's mark for unsaved changes.
  QString name;
  const Scene& scene = document_->scene();
  if (!sessionActions_->sessionPath().isEmpty()) {
    name = QFileInfo(sessionActions_->sessionPath()).fileName();
  } else if (!scene.empty()) {
    const SceneObject& o = scene.at(0);
    name = o.file.empty() ? QString::fromStdString(o.name)
                          : QFileInfo(QString::fromStdString(o.file)).fileName();
    if (scene.size() > 1) {
      name += tr(" and %1 more").arg(scene.size() - 1);
    }
  }
  setWindowTitle(name.isEmpty() ? QStringLiteral("quatview[*]")
                                : name + QStringLiteral(" \u2014 quatview[*]"));
}

} // namespace qv
