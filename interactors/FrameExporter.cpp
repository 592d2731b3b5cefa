// SPDX-License-Identifier: BSD-3-Clause
#include "FrameExporter.h"

#include "OffscreenView.h"
#include "SceneRenderer.h"
#include "Screenshot.h"
#include "SectionPlaneOutline.h"
#include "SessionPlayback.h"
#include "ViewController.h"
#include "fileio/AtomicFile.h"
#include "meshio/formats/VtkMessageCapture.h"
#include "session/SessionFrames.h"
#include "session/SessionInterpolation.h"

#include <vtkOggTheoraWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace qv {
namespace {
// Renders frame i; returns false if cancelled.
template <typename Each>
int renderFrames(OffscreenView& view, Scene& scene, const Session& session, double fps,
                 const ExportProgress& progress, Each each) {
  const int total = exportFrameCount(session, fps);
  // The cut is drawn; the plane's outline (a handle for the mouse) is not.
  SectionPlaneOutline& outline = view.controller().sceneRenderer().sectionOutline();
  outline.setHidden(true);
  struct Restore {
    SectionPlaneOutline& o;
    ~Restore() { o.setHidden(false); }
  } restore{outline};
  for (int i = 0; i < total; ++i) {
    const double t = localTime(session, exportFrameTime(i, fps));
    applySessionSample(sample(session, t), view.controller(), scene); // renders
    each(i);
    if (progress && !progress(i + 1, total)) {
      return -1;
    }
  }
  return total;
}
} // namespace

int exportPngFrames(OffscreenView& view, Scene& scene, const Session& session,
                    const std::string& dir, double fps, const ExportProgress& progress) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw std::runtime_error(dir + ": cannot create the folder: " + ec.message());
  }
  return renderFrames(view, scene, session, fps, progress, [&](int i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", i);
    saveScreenshot(view.window(), (std::filesystem::path(dir) / name).string());
  });
}

int exportVideo(OffscreenView& view, Scene& scene, const Session& session, const std::string& path,
                double fps, const ExportProgress& progress) {
  const std::string tmp = temporarySibling(path);
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(view.window());
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  auto writer = vtkSmartPointer<vtkOggTheoraWriter>::New();
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(tmp.c_str());
  writer->SetRate(static_cast<int>(std::lround(fps)));
  writer->SetQuality(2);
  bool started = false;
  // The encoder's own words (a file it cannot open, a size it refuses) go
  // into the error, not only to stderr.
  std::string encoderSays;
  const auto capturing = [&](const auto& call) {
    VtkMessageCapture capture;
    capture.watch(writer);
    call();
    if (capture.failed() && encoderSays.empty()) {
      encoderSays = capture.error();
    }
  };
  const int n = renderFrames(view, scene, session, fps, progress, [&](int) {
    grab->Modified();
    capturing([&] {
      if (!started) {
        writer->Start();
        started = true;
      }
      writer->Write();
    });
  });
  if (started) {
    capturing([&] { writer->End(); });
  }
  std::error_code ec;
  if (n < 0 || writer->GetError()) {
    std::filesystem::remove(tmp, ec);
    if (n < 0) {
      return -1;
    }
    const int* size = view.window()->GetSize();
    throw std::runtime_error(
        path + ": the video encoder (Ogg/Theora) failed at " + std::to_string(size[0]) + "x" +
        std::to_string(size[1]) + ": " +
        (encoderSays.empty() ? std::string("it gave no reason") : encoderSays));
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot write the video: " + ec.message());
  }
  return n;
}

} // namespace qv
