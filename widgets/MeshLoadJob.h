// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Loads mesh files on a worker thread, so the window stays responsive. A
// progress dialog offers Cancel: the reader cannot be interrupted mid-file,
// so a cancelled job's result is dropped when it arrives.
#include "LoadedMeshList.h"

#include <QFutureWatcher>
#include <QObject>
#include <QStringList>

#include <string>
#include <vector>

class QProgressDialog;
class QWidget;

namespace qv {

struct MeshLoadResult {
  LoadedMeshList meshes;
  std::vector<std::string> names; // one per mesh (a multiblock's blocks by their path)
  std::vector<std::string> files; // the given files that opened something
  QStringList errors;             // one line each: "FILE: problem"
};

class MeshLoadJob : public QObject {
  Q_OBJECT
public:
  // Starts at once; the job deletes itself after finished().
  // With `asSeries` the files are one time series (scene/FileObjects.h).
  MeshLoadJob(const QStringList& files, QWidget* dialogParent, bool asSeries = false);
  ~MeshLoadJob() override;
  void cancel();

signals:
  void finished(qv::MeshLoadResult* result, bool cancelled);

private:
  QFutureWatcher<MeshLoadResult*> watcher_;
  QProgressDialog* dialog_ = nullptr;
  bool cancelled_ = false;
};

} // namespace qv
