// SPDX-License-Identifier: BSD-3-Clause
#include "session/SessionJson.h"

#include "core/ObjectNames.h"
#include "fileio/AtomicFile.h"
#include "fileio/FileNames.h"
#include "math/Transforms.h"
#include "session/CameraJson.h"
#include "session/ColoringJson.h"
#include "session/InspectJson.h"
#include "session/SeriesJson.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

namespace qv {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json; // the writer keeps our field order

constexpr const char* kFormat = "quatview-session";

// ---- writing ----

ordered_json cameraJson(const CameraState& c) {
  return ordered_json(cameraStateToJson(c));
}

ordered_json toJson(const Session& s) {
  ordered_json j;
  j["format"] = kFormat;
  j["version"] = kSessionFormatVersion;
  j["cycle"] = std::string(cycleModeName(s.cycle));
  j["closed"] = s.closed;
  if (s.closingDuration) {
    j["closing_duration"] = *s.closingDuration;
  }
  j["keyframe_spacing"] = s.keyframeSpacing;
  ordered_json meta;
  meta["fps"] = s.fps;
  if (s.size) {
    meta["size"] = {s.size->width, s.size->height};
  }
  j["metadata"] = meta;
  j["meshes"] = ordered_json::array();
  for (const MeshEntry& m : s.meshes) {
    ordered_json mj = {{"id", m.id}, {"name", m.name}};
    if (m.path.empty()) {
      mj["generated"] = m.generated;
    } else {
      mj["path"] = m.path;
    }
    if (!m.clipped) {
      mj["clipped"] = false; // written only when it is not the default
    }
    if (m.threshold.active()) {
      mj["threshold"] = thresholdToJson(m.threshold);
    }
    if (m.series != SeriesSource::None) {
      mj["series"] = seriesToJson(m);
    }
    if (m.coloring.active()) {
      mj["coloring"] = coloringToJson(m.coloring);
    }
    j["meshes"].push_back(mj);
  }
  j["bookmarks"] = ordered_json::object();
  for (const auto& [name, camera] : s.bookmarks) {
    j["bookmarks"][name] = cameraJson(camera);
  }
  j["keyframes"] = ordered_json::array();
  for (const Keyframe& k : s.keyframes) {
    ordered_json kj;
    kj["time"] = k.time;
    kj["interpolation"] = std::string(interpolationName(k.interpolation));
    kj["ease"] = std::string(easeName(k.ease));
    kj["camera"] = cameraJson(k.camera);
    kj["objects"] = ordered_json::object();
    for (const auto& [id, m] : k.objects) {
      const auto rows = toRowMajor(m);
      kj["objects"][std::to_string(id)] =
          ordered_json(std::vector<double>(rows.begin(), rows.end()));
    }
    if (k.clip) {
      kj["clip"] = sectionPlaneToJson(*k.clip);
    }
    if (k.dataTime) {
      kj["data_time"] = *k.dataTime;
    }
    j["keyframes"].push_back(kj);
  }
  if (!s.measurements.empty()) {
    j["measurements"] = ordered_json::array();
    for (const Measurement& m : s.measurements) {
      j["measurements"].push_back(measurementToJson(m));
    }
  }
  return j;
}

// nlohmann's indented dump puts every number on a line of its own; people
// read matrices and vectors better on one line, so arrays of scalars stay flat.
void print(const ordered_json& j, int indent, std::string& out) {
  const bool flat = !j.is_structured() || j.empty() ||
                    (j.is_array() && std::none_of(j.begin(), j.end(), [](const ordered_json& e) {
                       return e.is_structured();
                     }));
  if (flat && j.is_array()) {
    out += '[';
    for (auto it = j.begin(); it != j.end(); ++it) {
      out += (it == j.begin() ? "" : ", ") + it->dump();
    }
    out += ']';
    return;
  }
  if (flat) {
    out += j.dump(); // a scalar, {} or []; dump() writes doubles so they round-trip
    return;
  }
  out += j.is_object() ? "{\n" : "[\n";
  for (auto it = j.begin(); it != j.end(); ++it) {
    out += (it == j.begin() ? "" : ",\n") + std::string(static_cast<std::size_t>(indent) + 2, ' ');
    if (j.is_object()) {
      out += ordered_json(it.key()).dump() + ": ";
    }
    print(*it, indent + 2, out);
  }
  out += '\n' + std::string(static_cast<std::size_t>(indent), ' ') + (j.is_object() ? "}" : "]");
}

// ---- reading ----
// Paths name fields the way the messages show them: keyframes[2].camera.

std::string sub(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

const json& member(const json& j, const char* key, const std::string& path) {
  const auto it = j.find(key);
  if (it == j.end()) {
    throw JsonFieldError(sub(path, key) + ": missing");
  }
  return *it;
}

const json* optionalMember(const json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

void requireObject(const json& j, const std::string& path,
                   std::initializer_list<const char*> allowed) {
  if (!j.is_object()) {
    throw JsonFieldError((path.empty() ? "the document" : path) + ": expected an object, got " +
                         std::string(j.type_name()));
  }
  // A misspelt optional field would otherwise be dropped without a word.
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find_if(allowed.begin(), allowed.end(),
                     [&](const char* a) { return it.key() == a; }) == allowed.end()) {
      throw JsonFieldError(sub(path, it.key()) + ": unknown field");
    }
  }
}

const json& requireArray(const json& j, const std::string& path) {
  if (!j.is_array()) {
    throw JsonFieldError(path + ": expected an array, got " + std::string(j.type_name()));
  }
  return j;
}

template <class E, class FromName>
E requireEnum(const json& j, const std::string& path, FromName fromName, const char* choices) {
  const std::string name = requireString(j, path);
  const auto value = fromName(name);
  if (!value) {
    throw JsonFieldError(path + ": unknown value \"" + name + "\" (expected " + choices + ")");
  }
  return *value;
}

int requireSize(const json& j, const std::string& path) {
  constexpr std::int64_t kMaxPixels = 1 << 16;
  if (!j.is_number_integer() || j.get<std::int64_t>() < 1 || j.get<std::int64_t>() > kMaxPixels) {
    throw JsonFieldError(path + ": expected a whole number of pixels from 1 to 65536");
  }
  return static_cast<int>(j.get<std::int64_t>());
}

// The version, 1 or kSessionFormatVersion.
int checkVersion(const json& j) {
  const json& v = member(j, "version", "");
  if (!v.is_number_integer()) {
    throw JsonFieldError("version: expected an integer, got " + v.dump());
  }
  const bool newer = v.is_number_unsigned() ? v.get<std::uint64_t>() > kSessionFormatVersion
                                            : v.get<std::int64_t>() > kSessionFormatVersion;
  if (newer) {
    throw JsonFieldError("version " + v.dump() + " is newer than this quatview understands (" +
                         std::to_string(kSessionFormatVersion) + ")");
  }
  if (v.get<std::int64_t>() < 1) {
    throw JsonFieldError("version " + v.dump() + " is not a quatview session version");
  }
  return static_cast<int>(v.get<std::int64_t>());
}

// Version 1 named objects by their scene names, so renaming an object lost
// its key frames; version 2 names them by the meshes' ids. A version 1
// document is made a version 2 one before it is read (the strict reader then
// checks it as any other): mesh i gets id i + 1, each name the id of the mesh
// the scene gave that name (a second "cube" was "cube (2)"). A name no mesh
// has was an object not from a file: version 1 moved one only when the
// session listed no meshes, the trefoil a batch run then shows, so "trefoil"
// there becomes that shape; any other such key or measurement is dropped
// (nothing replayed it). Fields of the wrong type are left for the reader to
// name.
void migrateVersion1(json& j) {
  std::map<std::string, std::uint64_t> ids;
  json* meshes = j.contains("meshes") && j["meshes"].is_array() ? &j["meshes"] : nullptr;
  if (meshes) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < meshes->size(); ++i) {
      json& m = (*meshes)[i];
      if (!m.is_object() || m.contains("id") || !m.contains("name") || !m["name"].is_string()) {
        continue;
      }
      m["id"] = i + 1;
      names.push_back(uniqueSceneName(m["name"].get<std::string>(), [&](const std::string& n) {
        return std::find(names.begin(), names.end(), n) != names.end();
      }));
      ids.emplace(names.back(), i + 1);
    }
  }
  const bool noMeshes = meshes ? meshes->empty() : !j.contains("meshes");
  const auto idOf = [&](const std::string& name) -> std::optional<std::uint64_t> {
    if (const auto it = ids.find(name); it != ids.end()) {
      return it->second;
    }
    if (noMeshes && name == kGeneratedTrefoil) {
      const std::uint64_t id = ids.size() + 1;
      j["meshes"].push_back({{"id", id}, {"name", name}, {"generated", kGeneratedTrefoil}});
      ids.emplace(name, id);
      return id;
    }
    return std::nullopt;
  };
  if (j.contains("keyframes") && j["keyframes"].is_array()) {
    for (json& k : j["keyframes"]) {
      if (!k.is_object() || !k.contains("objects") || !k["objects"].is_object()) {
        continue;
      }
      json byId = json::object();
      for (auto it = k["objects"].begin(); it != k["objects"].end(); ++it) {
        if (const auto id = idOf(it.key())) {
          byId[std::to_string(*id)] = it.value();
        }
      }
      k["objects"] = std::move(byId);
    }
  }
  if (j.contains("measurements") && j["measurements"].is_array()) {
    json kept = json::array();
    for (json& m : j["measurements"]) {
      bool resolved = m.is_object();
      for (const char* end : {"a_object", "b_object"}) {
        if (resolved && m.contains(end) && m[end].is_string()) {
          const auto id = idOf(m[end].get<std::string>());
          resolved = id.has_value();
          m[end] = id.value_or(0);
        }
      }
      if (resolved) {
        kept.push_back(std::move(m));
      }
    }
    j["measurements"] = std::move(kept);
  }
  j["version"] = kSessionFormatVersion;
}

