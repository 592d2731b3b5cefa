// SPDX-License-Identifier: BSD-3-Clause
#include "paraview/ParaViewExport.h"

#include "core/ObjectNames.h"
#include "fields/Colormap.h"
#include "fields/ScaleTicks.h"
#include "fileio/AtomicFile.h"
#include "fileio/FileNames.h"
#include "math/TrackballMath.h"
#include "math/Transforms.h"
#include "meshio/MeshFormats.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"
#include "meshio/VtkXmlBytes.h"
#include "paraview/RenderSessionScript.h" // generated from render_session.py
#include "scene/SceneLook.h"
#include "scene/SceneTime.h"
#include "series/SeriesFiles.h"
#include "session/SessionInterpolation.h"
#include "session/SessionJson.h"

#include <vtkCellData.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace qv {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxFrameSide = 16384;

// 17 significant digits, '.' whatever the C locale says (the Qt application
// sets it from the environment), so the number parses back to the same bits.
std::string num(double v) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument("a number to export is not finite");
  }
  std::array<char, 40> buf{};
  const auto r =
      std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, 17);
  return std::string(buf.data(), r.ptr);
}

std::string list(const double* v, std::size_t n) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) {
    s += (i ? ", " : "") + num(v[i]);
  }
  return s + "]";
}

std::string vec(const Vec3& v) {
  const double a[3] = {v.x, v.y, v.z};
  return list(a, 3);
}

// A Python bytes literal holding `s` exactly: paths are bytes on POSIX, and
// the script turns them back with os.fsdecode, so no encoding can break them.
std::string pyBytes(const std::string& s) {
  static const char* hex = "0123456789abcdef";
  std::string out = "b\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out + "\"";
}

void checkOptions(const ParaViewExportOptions& o) {
  if (o.width < 1 || o.height < 1 || o.width > kMaxFrameSide || o.height > kMaxFrameSide) {
    throw std::invalid_argument("ParaView export: frame size " + std::to_string(o.width) + "x" +
                                std::to_string(o.height) + " is not within 1..16384");
  }
  if (!(o.fps > 0.0) || !std::isfinite(o.fps)) {
    throw std::invalid_argument("ParaView export: fps must be a positive number");
  }
  if (o.clip && o.clip->enabled && !sectionPlaneProblem(o.clip->origin, o.clip->normal).empty()) {
    throw std::invalid_argument("ParaView export: the section plane: " +
                                sectionPlaneProblem(o.clip->origin, o.clip->normal));
  }
  for (const Vec3& c : {o.backgroundBottom, o.backgroundTop}) {
    for (int i = 0; i < 3; ++i) {
      if (!(c[i] >= 0.0 && c[i] <= 1.0)) {
        throw std::invalid_argument("ParaView export: background colours must be RGB in [0, 1]");
      }
    }
  }
  for (const auto& [id, m] : o.geometry) {
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        if (!std::isfinite(m[c][r])) {
          throw std::invalid_argument("ParaView export: the geometry matrix of mesh " +
                                      std::to_string(id) + " is not finite");
        }
      }
    }
  }
}

