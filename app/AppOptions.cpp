// SPDX-License-Identifier: BSD-3-Clause
#include "AppOptions.h"

#include "meshio/MeshLoader.h"
#include "session/SessionJson.h"

#include <QCommandLineParser>
#include <QRegularExpression>

#include <cmath>
#include <limits>

namespace qv {

QSize parseSize(const QString& text) {
  static const QRegularExpression re(QStringLiteral("^(\\d{1,5})x(\\d{1,5})$"));
  const auto m = re.match(text.trimmed());
  if (!m.hasMatch()) {
    return {};
  }
  const int w = m.captured(1).toInt(), h = m.captured(2).toInt();
  if (w < 1 || h < 1 || w > 16384 || h > 16384) {
    return {};
  }
  return {w, h};
}

namespace {

// "a,b,c": exactly `count` numbers separated by commas (blanks allowed).
bool parseNumbers(const QString& text, int count, double* out) {
  const QStringList parts = text.split(QLatin1Char(','));
  bool ok = parts.size() == count;
  for (int i = 0; ok && i < count; ++i) {
    out[i] = parts[i].trimmed().toDouble(&ok);
  }
  return ok;
}

// "OBJ, OFF, PLY, ...": the format table's extensions (meshio/MeshFormats.h).
QString formatNames() {
  QStringList names;
  for (const std::string& e : supportedMeshExtensions()) {
    names << QString::fromStdString(e).toUpper();
  }
  return names.join(QStringLiteral(", "));
}

// --color-by and the options that shape it, checked as a whole.
void parseColoring(const QCommandLineParser& parser, const QCommandLineOption& colorBy,
                   const QCommandLineOption& component, const QCommandLineOption& colormap,
                   const QCommandLineOption& range, const QCommandLineOption& logScale,
                   const QCommandLineOption& scalarBar, AppOptions& o) {
  if (!parser.isSet(colorBy)) {
    for (const QCommandLineOption* opt : {&component, &colormap, &range, &logScale, &scalarBar}) {
      if (parser.isSet(*opt)) {
        o.error = QStringLiteral("--%1 needs --color-by").arg(opt->names().first());
        return;
      }
    }
    return;
  }
  Coloring c;
  c.array = parser.value(colorBy).trimmed().toStdString();
  if (c.array.empty()) {
    o.error = QStringLiteral("--color-by wants the name of an array");
    return;
  }
  if (parser.isSet(component)) {
    const QString v = parser.value(component).trimmed().toLower();
    bool ok = false;
    const int n = v.toInt(&ok);
    if (v == QLatin1String("magnitude")) {
      c.component = kMagnitude;
    } else if (v == QLatin1String("x") || v == QLatin1String("y") || v == QLatin1String("z")) {
      c.component = v.at(0).toLatin1() - 'x';
    } else if (ok && n >= 0) {
      c.component = n;
    } else {
      o.error = QStringLiteral("--component wants 0, 1, 2, ..., x, y, z or magnitude, got '%1'")
                    .arg(parser.value(component));
      return;
    }
  }
  if (parser.isSet(colormap)) {
    c.colormap = parser.value(colormap).trimmed().toLower().toStdString();
  }
  if (parser.isSet(range)) {
    const QString value = parser.value(range).trimmed().toLower();
    double v[2] = {};
    if (const auto mode = autoRangeFromName(value.toStdString())) {
      c.autoRange = *mode;
    } else if (parseNumbers(value, 2, v)) {
      c.range = std::array<double, 2>{v[0], v[1]};
    } else {
      o.error = QStringLiteral("--range wants two numbers MIN,MAX, or auto, full or percentile, "
                               "got '%1'")
                    .arg(parser.value(range));
      return;
    }
  }
  c.log = parser.isSet(logScale);
  c.scalarBar = parser.isSet(scalarBar);
  if (const std::string problem = coloringProblem(c); !problem.empty()) {
    o.error = QStringLiteral("--color-by %1: %2")
                  .arg(QString::fromStdString(c.array), QString::fromStdString(problem));
    return;
  }
  o.coloring = c;
}

} // namespace

ViewOptions AppOptions::viewOptions(ViewOptions base) const {
  if (grid) {
    base.grid = true;
  }
  if (background) {
    base.background = *background;
  }
  if (parallel) {
    base.parallel = *parallel;
  }
  if (rotation) {
    base.rotation = *rotation;
  }
  if (rotationStep > 0.0) {
    base.rotationStep = rotationStep;
  }
  if (featureAngle >= 0.0) {
    base.featureAngle = featureAngle;
  }
  if (edges) {
    base.edges = *edges;
  }
  if (pointSize > 0.0) {
    base.pointSize = pointSize;
  }
  return base;
}

AppOptions parseCommandLine(const QStringList& arguments) {
  AppOptions o;
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "quatview: a mesh inspector with a quaternion virtual trackball.\n"
      "With no FILE it opens a generated sample mesh. Batch mode (--batch) renders\n"
      "offscreen and still needs an X display (use xvfb-run on a headless machine)."));
  const QCommandLineOption help(QStringList{"h", "help"},
                                QStringLiteral("Show this help and exit."));
  const QCommandLineOption version(QStringList{"v", "version"},
                                   QStringLiteral("Show the version and exit."));
  const QCommandLineOption info(
      QStringLiteral("info"),
      QStringLiteral("Print statistics of each FILE as JSON and exit (no display needed)."));
  const QCommandLineOption batch(QStringLiteral("batch"),
                                 QStringLiteral("Do not show a window; render offscreen."));
  const QCommandLineOption size(QStringLiteral("size"),
                                QStringLiteral("Render view size (default 800x600)."),
                                QStringLiteral("WxH"));
  const QCommandLineOption record(QStringLiteral("record-events"),
                                  QStringLiteral("Record the view's interaction events to LOG."),
                                  QStringLiteral("LOG"));
  const QCommandLineOption play(
      QStringLiteral("play-events"),
      QStringLiteral("Play interaction events from LOG (vtkInteractorEventRecorder format)."),
      QStringLiteral("LOG"));
  const QCommandLineOption shot(QStringLiteral("screenshot"),
                                QStringLiteral("Save the final frame as PNG."),
                                QStringLiteral("PNG"));
  const QCommandLineOption dump(
      QStringLiteral("dump-state"),
      QStringLiteral("Write camera, mode and objects as JSON at the end."), QStringLiteral("JSON"));
  const QCommandLineOption session(QStringLiteral("session"),
                                   QStringLiteral("Open a camera session and the meshes it names."),
                                   QStringLiteral("SESSION.json"));
  const QCommandLineOption frames(
      QStringLiteral("export-frames"),
      QStringLiteral("Render the session's replay to DIR/frame_00000.png ..."),
      QStringLiteral("DIR"));
  const QCommandLineOption video(
      QStringLiteral("export-video"),
      QStringLiteral("Render the session's replay to an Ogg/Theora video."),
      QStringLiteral("FILE.ogv"));
  const QCommandLineOption fps(
      QStringLiteral("fps"),
      QStringLiteral("Frames per second of an export (default: the session's)."),
      QStringLiteral("N"));
  const QCommandLineOption time(
      QStringLiteral("time"),
      QStringLiteral("Show the session at time T (seconds) before --screenshot/--dump-state."),
      QStringLiteral("T"));
  const QCommandLineOption seriesOpt(
      QStringLiteral("series"),
      QStringLiteral("Open the files as one time series: one file opens its numbered\n"
                     "siblings (run_0000.vtu, run_0001.vtu, ...), several are the steps."));
  const QCommandLineOption watchOpt(
      QStringLiteral("watch"),
      QStringLiteral("In the window, read each file again when it changes on disk (a series\n"
                     "shows its new steps), keeping the view (File > Watch Files)."));
  const QCommandLineOption rangeSteps(
      QStringLiteral("range-over-steps"),
      QStringLiteral(
          "With --color-by on a series: the colour range over every step (ParaView's\n"
          "Rescale over all timesteps), fixed, so a colour means one value throughout."));
  const QCommandLineOption seriesCache(
      QStringLiteral("series-cache"),
      QStringLiteral("Memory for a series' loaded steps, MiB (default: a quarter of RAM;\n"
                     "the window keeps it)."),
      QStringLiteral("MIB"));
  const QCommandLineOption timeStep(
      QStringLiteral("time-step"),
      QStringLiteral("Show the series at step N (0 is the first) of all their times."),
      QStringLiteral("N"));
  const QCommandLineOption dataTime(
      QStringLiteral("data-time"),
      QStringLiteral("Show the series at data time T (the step in effect at T)."),
      QStringLiteral("T"));
  const QCommandLineOption saveSession(
      QStringLiteral("save-session"),
      QStringLiteral("Save the session at the end (k in --play-events adds key frames)."),
      QStringLiteral("SESSION.json"));
  const QCommandLineOption saveMeshOpt(
      QStringLiteral("save-mesh"),
      QStringLiteral("With --batch, save the meshes as they are at the end (after --play-events,\n"
                     "object moves and bakes): FILE.vtp, .ply, .obj, .off, .stl or .om for\n"
                     "one mesh, or DIR/ for one NAME.vtp each. .vtp keeps every array and\n"
                     "the computed field --color-by names; the others keep the geometry."),
      QStringLiteral("FILE|DIR/"));
  const QCommandLineOption paraview(
      QStringLiteral("export-paraview"),
      QStringLiteral("Write DIR/render_session.py, a pvbatch script that renders the session\n"
                     "(--session or a positional SESSION.json) with ParaView; no display needed."),
      QStringLiteral("DIR"));
  const QCommandLineOption pvcc(
      QStringLiteral("export-pvcc"),
      QStringLiteral("Save the final camera as a ParaView camera file (Load Camera)."),
      QStringLiteral("FILE.pvcc"));
  const QCommandLineOption rotation(
      QStringLiteral("rotation"),
      QStringLiteral("How a left drag rotates: incremental (the reference's trackball, the\n"
                     "default), anchored (path independent: a closed drag returns exactly) or\n"
                     "turntable (azimuth and elevation, up stays up)."),
      QStringLiteral("MODE"));
  const QCommandLineOption rotationStep(QStringLiteral("rotation-step"),
                                        QStringLiteral("Degrees an arrow key turns (default 15)."),
                                        QStringLiteral("DEG"));
  const QCommandLineOption featureAngle(
      QStringLiteral("feature-angle"),
      QStringLiteral("Split normals where faces meet sharper than DEG degrees (default 30;\n"
                     "180: smooth everywhere). Normals a file brings are kept."),
      QStringLiteral("DEG"));
  const QCommandLineOption edges(
      QStringLiteral("edges"),
      QStringLiteral("Draw edges as lines: none (the default), feature (creases, boundaries)\n"
                     "or all."),
      QStringLiteral("WHICH"));
  const QCommandLineOption pointSize(
      QStringLiteral("point-size"),
      QStringLiteral("Pixels across a point of a point cloud (default 3, up to 64)."),
      QStringLiteral("PX"));
  const QCommandLineOption threshold(
      QStringLiteral("threshold"),
      QStringLiteral("Show only the cells whose value of array NAME is in [MIN, MAX] (a point\n"
                     "array: all of a cell's points), as ParaView's Threshold; a volume shows\n"
                     "the outer surface of the cells kept."),
      QStringLiteral("NAME,MIN,MAX"));
  const QCommandLineOption grid(QStringLiteral("grid"),
                                QStringLiteral("Show the ground grid under the objects."));
  const QCommandLineOption background(
      QStringLiteral("background"),
      QStringLiteral("The background: gradient (quatview's), dark, black, white, #rrggbb\n"
                     "or R,G,B with components from 0 to 1."),
      QStringLiteral("NAME"));
  const QCommandLineOption projection(
      QStringLiteral("projection"),
      QStringLiteral("The projection the view starts in: perspective (default) or parallel."),
      QStringLiteral("KIND"));
  const QCommandLineOption orbit(
      QStringLiteral("orbit"),
      QStringLiteral("Make a closed session that turns the camera 360 degrees about the\n"
                     "view's up through L in SECONDS, from the current view; with\n"
                     "--export-video/--export-frames it renders at once, with --save-session\n"
                     "it is written."),
      QStringLiteral("SECONDS"));
  const QCommandLineOption orbitAxis(
      QStringLiteral("orbit-axis"),
      QStringLiteral("The orbit's axis: up (the view's, default), x, y or z."),
      QStringLiteral("AXIS"));
  const QCommandLineOption orbitTurns(QStringLiteral("orbit-turns"),
                                      QStringLiteral("Turns of the orbit (default 1)."),
                                      QStringLiteral("N"));
  const QCommandLineOption clip(
      QStringLiteral("clip"),
      QStringLiteral("A section plane through point X,Y,Z with normal NX,NY,NZ: the side\n"
                     "the normal points into is kept (c in a view)."),
      QStringLiteral("X,Y,Z,NX,NY,NZ"));
  const QCommandLineOption colorBy(
      QStringLiteral("color-by"),
      QStringLiteral("Colour each mesh by an array of its file (a PLY property, VTK point\n"
                     "or cell data) or a computed field: mean-curvature,\n"
                     "gaussian-curvature, triangle-quality, area, distance (to the other\n"
                     "meshes). Vectors by their magnitude unless --component says."),
      QStringLiteral("NAME"));
  const QCommandLineOption component(
      QStringLiteral("component"),
      QStringLiteral("The component a vector array is coloured by: 0, 1, 2, ... (or x, y,\n"
                     "z), or magnitude (default)."),
      QStringLiteral("N"));
  const QCommandLineOption colormap(
      QStringLiteral("colormap"),
      QStringLiteral("viridis (default), inferno, cividis, coolwarm (blue-white-red) or grey."),
      QStringLiteral("MAP"));
  const QCommandLineOption range(
      QStringLiteral("range"),
      QStringLiteral("Map MIN..MAX over the colormap; values outside take the end colours.\n"
                     "Or how the range is taken from the values: full (all of them),\n"
                     "percentile (1st to 99th), auto (default: the percentiles where a few\n"
                     "outliers would leave the surface one colour, else full)."),
      QStringLiteral("MIN,MAX|MODE"));
  const QCommandLineOption logScale(
      QStringLiteral("log"), QStringLiteral("A logarithmic colour scale (positive values)."));
  const QCommandLineOption scalarBar(QStringLiteral("scalar-bar"),
                                     QStringLiteral("Show the colour bar of the colouring."));
  for (const auto* opt :
       {&help,        &version,     &info,      &batch,     &size,       &record,       &play,
        &shot,        &dump,        &session,   &frames,    &video,      &fps,          &time,
        &saveSession, &saveMeshOpt, &paraview,  &pvcc,      &rotation,   &rotationStep, &grid,
        &background,  &projection,  &orbit,     &orbitAxis, &orbitTurns, &clip,         &colorBy,
        &component,   &colormap,    &range,     &logScale,  &scalarBar,  &featureAngle, &edges,
        &pointSize,   &threshold,   &seriesOpt, &timeStep,  &dataTime,   &watchOpt,     &rangeSteps,
        &seriesCache}) {
    parser.addOption(*opt);
  }
  parser.addPositionalArgument(QStringLiteral("files"),
                               QStringLiteral("Mesh files to open (%1); a session\n"
                                              "file (.json, .qvsession) opens as --session.")
                                   .arg(formatNames()),
                               QStringLiteral("[FILE...]"));
  o.helpText = parser.helpText();
  if (!parser.parse(arguments)) {
    o.error = parser.errorText();
    return o;
  }
  o.showHelp = parser.isSet(help);
  o.showVersion = parser.isSet(version);
  o.info = parser.isSet(info);
  o.batch = parser.isSet(batch);
  o.recordEvents = parser.value(record);
  o.playEvents = parser.value(play);
  o.screenshot = parser.value(shot);
  o.dumpState = parser.value(dump);
  o.files = parser.positionalArguments();
  o.session = parser.value(session);
  o.exportFrames = parser.value(frames);
  o.exportVideo = parser.value(video);
  o.saveSession = parser.value(saveSession);
  o.saveMesh = parser.value(saveMeshOpt);
  o.exportParaView = parser.value(paraview);
  o.exportPvcc = parser.value(pvcc);
  // A session may come positionally (`quatview SESSION.json`, or the
  // desktop's %F): it takes the place of --session. One session at a time.
  if (!o.info) {
    QStringList meshes;
    for (const QString& f : o.files) {
      if (!isSessionPath(f.toStdString())) {
        meshes << f;
      } else if (o.session.isEmpty()) {
        o.session = f;
      } else {
        o.error = QStringLiteral("one session at a time: got '%1' and '%2'").arg(o.session, f);
      }
    }
    o.files = meshes;
  }
  auto number = [&](const QCommandLineOption& opt, const char* name, double min, double& out) {
    if (!parser.isSet(opt) || !o.error.isEmpty()) {
      return;
    }
    bool ok = false;
    const double v = parser.value(opt).toDouble(&ok);
    if (!ok || !std::isfinite(v) || v < min) {
      o.error = QStringLiteral("--%1 wants a number of at least %2, got '%3'")
                    .arg(name)
                    .arg(min)
                    .arg(parser.value(opt));
      return;
    }
    out = v;
  };
  number(fps, "fps", 0.001, o.fps);
  number(time, "time", 0.0, o.time);
  o.series = parser.isSet(seriesOpt);
  o.watch = parser.isSet(watchOpt);
  o.rangeOverSteps = parser.isSet(rangeSteps);
  if (parser.isSet(seriesCache) && o.error.isEmpty()) {
    bool ok = false;
    o.seriesCacheMiB = parser.value(seriesCache).toInt(&ok);
    if (!ok || o.seriesCacheMiB < 1) {
      o.error = QStringLiteral("--series-cache wants MiB, at least 1, got '%1'")
                    .arg(parser.value(seriesCache));
    }
  }
  if (parser.isSet(timeStep) && o.error.isEmpty()) {
    bool ok = false;
    o.timeStep = parser.value(timeStep).toInt(&ok);
    if (!ok || o.timeStep < 0) {
      o.error = QStringLiteral("--time-step wants a step number of at least 0, got '%1'")
                    .arg(parser.value(timeStep));
    }
  }
  if (parser.isSet(dataTime) && o.error.isEmpty()) {
    double t = 0.0;
    number(dataTime, "data-time", -std::numeric_limits<double>::max(), t);
    o.dataTime = t;
  }
  if (o.timeStep >= 0 && o.dataTime && o.error.isEmpty()) {
    o.error = QStringLiteral("--time-step and --data-time both say which step; give one");
  }
  if (parser.isSet(clip) && o.error.isEmpty()) {
    double v[6] = {};
    const bool ok = parseNumbers(parser.value(clip), 6, v);
    const std::string problem =
        ok ? sectionPlaneProblem(Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])) : "";
    if (!ok) {
      o.error = QStringLiteral("--clip wants six numbers X,Y,Z,NX,NY,NZ, got '%1'")
                    .arg(parser.value(clip));
    } else if (!problem.empty()) {
      o.error =
          QStringLiteral("--clip %1: %2").arg(parser.value(clip), QString::fromStdString(problem));
    } else {
      o.clip = makeSectionPlane(Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5]));
    }
  }
  if (o.error.isEmpty()) {
    parseColoring(parser, colorBy, component, colormap, range, logScale, scalarBar, o);
  }
  number(rotationStep, "rotation-step", 0.01, o.rotationStep);
  number(orbit, "orbit", 0.01, o.orbit);
  number(featureAngle, "feature-angle", 0.0, o.featureAngle);
  if (o.featureAngle > 180.0 && o.error.isEmpty()) {
    o.error = QStringLiteral("--feature-angle must be at most 180");
  }
  if (parser.isSet(threshold) && o.error.isEmpty()) {
    // The name may hold commas: the range is the last two fields.
    const QString text = parser.value(threshold);
    const int second = text.lastIndexOf(QLatin1Char(','));
    const int first = second > 0 ? text.lastIndexOf(QLatin1Char(','), second - 1) : -1;
    bool okMin = false, okMax = false;
    Threshold t;
    if (first > 0) {
      t.array = text.left(first).toStdString();
      t.min = text.mid(first + 1, second - first - 1).toDouble(&okMin);
      t.max = text.mid(second + 1).toDouble(&okMax);
    }
    const std::string problem = okMin && okMax ? thresholdProblem(t) : std::string();
    if (!okMin || !okMax) {
      o.error = QStringLiteral("--threshold wants NAME,MIN,MAX, got '%1'").arg(text);
    } else if (!problem.empty()) {
      o.error = QStringLiteral("--threshold %1: %2").arg(text, QString::fromStdString(problem));
    } else {
      o.threshold = t;
    }
  }
  number(pointSize, "point-size", 1.0, o.pointSize);
  if (o.pointSize > 64.0 && o.error.isEmpty()) {
    o.error = QStringLiteral("--point-size must be at most 64");
  }
  if (parser.isSet(edges)) {
    o.edges = parseEdgeDisplay(parser.value(edges).toStdString());
    if (!o.edges && o.error.isEmpty()) {
      o.error =
          QStringLiteral("--edges wants none, feature or all, got '%1'").arg(parser.value(edges));
    }
  }
  if (o.rotationStep > 180.0 && o.error.isEmpty()) {
    o.error = QStringLiteral("--rotation-step must be at most 180");
  }
  if (parser.isSet(rotation)) {
    o.rotation = rotationModeFromName(parser.value(rotation).toStdString());
    if (!o.rotation && o.error.isEmpty()) {
      o.error = QStringLiteral("--rotation wants incremental, anchored or turntable, got '%1'")
                    .arg(parser.value(rotation));
    }
  }
  o.grid = parser.isSet(grid);
  if (parser.isSet(background)) {
    o.background = parseBackground(parser.value(background).toStdString());
    if (!o.background && o.error.isEmpty()) {
      o.error = QStringLiteral("--background wants gradient, dark, black, white, #rrggbb or "
                               "R,G,B from 0 to 1, got '%1'")
                    .arg(parser.value(background));
    }
  }
  if (parser.isSet(projection)) {
    const QString kind = parser.value(projection);
    if (kind == QLatin1String("parallel") || kind == QLatin1String("perspective")) {
      o.parallel = kind == QLatin1String("parallel");
    } else if (o.error.isEmpty()) {
      o.error = QStringLiteral("--projection wants perspective or parallel, got '%1'").arg(kind);
    }
  }
  if (parser.isSet(orbitAxis)) {
    const auto axis = orbitAxisFromName(parser.value(orbitAxis).toStdString());
    if (axis) {
      o.orbitAxis = *axis;
    } else if (o.error.isEmpty()) {
      o.error =
          QStringLiteral("--orbit-axis wants up, x, y or z, got '%1'").arg(parser.value(orbitAxis));
    }
  }
  if (parser.isSet(orbitTurns)) {
    bool ok = false;
    o.orbitTurns = parser.value(orbitTurns).toInt(&ok);
    if ((!ok || o.orbitTurns < 1 || o.orbitTurns > 100) && o.error.isEmpty()) {
      o.error = QStringLiteral("--orbit-turns wants a whole number from 1 to 100, got '%1'")
                    .arg(parser.value(orbitTurns));
    }
  }
  if (o.orbit > 0.0 && !o.session.isEmpty() && o.error.isEmpty()) {
    o.error =
        QStringLiteral("--orbit makes its own session; it cannot open '%1' too").arg(o.session);
  }
  if (o.fps > 1000.0 && o.error.isEmpty()) {
    o.error = QStringLiteral("--fps must be at most 1000");
  }
  if ((!o.exportFrames.isEmpty() || !o.exportVideo.isEmpty() || o.time >= 0.0) &&
      o.session.isEmpty() && o.orbit == 0.0 && o.error.isEmpty()) {
    o.error =
        QStringLiteral("--export-frames, --export-video and --time need --session or --orbit");
  }
  // The window shows a session; rendering or writing one is batch work.
  if ((!o.exportFrames.isEmpty() || !o.exportVideo.isEmpty() || o.time >= 0.0 ||
       !o.saveSession.isEmpty() || !o.saveMesh.isEmpty()) &&
      !o.batch && o.error.isEmpty()) {
    o.error = QStringLiteral("--export-frames, --export-video, --time, --save-session and "
                             "--save-mesh work with --batch");
  }
  if (!o.exportParaView.isEmpty() && o.session.isEmpty() && o.error.isEmpty()) {
    o.error = QStringLiteral("--export-paraview needs --session");
  }
  if (parser.isSet(size)) {
    o.size = parseSize(parser.value(size));
    o.sizeGiven = true;
    if (o.size.isEmpty() && o.error.isEmpty()) {
      o.error = QStringLiteral("--size wants WxH with W and H from 1 to 16384, got '%1'")
                    .arg(parser.value(size));
    }
  }
  if (o.info && o.files.isEmpty() && o.error.isEmpty()) {
    o.error = QStringLiteral("--info needs at least one FILE");
  }
  return o;
}

} // namespace qv
