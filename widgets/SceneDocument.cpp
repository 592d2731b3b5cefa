#include "SceneDocument.h"

#include "MeshLoadError.h"
#include "MeshLoader.h"
#include "Primitives.h"

#include <QFileInfo>

namespace qv {

SceneDocument::SceneDocument(QObject* parent) : QObject(parent) {}

QStringList SceneDocument::openFiles(const QStringList& files) {
  QStringList errors;
  bool added = false;
  for (const QString& file : files) {
    try {
      LoadedMesh loaded = loadMesh(file.toStdString());
      const std::size_t i = scene_.add(QFileInfo(file).completeBaseName().toStdString(),
                                       QFileInfo(file).absoluteFilePath().toStdString(),
                                       loaded.format, std::move(loaded.mesh));
      scene_.at(i).normalsFromFile = loaded.normalsFromFile;
      scene_.at(i).colorsFromFile = loaded.colorsFromFile;
      added = true;
    } catch (const MeshLoadError& e) {
      errors << QString::fromStdString(e.what());
    }
  }
  if (added) {
    emit objectsChanged();
  }
  return errors;
}

void SceneDocument::addSample() {
  scene_.add("trefoil", "", "generated", makeTrefoilKnot());
  emit objectsChanged();
}

} // namespace qv
