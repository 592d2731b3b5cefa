#include "BatchRunner.h"

#include "AtomicFile.h"
#include "EventLog.h"
#include "EventPlayer.h"
#include "EventRecorder.h"
#include "MeshLoadError.h"
#include "MeshLoader.h"
#include "Primitives.h"
#include "Scene.h"
#include "Screenshot.h"
#include "ViewController.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <QFileInfo>

#include <cstdio>
#include <memory>

namespace qv {
namespace {
int fail(const std::string& message) {
  std::fprintf(stderr, "quatview: %s\n", message.c_str());
  return 1;
}
} // namespace

int runBatch(const AppOptions& options) {
  Scene scene;
  try {
    if (options.files.isEmpty()) {
      scene.add("trefoil", "", "generated", makeTrefoilKnot());
    }
    for (const QString& file : options.files) {
      LoadedMesh loaded = loadMesh(file.toStdString());
      const std::size_t i = scene.add(QFileInfo(file).completeBaseName().toStdString(),
                                      QFileInfo(file).absoluteFilePath().toStdString(),
                                      loaded.format, std::move(loaded.mesh));
      scene.at(i).normalsFromFile = loaded.normalsFromFile;
      scene.at(i).colorsFromFile = loaded.colorsFromFile;
      for (const auto& w : loaded.warnings) {
        std::fprintf(stderr, "quatview: warning: %s: %s\n", file.toLocal8Bit().constData(),
                     w.c_str());
      }
    }
  } catch (const MeshLoadError& e) {
    return fail(e.what());
  }

  std::vector<LoggedEvent> events;
  if (!options.playEvents.isEmpty()) {
    try {
      events = readEventLog(options.playEvents.toStdString());
    } catch (const EventLogError& e) {
      return fail(e.what());
    }
  }

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // deterministic frames, and what llvmpipe draws fastest
  window->SetSize(options.size.width(), options.size.height());
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  window->AddRenderer(renderer);
  auto interactor = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor->SetRenderWindow(window);
  interactor->SetSize(options.size.width(), options.size.height());
  ViewController view(renderer);
  view.attach(interactor);
  view.style()->SetPlaybackMode(true);
  window->Render(); // sizes are known from here on
  view.syncScene(scene);

  std::unique_ptr<EventRecorder> recorder;
  if (!options.recordEvents.isEmpty()) {
    recorder = std::make_unique<EventRecorder>(interactor, options.recordEvents.toStdString());
  }
  playEvents(interactor, events);

  try {
    if (recorder) {
      recorder->stop();
    }
    if (!options.screenshot.isEmpty()) {
      saveScreenshot(window, options.screenshot.toStdString());
    }
    if (!options.dumpState.isEmpty()) {
      writeFileAtomically(options.dumpState.toStdString(), stateDumpJson(view.snapshot(), scene));
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  return 0;
}

} // namespace qv