// Every step time of the session's series, increasing, each once (as the
// scene's sceneTimes).
std::vector<double> seriesTimes(const std::vector<MeshEntry>& meshes) {
  std::vector<double> all;
  for (const MeshEntry& m : meshes) {
    if (m.series != SeriesSource::None) {
      for (const SeriesStep& st : seriesListingOf(m).steps) {
        all.push_back(st.time);
      }
    }
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

// The names a quatview scene gives the session's meshes (Scene::uniqueName),
// which the script's MESHES show.
std::vector<std::string> sceneNames(const std::vector<MeshEntry>& meshes) {
  std::vector<std::string> names;
  for (const MeshEntry& m : meshes) {
    names.push_back(uniqueSceneName(m.name, [&](const std::string& n) {
      return std::find(names.begin(), names.end(), n) != names.end();
    }));
  }
  return names;
}

// `target` relative to the folder `from`, both made absolute and symlink-free
// where they exist, so the script's realpath-based join finds the file.
std::string relativePath(const fs::path& target, const fs::path& from) {
  std::error_code ec;
  fs::path t = fs::weakly_canonical(fs::absolute(target), ec);
  if (ec) {
    t = fs::absolute(target).lexically_normal();
  }
  fs::path f = fs::weakly_canonical(fs::absolute(from), ec);
  if (ec) {
    f = fs::absolute(from).lexically_normal();
  }
  const fs::path rel = t.lexically_relative(f);
  return rel.empty() ? t.string() : rel.generic_string();
}

} // namespace

bool paraViewReadsFile(const std::string& path) {
  if (isSeriesListingExtension(meshExtension(path))) {
    return true; // ParaView's PVD and file-series readers
  }
  const MeshFormat* f = findMeshFormat(meshExtension(path));
  return f != nullptr && f->paraViewReads;
}

ParaViewExportOptions paraViewExportOptionsFor(const Session& session) {
  ParaViewExportOptions o;
  if (session.size) {
    o.width = session.size->width;
    o.height = session.size->height;
  }
  o.fps = session.fps;
  return o;
}

std::string paraViewScript(const Session& session, const std::string& sessionPath,
                           const std::string& outDir, const ParaViewExportOptions& opts) {
  checkOptions(opts);
  validateSession(session);
  if (session.keyframes.empty()) {
    throw std::invalid_argument("ParaView export: the session has no key frames");
  }
  const std::vector<MeshEntry> meshes = resolveMeshPaths(session, sessionPath);
  std::set<ObjectId> ids;
  for (const MeshEntry& m : meshes) {
    if (m.id == kNoObject || !ids.insert(m.id).second) {
      throw std::invalid_argument("ParaView export: mesh '" + m.name +
                                  "' has no id of its own (key frames name meshes by id)");
    }
    if (!paraViewReadsFile(m.path)) {
      const std::string ext = lowerExtension(m.path);
      throw std::invalid_argument(
          "ParaView export: mesh '" + m.name + "' (" + m.path + "): the script does not read '" +
          ext + "' files (it reads " +
          formatPhrase([](const MeshFormat& f) { return f.paraViewReads; }) +
          "); save it as PLY and point the session at that");
    }
  }
  const std::vector<std::string> names = sceneNames(meshes);

  // render_session.py, embedded at build time, up to and with its marker
  // line; the session's data follow, then the rest of the script.
  const std::string_view script = kRenderSessionScript;
  const std::string_view marker = "# ---- written by quatview for this session ----\n";
  const std::size_t split = script.find(marker) + marker.size();
  std::string s(script.substr(0, split));
  s += "SOURCE_SESSION = os.fsdecode(" + pyBytes(fs::absolute(sessionPath).string()) + ")\n";
  s += "WIDTH, HEIGHT = " + std::to_string(opts.width) + ", " + std::to_string(opts.height) + "\n";
  s += "FPS = " + num(opts.fps) + "\n";
  s += "BACKGROUND_BOTTOM = " + vec(opts.backgroundBottom) + "\n";
  s += "BACKGROUND_TOP = " + vec(opts.backgroundTop) + "\n";
  s += "SURFACE_COLOR = " + vec(kDefaultSurfaceColor) + "\n";
  s += "# (name, path relative to this script's folder)\n";
  s += "MESHES = [\n";
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    s +=
        "    (" + pyBytes(names[m]) + ", " + pyBytes(relativePath(meshes[m].path, outDir)) + "),\n";
  }
  s += "]\n";

  // Frames as quatview's exporter renders them: frame i shows playback time
  // exportFrameTime(i); an object the sample does not name keeps the matrix it
  // had (identity before its first key frame), as in quatview's playback.
  const int count = exportFrameCount(session, opts.fps);
  std::vector<Mat4> geometry(meshes.size(), Mat4(1.0));
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    if (const auto it = opts.geometry.find(meshes[m].id); it != opts.geometry.end()) {
      geometry[m] = it->second;
    }
  }
  std::vector<Mat4> current = geometry;
  std::vector<std::vector<std::pair<int, Mat4>>> changes(meshes.size());
  // The section plane per mesh in its own coordinates (the Clip filter cuts
  // the data before UserTransform moves it): "None" when off.
  std::vector<std::vector<std::pair<int, std::string>>> clips(meshes.size());
  // The step time each frame shows (the series' own time, so ParaView's
  // readers show exactly quatview's step), when the session keys data time.
  const std::vector<double> times = seriesTimes(meshes);
  std::string dataTimes = "DATA_TIMES = [";
  s += "# Per frame: playback time, session time, eye, focal point, view up,\n";
  s += "# view angle (degrees), parallel projection (0 or 1), parallel scale.\n";
  s += "FRAMES = [\n";
  for (int i = 0; i < count; ++i) {
    const double playback = exportFrameTime(i, opts.fps);
    const double t = localTime(session, playback);
    const SessionSample sm = sample(session, t);
    const CameraFrame f = cameraFrame(sm.camera);
    dataTimes += (i > 0 ? ", " : "") + (sm.dataTime && !times.empty()
                                            ? num(times[stepAtTime(times, *sm.dataTime)])
                                            : std::string("None"));
    s += "    (" + num(playback) + ", " + num(t) + ", " + vec(f.eye) + ", " + vec(f.focal) + ", " +
         vec(f.up) + ", " + num(sm.camera.viewAngle) + ", " + (sm.camera.parallel ? "1" : "0") +
         ", " + num(f.parallelScale) + "),\n";
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      if (const auto it = sm.objects.find(meshes[m].id); it != sm.objects.end()) {
        current[m] = it->second * geometry[m];
      }
      if (changes[m].empty() || changes[m].back().second != current[m]) {
        changes[m].emplace_back(i, current[m]);
      }
      const std::optional<SectionPlane> plane = sm.clip ? sm.clip : opts.clip;
      std::string clip = "None";
      if (plane && plane->enabled && meshes[m].clipped && opts.unclipped.count(meshes[m].id) == 0) {
        const SectionPlane local = planeInObjectSpace(*plane, current[m]);
        clip = "(" + vec(local.origin) + ", " + vec(local.normal) + ")";
      }
      if (clips[m].empty() || clips[m].back().second != clip) {
        clips[m].emplace_back(i, clip);
      }
    }
  }
  s += "]\n";
  s += "# Per frame: the series' step time shown (None: no series time keyed).\n";
  s += dataTimes + "]\n";
  s += "# Per mesh (index in MESHES): [(first frame, 4x4 world matrix, row-major)],\n";
  s += "# a new entry whenever the matrix changes.\n";
  // {mesh: [(first frame, value), ...]} for MATRICES and CLIPS.
  auto perMesh = [&](const char* name, std::size_t count, auto entries) {
    s += std::string(name) + " = {\n";
    for (std::size_t m = 0; m < count; ++m) {
      s += "    " + std::to_string(m) + ": [\n";
      for (const auto& [frame, text] : entries(m)) {
        s += "        (" + std::to_string(frame) + ", " + text + "),\n";
      }
      s += "    ],\n";
    }
    s += "}\n";
  };
  perMesh("MATRICES", meshes.size(), [&](std::size_t m) {
    std::vector<std::pair<int, std::string>> out;
    for (const auto& [frame, matrix] : changes[m]) {
      const auto rows = toRowMajor(matrix);
      out.emplace_back(frame, list(rows.data(), rows.size()));
    }
    return out;
  });
  s += "# Per mesh coloured by a field: (its .vtp relative to this script's folder, array,\n";
  s += "# POINTS or CELLS, RGB points [x, r, g, b, ...] over the scale drawn, log scale,\n";
  s += "# colour bar title or None, the bar's label values and their texts).\n";
  s += "COLORINGS = {\n";
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const auto it = opts.coloring.find(meshes[m].id);
    if (it == opts.coloring.end()) {
      continue;
    }
    const ParaViewColoring& c = it->second;
    const ColormapTable* map = findColormap(c.colormap);
    if (map == nullptr || !(c.min < c.max) || (c.log && c.min <= 0.0)) {
      throw std::invalid_argument("ParaView export: mesh '" + names[m] +
                                  "': its colouring has no usable scale");
    }
    std::vector<double> points;
    const double lo = c.log ? std::log10(c.min) : c.min, hi = c.log ? std::log10(c.max) : c.max;
    for (std::size_t k = 0; k < map->count; ++k) {
      const double x = lo + map->points[k].x * (hi - lo);
      points.insert(points.end(), {c.log ? std::pow(10.0, x) : x, map->points[k].r,
                                   map->points[k].g, map->points[k].b});
    }
    s += "    " + std::to_string(m) + ": (" + pyBytes(relativePath(c.file, outDir)) + ", " +
         pyBytes(c.array) + ", \"" + (c.cell ? "CELLS" : "POINTS") + "\", " +
         list(points.data(), points.size()) + ", " + (c.log ? "True" : "False") + ", " +
         (c.scalarBar ? pyBytes(c.title) : std::string("None")) + ", " +
         list(c.labelValues.data(), c.labelValues.size()) + "),\n";
  }
  s += "}\n";
  s += "NAN_COLOR = " + vec(Vec3(kNanColor.r, kNanColor.g, kNanColor.b)) + "\n";
  s += "# Per mesh shown only where an array is in a range (quatview's Show only,\n";
  s += "# ParaView's Threshold): (array, min, max).\n";
  s += "THRESHOLDS = {\n";
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Threshold& t = meshes[m].threshold;
    if (t.active()) {
      s += "    " + std::to_string(m) + ": (" + pyBytes(t.array) + ", " + num(t.min) + ", " +
           num(t.max) + "),\n";
    }
  }
  s += "}\n";
  s += "# Per mesh: [(first frame, None or (origin, normal) of the section plane in the\n";
  s += "# mesh's own coordinates; the side the normal points into is kept)].\n";
  perMesh("CLIPS", meshes.size(), [&](std::size_t m) { return clips[m]; });
  s += script.substr(split);
  return s;
}

