// SPDX-License-Identifier: BSD-3-Clause
#include "MeshLoadJob.h"

#include "scene/FileObjects.h"

#include <QProgressDialog>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <memory>

namespace qv {

MeshLoadJob::MeshLoadJob(const QStringList& files, QWidget* dialogParent, bool asSeries) {
  if (dialogParent) {
    dialog_ = new QProgressDialog(tr("Loading %n mesh(es)...", nullptr, files.size()), tr("Cancel"),
                                  0, 0, dialogParent);
    dialog_->setWindowModality(Qt::WindowModal);
    dialog_->setMinimumDuration(300); // quick loads show no dialog
    connect(dialog_, &QProgressDialog::canceled, this, &MeshLoadJob::cancel);
  }
  connect(&watcher_, &QFutureWatcher<MeshLoadResult*>::finished, this, [this] {
    std::unique_ptr<MeshLoadResult> result(watcher_.result());
    if (dialog_) {
      dialog_->reset();
      dialog_->deleteLater();
      dialog_ = nullptr;
    }
    emit finished(result.get(), cancelled_);
    deleteLater();
  });
  watcher_.setFuture(QtConcurrent::run([files, asSeries]() {
    std::vector<std::string> paths;
    for (const QString& f : files) {
      paths.push_back(f.toStdString());
    }
    OpenedFiles opened = openFiles(paths, asSeries);
    auto* r = new MeshLoadResult;
    r->meshes = std::move(opened.meshes);
    r->names = std::move(opened.names);
    r->files = std::move(opened.files);
    for (const std::string& e : opened.errors) {
      r->errors << QString::fromStdString(e);
    }
    return r;
  }));
}

MeshLoadJob::~MeshLoadJob() {
  watcher_.waitForFinished();
}

void MeshLoadJob::cancel() {
  cancelled_ = true;
}

} // namespace qv