// A key frame's object: a mesh id written as a JSON key ("3").
ObjectId objectKey(const std::string& key, const std::string& path) {
  ObjectId id = 0;
  const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), id);
  if (ec != std::errc() || end != key.data() + key.size() || id == kNoObject) {
    throw JsonFieldError(sub(path, key) + ": expected a mesh id (a whole number from 1)");
  }
  return id;
}

Mat4 readMatrix(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 16) {
    throw JsonFieldError(path + ": expected 16 numbers (row-major)");
  }
  std::array<double, 16> rows{};
  for (std::size_t i = 0; i < 16; ++i) {
    rows[i] = requireNumber(j[i], index(path, i));
  }
  return fromRowMajor(rows);
}

Keyframe readKeyframe(const json& j, const std::string& path) {
  requireObject(j, path,
                {"time", "interpolation", "ease", "camera", "objects", "clip", "data_time"});
  Keyframe k;
  k.time = requireNumber(member(j, "time", path), sub(path, "time"));
  k.interpolation =
      requireEnum<Interpolation>(member(j, "interpolation", path), sub(path, "interpolation"),
                                 interpolationFromName, "constant, linear or smooth");
  if (const json* e = optionalMember(j, "ease")) {
    k.ease = requireEnum<Ease>(*e, sub(path, "ease"), easeFromName, "none, in, out or in_out");
  }
  k.camera = cameraStateFromJson(member(j, "camera", path), sub(path, "camera"));
  if (const json* objects = optionalMember(j, "objects")) {
    if (!objects->is_object()) {
      throw JsonFieldError(sub(path, "objects") + ": expected an object of mesh id: matrix");
    }
    for (auto it = objects->begin(); it != objects->end(); ++it) {
      k.objects[objectKey(it.key(), sub(path, "objects"))] =
          readMatrix(it.value(), sub(sub(path, "objects"), it.key()));
    }
  }
  if (const json* clip = optionalMember(j, "clip")) {
    k.clip = sectionPlaneFromJson(*clip, sub(path, "clip"));
  }
  if (const json* t = optionalMember(j, "data_time")) {
    k.dataTime = requireNumber(*t, sub(path, "data_time"));
  }
  return k;
}

