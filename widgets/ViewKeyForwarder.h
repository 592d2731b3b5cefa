// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Single-key shortcuts (r, x, p, k, h, ...) are the views' own keys, handled
// by the trackball style. Qt sends a key to the focus widget, so after a
// click on a dock button the view never saw them: K was silently lost. This
// application-wide filter gives a plain key (no Ctrl, Alt or Meta) to the
// view under the pointer, and that view the focus, unless the user is typing
// into a text field or a menu or dialog is open; the way Blender and
// ParaView's render views treat the pointer as the keyboard's target.
#include <QObject>

namespace qv {

class RenderView;
class ViewArea;

class ViewKeyForwarder : public QObject {
  Q_OBJECT
public:
  ViewKeyForwarder(ViewArea* area, QObject* parent);

  // The view whose render widget is under the global position, or nullptr.
  RenderView* viewAt(const QPoint& global) const;

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  ViewArea* area_;
};

} // namespace qv
