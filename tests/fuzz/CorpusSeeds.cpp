// SPDX-License-Identifier: BSD-3-Clause
#include "CorpusSeeds.h"

#include "DatasetSeeds.h"
#include "FuzzEntryPoints.h"
#include "HostileCases.h"
#include "MeshFiles.h"
#include "TestShapes.h"
#include "batch/EventLog.h"
#include "math/Quaternion.h"
#include "mesh/MeshBridge.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"
#include "session/Session.h"
#include "session/SessionJson.h"

#include <vtkAppendFilter.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <utility>

namespace qvfuzz {
namespace {

using nlohmann::ordered_json;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// File names for seeds: the case's own name made safe, unique per target.
class SeedList {
public:
  void add(const std::string& name, const std::string& bytes, Seed::Expect expect) {
    std::string safe;
    for (const char c : name) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.';
      safe += ok ? c : '_';
    }
    std::string unique = safe;
    for (int i = 2; !names_.insert(unique).second; ++i) {
      unique = safe + "-" + std::to_string(i);
    }
    seeds_.push_back({unique, bytes, expect});
  }
  std::vector<Seed> take() { return std::move(seeds_); }

private:
  std::set<std::string> names_;
  std::vector<Seed> seeds_;
};

// ---- meshes ----

void addMesh(SeedList& list, const std::string& name, const std::string& fileName,
             const std::string& bytes, Seed::Expect expect = Seed::Expect::Accept) {
  const std::string ext = qv::meshExtension(fileName);
  if (!qv::isSupportedMeshExtension(ext)) {
    return; // the fuzz target always uses a supported extension
  }
  list.add(name, std::string(1, static_cast<char>(byteForMeshExtension(ext))) + bytes, expect);
}

// What quatview itself writes: every format, with and without normals and
// colours, binary and ASCII.
void addWrittenMeshes(SeedList& list) {
  qvtest::TempDir dir;
  qv::PolyMesh cube = qvtest::makeCube();
  qv::PolyMesh torus = qvtest::makeTorus(8, 5, 1.0, 0.3);
  torus.request_vertex_colors();
  int i = 0;
  for (const auto vh : torus.vertices()) {
    torus.set_color(vh, qv::PolyMesh::Color(static_cast<unsigned char>(i * 7),
                                            static_cast<unsigned char>(255 - i), 128));
    ++i;
  }
  const std::vector<std::pair<std::string, const qv::PolyMesh*>> meshes = {{"cube", &cube},
                                                                           {"torus", &torus}};
  for (const auto& [name, mesh] : meshes) {
    for (const std::string& ext : qv::supportedMeshExtensions()) {
      for (const bool binary : {true, false}) {
        qv::SaveOptions options;
        options.binary = binary;
        const std::string path = dir.file(name + "." + ext);
        try {
          qv::saveMesh(*mesh, path, options);
        } catch (const std::exception&) {
          continue; // a seed less; the writer has its own tests
        }
        addMesh(list, "written-" + name + (binary ? "-binary." : "-ascii.") + ext, path,
                readFile(path));
      }
    }
  }
}

// VTK's own writers: legacy ASCII and binary, XML ASCII, binary and
// appended (zlib), a polydata with point and cell arrays and a strip, and the
// same cells as an unstructured grid.
void addVtkMeshes(SeedList& list) {
  qvtest::TempDir dir;
  vtkSmartPointer<vtkPolyData> pd = qv::toPolyData(qvtest::makeTorus(6, 4, 1.0, 0.3));
  auto t = vtkSmartPointer<vtkFloatArray>::New();
  t->SetName("temperature");
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
    t->InsertNextValue(static_cast<float>(i) * 0.5f);
  }
  pd->GetPointData()->AddArray(t);
  auto region = vtkSmartPointer<vtkIntArray>::New();
  region->SetName("region");
  for (vtkIdType i = 0; i < pd->GetNumberOfPolys(); ++i) {
    region->InsertNextValue(static_cast<int>(i % 3));
  }
  pd->GetCellData()->AddArray(region);
  for (const bool binary : {false, true}) {
    const std::string path = dir.file("torus.vtk");
    auto w = vtkSmartPointer<vtkPolyDataWriter>::New();
    w->SetInputData(pd);
    w->SetFileName(path.c_str());
    binary ? w->SetFileTypeToBinary() : w->SetFileTypeToASCII();
    if (w->Write() == 1) {
      addMesh(list, std::string("vtk-torus-") + (binary ? "binary" : "ascii") + ".vtk", path,
              readFile(path));
    }
  }
  auto grid = vtkSmartPointer<vtkAppendFilter>::New();
  grid->AddInputData(pd);
  grid->Update();
  for (const int mode : {vtkXMLWriter::Ascii, vtkXMLWriter::Binary, vtkXMLWriter::Appended}) {
    const std::string suffix = mode == vtkXMLWriter::Ascii    ? "ascii"
                               : mode == vtkXMLWriter::Binary ? "binary"
                                                              : "appended";
    const std::string vtp = dir.file("torus.vtp"), vtu = dir.file("torus.vtu");
    auto p = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    p->SetInputData(pd);
    p->SetFileName(vtp.c_str());
    p->SetDataMode(mode);
    auto u = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    u->SetInputData(grid->GetOutput());
    u->SetFileName(vtu.c_str());
    u->SetDataMode(mode);
    if (p->Write() == 1) {
      addMesh(list, "vtp-torus-" + suffix + ".vtp", vtp, readFile(vtp));
    }
    if (u->Write() == 1) {
      addMesh(list, "vtu-torus-" + suffix + ".vtu", vtu, readFile(vtu));
    }
  }
}