Session fromJson(json j) {
  if (!j.is_object()) {
    throw JsonFieldError("expected a JSON object at the top level, got " +
                         std::string(j.type_name()));
  }
  // The format first: a different kind of file should say so, not that a
  // field is missing.
  const json& format = member(j, "format", "");
  if (!format.is_string() || format.get<std::string>() != kFormat) {
    throw JsonFieldError(std::string("format: expected \"") + kFormat + "\", got " + format.dump());
  }
  if (checkVersion(j) == 1) {
    migrateVersion1(j);
  }
  requireObject(j, "",
                {"format", "version", "cycle", "closed", "closing_duration", "keyframe_spacing",
                 "metadata", "meshes", "bookmarks", "keyframes", "measurements"});
  Session s;
  s.cycle = requireEnum<CycleMode>(member(j, "cycle", ""), "cycle", cycleModeFromName,
                                   "once, repeat or pingpong");
  s.closed = requireBool(member(j, "closed", ""), "closed");
  if (const json* c = optionalMember(j, "closing_duration")) {
    s.closingDuration = requireNumber(*c, "closing_duration");
    if (*s.closingDuration < 0.0) {
      throw JsonFieldError("closing_duration: must not be negative");
    }
  }
  s.keyframeSpacing = requireNumber(member(j, "keyframe_spacing", ""), "keyframe_spacing");
  if (!(s.keyframeSpacing > 0.0)) {
    throw JsonFieldError("keyframe_spacing: must be positive");
  }
  if (const json* meta = optionalMember(j, "metadata")) {
    requireObject(*meta, "metadata", {"fps", "size"});
    if (const json* fps = optionalMember(*meta, "fps")) {
      s.fps = requireNumber(*fps, "metadata.fps");
      if (!(s.fps > 0.0)) {
        throw JsonFieldError("metadata.fps: must be positive");
      }
    }
    if (const json* size = optionalMember(*meta, "size")) {
      if (!size->is_array() || size->size() != 2) {
        throw JsonFieldError("metadata.size: expected [width, height]");
      }
      s.size = SizeHint{requireSize((*size)[0], "metadata.size[0]"),
                        requireSize((*size)[1], "metadata.size[1]")};
    }
  }
  if (const json* meshes = optionalMember(j, "meshes")) {
    requireArray(*meshes, "meshes");
    for (std::size_t i = 0; i < meshes->size(); ++i) {
      const std::string path = index("meshes", i);
      requireObject(
          (*meshes)[i], path,
          {"id", "name", "path", "generated", "clipped", "coloring", "threshold", "series"});
      MeshEntry m;
      m.id = requireObjectId(member((*meshes)[i], "id", path), sub(path, "id"));
      m.name = requireString(member((*meshes)[i], "name", path), sub(path, "name"));
      if (const json* generated = optionalMember((*meshes)[i], "generated")) {
        m.generated = requireString(*generated, sub(path, "generated"));
        if (m.generated != kGeneratedTrefoil) {
          throw JsonFieldError(sub(path, "generated") + ": unknown shape \"" + m.generated +
                               "\" (expected " + kGeneratedTrefoil + ")");
        }
        if (optionalMember((*meshes)[i], "path")) {
          throw JsonFieldError(path + ": a path or a generated shape, not both");
        }
      } else {
        m.path = requireString(member((*meshes)[i], "path", path), sub(path, "path"));
      }
      if (const json* clipped = optionalMember((*meshes)[i], "clipped")) {
        m.clipped = requireBool(*clipped, sub(path, "clipped"));
      }
      if (const json* coloring = optionalMember((*meshes)[i], "coloring")) {
        m.coloring = coloringFromJson(*coloring, sub(path, "coloring"));
      }
      if (const json* threshold = optionalMember((*meshes)[i], "threshold")) {
        m.threshold = thresholdFromJson(*threshold, sub(path, "threshold"));
      }
      if (const json* series = optionalMember((*meshes)[i], "series")) {
        seriesFromJson(*series, m, sub(path, "series"));
      }
      if (m.path.empty() && m.generated.empty()) {
        throw JsonFieldError(sub(path, "path") + ": must not be empty");
      }
      s.meshes.push_back(std::move(m));
    }
  }
  if (const json* bookmarks = optionalMember(j, "bookmarks")) {
    if (!bookmarks->is_object()) {
      throw JsonFieldError("bookmarks: expected an object of name: camera");
    }
    for (auto it = bookmarks->begin(); it != bookmarks->end(); ++it) {
      s.bookmarks[it.key()] = cameraStateFromJson(it.value(), sub("bookmarks", it.key()));
    }
  }
  const json& keys = requireArray(member(j, "keyframes", ""), "keyframes");
  if (keys.size() > kMaxSessionKeyframes) {
    throw JsonFieldError("keyframes: " + std::to_string(keys.size()) +
                         " key frames, more than the " + std::to_string(kMaxSessionKeyframes) +
                         " allowed");
  }
  s.keyframes.reserve(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    Keyframe k = readKeyframe(keys[i], index("keyframes", i));
    if (i > 0 && k.time < s.keyframes.back().time) {
      throw JsonFieldError(index("keyframes", i) + ".time: " + json(k.time).dump() +
                           " is before the previous key frame's " +
                           json(s.keyframes.back().time).dump() +
                           " (key frames must be in time order)");
    }
    s.keyframes.push_back(std::move(k));
  }
  if (const json* measurements = optionalMember(j, "measurements")) {
    requireArray(*measurements, "measurements");
    if (measurements->size() > kMaxSessionMeasurements) {
      throw JsonFieldError("measurements: " + std::to_string(measurements->size()) +
                           ", more than the " + std::to_string(kMaxSessionMeasurements) +
                           " allowed");
    }
    for (std::size_t i = 0; i < measurements->size(); ++i) {
      s.measurements.push_back(measurementFromJson((*measurements)[i], index("measurements", i)));
    }
  }
  try {
    // What only the whole session shows: a measurement name or a mesh id
    // used twice, a key frame naming no mesh.
    validateSession(s);
    validateSessionReferences(s);
  } catch (const std::invalid_argument& e) {
    throw JsonFieldError(std::string(e.what()).substr(std::string("session: ").size()));
  }
  return s;
}

} // namespace

