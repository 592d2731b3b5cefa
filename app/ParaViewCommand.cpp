// SPDX-License-Identifier: BSD-3-Clause
#include "ParaViewCommand.h"

#include "fileio/AtomicFile.h"
#include "fileio/FileNames.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"
#include "paraview/ParaViewExport.h"
#include "scene/MeshBuild.h"
#include "scene/SceneColoring.h"
#include "scene/SceneTime.h"
#include "scene/SessionScene.h"
#include "series/SeriesFiles.h"
#include "session/SessionInterpolation.h"
#include "session/SessionJson.h"
#include "view/ViewOptions.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

namespace qv {
namespace {

// Coloured meshes (by the session, or --color-by for all) go to ParaView as
// .vtp files beside the script holding the values quatview colours by.
void colorForParaView(const Session& session, const std::string& sessionPath,
                      const std::string& dir, const std::optional<Coloring>& override,
                      ParaViewExportOptions& opts) {
  const std::vector<MeshEntry> meshes = resolveMeshPaths(session, sessionPath);
  const bool any = override || std::any_of(meshes.begin(), meshes.end(),
                                           [](const MeshEntry& m) { return m.coloring.active(); });
  if (!any) {
    return;
  }
  Scene scene;
  for (const MeshEntry& m : meshes) {
    finishMeshBuild(scene, addOpened(scene, m.name, m.path, openSessionMesh(m)));
  }
  std::filesystem::create_directories(dir);
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const Coloring c = override ? *override : meshes[i].coloring;
    if (!c.active()) {
      continue;
    }
    if (const std::string problem = setColoring(scene, i, c); !problem.empty()) {
      throw std::runtime_error(meshes[i].path + ": " + problem);
    }
    if (scene.at(i).series) {
      ParaViewColoring c2 = seriesParaViewColoring(scene, i); // the files' own array
      c2.file = meshes[i].path; // what the script opens: the .pvd, or the .series written for it
      opts.coloring[meshes[i].id] = c2;
      continue;
    }
    const std::string file =
        (std::filesystem::path(dir) / ("colouring-" + std::to_string(i) + ".vtp")).string();
    opts.coloring[meshes[i].id] = writeParaViewColoring(scene, i, file);
  }
}

// A ParaView file-series listing of `l`'s steps at their times, in
// DIR/meshes; its path.
std::string writeSeriesListing(const std::string& name, const SeriesListing& l,
                               const std::string& dir, std::set<std::string>& stems) {
  std::string stem = safeFileStem(name);
  for (int k = 2; !stems.insert(stem).second; ++k) {
    stem = safeFileStem(name) + "-" + std::to_string(k);
  }
  const std::filesystem::path file = std::filesystem::absolute(dir) / "meshes" /
                                     (stem + "." + meshExtension(l.source) + ".series");
  std::filesystem::create_directories(file.parent_path());
  nlohmann::ordered_json j = {{"file-series-version", "1.0"},
                              {"files", nlohmann::ordered_json::array()}};
  for (const SeriesStep& st : l.steps) {
    j["files"].push_back({{"name", st.file}, {"time", st.time}});
  }
  writeFileAtomically(file.string(), j.dump(2) + "\n");
  return file.string();
}

// ParaView cannot make quatview's shapes, and the script reads only the
// formats whose table row says so: each other object is saved in `dir` and
// the session points at it: a grid (a .vtu, a parallel or structured file)
// as its volume (writeParaViewVolume), a made shape as the PLY surface
// quatview draws, with its arrays (PlyWriter.h).
void saveSurfacesParaViewCannotRead(Session& session, const std::string& sessionPath,
                                    const std::string& dir) {
  const std::vector<MeshEntry> resolved = resolveMeshPaths(session, sessionPath);
  std::set<std::string> stems;
  for (std::size_t i = 0; i < session.meshes.size(); ++i) {
    MeshEntry& m = session.meshes[i];
    if (m.series == SeriesSource::Numbered || m.series == SeriesSource::Files) {
      // Numbered files or a list: handed over as a .series of the same
      // steps at the same times, which ParaView's file-series reader reads.
      // The entry keeps its steps (their times come from them: the .series
      // names files outside its own folder, which quatview's reader of
      // listings refuses), and the script reads the .series.
      const SeriesListing l = seriesListingOf(resolved[i]);
      m.path = writeSeriesListing(m.name, l, dir, stems);
      m.series = SeriesSource::Files;
      m.steps.clear();
      for (const SeriesStep& st : l.steps) {
        m.steps.push_back(st.file);
      }
      continue;
    }
    if (m.series == SeriesSource::Listing ||
        (m.generated.empty() && paraViewReadsFile(resolved[i].path))) {
      continue;
    }
    std::string stem = safeFileStem(m.name);
    for (int k = 2; !stems.insert(stem).second; ++k) {
      stem = safeFileStem(m.name) + "-" + std::to_string(k);
    }
    const std::filesystem::path file = std::filesystem::absolute(dir) / "meshes" / (stem + ".ply");
    std::filesystem::create_directories(file.parent_path());
    if (m.generated.empty()) {
      const LoadedMesh loaded = loadMesh(resolved[i].path); // MeshLoadError names the file
      if (loaded.volume) {
        // The grid itself, so the script's Clip of it is solid.
        m.path = writeParaViewVolume(loaded.volume, file.string());
        continue;
      }
      saveMesh(*loaded.mesh, file.string(), SaveOptions{}, loaded.fields);
    } else {
      saveMesh(*makeGeneratedMesh().built->mesh, file.string());
    }
    m.path = file.string();
    m.generated.clear();
  }
}

} // namespace

