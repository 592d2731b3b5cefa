#include "ParaViewCommand.h"

#include "paraview/ParaViewExport.h"
#include "session/SessionInterpolation.h"
#include "session/SessionJson.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace qv {

int runParaViewExport(const AppOptions& options) {
  namespace fs = std::filesystem;
  const std::string sessionPath = options.session.toStdString();
  const std::string dir = options.exportParaView.toStdString();
  try {
    const Session session = loadSession(sessionPath);
    // ParaView would fail on a missing mesh only when the script runs, far
    // from here: say it now, naming the session and the mesh.
    for (const MeshEntry& m : resolveMeshPaths(session, sessionPath)) {
      std::error_code ec;
      if (!fs::is_regular_file(m.path, ec)) {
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
