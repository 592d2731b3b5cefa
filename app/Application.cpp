#include "Application.h"

#include "AppOptions.h"
#include "BatchRunner.h"
#include "MainWindow.h"
#include "RenderView.h"
#include "SceneDocument.h"

#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>

namespace qv {

int runQuatview(int argc, char** argv) {
  QCoreApplication::setApplicationName(QStringLiteral("quatview"));
  QCoreApplication::setOrganizationName(QStringLiteral("quatview"));
  QCoreApplication::setApplicationVersion(QStringLiteral(QUATVIEW_VERSION));

  // Parse under a QCoreApplication (QCommandLineParser needs one), which
  // needs no display; the QApplication comes only when a window is wanted.
  AppOptions options;
  {
    QCoreApplication core(argc, argv);
    options = parseCommandLine(QCoreApplication::arguments());
  }
  if (!options.error.isEmpty()) {
    std::fprintf(stderr, "quatview: %s (see --help)\n", qPrintable(options.error));
    return 2;
  }
  if (options.showHelp) {
    std::fputs(qPrintable(options.helpText), stdout);
    return 0;
  }
  if (options.showVersion) {
    std::printf("quatview %s\n", QUATVIEW_VERSION);
    return 0;
  }

  if (options.batch) {
    // Offscreen rendering still needs an X display (xvfb-run on a headless
    // machine), but no QApplication and no window.
    return runBatch(options);
  }

  // VTK's widget needs its surface format set before the QApplication exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  SceneDocument document;
  MainWindow window(&document);
  window.show();
  if (options.files.isEmpty()) {
    document.addSample();
  } else {
    // After the event loop starts, so an error dialog has a window to sit on.
    QTimer::singleShot(0, &window, [&] { window.openFiles(options.files); });
  }
  return app.exec();
}

} // namespace qv
