// SPDX-License-Identifier: BSD-3-Clause
#include "ObjectActions.h"

#include "ObjectMode.h"
#include "RenderView.h"
#include "SceneDocument.h"
#include "ViewArea.h"
#include "ViewController.h"

#include <QVTKOpenGLNativeWidget.h>

#include <QAction>
#include <QCursor>
#include <QMenu>

namespace qv {

ObjectActions::ObjectActions(SceneDocument* document, ViewArea* area,
                             std::function<int()> currentObject, QObject* parent)
    : QObject(parent), document_(document), area_(area), currentObject_(std::move(currentObject)) {}

void ObjectActions::populate(QMenu* menu) {
  QAction* pick = menu->addAction(tr("&Pick / Release Object Under Cursor\tp"), this, [this] {
    // The same path as the p key: at the cursor in the active view.
    RenderView* v = area_->activeView();
    const QPoint p = v->vtkWidget()->mapFromGlobal(QCursor::pos());
    const int h = v->vtkWidget()->height();
    v->controller().objectMode().togglePick(p.x(), h - 1 - p.y());
    v->render();
  });
  pick->setObjectName(QStringLiteral("actionPick"));
  QAction* select = menu->addAction(tr("Select Current Object"), this, [this] {
    if (currentObject_() >= 0) {
      area_->activeView()->controller().objectMode().select(
          static_cast<std::size_t>(currentObject_()));
      area_->activeView()->render();
    }
  });
  select->setObjectName(QStringLiteral("actionSelectCurrent"));
  QAction* reset = menu->addAction(tr("&Reset Transform"), this, [this] {
    const auto sel = area_->activeView()->controller().objectMode().selected();
    const int i = sel ? static_cast<int>(*sel) : currentObject_();
    if (i >= 0) {
      document_->resetTransform(static_cast<std::size_t>(i));
    }
  });
  reset->setObjectName(QStringLiteral("actionResetTransform"));
}

} // namespace qv
