// SPDX-License-Identifier: BSD-3-Clause
#include "ViewKeyForwarder.h"

#include "RenderView.h"
#include "ViewArea.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QCursor>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

#include <cmath>

namespace qv {
namespace {
bool takesText(const QWidget* w) {
  if (qobject_cast<const QLineEdit*>(w) || qobject_cast<const QAbstractSpinBox*>(w)) {
    return true;
  }
  if (const auto* c = qobject_cast<const QComboBox*>(w)) {
    return c->isEditable();
  }
  if (const auto* t = qobject_cast<const QPlainTextEdit*>(w)) {
    return !t->isReadOnly();
  }
  if (const auto* t = qobject_cast<const QTextEdit*>(w)) {
    return !t->isReadOnly();
  }
  return false;
}
} // namespace

ViewKeyForwarder::ViewKeyForwarder(ViewArea* area, QObject* parent)
    : QObject(parent), area_(area) {}

RenderView* ViewKeyForwarder::viewAt(const QPoint& global) const {
  for (int i = 0; i < area_->viewCount(); ++i) {
    RenderView* v = area_->view(i);
    QWidget* w = v->vtkWidget();
    if (w->isVisible() && w->rect().contains(w->mapFromGlobal(global))) {
      return v;
    }
  }
  return nullptr;
}

bool ViewKeyForwarder::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::KeyPress && event->type() != QEvent::KeyRelease) {
    return false;
  }
  auto* focus = QApplication::focusWidget();
  // Once per key: Qt offers an unhandled key to the parents too.
  if (watched != focus || !focus || QApplication::activePopupWidget() ||
      QApplication::activeModalWidget() || takesText(focus)) {
    return false;
  }
  auto* key = static_cast<QKeyEvent*>(event);
  if (key->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) {
    return false; // the window's shortcuts (Ctrl+Z, ...)
  }
  RenderView* view = viewAt(QCursor::pos());
  if (!view || focus == view->vtkWidget() || focus->window() != view->window()) {
    return false;
  }
  QVTKOpenGLNativeWidget* target = view->vtkWidget();
  target->setFocus(Qt::OtherFocusReason); // the view becomes active and shows it
  // P picks at the pointer: give the interactor its position in VTK's
  // pixels (origin bottom left) in case no mouse move reached it yet.
  const QPoint local = target->mapFromGlobal(QCursor::pos());
  const double dpr = target->devicePixelRatioF();
  if (vtkRenderWindowInteractor* iren = view->renderWindow()->GetInteractor()) {
    iren->SetEventPosition(static_cast<int>(std::lround(local.x() * dpr)),
                           static_cast<int>(std::lround((target->height() - 1 - local.y()) * dpr)));
  }
  QKeyEvent copy(key->type(), key->key(), key->modifiers(), key->text(), key->isAutoRepeat(),
                 static_cast<ushort>(key->count()));
  QCoreApplication::sendEvent(target, &copy);
  return true;
}

} // namespace qv