// ---- sessions ----

qv::CameraState camera(double angle, double zEye, double tz, double viewAngle = 30.0,
                       bool parallel = false) {
  qv::CameraState c;
  c.qRot = qv::quatFromAxisAngle(qv::Vec3(0.3, 1.0, 0.2), angle);
  c.center = qv::Vec3(0.5, -0.25, 1.0);
  c.zEye = zEye;
  c.t = qv::Vec3(0.1, -0.2, tz);
  c.viewAngle = viewAngle;
  c.parallel = parallel;
  return c;
}

qv::Mat4 translation(double x, double y, double z) {
  qv::Mat4 m(1.0);
  m[3] = qv::Vec4(x, y, z, 1.0);
  return m;
}

std::vector<std::pair<std::string, qv::Session>> builtSessions() {
  std::vector<std::pair<std::string, qv::Session>> out;
  out.emplace_back("empty", qv::Session{});

  qv::Session one;
  qv::addKeyframe(one, 0.0, camera(0.0, 5.0, 0.0));
  out.emplace_back("one-keyframe", one);

  qv::Session all;
  all.cycle = qv::CycleMode::PingPong;
  all.closed = true;
  all.closingDuration = 0.5;
  all.keyframeSpacing = 0.25;
  all.fps = 60.0;
  all.size = qv::SizeHint{640, 480};
  all.meshes = {{"cube", "cube.obj"}, {"knot", "../meshes/knot.ply"}};
  all.meshes[0].id = 1;
  all.meshes[1].id = 2;
  all.bookmarks["top"] = camera(1.5, 3.0, -1.0, 45.0, true);
  all.bookmarks["side"] = camera(-0.5, 8.0, 2.0);
  const qv::Interpolation modes[] = {qv::Interpolation::Constant, qv::Interpolation::Linear,
                                     qv::Interpolation::Smooth};
  const qv::Ease eases[] = {qv::Ease::None, qv::Ease::In, qv::Ease::Out, qv::Ease::InOut};
  for (int k = 0; k < 8; ++k) {
    qv::Keyframe key;
    key.time = k < 4 ? 0.5 * k : 0.5 * (k - 1); // two key frames at one time: a jump
    key.camera = camera(0.4 * k, 4.0 + k, -0.5 * k, 20.0 + 5.0 * k, k == 5);
    key.interpolation = modes[k % 3];
    key.ease = eases[k % 4];
    key.objects[1] = translation(k, 0.0, -k);
    if (k % 2 == 0) {
      key.objects[2] = qv::Mat4(2.0); // not rigid: interpolated entry by entry
    }
    qv::addKeyframe(all, key);
  }
  out.emplace_back("everything", all);
  return out;
}