int runParaViewExport(const AppOptions& options) {
  namespace fs = std::filesystem;
  const std::string sessionPath = options.session.toStdString();
  const std::string dir = options.exportParaView.toStdString();
  try {
    Session session = loadSession(sessionPath);
    saveSurfacesParaViewCannotRead(session, sessionPath, dir);
    // ParaView would fail on a missing mesh only when the script runs, far
    // from here: say it now, naming the session and the mesh.
    for (const MeshEntry& m : resolveMeshPaths(session, sessionPath)) {
      std::error_code ec;
      if (m.series == SeriesSource::None && !fs::is_regular_file(m.path, ec)) {
        throw std::runtime_error(sessionPath + ": mesh '" + m.name + "' (" + m.path +
                                 ") is not a readable file");
      }
    }
    ParaViewExportOptions opts = paraViewExportOptionsFor(session);
    if (options.sizeGiven) {
      opts.width = options.size.width();
      opts.height = options.size.height();
    }
    if (options.fps > 0.0) {
      opts.fps = options.fps;
    }
    opts.clip = options.clip;
    const Background background = options.viewOptions(ViewOptions{}).background; // --background
    opts.backgroundBottom = background.bottom;
    opts.backgroundTop = background.top;
    colorForParaView(session, sessionPath, dir, options.coloring, opts);
    exportParaViewScript(session, sessionPath, dir, opts);
    const std::string pvcc = (fs::path(dir) / "start.pvcc").string();
    exportParaViewCamera(sample(session, localTime(session, exportFrameTime(0, opts.fps))).camera,
                         pvcc);
    const std::string script = (fs::path(dir) / kParaViewScriptName).string();
    std::printf("quatview: wrote %s (%d frames, %dx%d at %g fps) and %s\n"
                "quatview: render with: xvfb-run -a pvbatch %s   (docs/scaling.md)\n",
                script.c_str(), exportFrameCount(session, opts.fps), opts.width, opts.height,
                opts.fps, pvcc.c_str(), script.c_str());
    return 0;
  } catch (const std::invalid_argument& e) { // what ParaView cannot be handed
    std::fprintf(stderr, "quatview: %s: %s\n", sessionPath.c_str(), e.what());
    return 1;
  } catch (const std::exception& e) { // SessionError and write errors name their file
    std::fprintf(stderr, "quatview: %s\n", e.what());
    return 1;
  }
}

} // namespace qv
