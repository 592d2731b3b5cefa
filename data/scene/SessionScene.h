// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Between a session and the scene, one piece of code for batch and the
// window: which objects a session opens, how its file ids become the scene's
// object ids once they are in, and the session a file holds for a scene.
#include "fields/Coloring.h"
#include "scene/MeshBuild.h"
#include "scene/Scene.h"
#include "session/Session.h"

#include <optional>
#include <string>
#include <vector>

namespace qv {

// The name an object opened from `path` gets: the file's name without its
// last extension ("bunny" for meshes/bunny.ply), as the window, batch and
// --info name it.
std::string objectNameForFile(const std::string& path);

// The shape quatview makes when there is no file (the trefoil knot).
OpenedMesh makeGeneratedMesh();

// One session object opened, in the form the scene takes: a file read
// (openMesh) or a shape made. Throws MeshLoadError naming the file. Safe on
// a loader thread.
OpenedMesh openSessionMesh(const MeshEntry& entry);

// The session's meshes (paths made absolute: resolveMeshPaths) are in the
// scene as objects `ids`, in the same order: the key frames, the measurements
// and the entries name the scene's ids instead of the file's, each object is
// clipped as its entry says, and the scene takes the measurements. A key
// naming no listed mesh is dropped.
void bindSession(Scene& scene, Session& session, const std::vector<ObjectId>& ids);

// Colours each of the session's objects as its entry says, or, with
// `override` (--color-by), every object of the scene by it. The meshes must
// be built (fields are read from them). Returns one line per object that
// cannot be coloured ("file: problem"); the others are coloured.
std::vector<std::string> colorAsSession(Scene& scene, const Session& session,
                                        const std::optional<Coloring>& override);
// The same for thresholds (--threshold overrides every entry's).
std::vector<std::string> thresholdAsSession(Scene& scene, const Session& session,
                                            const std::optional<Threshold>& override);

// How a session file lists object `o` (its id left unset): its file, or the
// series it is, with its colouring, threshold and clipping.
MeshEntry meshEntryFor(const SceneObject& o);

// The session as a file holds it for `scene`: its objects from files, and the
// shape quatview makes, as the meshes (ids 1, 2, ... in the scene's order);
// key frames and measurements naming them. Objects that are neither (nothing
// could open them again) and keys of objects no longer in the scene are left
// out. Mesh paths are as the scene has them (absolute).
Session sessionForFile(const Session& session, const Scene& scene);

} // namespace qv