// The ```json block of docs/sessions.md that follows "Example:".
std::string docExample(const std::string& sessionsDoc) {
  const std::string doc = readFile(sessionsDoc);
  const std::size_t example = doc.find("Example:");
  const std::size_t begin = doc.find("```json\n", example == std::string::npos ? 0 : example);
  if (begin == std::string::npos) {
    return "";
  }
  const std::size_t body = begin + 8;
  const std::size_t end = doc.find("```", body);
  return end == std::string::npos ? "" : doc.substr(body, end - body);
}

using Mutation = std::function<void(ordered_json&)>;

// Variants of the example: "broken-" ones the reader must refuse, "edge-"
// ones it may accept.
std::vector<std::pair<std::string, Mutation>> sessionMutations() {
  std::vector<std::pair<std::string, Mutation>> m;
  for (const char* field :
       {"format", "version", "cycle", "closed", "keyframe_spacing", "keyframes"}) {
    m.emplace_back(std::string("broken-without-") + field,
                   [field](ordered_json& j) { j.erase(field); });
  }
  for (const char* field : {"closing_duration", "metadata", "meshes", "bookmarks"}) {
    m.emplace_back(std::string("edge-without-") + field,
                   [field](ordered_json& j) { j.erase(field); });
  }
  const auto set = [](const std::string& name, ordered_json::json_pointer where,
                      ordered_json value) {
    const bool edge = name.rfind("edge-", 0) == 0;
    return std::make_pair(edge ? name : "broken-" + name,
                          Mutation([where, value](ordered_json& j) { j[where] = value; }));
  };
  using P = ordered_json::json_pointer;
  m.push_back(set("format-state", P("/format"), "quatview-state"));
  m.push_back(set("version-3", P("/version"), 3));
  m.push_back(set("edge-version-1", P("/version"), 1)); // migrated (names, not ids)
  m.push_back(set("version-0", P("/version"), 0));
  m.push_back(set("version-string", P("/version"), "1"));
  m.push_back(set("version-real", P("/version"), 1.0));
  m.push_back(set("version-huge", P("/version"), 18446744073709551615ull));
  m.push_back(set("version-negative", P("/version"), -9223372036854775807ll));
  m.push_back(set("cycle-unknown", P("/cycle"), "loop"));
  m.push_back(set("cycle-number", P("/cycle"), 3));
  m.push_back(set("closed-string", P("/closed"), "true"));
  m.push_back(set("closing-negative", P("/closing_duration"), -1.0));
  m.push_back(set("spacing-zero", P("/keyframe_spacing"), 0.0));
  m.push_back(set("edge-spacing-tiny", P("/keyframe_spacing"), 5e-324));
  m.push_back(set("fps-zero", P("/metadata/fps"), 0));
  m.push_back(set("size-zero", P("/metadata/size"), ordered_json::array({0, 720})));
  m.push_back(set("size-short", P("/metadata/size"), ordered_json::array({1280})));
  m.push_back(set("size-real", P("/metadata/size"), ordered_json::array({1280.5, 720})));
  m.push_back(set("size-huge", P("/metadata/size"), ordered_json::array({65537, 720})));
  m.push_back(set("metadata-unknown", P("/metadata/title"), "x"));
  m.push_back(set("meshes-object", P("/meshes"), ordered_json::object()));
  m.push_back(set("mesh-empty-path", P("/meshes/0/path"), ""));
  m.push_back(set("mesh-unknown-field", P("/meshes/0/format"), "ply"));
  m.push_back(set("bookmarks-array", P("/bookmarks"), ordered_json::array()));
  m.push_back(set("bookmark-zero-q", P("/bookmarks/front/q_rot"),
                  ordered_json::array({0.0, 0.0, 0.0, 0.0})));
  m.push_back(set("edge-bookmark-unnormalised-q", P("/bookmarks/front/q_rot"),
                  ordered_json::array({0.0, 3.0, 0.0, 4.0})));
  m.push_back(set("keyframes-object", P("/keyframes"), ordered_json::object()));
  m.push_back(set("time-string", P("/keyframes/1/time"), "1.5"));
  m.push_back(set("time-out-of-order", P("/keyframes/2/time"), 0.0));
  m.push_back(set("edge-time-equal", P("/keyframes/2/time"), 1.5));
  m.push_back(set("interpolation-cubic", P("/keyframes/0/interpolation"), "cubic"));
  m.push_back(set("ease-unknown", P("/keyframes/0/ease"), "sometimes"));
  m.push_back(set("field-misspelt", P("/keyframes/0/eas"), "in"));
  m.push_back(set("z-eye-negative", P("/keyframes/0/camera/z_eye"), -5.0));
  m.push_back(set("eye-behind-center", P("/keyframes/0/camera/t/2"), -6.0));
  m.push_back(set("view-angle-180", P("/keyframes/0/camera/view_angle"), 180.0));
  m.push_back(set("q-three", P("/keyframes/0/camera/q_rot"), ordered_json::array({0.0, 0.0, 1.0})));
  m.push_back(set("parallel-number", P("/keyframes/0/camera/parallel"), 0));
  m.push_back(set("center-short", P("/keyframes/0/camera/center"), ordered_json::array({0, 0})));
  m.push_back(set("mesh-id-zero", P("/meshes/0/id"), 0));
  m.push_back(set("mesh-id-string", P("/meshes/0/id"), "1"));
  m.push_back(set("mesh-shape-unknown", P("/meshes/0/generated"), "teapot"));
  m.push_back(set("key-names-no-mesh", P("/keyframes/0/objects/9"),
                  ordered_json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})));
  m.push_back(set("key-by-name", P("/keyframes/0/objects/bunny"),
                  ordered_json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})));
  m.push_back(set("matrix-15", P("/keyframes/0/objects/1"),
                  ordered_json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0})));
  m.push_back(set("objects-array", P("/keyframes/0/objects"), ordered_json::array()));
  m.push_back(set("camera-null", P("/keyframes/1/camera"), nullptr));
  m.push_back(set("edge-large-numbers", P("/keyframes/1/camera/center"),
                  ordered_json::array({1e308, -1e308, 1.7976931348623157e308})));
  return m;
}