void exportParaViewScript(const Session& session, const std::string& sessionPath,
                          const std::string& outDir, const ParaViewExportOptions& opts) {
  const std::string text = paraViewScript(session, sessionPath, outDir, opts);
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec || !fs::is_directory(outDir)) {
    throw std::runtime_error(outDir + ": cannot create the folder: " +
                             (ec ? ec.message() : std::string("not a folder")));
  }
  writeFileAtomically((fs::path(outDir) / kParaViewScriptName).string(), text);
}

std::string paraViewCameraConfiguration(const CameraState& state) {
  const CameraFrame f = cameraFrame(state);
  // The layout of ParaView's own writer (vtkSMCameraConfigurationWriter).
  const std::string id = "1";
  auto property = [&](const std::string& name, const std::vector<std::string>& values,
                      const std::string& extra = "") {
    std::string p = "    <Property name=\"" + name + "\" id=\"" + id + "." + name +
                    "\" number_of_elements=\"" + std::to_string(values.size()) + "\">\n";
    for (std::size_t i = 0; i < values.size(); ++i) {
      p += "      <Element index=\"" + std::to_string(i) + "\" value=\"" + values[i] + "\"/>\n";
    }
    return p + extra + "    </Property>\n";
  };
  auto three = [](const Vec3& v) {
    return std::vector<std::string>{num(v.x), num(v.y), num(v.z)};
  };
  std::string x = "<?xml version=\"1.0\"?>\n";
  x += "<PVCameraConfiguration description=\"ParaView camera configuration\" version=\"1.0\">\n";
  x += "  <Proxy group=\"views\" type=\"RenderView\" id=\"" + id + "\" servers=\"21\">\n";
  x += property("CameraPosition", three(f.eye));
  x += property("CameraFocalPoint", three(f.focal));
  x += property("CameraViewUp", three(f.up));
  x += property("CenterOfRotation", three(state.center));
  x += property("RotationFactor", {"1"});
  x += property("CameraViewAngle", {num(state.viewAngle)});
  x += property("CameraParallelScale", {num(f.parallelScale)});
  x += property("CameraParallelProjection", {state.parallel ? "1" : "0"},
                "      <Domain name=\"bool\" id=\"" + id + ".CameraParallelProjection.bool\"/>\n");
  x += "  </Proxy>\n";
  x += "</PVCameraConfiguration>\n";
  return x;
}

