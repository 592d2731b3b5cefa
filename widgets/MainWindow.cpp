#include "MainWindow.h"

#include "ColorDock.h"
#include "EventPlayer.h"
#include "InspectionActions.h"
#include "InspectionEdits.h"
#include "MeasurementsDock.h"
#include "MeshInfoDock.h"
#include "MeshLoadJob.h"
#include "ObjectMode.h"
#include "ParaViewActions.h"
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
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>

namespace qv {
namespace {
constexpr int kMaxRecent = 10;
constexpr int kLayoutVersion = 4; // docks as in createDocks() (3: Measurements, 4: Colour)
constexpr int kDockColumnWidth = 280;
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
  createStatusBar();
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
  });
  connect(document_, &SceneDocument::warnings, this, [this](const QStringList& w) {
    statusBar()->showMessage(w.join(QStringLiteral("; ")), 10000);
  });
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
  connect(sessionActions_, &SessionActions::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, 15000); });
  connect(inspection_, &InspectionActions::message, this,
          [this](const QString& text, int ms) { statusBar()->showMessage(text, ms); });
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
  infoDock_->raise();
  // On the right, shown by Inspect > Measurements or the first measurement:
  // the default window keeps its one column of docks.
  addDockWidget(Qt::RightDockWidgetArea, inspection_->measurementsDock());
  inspection_->measurementsDock()->hide();
  connect(inspection_->edits(), &InspectionEdits::sectionChanged, sceneDock_,
          &SceneDock::refreshSectionRow);
  connect(sceneDock_, &SceneDock::sectionToggled, inspection_->edits(),
          &InspectionEdits::setSectionEnabled);
  connect(sceneDock_, &SceneDock::sectionChosen, inspection_, &InspectionActions::pickSectionPlane);
  sessionDock_ = new SessionDock(session_, this);
  addDockWidget(Qt::BottomDockWidgetArea, sessionDock_);
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  resizeDocks({sceneDock_}, {kDockColumnWidth}, Qt::Horizontal);
  resizeDocks({sceneDock_, infoDock_}, {170, 400}, Qt::Vertical);
  connect(sceneDock_, &SceneDock::currentChanged, this, [this](int i) {
    infoDock_->showObject(i);
    transformDock_->setObject(i);
    colorDock_->setObject(i);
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
  redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)});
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
  named(object->addAction(tr("&Pick / Release Object Under Cursor\tP"), this,
                          [this] {
                            // The same path as the P key: at the cursor in the active view.
                            RenderView* v = activeView();
                            const QPoint p = v->vtkWidget()->mapFromGlobal(QCursor::pos());
                            const int h = v->vtkWidget()->height();
                            v->controller().objectMode().togglePick(p.x(), h - 1 - p.y());
                            v->render();
                          }),
        "actionPick");
  named(object->addAction(tr("Select Current Object"), this,
                          [this] {
                            if (currentObject() >= 0) {
                              activeView()->controller().objectMode().select(
                                  static_cast<std::size_t>(currentObject()));
                              activeView()->render();
                            }
                          }),
        "actionSelectCurrent");
  named(object->addAction(tr("&Reset Transform"), this,
                          [this] {
                            const auto sel = activeView()->controller().objectMode().selected();
                            const int i = sel ? static_cast<int>(*sel) : currentObject();
                            if (i >= 0) {
                              document_->resetTransform(static_cast<std::size_t>(i));
                            }
                          }),
        "actionResetTransform");
  object->addAction(transformDock_->toggleViewAction());
  object->addAction(colorDock_->toggleViewAction());

  inspection_->populate(menuBar()->addMenu(tr("&Inspect")));
  sessionActions_->populateSession(menuBar()->addMenu(tr("&Session")));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  named(help->addAction(tr("&Keyboard and Mouse..."), this, &MainWindow::showShortcuts),
        "actionShortcuts")
      ->setShortcut(QKeySequence::HelpContents);
  named(help->addAction(tr("&About quatview"), this, &MainWindow::showAbout), "actionAbout");
  rebuildRecentMenu();
}

void MainWindow::createStatusBar() {
  modeLabel_ = new QLabel(this);
  frameLabel_ = new QLabel(this);
  trianglesLabel_ = new QLabel(this);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 0);
  progress_->setMaximumWidth(160);
  progress_->hide();
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(trianglesLabel_);
  statusBar()->addPermanentWidget(frameLabel_);
  statusBar()->addPermanentWidget(modeLabel_);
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
  connect(view, &RenderView::objectChanged, this, [this, view](int i) {
    // The manipulated view already shows it; the others follow.
    for (int k = 0; k < area_->viewCount(); ++k) {
      if (area_->view(k) != view) {
        area_->view(k)->controller().updateObject(static_cast<std::size_t>(i));
        area_->view(k)->render();
      }
    }
  });
  connect(view, &RenderView::pickModeChanged, this, &MainWindow::updateStatus);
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

QString MainWindow::statusMode() const {
  return modeLabel_->text();
}

QString MainWindow::statusTriangles() const {
  return trianglesLabel_->text();
}

void MainWindow::updateStatus() {
  RenderView* v = activeView();
  const auto sel = v->controller().objectMode().selected();
  const bool plane = v->controller().objectMode().sectionPlaneSelected();
  modeLabel_->setText(
      plane ? tr("Object: section plane")
      : sel && *sel < document_->scene().size()
          ? tr("Object: %1").arg(QString::fromStdString(document_->scene().at(*sel).name))
          : tr("Camera"));
  modeLabel_->setStyleSheet(
      sel || plane ? QStringLiteral("QLabel { background: #f0b020; color: black; padding: 0 6px; }")
                   : QString());
  frameLabel_->setText(
      tr("%1 ms").arg(v->renderer()->GetLastRenderTimeInSeconds() * 1000.0, 0, 'f', 1));
  trianglesLabel_->setText(
      tr("%L1 triangles").arg(v->controller().sceneRenderer().triangleCount()));
}

