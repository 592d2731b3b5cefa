// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Hands a scene and its camera session to ParaView (docs/scaling.md): a
// self-contained pvbatch script that renders every frame of the session with
// the cameras and object matrices quatview computes, and ParaView camera
// configuration files (.pvcc). Pure data code: writes text, renders nothing.
#include "math/CameraState.h"
#include "math/MathTypes.h"
#include "scene/Scene.h"
#include "scene/SceneLook.h"
#include "session/Session.h"
#include "session/SessionFrames.h" // exportFrameCount(), exportFrameTime(): the frames both exporters write

#include <map>
#include <optional>
#include <set>
#include <string>

class vtkDataSet;

namespace qv {

// The script exportParaViewScript() writes into its folder.
inline constexpr const char* kParaViewScriptName = "render_session.py";

// The array a coloured mesh's .vtp holds for ParaView, followed by the
// object's index (one colour map per mesh): the one number per tuple quatview
// colours by (a vector's magnitude or component already taken).
inline constexpr const char* kParaViewColorArray = "quatview colouring ";

// A mesh coloured by a field, as ParaView is handed it: a .vtp holding the
// mesh and kParaViewColorArray (writeParaViewColoring), read in place of the
// mesh file, and the colour scale quatview draws it with.
struct ParaViewColoring {
  std::string file;  // the .vtp
  std::string array; // its array: kParaViewColorArray + index
  std::string title; // the colour bar's title, as quatview's (colorBarTitle)
  bool cell = false; // cell data (flat) rather than point data
  std::string colormap = "viridis";
  double min = 0.0, max = 1.0; // the scale drawn (ColorScale), not the values'
  bool log = false;
  bool scalarBar = false;
  // The colour bar's tick labels, as quatview's bar has them (ScaleTicks.h),
  // each the number its text reads, so ParaView's "%g" writes the same
  // words; the range's ends are ParaView's range labels.
  std::vector<double> labelValues;
};

struct ParaViewExportOptions {
  int width = 800; // frame size, pixels (1..16384)
  int height = 600;
  double fps = 30.0; // frame i shows playback time exportFrameTime(i, fps)
  // quatview's gradient background (SceneRenderer), RGB in [0, 1].
  Vec3 backgroundBottom = kDefaultBackgroundBottom;
  Vec3 backgroundTop = kDefaultBackgroundTop;
  // Per object (the session mesh's id): a matrix applied in object space
  // before the world matrix, for geometry the mesh file does not hold: the
  // window's baked and previewed shear/scale (preview * baked). Missing:
  // identity.
  std::map<ObjectId, Mat4> geometry;
  // The section plane where the session keys none (the view's, or --clip);
  // a session's own planes win (SessionSample::clip).
  std::optional<SectionPlane> clip;
  // Objects (mesh ids) the plane does not cut.
  std::set<ObjectId> unclipped;
  // Objects (mesh ids) coloured by a field.
  std::map<ObjectId, ParaViewColoring> coloring;
};

// Whether ParaView has a reader for the file, by its extension (.ply, .stl,
// .obj, .vtk, .vtp, any case): the meshes exportParaViewScript accepts.
bool paraViewReadsFile(const std::string& path);

// The defaults with the session's hints: metadata.size (when set) and fps.
ParaViewExportOptions paraViewExportOptionsFor(const Session& session);

// Writes outDir/render_session.py (creating outDir), a pvbatch script that
// renders frames frame_00000.png ... of the session, exportFrameCount(session,
// opts.fps) of them, to `frames/` beside itself (or --out DIR). The meshes are
// opened by paths relative to outDir (nothing is copied; move outDir and the
// meshes together), each frame's camera (cameraFrame of the sampled state:
// eye, focal point, up, view angle, parallel scale and projection) and object
// matrices are literal numbers in the script, so ParaView's own interpolation
// is never used. `sessionPath` is the session file the mesh paths are
// relative to (resolveMeshPaths). The script's options and the MPI commands
// are in docs/scaling.md.
//
// Throws std::invalid_argument for a session validateSession() refuses, one
// without key frames, a mesh ParaView cannot read (only .ply, .stl, .obj,
// .vtk, .vtp: convert OFF and OM meshes to PLY first) or options out of
// range, and std::runtime_error naming the folder or file when writing fails
// (the write is atomic: an old script survives a failed export).
void exportParaViewScript(const Session& session, const std::string& sessionPath,
                          const std::string& outDir, const ParaViewExportOptions& opts);

// The script's text, as exportParaViewScript() writes it into outDir (the
// relative mesh paths depend on outDir). Same errors, minus the writing.
std::string paraViewScript(const Session& session, const std::string& sessionPath,
                           const std::string& outDir, const ParaViewExportOptions& opts);

// A ParaView camera configuration, as ParaView's "Save Camera" writes it
// (<PVCameraConfiguration version="1.0">, a RenderView proxy with
// CameraPosition, CameraFocalPoint, CameraViewUp, CenterOfRotation (the
// trackball centre L), RotationFactor, CameraViewAngle, CameraParallelScale
// and CameraParallelProjection), from cameraFrame(state). Numbers keep every
// bit (17 significant digits). Throws std::invalid_argument for a state with
// numbers that are not finite.
std::string paraViewCameraConfiguration(const CameraState& state);

// Writes paraViewCameraConfiguration(state) atomically to pvccPath ("Load
// Camera" in ParaView, or vtkSMCameraConfigurationReader in Python). Throws
// std::runtime_error naming the file when the write fails.
void exportParaViewCamera(const CameraState& state, const std::string& pvccPath);

// Writes `path` (a .vtp, atomically) for object `index` of the scene, coloured
// by its colouring (which must be resolved: setColoring), and returns what the
// options need to colour it the same in ParaView. Throws MeshSaveError.
// An object with a volume is handed over as its grid instead (so the
// script's Clip is solid, as quatview's section): a VTK XML file of the
// grid's type (.vtu, .vti, .vts or .vtr) at `path` with its extension
// changed, in the file's coordinates (the caller's geometry matrix is then
// preview * baked), when the colouring is one of the grid's arrays;
// otherwise (a computed field) the surface .vtp as above.
ParaViewColoring writeParaViewColoring(const Scene& scene, std::size_t index,
                                       const std::string& path);

// A coloured series (issue 31): the script reads its listing and colours
// each step by the files' own array, over the scale quatview draws (fix the
// range, --range, to keep it over every step, as quatview then does).
// Throws std::invalid_argument for a computed field or a component.
ParaViewColoring seriesParaViewColoring(const Scene& scene, std::size_t index);
// The scale, title and labels of object o's colouring, for `file`'s `array`.
ParaViewColoring describedColoring(const SceneObject& o, const std::string& file,
                                   const std::string& array);

// Whether writeParaViewColoring hands object `index` over as its grid.
bool paraViewColorsTheVolume(const SceneObject& o);

// A volume as ParaView is handed it: the grid (cells and arrays as read)
// as a VTK XML file of its type at `path` with the extension changed to the
// type's (.vtu, .vti, .vts, .vtr), written atomically. Returns the path
// written. Throws std::runtime_error naming the file.
std::string writeParaViewVolume(vtkDataSet* volume, const std::string& path);

} // namespace qv