void exportParaViewCamera(const CameraState& state, const std::string& pvccPath) {
  writeFileAtomically(pvccPath, paraViewCameraConfiguration(state));
}

namespace {

// The grid's own array the object is coloured by, or null.
vtkDataArray* volumeArray(const SceneObject& o) {
  if (!o.volume || !o.colorField) {
    return nullptr;
  }
  vtkFieldData* data = o.colorField->association == FieldAssociation::Point
                           ? static_cast<vtkFieldData*>(o.volume->GetPointData())
                           : static_cast<vtkFieldData*>(o.volume->GetCellData());
  return data->GetArray(o.coloring.array.c_str());
}

} // namespace

bool paraViewColorsTheVolume(const SceneObject& o) {
  return o.coloring.active() && volumeArray(o) != nullptr;
}

std::string writeParaViewVolume(vtkDataSet* volume, const std::string& path) {
  const std::string file = fs::path(path).replace_extension(vtkXmlExtension(volume)).string();
  const std::string bytes = vtkXmlBytes(volume);
  if (bytes.empty()) {
    throw std::runtime_error(file + ": VTK could not write the volume");
  }
  writeFileAtomically(file, bytes);
  return file;
}

ParaViewColoring writeParaViewColoring(const Scene& scene, std::size_t index,
                                       const std::string& path) {
  const SceneObject& o = scene.at(index);
  if (!o.coloring.active() || !o.colorField) {
    throw std::invalid_argument("ParaView export: '" + o.name + "' is not coloured by a field");
  }
  const FieldArray& f = *o.colorField;
  const std::string name = kParaViewColorArray + std::to_string(index);
  std::string file = path;
  if (vtkDataArray* grid = volumeArray(o)) {
    // The grid with the number per tuple quatview colours by, added.
    auto copy = vtkSmartPointer<vtkDataSet>::Take(o.volume->NewInstance());
    copy->ShallowCopy(o.volume);
    auto values = vtkSmartPointer<vtkDoubleArray>::New();
    values->SetName(name.c_str());
    values->SetNumberOfTuples(grid->GetNumberOfTuples());
    const int n = grid->GetNumberOfComponents();
    for (vtkIdType t = 0; t < grid->GetNumberOfTuples(); ++t) {
      double v = 0.0;
      if (o.coloring.component >= 0 && o.coloring.component < n) {
        v = grid->GetComponent(t, o.coloring.component);
      } else {
        for (int k = 0; k < n; ++k) {
          v += grid->GetComponent(t, k) * grid->GetComponent(t, k);
        }
        v = n == 1 ? grid->GetComponent(t, 0) : std::sqrt(v);
      }
      values->SetValue(t, v);
    }
    (f.association == FieldAssociation::Point ? static_cast<vtkFieldData*>(copy->GetPointData())
                                              : copy->GetCellData())
        ->AddArray(values);
    file = writeParaViewVolume(copy, path);
  } else {
    FieldArray values;
    values.name = name;
    values.association = f.association;
    values.values.resize(f.tuples());
    for (std::size_t i = 0; i < values.values.size(); ++i) {
      values.values[i] = fieldValue(f, i, o.coloring.component);
    }
    saveMesh(*o.mesh, path, {}, {values});
  }
  return describedColoring(o, file, name);
}