// ---- event logs ----

qv::LoggedEvent event(const std::string& name, int x, int y, int modifiers = 0, int key = 0,
                      const std::string& sym = "0", int repeat = 0) {
  qv::LoggedEvent e;
  e.name = name;
  e.x = x;
  e.y = y;
  e.modifiers = modifiers;
  e.keyCode = key;
  e.repeatCount = repeat;
  e.keySym = sym;
  return e;
}

std::string logOf(const std::vector<qv::LoggedEvent>& events, const std::string& eol = "\n") {
  std::string text = std::string(qv::kEventLogHeader) + eol;
  for (const auto& e : events) {
    text += qv::formatEvent(e) + eol;
  }
  return text;
}

std::vector<qv::LoggedEvent> drag(const std::string& button, int x0, int y0, int x1, int y1,
                                  int steps, int modifiers = 0) {
  std::vector<qv::LoggedEvent> out = {event(button + "ButtonPressEvent", x0, y0, modifiers)};
  for (int i = 1; i <= steps; ++i) {
    out.push_back(
        event("MouseMoveEvent", x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps, modifiers));
  }
  out.push_back(event(button + "ButtonReleaseEvent", x1, y1, modifiers));
  out.push_back(event("TimerEvent", x1, y1));
  return out;
}

} // namespace

