// SPDX-License-Identifier: BSD-3-Clause
#include "Application.h"

#include "AppOptions.h"
#include "BatchRunner.h"
#include "DataTimeBar.h"
#include "EventRecorder.h"
#include "FileReload.h"
#include "InspectionActions.h"
#include "InspectionEdits.h"
#include "MainWindow.h"
#include "ParaViewCommand.h"
#include "RenderView.h"
#include "SceneDocument.h"
#include "Screenshot.h"
#include "SessionActions.h"
#include "SessionController.h"
#include "StartupProfile.h"
#include "ViewActions.h"
#include "ViewController.h"
#include "batch/InfoCommand.h"
#include "batch/StateDump.h"
#include "fileio/AtomicFile.h"
#include "paraview/ParaViewExport.h"
#include "scene/SessionScene.h"
#include "series/StepCache.h"
#include "session/SessionInterpolation.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include <QApplication>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace qv {

int runQuatview(int argc, char** argv) {
  startupMark("main");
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
  startupMark("options parsed");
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

  if (options.info) {
    std::vector<std::string> files;
    for (const QString& f : options.files) {
      files.push_back(f.toStdString());
    }
    return runInfoCommand(files, std::cout, std::cerr, options.coloring.value_or(Coloring{}),
                          options.series);
  }
  if (!options.exportParaView.isEmpty()) {
    return runParaViewExport(options);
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
  if (options.sizeGiven) {
    window.resize(options.size);
  }
  // The command line wins over the saved settings, for this run and after.
  window.viewActions()->setOptions(options.viewOptions(window.viewActions()->options()));
  window.show();
  std::unique_ptr<EventRecorder> recorder;
  if (!options.recordEvents.isEmpty()) {
    recorder = std::make_unique<EventRecorder>(window.activeView()->renderWindow()->GetInteractor(),
                                               options.recordEvents.toStdString());
  }
  // After the event loop starts, so an error dialog has a window to sit on.
  QTimer::singleShot(0, &window, [&] {
    {
      // The series cache's budget: --series-cache, kept, or a quarter of RAM.
      QSettings settings;
      if (options.seriesCacheMiB > 0) {
        settings.setValue(QStringLiteral("series/cacheMiB"), options.seriesCacheMiB);
      }
      setStepCacheBudget(static_cast<std::size_t>(std::max(
                             0, settings.value(QStringLiteral("series/cacheMiB"), 0).toInt()))
                         << 20);
    }
    if (!options.session.isEmpty()) {
      window.sessionActions()->openSession(options.session); // says what went wrong itself
    }
    if (options.files.isEmpty() && options.session.isEmpty()) {
      document.addSample();
    } else if (!options.files.isEmpty()) {
      const QStringList errors =
          window.openFilesNow(options.files, false, options.series); // no undo step
      if (!errors.isEmpty()) {
        QMessageBox::warning(&window, QObject::tr("Could not open"),
                             errors.join(QLatin1Char('\n')));
      }
    }
    window.fileReload()->setWatching(options.watch);
    if (const QString problem = window.dataTimeBar()->showAsked(options.timeStep, options.dataTime);
        !problem.isEmpty()) {
      QMessageBox::warning(&window, QObject::tr("Could not show the time"), problem);
    }
    if (options.coloring) {       // every object, as in batch
      document.ensureAllMeshes(); // their arrays and fields: the built meshes'
      QStringList problems;
      for (const std::string& p : colorAsSession(document.scene(), Session{}, options.coloring)) {
        problems << QString::fromStdString(p);
      }
      if (!problems.isEmpty()) {
        QMessageBox::warning(&window, QObject::tr("Could not colour"),
                             problems.join(QLatin1Char('\n')));
      }
    }
    if (options.threshold) { // every object, as in batch
      document.ensureAllMeshes();
      QStringList problems;
      for (const std::string& p :
           thresholdAsSession(document.scene(), Session{}, options.threshold)) {
        problems << QString::fromStdString(p);
      }
      if (!problems.isEmpty()) {
        QMessageBox::warning(&window, QObject::tr("Could not threshold"),
                             problems.join(QLatin1Char('\n')));
      }
    }
    // As in batch: a session that keys the plane sets it, --clip does not.
    if (options.clip && !keysSectionPlane(window.session()->session())) {
      window.inspectionActions()->edits()->setSectionPlane(*options.clip, QString(), false);
      if (!document.scene().sectionKeepsAnything()) {
        window.statusBar()->showMessage(QObject::tr("--clip: the section plane removes every face"),
                                        15000);
      }
    }
    if (!options.playEvents.isEmpty()) {
      QString error;
      if (!window.playEventLog(options.playEvents, &error)) {
        QMessageBox::warning(&window, QObject::tr("Could not play events"), error);
      }
    }
    if (options.orbit > 0.0) { // from the view the events left, as in batch
      window.sessionActions()->newOrbit(options.orbit, options.orbitAxis, options.orbitTurns,
                                        false);
    }
    try {
      if (!options.screenshot.isEmpty()) {
        saveScreenshot(window.activeView()->renderWindow(), options.screenshot.toStdString());
      }
      if (!options.dumpState.isEmpty()) {
        writeFileAtomically(
            options.dumpState.toStdString(),
            stateDumpJson(window.activeView()->controller().snapshot(), document.scene()));
      }
      if (!options.exportPvcc.isEmpty()) {
        exportParaViewCamera(window.activeView()->controller().style()->GetCameraState(),
                             options.exportPvcc.toStdString());
      }
    } catch (const std::exception& e) {
      QMessageBox::warning(&window, QObject::tr("Could not write"),
                           QString::fromStdString(e.what()));
    }
  });
  const int rc = app.exec();
  if (recorder) {
    try {
      recorder->stop();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "quatview: %s\n", e.what());
      return 1;
    }
  }
  return rc;
}

} // namespace qv
