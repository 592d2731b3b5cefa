// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The session file: JSON, {"format": "quatview-session", "version": 2, ...},
// documented with an example in docs/sessions.md; version 1 files (objects
// named by name) are migrated as they are read. The reader is strict: a
// missing or mistyped field, a number that is not finite, an unknown name or
// version all refuse the file with a message naming the source and the field,
// e.g. "s.json: keyframes[2].camera.q_rot: expected [x, y, z, w]".
#include "session/Session.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace qv {

class SessionError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

constexpr int kSessionFormatVersion = 2;
constexpr std::uintmax_t kMaxSessionFileBytes = 64u * 1024u * 1024u;
constexpr std::size_t kMaxSessionKeyframes = 100000;
// Each measurement is drawn with a label of its own: thousands, not millions.
constexpr std::size_t kMaxSessionMeasurements = 10000;

// The text of a session, mesh paths written as they are. Deterministic, so
// sessionToJson(sessionFromJson(sessionToJson(s))) == sessionToJson(s), and
// doubles keep every bit. Throws SessionError for a session validateSession()
// refuses or one with more than kMaxSessionKeyframes key frames.
std::string sessionToJson(const Session& s);

// Parses and checks a session; `sourceName` starts every message. Throws
// SessionError. Mesh paths stay as written (relative to the session file).
Session sessionFromJson(const std::string& text, const std::string& sourceName);

// Writes atomically (writeFileAtomically), absolute mesh paths made relative
// to the folder of `path`. Throws SessionError or std::runtime_error.
void saveSession(const Session& s, const std::string& path);

// Reads `path` (at most kMaxSessionFileBytes). Throws SessionError naming it.
Session loadSession(const std::string& path);

// Whether a file name is a session's: ".json" or ".qvsession", any case (the
// names a file manager and the command line hand over; the MIME type in
// app/desktop also knows a session by its "format" field).
bool isSessionPath(const std::string& path);

// The meshes with paths made absolute against the session file's folder;
// absolute paths stay as they are. Results are lexically normal.
std::vector<MeshEntry> resolveMeshPaths(const Session& s, const std::string& sessionFilePath);

// The session with absolute mesh paths made relative to the session file's
// folder (generic '/' separators); relative paths stay as they are.
Session withRelativeMeshPaths(const Session& s, const std::string& sessionFilePath);

} // namespace qv