void MainWindow::onObjectsChanged() {
  for (int i = 0; i < area_->viewCount(); ++i) {
    area_->view(i)->controller().objectMode().release(); // indices may have moved
  }
  area_->syncScene(document_->scene());
  updateStatus();
}

void MainWindow::openFiles(const QStringList& files) {
  ++loadsRunning_;
  progress_->show();
  auto* job = new MeshLoadJob(files, this);
  connect(job, &MeshLoadJob::finished, this, &MainWindow::onLoaded);
}

QStringList MainWindow::openFilesNow(const QStringList& files) {
  const std::size_t before = document_->scene().size();
  const QStringList errors = document_->openFiles(files);
  QStringList opened; // a file that failed is no recent file
  for (std::size_t i = before; i < document_->scene().size(); ++i) {
    opened << QString::fromStdString(document_->scene().at(i).file);
  }
  addRecent(opened);
  return errors;
}

void MainWindow::onLoaded(MeshLoadResult* result, bool cancelled) {
  if (--loadsRunning_ == 0) {
    progress_->hide();
  }
  if (cancelled) {
    statusBar()->showMessage(tr("Loading cancelled"), 5000);
  } else {
    QStringList opened; // a file that failed is no recent file
    for (const OpenedMesh& m : result->meshes) {
      opened << QString::fromStdString(fileOf(m));
    }
    document_->addLoaded(std::move(result->meshes));
    addRecent(opened);
    showErrors(tr("Could not open"), result->errors);
  }
  emit loadFinished();
}

void MainWindow::showErrors(const QString& title, const QStringList& errors) {
  if (!errors.isEmpty()) {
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
  const QString folder = QSettings().value(QStringLiteral("lastDirectory")).toString();
  auto* dialog = new QFileDialog(
      this, tr("Open Meshes"), folder,
      tr("Meshes (%1);;All files (*)").arg(QString::fromStdString(meshFileFilter())));
  dialog->setObjectName(QStringLiteral("openDialog"));
  dialog->setFileMode(QFileDialog::ExistingFiles);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QFileDialog::filesSelected, this, &MainWindow::openFiles);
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

void MainWindow::addRecent(const QStringList& files) {
  if (files.isEmpty()) {
    return;
  }
  QSettings settings;
  settings.setValue(QStringLiteral("lastDirectory"), QFileInfo(files.last()).absolutePath());
  QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
  for (const QString& f : files) {
    const QString abs = QFileInfo(f).absoluteFilePath();
    recent.removeAll(abs);
    recent.prepend(abs);
  }
  while (recent.size() > kMaxRecent) {
    recent.removeLast();
  }
  settings.setValue(QStringLiteral("recentFiles"), recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
  for (const QString& f : recent) {
    recentMenu_->addAction(QFileInfo(f).fileName(), this, [this, f] { openFiles({f}); })
        ->setToolTip(f);
  }
  recentMenu_->setEnabled(!recent.isEmpty());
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
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray(), kLayoutVersion);
  viewActions_->spinAction()->setChecked(
      settings.value(QStringLiteral("view/spin"), true).toBool());
  viewActions_->lodAction()->setChecked(
      settings.value(QStringLiteral("view/levelOfDetail"), true).toBool());
  viewActions_->gridAction()->setChecked(
      settings.value(QStringLiteral("view/grid"), false).toBool());
  viewActions_->setBackground(
      settings.value(QStringLiteral("view/background"), QStringLiteral("gradient")).toString());
  viewActions_->linkAction()->setChecked(
      settings.value(QStringLiteral("view/linked"), true).toBool());
  const auto mode = rotationModeFromName(
      settings.value(QStringLiteral("view/rotationMode")).toString().toStdString());
  viewActions_->setRotationMode(mode.value_or(RotationMode::Incremental));
  viewActions_->setRotationStep(
      settings.value(QStringLiteral("view/rotationStep"), 15.0).toDouble());
}

void MainWindow::writeSettings() {
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState(kLayoutVersion));
  settings.setValue(QStringLiteral("view/spin"), viewActions_->spinAction()->isChecked());
  settings.setValue(QStringLiteral("view/levelOfDetail"), viewActions_->lodAction()->isChecked());
  settings.setValue(QStringLiteral("view/grid"), viewActions_->gridAction()->isChecked());
  settings.setValue(QStringLiteral("view/background"), viewActions_->background());
  settings.setValue(QStringLiteral("view/linked"), viewActions_->linkAction()->isChecked());
  settings.setValue(QStringLiteral("view/rotationMode"),
                    QString::fromStdString(rotationModeName(viewActions_->rotationMode())));
  settings.setValue(QStringLiteral("view/rotationStep"), viewActions_->rotationStep());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (document_->modified() || session_->modified()) {
    const auto answer = QMessageBox::question(
        this, tr("Quit quatview"),
        session_->modified() ? tr("The camera session has changes that are not saved. Quit anyway?")
                             : tr("The scene has changes that are not saved. Quit anyway?"),
        QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
    if (answer != QMessageBox::Discard) {
      event->ignore();
      return;
    }
  }
  writeSettings();
  event->accept();
}

} // namespace qv