std::vector<Seed> meshSeeds() {
  SeedList list;
  for (const qvtest::HostileCase& c : qvtest::hostileCases()) {
    if (c.kind == qvtest::HostileCase::Kind::File) {
      addMesh(list, "hostile-" + c.file, c.file, c.bytes, Seed::Expect::Refuse);
    }
  }
  for (const qvtest::AcceptedCase& c : qvtest::acceptedCases()) {
    addMesh(list, "accepted-" + c.file, c.file, c.bytes);
  }
  addMesh(list, "cube.obj", "cube.obj", qvtest::kCubeObj);
  addMesh(list, "cube.off", "cube.off", qvtest::kCubeOff);
  addMesh(list, "cube.ply", "cube.ply", qvtest::kCubePly);
  addMesh(list, "bowtie.off", "bowtie.off", qvtest::kBowtieOff);
  addMesh(list, "fin.off", "fin.off", qvtest::kFinOff);
  addMesh(list, "cube-binary.stl", "cube.stl", qvtest::binaryStl(qvtest::cubeTriangles()));
  addMesh(list, "cube-ascii.stl", "cube.stl", qvtest::asciiStl(qvtest::cubeTriangles()));
  addMesh(list, "tetrahedron-le.ply", "t.ply", qvtest::binaryPlyTetrahedron(false));
  addMesh(list, "tetrahedron-be.ply", "t.ply", qvtest::binaryPlyTetrahedron(true));
  addMesh(list, "quad.om", "quad.om", qvtest::omFile(qvtest::omQuad()));
  addWrittenMeshes(list);
  addVtkMeshes(list);
  for (const auto& [name, bytes] : datasetSeedFiles()) {
    addMesh(list, name, name, bytes);
  }
  return list.take();
}

const std::vector<FormatTarget>& formatTargets() {
  static const std::vector<FormatTarget> targets = {
      {"fuzz_vtp", "vtp"}, {"fuzz_vtu", "vtu"}, {"fuzz_vti", "vti"},
      {"fuzz_vts", "vts"}, {"fuzz_vtr", "vtr"}, {"fuzz_pvtu", "pvtu"},
      {"fuzz_vtm", "vtm"}, {"fuzz_pvd", "pvd"}, {"fuzz_series", "series"}};
  return targets;
}

std::vector<Seed> formatSeeds(const std::string& extension) {
  if (extension == "pvd" || extension == "series") {
    return seriesSeeds(extension); // listings: not in the mesh format table
  }
  const char first = static_cast<char>(byteForMeshExtension(extension));
  std::vector<Seed> out;
  for (Seed& s : meshSeeds()) {
    if (!s.bytes.empty() && s.bytes[0] == first) {
      s.bytes.erase(0, 1);
      out.push_back(std::move(s));
    }
  }
  return out;
}

std::vector<Seed> legacyStructuredSeeds() {
  std::vector<Seed> out;
  for (Seed& s : formatSeeds("vtk")) {
    const std::string head = s.bytes.substr(0, 512);
    if (head.find("DATASET STRUCTURED_") != std::string::npos ||
        head.find("DATASET RECTILINEAR_GRID") != std::string::npos) {
      out.push_back(std::move(s));
    }
  }
  return out;
}

