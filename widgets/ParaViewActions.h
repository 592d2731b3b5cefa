// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// File > Export to ParaView: the session as a pvbatch script, and the active
// view's camera as a .pvcc file (docs/scaling.md).
#include <QObject>
#include <QString>

class QMenu;
class QWidget;

namespace qv {

class SceneDocument;
class SessionController;
class ViewArea;

class ParaViewActions : public QObject {
  Q_OBJECT
public:
  ParaViewActions(QWidget* window, SceneDocument* document, SessionController* session,
                  ViewArea* area);

  void populate(QMenu* menu);

  // Writes dir/render_session.py for the window's session and scene, at the
  // active view's size. Objects with no file (the sample) or in a format
  // ParaView cannot read (OFF, OM) are written as PLY into dir/meshes/ as
  // they are now; the others are read from their files, with baked and
  // previewed shear/scale passed on as matrices. Errors in a dialog.
  bool exportScript(const QString& dir);
  bool exportCamera(const QString& pvccPath);

private:
  QWidget* window_;
  SceneDocument* document_;
  SessionController* session_;
  ViewArea* area_;
};

} // namespace qv
