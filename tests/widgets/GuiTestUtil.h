// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared pieces of the GUI tests: a shown main window, answering dialogs
// without hanging, and real X input through xdotool (XTest), the way a
// person's mouse and keyboard reach the window.
#include "MainWindow.h"
#include "RenderView.h"
#include "SceneDocument.h"
#include "SessionController.h"

#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QProcess>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <QWidget>

#include <functional>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace qvtest {

// An axis-aligned cube of side `size` as OFF text, shifted by `shift` in x.
inline std::string cubeOff(double shift, double size = 1.0) {
  std::string s = "OFF\n8 6 0\n";
  for (int i = 0; i < 8; ++i) {
    s += std::to_string(shift + size * (i & 1)) + " " + std::to_string(size * ((i >> 1) & 1)) +
         " " + std::to_string(size * ((i >> 2) & 1)) + "\n";
  }
  return s + "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
}

struct TestWindow {
  qv::SceneDocument document;
  qv::MainWindow window{&document};
  explicit TestWindow(int width = 1000, int height = 700) {
    window.resize(width, height);
    window.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&window));
  }
  ~TestWindow();
  QAction* action(const char* name) const {
    QAction* a = window.action(QString::fromLatin1(name));
    EXPECT_NE(a, nullptr) << name;
    return a;
  }
};

// The first visible top-level widget of type D, or nullptr.
template <typename D> D* visibleDialog() {
  D* found = nullptr;
  for (QWidget* w : QApplication::topLevelWidgets()) {
    if (auto* d = qobject_cast<D*>(w); d && d->isVisible()) {
      found = d;
    }
  }
  return found;
}

// Calls `answer` on the next dialog of type D once it is shown (polling, up
// to 10 s), so a test never hangs on a modal dialog.
template <typename D, typename F> void whenDialog(F answer, int triesLeft = 100) {
  QTimer::singleShot(100, [answer, triesLeft] {
    if (D* found = visibleDialog<D>()) {
      answer(found);
    } else if (triesLeft > 0) {
      whenDialog<D>(answer, triesLeft - 1);
    }
  });
}

// Closes the next message box, returning its text.
inline void closeNextDialog(QString* text) {
  whenDialog<QMessageBox>([text](QMessageBox* box) {
    *text = box->text();
    box->accept();
  });
}

// Waits (running the event loop) until `done` holds or `ms` pass.
inline bool waitFor(const std::function<bool()>& done, int ms = 10000) {
  QElapsedTimer clock;
  clock.start();
  while (!done()) {
    if (clock.elapsed() > ms) {
      return false;
    }
    QTest::qWait(20);
  }
  return true;
}

// Real X input: xdotool sends XTest events to the X server, which delivers
// them to the window like a person's. Without a window manager the window
// must be given the X input focus first (windowfocus, not windowactivate).
class XDo {
public:
  static bool available() { return !QStandardPaths::findExecutable("xdotool").isEmpty(); }

  // Runs xdotool with `args`, then lets the window handle what arrived.
  static bool run(const QStringList& args, int settleMs = 150) {
    const int rc = QProcess::execute(QStringLiteral("xdotool"), args);
    QTest::qWait(settleMs);
    return rc == 0;
  }
  static bool focus(QWidget* window) {
    return run({QStringLiteral("windowfocus"), QStringLiteral("--sync"),
                QString::number(window->winId())});
  }
  static QPoint global(QWidget* w, QPoint local) { return w->mapToGlobal(local); }
  static bool moveTo(QWidget* w, QPoint local, int settleMs = 100) {
    const QPoint g = global(w, local);
    return run({QStringLiteral("mousemove"), QString::number(g.x()), QString::number(g.y())},
               settleMs);
  }
  static bool click(QWidget* w, QPoint local, int button = 1) {
    const QPoint g = global(w, local);
    return run({QStringLiteral("mousemove"), QString::number(g.x()), QString::number(g.y()),
                QStringLiteral("click"), QString::number(button)});
  }
  static bool clickCentre(QWidget* w) { return click(w, w->rect().center()); }
  // Press at `from`, move in `steps` steps to `to`, release (one xdotool call).
  static bool drag(QWidget* w, QPoint from, QPoint to, int steps = 8, int button = 1) {
    std::vector<QPoint> path;
    for (int i = 1; i <= steps; ++i) {
      path.push_back(from + (to - from) * i / steps);
    }
    return dragThrough(w, from, path, 0.02, button);
  }
  // Press at `from`, move through `path` (widget coordinates) a pause of
  // `pause` seconds apart, release after a rest (so no spin starts).
  static bool dragThrough(QWidget* w, QPoint from, const std::vector<QPoint>& path, double pause,
                          int button = 1) {
    const QPoint a = global(w, from);
    QStringList args{QStringLiteral("mousemove"), QString::number(a.x()), QString::number(a.y()),
                     QStringLiteral("mousedown"), QString::number(button)};
    for (const QPoint& local : path) {
      const QPoint p = global(w, local);
      args << QStringLiteral("sleep") << QString::number(pause) << QStringLiteral("mousemove")
           << QString::number(p.x()) << QString::number(p.y());
    }
    args << QStringLiteral("sleep") << QStringLiteral("0.3") << QStringLiteral("mouseup")
         << QString::number(button);
    return run(args, 300);
  }
  static bool key(const QString& keys) { return run({QStringLiteral("key"), keys}); }
  static bool type(const QString& text) {
    return run({QStringLiteral("type"), QStringLiteral("--delay"), QStringLiteral("15"), text});
  }
};

// A key press as Qt delivers it to the focused view: through the shortcut
// map first (QTest does as the event loop does), then the widget.
inline void keyInView(TestWindow& w, Qt::Key key, Qt::KeyboardModifiers mods) {
  // Window shortcuts act in the active window only.
  w.window.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w.window));
  QWidget* vtk = w.window.activeView()->vtkWidget();
  vtk->setFocus(Qt::OtherFocusReason);
  QTest::keyClick(vtk, key, mods);
  QTest::qWait(50);
}

inline TestWindow::~TestWindow() {
  document.undoStack()->setClean(); // no "quit anyway?" question
  window.session()->setModified(false);
  window.close();
}

} // namespace qvtest
