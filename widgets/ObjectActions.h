// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Object menu: pick or release the object under the cursor (as p),
// select the current object for moving, reset its transform.
#include <QObject>

#include <functional>

class QMenu;

namespace qv {

class SceneDocument;
class ViewArea;

class ObjectActions : public QObject {
  Q_OBJECT
public:
  ObjectActions(SceneDocument* document, ViewArea* area, std::function<int()> currentObject,
                QObject* parent);
  void populate(QMenu* menu);

private:
  SceneDocument* document_;
  ViewArea* area_;
  std::function<int()> currentObject_;
};

} // namespace qv
