// SPDX-License-Identifier: BSD-3-Clause
#include "FuzzEntryPoints.h"

#include "FuzzChecks.h"
#include "batch/EventLog.h"
#include "mesh/MeshBridge.h"
#include "meshio/MeshFormats.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"

#include <vtkPolyData.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

namespace qvfuzz {
namespace fs = std::filesystem;

namespace {

// The format table's order (meshio/MeshFormats.h): bytes 0-4 keep the
// formats the kept inputs were found with (all start with one of them), and
// a new format comes last.
const std::vector<qv::MeshFormat>& formats() {
  return qv::meshFormats();
}

// A folder of this process's own for the mesh inputs, removed at exit.
class ScratchFolder {
public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "quatview-fuzz-XXXXXX").string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (!::mkdtemp(name.data())) {
      throw std::runtime_error("fuzzMeshLoader: cannot create a scratch folder in " +
                               fs::temp_directory_path().string());
    }
    path_ = name.data();
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

const fs::path& scratchFolder() {
  static ScratchFolder folder;
  return folder.path();
}

void writeBytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (size > 0) {
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  if (!out) {
    throw std::runtime_error("fuzzMeshLoader: cannot write " + path);
  }
}

} // namespace

std::string meshExtensionForByte(std::uint8_t first) {
  return formats()[first % formats().size()].extension;
}

std::uint8_t byteForMeshExtension(const std::string& extension) {
  for (std::size_t i = 0; i < formats().size(); ++i) {
    if (extension == formats()[i].extension) {
      return static_cast<std::uint8_t>(i);
    }
  }
  throw std::invalid_argument("not a mesh extension quatview reads: '" + extension + "'");
}

Outcome fuzzMeshLoader(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return Outcome::Refused; // no byte to pick an extension with
  }
  const std::string ext = meshExtensionForByte(data[0]);
  const std::string path = (scratchFolder() / ("input." + ext)).string();
  writeBytes(path, data + 1, size - 1);
  qv::LoadedMesh loaded;
  try {
    loaded = qv::loadMesh(path);
  } catch (const qv::MeshLoadError& e) {
    const std::string what = e.what();
    require(startsWith(what, path + ": "),
            "MeshLoadError does not start with the file: " + visible(what));
    require(e.file() == path, "MeshLoadError::file() is not the path: " + visible(e.file()));
    require(printableLine(what), "MeshLoadError is not one printable line: " + visible(what));
    return Outcome::Refused;
  }
  require(loaded.format == ext, "loaded format '" + loaded.format + "' for a ." + ext + " file");
  for (const std::string& w : loaded.warnings) {
    require(printableLine(w), "a warning is not one printable line: " + visible(w));
  }
  for (const auto vh : loaded.mesh->vertices()) {
    const auto& p = loaded.mesh->point(vh);
    require(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]),
            "vertex " + std::to_string(vh.idx()) + " loaded with a non-finite coordinate");
  }
  // What the viewer does next with a loaded mesh.
  const auto polyData = qv::toPolyData(*loaded.mesh);
  require(polyData &&
              polyData->GetNumberOfPoints() == static_cast<vtkIdType>(loaded.mesh->n_vertices()),
          "toPolyData lost points");
  return Outcome::Accepted;
}

Outcome fuzzEventLog(const std::uint8_t* data, std::size_t size) {
  const std::string source = "fuzz.log";
  std::vector<qv::LoggedEvent> events;
  try {
    events = qv::parseEventLog(asText(data, size), source);
  } catch (const qv::EventLogError& e) {
    const std::string what = e.what();
    require(startsWith(what, source + ":"),
            "EventLogError does not start with the source: " + visible(what));
    require(oneLine(what), "EventLogError is not one line: " + visible(what));
    return Outcome::Refused;
  }
  // What the recorder writes for these events must read back as them.
  std::string text = std::string(qv::kEventLogHeader) + "\n";
  for (const qv::LoggedEvent& e : events) {
    require(qv::isPlayedEvent(e.name), "parsed an event that is not played: " + visible(e.name));
    require(!e.keySym.empty(), "parsed an event with an empty keysym");
    text += qv::formatEvent(e) + "\n";
  }
  std::vector<qv::LoggedEvent> again;
  try {
    again = qv::parseEventLog(text, "roundtrip.log");
  } catch (const qv::EventLogError& e) {
    throw FuzzInvariantError(std::string("formatted events do not parse: ") + e.what());
  }
  require(again.size() == events.size(), "formatted events parse to a different count");
  for (std::size_t i = 0; i < events.size(); ++i) {
    const qv::LoggedEvent& a = events[i];
    const qv::LoggedEvent& b = again[i];
    require(a.name == b.name && a.x == b.x && a.y == b.y && a.modifiers == b.modifiers &&
                a.keyCode == b.keyCode && a.repeatCount == b.repeatCount && a.keySym == b.keySym,
            "event " + std::to_string(i) + " does not survive formatting: " + qv::formatEvent(a) +
                " vs " + qv::formatEvent(b));
  }
  return Outcome::Accepted;
}

} // namespace qvfuzz
