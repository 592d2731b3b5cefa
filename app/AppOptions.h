// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the command line asked for. Parsed under a QCoreApplication, before
// any display is needed, so --help, --version and --info work without one.
#include "fields/Coloring.h"
#include "inspect/SectionPlane.h"
#include "math/NavigationMath.h"
#include "session/OrbitSession.h"
#include "view/ViewOptions.h"

#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>

namespace qv {

struct AppOptions {
  QStringList files;
  bool showHelp = false;
  bool showVersion = false;
  bool info = false;    // --info: mesh statistics as JSON, no window
  bool batch = false;   // --batch: no window; render offscreen
  QSize size{800, 600}; // --size WxH
  bool sizeGiven = false;
  QString recordEvents;   // --record-events LOG
  QString playEvents;     // --play-events LOG
  QString screenshot;     // --screenshot PNG
  QString dumpState;      // --dump-state JSON
  QString session;        // --session S.json: open a camera session (and its meshes)
  QString exportFrames;   // --export-frames DIR
  QString exportVideo;    // --export-video FILE.ogv
  QString saveSession;    // --save-session S.json (K in a played log adds key frames)
  QString saveMesh;       // --save-mesh FILE or DIR/ (scene/SceneMeshSave.h)
  QString exportParaView; // --export-paraview DIR (with --session)
  QString exportPvcc;     // --export-pvcc FILE.pvcc: the final camera for ParaView
  std::optional<RotationMode>
      rotation;              // --rotation incremental|anchored|turntable (unset: as saved)
  double rotationStep = 0.0; // --rotation-step DEG (0: as saved, 15 by default)
  bool grid = false;         // --grid: the ground grid (unset: as saved)
  std::optional<Background> background; // --background NAME
  std::optional<bool> parallel;         // --projection parallel|perspective
  double orbit = 0.0;                   // --orbit SECONDS: a closed orbit session (0: none)
  OrbitAxis orbitAxis = OrbitAxis::Up;  // --orbit-axis up|x|y|z
  int orbitTurns = 1;                   // --orbit-turns N
  double fps = 0.0;                     // --fps N (0: the session's own)
  double time = -1.0;                   // --time T (negative: not given)
  bool series = false;                  // --series: the files are one time series
  bool rangeOverSteps = false;          // --range-over-steps: a series' colour range over all steps
  int seriesCacheMiB = 0;               // --series-cache MIB (0: as saved, a quarter of RAM)
  bool watch = false;                   // --watch: reload what changes on disk (window)
  int timeStep = -1;                    // --time-step N (0-based; negative: not given)
  std::optional<double> dataTime;       // --data-time T
  std::optional<SectionPlane> clip;     // --clip X,Y,Z,NX,NY,NZ
  double featureAngle = -1.0;           // --feature-angle DEG (negative: as saved, 30 by default)
  std::optional<EdgeDisplay> edges;     // --edges none|feature|all
  double pointSize = 0.0;               // --point-size PX (0: as saved, 3 by default)
  // --color-by NAME with --component, --colormap, --range, --log and
  // --scalar-bar: every mesh opened from the command line is coloured so.
  std::optional<Coloring> coloring;
  std::optional<Threshold> threshold; // --threshold NAME,MIN,MAX: every mesh shows only those cells
  QString helpText;
  QString error; // non-empty: a bad option; print it and exit non-zero

  // `base` (the saved view options, or the defaults in batch) with what the
  // command line says: --grid, --background, --projection, --rotation,
  // --rotation-step, --feature-angle, --edges and --point-size win.
  ViewOptions viewOptions(ViewOptions base) const;

  bool wantsOutputs() const {
    return !screenshot.isEmpty() || !dumpState.isEmpty() || !exportPvcc.isEmpty();
  }
};

AppOptions parseCommandLine(const QStringList& arguments);

// "800x600" -> QSize; invalid or out of [1, 16384] gives an empty QSize.
QSize parseSize(const QString& text);

} // namespace qv