std::vector<Seed> sessionSeeds(const std::string& sessionsDoc) {
  SeedList list;
  for (const auto& [name, session] : builtSessions()) {
    list.add("written-" + name + ".json", qv::sessionToJson(session), Seed::Expect::Accept);
  }
  std::string example = docExample(sessionsDoc);
  ordered_json base;
  try {
    base = ordered_json::parse(example);
  } catch (const ordered_json::exception&) {
    example = qv::sessionToJson(builtSessions().back().second); // the doc moved: still seed
    base = ordered_json::parse(example);
  }
  list.add("doc-example.json", example, Seed::Expect::Accept);
  for (const auto& [name, mutate] : sessionMutations()) {
    ordered_json j = base;
    try {
      mutate(j);
    } catch (const ordered_json::exception&) {
      continue; // the example no longer has that field
    }
    list.add(name + ".json", j.dump(2),
             name.rfind("broken-", 0) == 0 ? Seed::Expect::Refuse : Seed::Expect::Either);
  }
  // Text-level damage JSON values cannot express.
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = example;
    const std::size_t at = s.find(from);
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  list.add("broken-nan.json", replaced("\"fps\": 30.0", "\"fps\": NaN"), Seed::Expect::Refuse);
  list.add("broken-infinity.json", replaced("\"z_eye\": 5.0", "\"z_eye\": Infinity"),
           Seed::Expect::Refuse);
  list.add("broken-1e999.json", replaced("\"z_eye\": 5.0", "\"z_eye\": 1e999"),
           Seed::Expect::Refuse);
  list.add("broken-lone-surrogate.json", replaced("\"bunny\"", "\"bu\\u0000n\\ud800ny\""),
           Seed::Expect::Refuse);
  list.add("broken-invalid-utf8.json", replaced("\"bunny\"", "\"bu\xff\xfeny\""),
           Seed::Expect::Refuse);
  list.add("edge-duplicate-key.json",
           replaced("\"closed\": true", "\"closed\": true, \"closed\": 1"), Seed::Expect::Either);
  for (const int percent : {1, 25, 50, 75, 99}) {
    list.add("broken-truncated-" + std::to_string(percent) + ".json",
             example.substr(0, example.size() * static_cast<std::size_t>(percent) / 100),
             Seed::Expect::Refuse);
  }
  list.add("broken-trailing.json", example + "}", Seed::Expect::Refuse);
  list.add("edge-bom.json", "\xef\xbb\xbf" + example, Seed::Expect::Either);
  list.add("broken-empty.json", "", Seed::Expect::Refuse);
  list.add("broken-null.json", "null", Seed::Expect::Refuse);
  list.add("broken-array.json", "[" + example + "]", Seed::Expect::Refuse);
  list.add("broken-nested.json", std::string(2000, '[') + std::string(2000, ']'),
           Seed::Expect::Refuse);
  return list.take();
}

