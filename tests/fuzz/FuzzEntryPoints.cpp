// SPDX-License-Identifier: BSD-3-Clause
#include "FuzzEntryPoints.h"

#include "FuzzChecks.h"
#include "batch/EventLog.h"
#include "mesh/MeshBridge.h"
#include "meshio/MeshFormats.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "scene/FileObjects.h"
#include "scene/SessionScene.h"
#include "series/SeriesFiles.h"

#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <utility>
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

void writeBytes(const std::string& path, const std::uint8_t* data, std::size_t size);

// Files beside every input, for a parallel file's pieces and a multiblock's
// blocks to name (seeds do: piece_0.vtu, ...), so the fuzzer reaches past the
// "does not exist" refusal into the merge and the blocks' loads.
void writeCompanions(const fs::path& dir) {
  const std::string points = "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" "
                             "format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>";
  const std::string vtu =
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"4\" "
      "NumberOfCells=\"1\"><PointData><DataArray type=\"Float32\" Name=\"t\" "
      "format=\"ascii\">1 2 3 4</DataArray></PointData>" +
      points +
      "<Cells><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3"
      "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4</DataArray>"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray></Cells>"
      "</Piece></UnstructuredGrid></VTKFile>\n";
  const std::string vtp =
      "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"4\" NumberOfPolys=\"1\">" +
      points +
      "<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2"
      "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray>"
      "</Polys></Piece></PolyData></VTKFile>\n";
  const std::string vti =
      "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 2 0 2 0 1\" Origin=\"0 0 0\" "
      "Spacing=\"1 1 1\"><Piece Extent=\"0 2 0 2 0 1\"></Piece></ImageData></VTKFile>\n";
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"piece_0.vtu", vtu},
                                   {"piece_1.vtu", vtu},
                                   {"piece_0.vtp", vtp},
                                   {"piece_0.vti", vti}}) {
    writeBytes((dir / name).string(), reinterpret_cast<const std::uint8_t*>(text.data()),
               text.size());
  }
}

const fs::path& scratchFolder() {
  static ScratchFolder folder;
  static const bool companions = (writeCompanions(folder.path()), true);
  (void)companions;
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

namespace {

void checkRefusal(const qv::MeshLoadError& e, const std::string& path) {
  const std::string what = e.what();
  require(startsWith(what, path + ": "),
          "MeshLoadError does not start with the file: " + visible(what));
  require(e.file() == path, "MeshLoadError::file() is not the path: " + visible(e.file()));
  require(printableLine(what), "MeshLoadError is not one printable line: " + visible(what));
}

void checkLoaded(const qv::LoadedMesh& loaded, const std::string& ext);

} // namespace

Outcome fuzzMeshLoader(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return Outcome::Refused; // no byte to pick an extension with
  }
  return fuzzMeshFile(meshExtensionForByte(data[0]), data + 1, size - 1);
}

Outcome fuzzMeshFile(const std::string& ext, const std::uint8_t* data, std::size_t size) {
  const std::string path = (scratchFolder() / ("input." + ext)).string();
  writeBytes(path, data, size);
  if (qv::isSeriesListingExtension(ext)) {
    // A .pvd or .series as the window opens it: each part a series whose
    // first loadable step is loaded (the other steps load as played).
    std::vector<qv::MeshEntry> parts;
    try {
      parts = qv::objectsInFile(path);
    } catch (const qv::MeshLoadError& e) {
      checkRefusal(e, path);
      return Outcome::Refused;
    }
    for (const qv::MeshEntry& part : parts) {
      require(printableLine(part.name),
              "a part's name is not one printable line: " + visible(part.name));
      try {
        const qv::OpenedMesh opened = qv::openSessionMesh(part);
        require(opened.series && opened.step && opened.built, "a series opened without its step");
        checkLoaded(*opened.built, qv::meshExtension(opened.built->file));
        for (const std::string& w : opened.series->listing.warnings) {
          require(printableLine(w), "a series warning is not one printable line: " + visible(w));
        }
      } catch (const qv::MeshLoadError& e) {
        checkRefusal(e, path);
      }
    }
    return Outcome::Accepted;
  }
  if (qv::isMultiBlockExtension(ext)) {
    // As the window opens it: its blocks, each a file of its own.
    std::vector<qv::MeshEntry> blocks;
    try {
      blocks = qv::objectsInFile(path);
    } catch (const qv::MeshLoadError& e) {
      checkRefusal(e, path);
      return Outcome::Refused;
    }
    for (const qv::MeshEntry& b : blocks) {
      require(printableLine(b.name),
              "a block's name is not one printable line: " + visible(b.name));
      try {
        checkLoaded(qv::loadMesh(b.path), qv::meshExtension(b.path));
      } catch (const qv::MeshLoadError& e) {
        checkRefusal(e, b.path);
      }
    }
    return Outcome::Accepted;
  }
  qv::LoadedMesh loaded;
  try {
    loaded = qv::loadMesh(path);
  } catch (const qv::MeshLoadError& e) {
    checkRefusal(e, path);
    return Outcome::Refused;
  }
  checkLoaded(loaded, ext);
  return Outcome::Accepted;
}

Outcome fuzzLegacyStructured(const std::uint8_t* data, std::size_t size) {
  // Only the structured kinds: anything else is the mesh loader target's.
  const std::string_view head(reinterpret_cast<const char*>(data),
                              std::min<std::size_t>(size, 512));
  const std::size_t at = head.find("DATASET ");
  if (at == std::string_view::npos) {
    return Outcome::Refused;
  }
  const std::string_view kind = head.substr(at + 8);
  if (!startsWith(std::string(kind.substr(0, 17)), "STRUCTURED_POINTS") &&
      !startsWith(std::string(kind.substr(0, 15)), "STRUCTURED_GRID") &&
      !startsWith(std::string(kind.substr(0, 16)), "RECTILINEAR_GRID")) {
    return Outcome::Refused;
  }
  return fuzzMeshFile("vtk", data, size);
}

namespace {

void checkLoaded(const qv::LoadedMesh& loaded, const std::string& ext) {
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
}

} // namespace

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
