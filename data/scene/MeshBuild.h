// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Opening a file in two steps (issue 16): the first frame is drawn from the
// validated file's flat arrays, while OpenMesh's halfedge mesh is built from
// them on a worker thread; what needs the mesh (statistics, Apply, save,
// computed fields, --info) waits for finishMeshBuild().
#include "meshio/MeshLoader.h"
#include "scene/Scene.h"

#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class vtkPolyData;

namespace qv {

// One file's build, running from construction. Dropping it waits for the
// thread (a future from std::async), so nothing outlives the scene.
class MeshBuild {
public:
  // `whenAsked`: the build runs in take(), on the caller's thread, not
  // from construction (a batch screenshot that never needs the mesh).
  explicit MeshBuild(MeshDraft draft, bool whenAsked = false);
  ~MeshBuild();
  MeshBuild(const MeshBuild&) = delete;
  MeshBuild& operator=(const MeshBuild&) = delete;

  bool ready() const;
  // Waits; the mesh, or the MeshLoadError the build threw. Once only.
  LoadedMesh take();

  // Builds started while a gate is set wait for it before they begin: how
  // tests hold a window in its "drawn, mesh not built yet" state for as long
  // as they look at it (a build's few hundred ms race the first frame).
  // An invalid future clears it.
  static void setGate(std::shared_future<void> gate);

private:
  std::future<LoadedMesh> result_;
  bool whenAsked_ = false;
};

// A file as a loader hands it over: a drawable draft, built once it is in
// the scene (behind its first frame), or anything else built already.
struct OpenedMesh {
  MeshDraft draft;
  std::optional<LoadedMesh> built;
  // A time series (scene/SceneTime.h): `step` is the step `built` is, and
  // the object draws its polydata.
  std::shared_ptr<SeriesTrack> series;
  std::shared_ptr<const StepData> step;
  // A drawable draft's build waits until finishMeshBuild asks for it
  // (MeshBuild's `whenAsked`) instead of running behind the first frame.
  bool buildWhenAsked = false;
};
// Reads, validates, and builds unless the draft is drawable. Throws
// MeshLoadError. For a loader thread: the drawing starts at addOpened.
OpenedMesh openMesh(const std::string& path);
std::size_t addOpened(Scene& scene, std::string name, std::string file, OpenedMesh opened);
// Object `o` takes a built OpenedMesh (`built` set): its format, mesh,
// arrays, flags, warnings, series and the polydata drawn (the step's, or
// made from the mesh). For addOpened and a reload.
void adoptOpened(SceneObject& o, OpenedMesh opened);

// Adds a drawable draft (MeshDraft::drawable()) as an object whose polydata
// is drawn from its arrays now and whose mesh is built behind it; any other
// draft is built here and added whole. Returns the object's index.
std::size_t addDraft(Scene& scene, std::string name, std::string file, MeshDraft draft,
                     bool buildWhenAsked = false);

// What finishing a build changed.
struct BuildFinish {
  bool finished = false;             // there was a build to finish
  bool polyDataReplaced = false;     // the mesh differed from the draft: redraw it
  std::vector<std::string> warnings; // the build's, beyond the draft's
};

// Waits for object `index`'s build (if it has one) and gives the object its
// mesh, arrays, flags and every warning. Throws the build's MeshLoadError
// (the object keeps its draft; the caller removes it).
BuildFinish finishMeshBuild(Scene& scene, std::size_t index);
bool meshBuildPending(const SceneObject& o);

} // namespace qv
