// SPDX-License-Identifier: BSD-3-Clause
#include "BatchRunner.h"

#include "EventPlayer.h"
#include "EventRecorder.h"
#include "FrameExporter.h"
#include "InspectionTools.h"
#include "OffscreenView.h"
#include "SceneRenderer.h"
#include "Screenshot.h"
#include "SessionPlayback.h"
#include "StartupProfile.h"
#include "ViewController.h"
#include "batch/EventLog.h"
#include "fileio/AtomicFile.h"
#include "mesh/Primitives.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "paraview/ParaViewExport.h"
#include "scene/FileObjects.h"
#include "scene/MeshBuild.h"
#include "scene/Scene.h"
#include "scene/SceneMeshSave.h"
#include "scene/SceneTime.h"
#include "scene/SessionScene.h"
#include "series/SeriesFiles.h"
#include "series/StepCache.h"
#include "session/OrbitSession.h"
#include "session/SessionInterpolation.h"
#include "session/SessionJson.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkGenericRenderWindowInteractor.h>

#include <QFileInfo>

#include <algorithm>
#include <cstdio>
#include <future>
#include <memory>
#include <optional>
#include <stdexcept>

namespace qv {
namespace {
int fail(const std::string& message) {
  std::fprintf(stderr, "quatview: %s\n", message.c_str());
  return 1;
}

void printWarnings(const std::string& file, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) {
    std::fprintf(stderr, "quatview: warning: %s: %s\n", file.c_str(), w.c_str());
  }
}

// The objects to open: a session's (paths absolute), then the command line's
// files (a multiblock's blocks one by one: objectsInFile). The first
// session.meshes.size() are the session's. Throws MeshLoadError.
std::vector<MeshEntry> objectsToOpen(const Session& session, const AppOptions& options) {
  std::vector<MeshEntry> out;
  if (!options.session.isEmpty()) {
    out = resolveMeshPaths(session, options.session.toStdString());
  }
  if (options.series && !options.files.isEmpty()) {
    std::vector<std::string> files;
    for (const QString& file : options.files) {
      files.push_back(file.toStdString());
    }
    out.push_back(seriesEntryForFiles(files));
    return out;
  }
  for (const QString& file : options.files) {
    for (MeshEntry& e : objectsInFile(file.toStdString())) {
      out.push_back(std::move(e));
    }
    if (const auto place = numberedPlace(file.toStdString()); place && options.files.size() == 1) {
      std::fprintf(stderr,
                   "quatview: %s is file %zu of %zu numbered files; --series opens them as a "
                   "time series\n",
                   qPrintable(file), place->index + 1, place->count);
    }
  }
  return out;
}

// --time-step or --data-time (else the first time): every series shows its
// step there. "" or what is wrong.
std::string showAskedTime(Scene& scene, const AppOptions& options) {
  if (!sceneHasSeries(scene)) {
    return options.timeStep >= 0 || options.dataTime
               ? "--time-step and --data-time need a time series (a .pvd, a .series, or "
                 "--series FILES)"
               : "";
  }
  const std::vector<double> times = sceneTimes(scene);
  double t = times.front();
  if (options.timeStep >= 0) {
    if (static_cast<std::size_t>(options.timeStep) >= times.size()) {
      return "--time-step " + std::to_string(options.timeStep) + ": the series have " +
             std::to_string(times.size()) + " steps (0.." + std::to_string(times.size() - 1) + ")";
    }
    t = times[static_cast<std::size_t>(options.timeStep)];
  } else if (options.dataTime) {
    t = *options.dataTime;
  }
  for (const std::string& m : showDataTime(scene, t, true).messages) {
    std::fprintf(stderr, "quatview: warning: %s\n", m.c_str());
  }
  return "";
}

// Every object opened, in order, on a thread of its own: the offscreen
// view's GL context (a quarter of a second) is made meanwhile (with no thread
// to spare, when the future is asked). The future throws the first file's
// MeshLoadError.
std::future<std::vector<OpenedMesh>> openObjects(std::vector<MeshEntry> entries) {
  return std::async(std::launch::async | std::launch::deferred, [entries = std::move(entries)] {
    std::vector<OpenedMesh> opened;
    opened.reserve(entries.size());
    for (const MeshEntry& m : entries) {
      opened.push_back(openSessionMesh(m));
    }
    return opened;
  });
}

// Waits for every object's mesh; true when some polydata was replaced (the
// mesh differed from the file's arrays), which the view must sync again.
// Throws the first build's MeshLoadError.
bool finishBuilds(Scene& scene, const std::vector<std::string>& files) {
  bool replaced = false;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const BuildFinish f = finishMeshBuild(scene, i);
    printWarnings(i < files.size() ? files[i] : scene.at(i).file, f.warnings);
    replaced = replaced || f.polyDataReplaced;
  }
  return replaced;
}