std::vector<Seed> eventLogSeeds() {
  SeedList list;
  std::vector<qv::LoggedEvent> session = drag("Left", 400, 300, 520, 260, 12);
  for (const auto& d : {drag("Middle", 10, 10, 90, 200, 5), drag("Right", 700, 500, 650, 100, 6),
                        drag("Left", 100, 100, 300, 100, 4, 1), drag("Left", 50, 50, 60, 40, 2, 2),
                        drag("Left", 0, 0, 799, 599, 3, 7)}) {
    session.insert(session.end(), d.begin(), d.end());
  }
  for (const auto& e :
       {event("MouseWheelForwardEvent", 400, 300), event("MouseWheelBackwardEvent", 400, 300, 2),
        event("KeyPressEvent", 0, 0, 0, 'r', "r"), event("CharEvent", 0, 0, 0, 'r', "r"),
        event("KeyReleaseEvent", 0, 0, 0, 'r', "r"), event("KeyPressEvent", 0, 0, 1, 0, "Shift_L"),
        event("KeyReleaseEvent", 0, 0, 0, 0, "Shift_L"),
        event("LeftButtonPressEvent", 200, 200, 0, 0, "0", 1),
        event("LeftButtonReleaseEvent", 200, 200), event("LeftButtonDoubleClickEvent", 200, 200),
        event("EnterEvent", 1, 1), event("LeaveEvent", -1, 700),
        event("MouseMoveEvent", -1000000, 1000000, 7, 255, "0", 1000)}) {
    session.push_back(e);
  }
  list.add("valid-session.log", logOf(session), Seed::Expect::Accept);
  list.add("valid-crlf.log", logOf(drag("Left", 1, 2, 3, 4, 2), "\r\n"), Seed::Expect::Accept);
  list.add("valid-header-only.log", std::string(qv::kEventLogHeader) + "\n", Seed::Expect::Accept);
  list.add("valid-empty.log", "", Seed::Expect::Accept);
  list.add("valid-no-final-newline.log",
           std::string(qv::kEventLogHeader) + "\nMouseMoveEvent 1 2 0 0 0 0", Seed::Expect::Accept);
  list.add("valid-ignored-and-comments.log",
           std::string(qv::kEventLogHeader) +
               "\n# a comment\n\n   \nExposeEvent 0 0 0 0 0 0\nConfigureEvent 800 600 0 0 0 0\n"
               "RenderEvent 0 0 0 0 0 0\nStartEvent 0 0 0 0 0 0\nEndEvent 0 0 0 0 0 0\n"
               "\tTimerEvent\t5 5 0 0 0 0  \n#MouseMoveEvent x\n",
           Seed::Expect::Accept);
  list.add("valid-eight-fields.log",
           std::string(qv::kEventLogHeader) + "\nMouseMoveEvent 10 20 0 0 0 0 0\n" +
               "KeyPressEvent 0 0 0 113 0 q 0\n",
           Seed::Expect::Accept);
  list.add("valid-signs.log",
           std::string(qv::kEventLogHeader) + "\nMouseMoveEvent +5 -0 00 0 0 0\n",
           Seed::Expect::Accept);
  const std::string header = std::string(qv::kEventLogHeader) + "\n";
  const std::vector<std::pair<std::string, std::string>> broken = {
      {"unknown-event", "FooEvent 1 2 0 0 0 0\n"},
      {"six-fields", "MouseMoveEvent 1 2 0 0 0\n"},
      {"nine-fields", "MouseMoveEvent 1 2 0 0 0 0 0 0\n"},
      {"eighth-not-zero", "MouseMoveEvent 1 2 0 0 0 0 1\n"},
      {"x-too-large", "MouseMoveEvent 1000001 2 0 0 0 0\n"},
      {"y-too-small", "MouseMoveEvent 1 -1000001 0 0 0 0\n"},
      {"modifiers-8", "MouseMoveEvent 1 2 8 0 0 0\n"},
      {"keycode-256", "KeyPressEvent 0 0 0 256 0 x\n"},
      {"repeat-1001", "LeftButtonPressEvent 0 0 0 0 1001 0\n"},
      {"x-word", "MouseMoveEvent abc 2 0 0 0 0\n"},
      {"x-real", "MouseMoveEvent 1.5 2 0 0 0 0\n"},
      {"x-overflow", "MouseMoveEvent 99999999999999999999 2 0 0 0 0\n"},
      {"x-long-token", "MouseMoveEvent 000000000000000000001 2 0 0 0 0\n"},
      {"nul-byte", std::string("MouseMoveEvent 1 2 0 0 0 0\0\n", 28)},
      {"long-line", "MouseMoveEvent 1 2 0 0 0 " + std::string(5000, 'x') + "\n"},
      {"binary", "\x01\x02\x03\xff\xfe\n"},
      {"lower-case", "mousemoveevent 1 2 0 0 0 0\n"},
  };
  for (const auto& [name, line] : broken) {
    list.add("broken-" + name + ".log",
             header + logOf(drag("Left", 5, 5, 9, 9, 2)).substr(header.size()) + line,
             Seed::Expect::Refuse);
  }
  return list.take();
}

} // namespace qvfuzz