std::string sessionToJson(const Session& s) {
  try {
    validateSession(s);
    validateSessionReferences(s);
    if (s.keyframes.size() > kMaxSessionKeyframes) {
      throw std::invalid_argument("session: more than " + std::to_string(kMaxSessionKeyframes) +
                                  " key frames");
    }
    std::string out;
    print(toJson(s), 0, out);
    out += '\n';
    return out;
  } catch (const std::invalid_argument& e) {
    throw SessionError(std::string("cannot write the session: ") + e.what());
  } catch (const nlohmann::json::exception& e) { // a name or path not valid UTF-8
    throw SessionError(std::string("cannot write the session: ") + e.what());
  }
}

Session sessionFromJson(const std::string& text, const std::string& sourceName) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // NaN, Infinity and truncated text all end here, with the byte position.
    throw SessionError(sourceName + ": not valid JSON at byte " + std::to_string(e.byte) + ": " +
                       e.what());
  } catch (const json::exception& e) { // a number too large for a double: 1e999
    throw SessionError(sourceName + ": not valid JSON: " + e.what());
  }
  try {
    return fromJson(std::move(j));
  } catch (const JsonFieldError& e) {
    throw SessionError(sourceName + ": " + e.what());
  }
}

void saveSession(const Session& s, const std::string& path) {
  writeFileAtomically(path, sessionToJson(withRelativeMeshPaths(s, path)));
}

Session loadSession(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && status.type() != fs::file_type::not_found) {
    throw SessionError(path + ": cannot read the session file: " + ec.message());
  }
  if (!fs::exists(status)) {
    throw SessionError(path + ": cannot read the session file: no such file");
  }
  if (fs::is_directory(status)) {
    throw SessionError(path + ": cannot read the session file: it is a folder");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) {
    throw SessionError(path + ": cannot read the session file: " + ec.message());
  }
  if (size > kMaxSessionFileBytes) {
    throw SessionError(path + ": " + std::to_string(size) +
                       " bytes, more than the 64 MiB a session file may have");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw SessionError(path + ": cannot open the session file");
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  // Bounded read: the file may have grown since file_size().
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxSessionFileBytes) {
      throw SessionError(path + ": more than the 64 MiB a session file may have");
    }
  }
  if (in.bad()) {
    throw SessionError(path + ": cannot read the session file");
  }
  return sessionFromJson(text, path);
}

bool isSessionPath(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".json" || ext == ".qvsession";
}

} // namespace qv