// K in a played log: a key frame at the timeline's cursor, which then moves
// on by the session's spacing.
} // namespace

int runBatch(const AppOptions& options) {
  if (options.seriesCacheMiB > 0) {
    setStepCacheBudget(static_cast<std::size_t>(options.seriesCacheMiB) << 20);
  }
  Scene scene;
  Session session;
  std::vector<std::string> files; // as given, per object: warnings name them so
  std::vector<MeshEntry> entries;
  try {
    if (!options.session.isEmpty()) {
      session = loadSession(options.session.toStdString());
    }
    entries = objectsToOpen(session, options);
  } catch (const std::exception& e) { // SessionError: one line naming the file
    return fail(e.what());
  }
  const bool colored =
      options.coloring || options.threshold ||
      std::any_of(session.meshes.begin(), session.meshes.end(),
                  [](const MeshEntry& m) { return m.coloring.active() || m.threshold.active(); });
  // A screenshot of the files as they open (no events, keyframes, colouring
  // or exports): its frame is drawn from the files' arrays, and the meshes
  // are built (behind it) only when the run also saves them.
  const bool firstFrameOnly = !options.screenshot.isEmpty() && options.playEvents.isEmpty() &&
                              session.keyframes.empty() && options.orbit <= 0.0 && !colored &&
                              options.exportFrames.isEmpty() && options.exportVideo.isEmpty() &&
                              options.recordEvents.isEmpty() && !options.clip;
  const bool meshesSaved = !options.saveMesh.isEmpty(); // the one later step that needs them
  std::future<std::vector<OpenedMesh>> opening = openObjects(entries);
  QSize size = options.size;
  if (!options.sizeGiven && session.size) {
    size = QSize(session.size->width, session.size->height);
  }
  OffscreenView view(size.width(), size.height());
  startupMark("offscreen view made (the files read meanwhile)");
  try {
    std::vector<OpenedMesh> opened = opening.get();
    std::vector<ObjectId> ids;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const MeshEntry& m = entries[i];
      const std::string file =
          m.path.empty()
              ? ""
              : QFileInfo(QString::fromStdString(m.path)).absoluteFilePath().toStdString();
      // A screenshot of the files as they open needs no halfedge mesh (as
      // f3d makes none): its build waits until something asks for it, and
      // nothing does. That is the memory of a 5M-triangle mesh's halfedges.
      opened[i].buildWhenAsked = firstFrameOnly && !meshesSaved;
      const std::size_t k = addOpened(scene, m.name, file, std::move(opened[i]));
      printWarnings(m.path, scene.at(k).loadWarnings);
      ids.push_back(scene.at(k).id);
      files.push_back(m.path);
    }
    bindSession(scene, session, ids); // its key frames and measurements name these objects
    if (scene.empty()) {
      scene.add("trefoil", "", kGeneratedFormat, makeTrefoilKnot());
    }
    startupMark("files read, validated and drawable");
  } catch (const std::exception& e) { // MeshLoadError: one line naming the file
    return fail(e.what());
  }
  try {
    if (colored || !firstFrameOnly) {
      finishBuilds(scene, files); // all that follows may use the meshes
    }
    if (const auto problems = colorAsSession(scene, session, options.coloring); !problems.empty()) {
      return fail(problems.front());
    }
    if (const auto problems = thresholdAsSession(scene, session, options.threshold);
        !problems.empty()) {
      return fail(problems.front());
    }
    for (std::size_t i = 0; options.rangeOverSteps && i < scene.size(); ++i) {
      if (scene.at(i).series && scene.at(i).coloring.active()) {
        if (const std::string problem = fixColorRangeOverSteps(scene, i); !problem.empty()) {
          return fail(problem);
        }
      }
    }
    if (const std::string problem = showAskedTime(scene, options); !problem.empty()) {
      return fail(problem);
    }
  } catch (const std::exception& e) {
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

  ViewController& controller = view.controller();
  controller.style()->SetPlaybackMode(true);
  controller.applyViewOptions(options.viewOptions(ViewOptions{}), true);
  if (options.clip) {
    scene.setSection(*options.clip);
  }
  // Framing a new scene renders through the interactor, as the window wants;
  // a batch run renders each picture where it takes it, so a frame there
  // would be drawn twice (the first of a 5M-triangle mesh: 0.8 s on llvmpipe).
  const auto syncQuietly = [&] {
    view.interactor()->EnableRenderOff();
    controller.syncScene(scene);
    view.interactor()->EnableRenderOn();
  };
  syncQuietly();
  startupMark("views made (the normals split)");
  std::string firstFrame;
  try {
    if (firstFrameOnly) {
      firstFrame = renderPng(view.window()); // the file's faces, from its arrays
      startupMark("first frame drawn");
      if (meshesSaved) { // --save-mesh: the meshes were built meanwhile
        const bool redraw = finishBuilds(scene, files);
        startupMark("meshes built");
        if (redraw) {
          syncQuietly();
          firstFrame.clear(); // drawn again from the meshes below
        }
      }
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  if (!session.keyframes.empty()) {
    applySessionSample(sample(session, 0.0), controller, scene);
  }
  if (!scene.sectionKeepsAnything()) {
    std::fprintf(stderr, "quatview: warning: the section plane removes every face\n");
  }
  InspectionTools::Edits edits; // c, m and v in a played log: the scene at once, words to stderr
  edits.message = [](const std::string& text) {
    std::fprintf(stderr, "quatview: %s\n", text.c_str());
  };
  controller.inspection().setEdits(std::move(edits));

  // k in a played log adds a key frame, spaced as the window's; h has no
  // overlay to show in a batch picture.
  double keyTime = nextKeyframeTime(session);
  controller.style()->GetCommands().add("add_keyframe", [&] {
    addKeyframe(session, captureKeyframe(keyTime, controller, scene));
    keyTime += session.keyframeSpacing;
  });
  controller.style()->GetCommands().add("toggle_help", [] {});

  std::unique_ptr<EventRecorder> recorder;
  if (!options.recordEvents.isEmpty()) {
    recorder =
        std::make_unique<EventRecorder>(view.interactor(), options.recordEvents.toStdString());
  }
  playEvents(view.interactor(), events);
  if (options.orbit > 0.0) {
    // From the view the events left: the whole orbit session.
    session = makeOrbitSession(controller.style()->GetCameraState(), options.orbit,
                               options.orbitAxis, options.orbitTurns);
    if (const std::vector<double> times = sceneTimes(scene); times.size() > 1) {
      playDataTime(session, times.front(), times.back()); // the orbit films the run
    }
  }

  try {
    if (recorder) {
      recorder->stop();
    }
    const double fps = options.fps > 0.0 ? options.fps : session.fps;
    auto progress = [](int done, int total) {
      std::fprintf(stderr, "\rquatview: frame %d/%d", done, total);
      if (done == total) {
        std::fputc('\n', stderr);
      }
      return true;
    };
    if (!options.exportFrames.isEmpty()) {
      exportPngFrames(view, scene, session, options.exportFrames.toStdString(), fps, progress);
    }
    if (!options.exportVideo.isEmpty()) {
      exportVideo(view, scene, session, options.exportVideo.toStdString(), fps, progress);
    }
    if (options.time >= 0.0 && !session.keyframes.empty()) {
      applySessionSample(sample(session, localTime(session, options.time)), controller, scene);
    }
    if (!options.screenshot.isEmpty() && !firstFrame.empty()) {
      writeScreenshot(firstFrame, options.screenshot.toStdString());
    } else if (!options.screenshot.isEmpty()) {
      saveScreenshot(view.window(), options.screenshot.toStdString());
    }
    if (!options.screenshot.isEmpty()) {
      startupMark("screenshot written");
    }
    if (!options.dumpState.isEmpty()) {
      writeFileAtomically(options.dumpState.toStdString(),
                          stateDumpJson(controller.snapshot(), scene));
    }
    if (!options.exportPvcc.isEmpty()) {
      exportParaViewCamera(controller.style()->GetCameraState(), options.exportPvcc.toStdString());
    }
    if (!options.saveMesh.isEmpty()) {
      std::vector<std::string> kept;
      saveSceneMeshes(scene, options.saveMesh.toStdString(), kept);
      for (const std::string& w : kept) {
        std::fprintf(stderr, "quatview: warning: %s\n", w.c_str());
      }
    }
    if (!options.saveSession.isEmpty()) {
      session = sessionForFile(session, scene);
      saveSession(withRelativeMeshPaths(session, options.saveSession.toStdString()),
                  options.saveSession.toStdString());
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  return 0;
}

} // namespace qv
