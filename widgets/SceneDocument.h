#pragma once
// The open scene as a Qt object: it owns qv::Scene, loads files into it and
// tells the views when it changed. Loading logic itself lives in data/.
#include "Scene.h"

#include <QObject>
#include <QString>
#include <QStringList>

namespace qv {

class SceneDocument : public QObject {
  Q_OBJECT
public:
  explicit SceneDocument(QObject* parent = nullptr);

  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }

  // Loads each file and adds it; a file that fails leaves the scene as it was
  // and its one-line error is returned (the others still load).
  QStringList openFiles(const QStringList& files);
  // Adds the generated sample mesh.
  void addSample();

signals:
  void objectsChanged();
  void objectChanged(int index);

private:
  Scene scene_;
};

} // namespace qv
