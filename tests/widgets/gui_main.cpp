// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest main for the GUI tests: a real QApplication on the X display
// (Xvfb in CI), with VTK's surface format set first as quatview does.
#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QDir>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>

#include <cstdlib>
#include <gtest/gtest.h>
#include <unistd.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (!std::getenv("DISPLAY")) {
    if (std::getenv("QUATVIEW_REQUIRE_DISPLAY")) {
      std::fprintf(stderr, "no X display but QUATVIEW_REQUIRE_DISPLAY is set\n");
      return 1;
    }
    std::printf("[  SKIPPED ] no X display: run under xvfb-run -a (./dev.sh test does)\n");
    return 0;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  // Settings go to a throwaway test location, never the user's.
  QStandardPaths::setTestModeEnabled(true);
  // Qt's own dialogs, so the tests can find and answer them.
  QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
  QApplication app(argc, argv);
  // CTest runs the GUI tests in parallel processes: each gets its own settings.
  const QString settingsDir =
      QDir::temp().filePath(QStringLiteral("quatview-gui-settings-%1").arg(getpid()));
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir);
  QCoreApplication::setOrganizationName(QStringLiteral("quatview-tests"));
  QCoreApplication::setApplicationName(QStringLiteral("quatview-gui-tests"));
  const int rc = RUN_ALL_TESTS();
  QDir(settingsDir).removeRecursively();
  return rc;
}
