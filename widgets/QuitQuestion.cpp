// SPDX-License-Identifier: BSD-3-Clause
#include "QuitQuestion.h"

#include "SceneDocument.h"
#include "SessionActions.h"
#include "SessionController.h"

#include <QMessageBox>
#include <QPushButton>
#include <QStringList>

namespace qv {
namespace {
QString counted(std::size_t n, const QString& one, const QString& many) {
  return QStringLiteral("%1 %2").arg(n).arg(n == 1 ? one : many);
}
} // namespace

QuitQuestion::QuitQuestion(QWidget* window, const SceneDocument& document,
                           const SessionController& session, SessionActions& sessionActions)
    : window_(window), document_(document), session_(session), sessionActions_(sessionActions) {}

QString QuitQuestion::unsavedWork() const {
  QStringList parts;
  const Session& s = session_.session();
  if (session_.modified() && !s.keyframes.empty()) {
    parts << counted(s.keyframes.size(), QObject::tr("key frame"), QObject::tr("key frames"));
  } else if (session_.modified() && !s.bookmarks.empty()) {
    parts << counted(s.bookmarks.size(), QObject::tr("bookmark"), QObject::tr("bookmarks"));
  }
  if (const int edits = document_.unsavedEdits(); edits > 0) {
    parts << counted(static_cast<std::size_t>(edits), QObject::tr("edit of the scene"),
                     QObject::tr("edits of the scene"));
  }
  return parts.join(QObject::tr(" and "));
}

bool QuitQuestion::mayClose() const {
  const QString unsaved = unsavedWork();
  if (unsaved.isEmpty()) {
    return true;
  }
  QMessageBox box(QMessageBox::Question, QObject::tr("Quit quatview"),
                  QObject::tr("%1 not saved.").arg(unsaved.left(1).toUpper() + unsaved.mid(1)),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, window_);
  box.setObjectName(QStringLiteral("quitQuestion"));
  box.setInformativeText(QObject::tr("Save them in a session file before quitting?"));
  box.setDefaultButton(QMessageBox::Save);
  box.button(QMessageBox::Save)->setText(QObject::tr("&Save Session..."));
  box.button(QMessageBox::Discard)->setText(QObject::tr("&Discard"));
  box.button(QMessageBox::Cancel)->setText(QObject::tr("&Cancel"));
  const int answer = box.exec();
  if (answer == QMessageBox::Discard) {
    return true;
  }
  if (answer != QMessageBox::Save) {
    return false;
  }
  const QString path = sessionActions_.sessionPath();
  return path.isEmpty() ? sessionActions_.saveSessionAs() : sessionActions_.saveSession(path);
}

} // namespace qv