ParaViewColoring seriesParaViewColoring(const Scene& scene, std::size_t index) {
  const SceneObject& o = scene.at(index);
  if (!o.series || !o.coloring.active() || !o.colorField) {
    throw std::invalid_argument("ParaView export: '" + o.name + "' is not a coloured series");
  }
  if (findField(o.fields, o.coloring.array) == nullptr ||
      (o.colorField->components > 1 && o.coloring.component != kMagnitude)) {
    // The script colours each step by the file's own array, as it reads it.
    throw std::invalid_argument("ParaView export: series '" + o.name + "' is coloured by '" +
                                o.coloring.array +
                                "', which is not one of its files' arrays (or a component of "
                                "one); a series hands ParaView its files' arrays only");
  }
  return describedColoring(o, o.series->listing.source, o.coloring.array);
}

ParaViewColoring describedColoring(const SceneObject& o, const std::string& file,
                                   const std::string& name) {
  const FieldArray& f = *o.colorField;
  const ColorScale scale = colorScale(o.coloring, f);
  ParaViewColoring c;
  c.file = file;
  c.array = name;
  c.title = colorBarTitle(o.coloring, f.components);
  c.cell = f.association == FieldAssociation::Cell;
  c.colormap = o.coloring.colormap;
  c.min = scale.valid ? scale.min : 0.0;
  c.max = scale.valid ? scale.max : 1.0;
  c.log = scale.valid && scale.log;
  c.scalarBar = o.coloring.scalarBar;
  for (const ScaleTick& t : scaleTicks(scale, 7)) {
    c.labelValues.push_back(std::strtod(t.label.c_str(), nullptr));
  }
  return c;
}

} // namespace qv
