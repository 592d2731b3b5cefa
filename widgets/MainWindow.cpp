#include "MainWindow.h"

#include "MeshLoader.h"
#include "RenderView.h"
#include "SceneDocument.h"
#include "ViewController.h"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

namespace qv {

MainWindow::MainWindow(SceneDocument* document, QWidget* parent)
    : QMainWindow(parent), document_(document), view_(new RenderView(this)) {
  setWindowTitle(QStringLiteral("quatview"));
  setCentralWidget(view_);
  createActions();
  connect(document_, &SceneDocument::objectsChanged, this, &MainWindow::onObjectsChanged);
  statusBar()->showMessage(tr("Ready"));
  resize(1024, 768);
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  openAction_ = file->addAction(tr("&Open..."), this, [this] {
    const QStringList files = QFileDialog::getOpenFileNames(
        this, tr("Open Mesh"), QString(),
        tr("Meshes (%1);;All files (*)").arg(QString::fromStdString(meshFileFilter())));
    if (!files.isEmpty()) {
      openFiles(files);
    }
  });
  openAction_->setShortcut(QKeySequence::Open);
  file->addSeparator();
  quitAction_ = file->addAction(tr("&Quit"), this, &QWidget::close);
  quitAction_->setShortcut(QKeySequence::Quit);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About quatview"), this, &MainWindow::showAbout);
}

void MainWindow::openFiles(const QStringList& files) {
  const QStringList errors = document_->openFiles(files);
  if (!errors.isEmpty()) {
    QMessageBox::warning(this, tr("Could not open"), errors.join(QLatin1Char('\n')));
  }
}

void MainWindow::onObjectsChanged() {
  view_->controller().syncScene(document_->scene());
  view_->render();
  statusBar()->showMessage(tr("%n object(s)", nullptr, static_cast<int>(document_->scene().size())));
}

void MainWindow::showAbout() {
  QMessageBox::about(this, tr("About quatview"),
                     tr("<b>quatview %1</b><p>A mesh inspector with a quaternion trackball.</p>")
                         .arg(QCoreApplication::applicationVersion()));
}

} // namespace qv
