// SPDX-License-Identifier: BSD-3-Clause
// Tests of the session file (data/session/SessionJson.h): byte-identical round trips,
// every field surviving, strict refusal of malformed files with messages that
// name the field, bounded loading, and mesh paths relative to the file.
#include "SessionTestUtil.h"
#include "math/Transforms.h"
#include "session/SessionJson.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

using namespace qv;
using namespace sessiontest;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Mesh ids as a scene might have them after other objects came and went.
constexpr ObjectId kBunny = 3;
constexpr ObjectId kCow = 7;

// A session using every field, with doubles that need all 17 digits.
Session richSession() {
  Session s;
  s.cycle = CycleMode::PingPong;
  s.closed = true;
  s.closingDuration = 1.0 / 3.0;
  s.keyframeSpacing = 0.1;
  s.fps = 59.94;
  s.size = SizeHint{1280, 720};
  s.meshes = {{"bunny", "meshes/bunny.ply"}, {"cow", "../shared/cow.obj"}};
  s.meshes[0].id = kBunny;
  s.meshes[1].id = kCow;
  s.bookmarks["front"] = camera(axisAngle(Vec3(0, 1, 0), 0.1), Vec3(1e-300, -0.0, 3), 2.5,
                                Vec3(0.1, 0.2, -0.3), 45.0, true);
  s.bookmarks["top view"] = camera(axisAngle(Vec3(1, 0, 0), -kPi / 2), Vec3(0.0), 7.0, Vec3(0.0));
  const Interpolation modes[] = {Interpolation::Constant, Interpolation::Linear,
                                 Interpolation::Smooth};
  const Ease eases[] = {Ease::None, Ease::In, Ease::Out, Ease::InOut};
  for (int i = 0; i < 5; ++i) {
    Keyframe k;
    k.time = i * 0.7 + 1.0 / 7.0;
    k.camera = camera(axisAngle(Vec3(0.3, 1.0, -0.2 * i), 0.9 * i), Vec3(i / 3.0, 2.0, -1.0),
                      3.0 + i, Vec3(0.01 * i, 0.0, -0.5), 30.0 + i * 1e-9, i % 2 == 1);
    k.interpolation = modes[i % 3];
    k.ease = eases[i % 4];
    if (i != 2) {
      k.objects[kBunny] = compose(translation(Vec3(i, 0.1, 2.0 / 3.0)), rotationX(0.2 * i));
    }
    if (i == 3) {
      k.objects[kCow] = compose(scaling(Vec3(1.5, 1, 1)), shearing(ShearPair::YZ, 0.25));
    }
    s.keyframes.push_back(k);
  }
  return s;
}

std::string scratchDir() {
  std::string pattern = (fs::temp_directory_path() / "qv-session-XXXXXX").string();
  const char* made = mkdtemp(pattern.data());
  if (made == nullptr) {
    throw std::runtime_error("mkdtemp failed");
  }
  return made;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

// The message of the SessionError the text raises ("" if it loads).
std::string errorOf(const std::string& text) {
  try {
    sessionFromJson(text, "s.json");
  } catch (const SessionError& e) {
    return e.what();
  }
  return "";
}

struct Malformed {
  const char* what;
  std::string text;
  const char* message; // must appear in the error
};

std::string mutated(const std::function<void(json&)>& change) {
  json j = json::parse(sessionToJson(richSession()));
  change(j);
  return j.dump();
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = sessionToJson(richSession());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

} // namespace

TEST(SessionJson, RoundTripIsByteIdenticalAndKeepsEveryField) {
  const Session s = richSession();
  const std::string text = sessionToJson(s);
  const Session back = sessionFromJson(text, "rich.json");
  EXPECT_EQ(back, s); // every field, doubles bit for bit (operator== compares them all)
  EXPECT_EQ(sessionToJson(back), text);
  // Spot checks that operator== itself covers these.
  EXPECT_EQ(back.closingDuration, 1.0 / 3.0);
  EXPECT_EQ(back.size, (SizeHint{1280, 720}));
  EXPECT_EQ(back.keyframes[3].objects.at(kCow), s.keyframes[3].objects.at(kCow));
  EXPECT_EQ(back.keyframes[4].ease, Ease::None);
  EXPECT_EQ(back.bookmarks.at("top view"), s.bookmarks.at("top view"));
}

TEST(SessionJson, SaveLoadSaveIsByteIdentical) {
  const std::string dir = scratchDir();
  const std::string a = dir + "/a.json", b = dir + "/b.json";
  saveSession(richSession(), a);
  saveSession(loadSession(a), b);
  EXPECT_EQ(readText(a), readText(b));
  EXPECT_EQ(loadSession(b), richSession());
  fs::remove_all(dir);
}

TEST(SessionJson, TextIsReadableAndStartsWithTheFormat) {
  const std::string text = sessionToJson(richSession());
  EXPECT_EQ(text.rfind("{\n  \"format\": \"quatview-session\",\n  \"version\": 2,\n", 0), 0u)
      << text.substr(0, 80);
  // Vectors and matrices stay on one line.
  EXPECT_NE(text.find("\"size\": [1280, 720]"), std::string::npos);
  EXPECT_NE(text.find("\"3\": [1.0, 0.0, 0.0, 0.0, 0.0, 1.0,"), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
}

TEST(SessionJson, OptionalFieldsTakeTheirDefaults) {
  const std::string minimal = R"({"format": "quatview-session", "version": 1,
    "cycle": "once", "closed": false, "keyframe_spacing": 2,
    "keyframes": [{"time": 0, "interpolation": "linear",
      "camera": {"q_rot": [0, 0, 0, 1], "center": [0, 0, 0], "z_eye": 1, "t": [0, 0, 0],
                 "view_angle": 30, "parallel": false}}]})";
  const Session s = sessionFromJson(minimal, "min.json");
  ASSERT_EQ(s.keyframes.size(), 1u);
  EXPECT_EQ(s.keyframes[0].ease, Ease::None);
  EXPECT_TRUE(s.keyframes[0].objects.empty());
  EXPECT_FALSE(s.closingDuration);
  EXPECT_FALSE(s.size);
  EXPECT_EQ(s.fps, 30.0);
  EXPECT_EQ(s.keyframeSpacing, 2.0);
  EXPECT_TRUE(s.meshes.empty() && s.bookmarks.empty());
}

TEST(SessionJson, MalformedFilesAreRefusedNamingTheField) {
  const std::string good = sessionToJson(richSession());
  std::string manyKeys = R"({"format": "quatview-session", "version": 1, "cycle": "once",
    "closed": false, "keyframe_spacing": 1, "keyframes": [0)";
  for (int i = 0; i < 100000; ++i) {
    manyKeys += ",0";
  }
  manyKeys += "]}";
  const std::vector<Malformed> cases = {
      {"not an object", "[1, 2, 3]", "s.json: expected a JSON object at the top level"},
      {"empty text", "", "s.json: not valid JSON at byte"},
      {"truncated", good.substr(0, good.size() / 2), "s.json: not valid JSON at byte"},
      {"wrong format", mutated([](json& j) { j["format"] = "quatview-state"; }),
       "s.json: format: expected \"quatview-session\""},
      {"missing format", mutated([](json& j) { j.erase("format"); }), "s.json: format: missing"},
      {"newer version", mutated([](json& j) { j["version"] = 3; }),
       "s.json: version 3 is newer than this quatview understands (2)"},
      {"unknown version", mutated([](json& j) { j["version"] = 0; }),
       "s.json: version 0 is not a quatview session version"},
      {"version as text", mutated([](json& j) { j["version"] = "1"; }),
       "s.json: version: expected an integer"},
      {"bare NaN", replaced("\"time\": 0.14285714285714285", "\"time\": NaN"),
       "s.json: not valid JSON at byte"},
      {"NaN as a string", mutated([](json& j) { j["keyframes"][1]["time"] = "NaN"; }),
       "s.json: keyframes[1].time: expected a number, got string"},
      {"bare Infinity", replaced("\"z_eye\": 3.0", "\"z_eye\": Infinity"),
       "s.json: not valid JSON at byte"},
      {"overflowing number", replaced("\"z_eye\": 3.0", "\"z_eye\": 1e999"),
       "number overflow parsing '1e999'"},
      {"number as a string", mutated([](json& j) { j["keyframe_spacing"] = "1"; }),
       "s.json: keyframe_spacing: expected a number, got string"},
      {"negative spacing", mutated([](json& j) { j["keyframe_spacing"] = -1.0; }),
       "s.json: keyframe_spacing: must be positive"},
      {"negative closing", mutated([](json& j) { j["closing_duration"] = -0.5; }),
       "s.json: closing_duration: must not be negative"},
      {"unknown interpolation",
       mutated([](json& j) { j["keyframes"][0]["interpolation"] = "cubic"; }),
       "s.json: keyframes[0].interpolation: unknown value \"cubic\""},
      {"unknown ease", mutated([](json& j) { j["keyframes"][3]["ease"] = "bounce"; }),
       "s.json: keyframes[3].ease: unknown value \"bounce\""},
      {"unknown cycle", mutated([](json& j) { j["cycle"] = "loop"; }),
       "s.json: cycle: unknown value \"loop\""},
      {"closed not a bool", mutated([](json& j) { j["closed"] = "yes"; }),
       "s.json: closed: expected true or false"},
      {"unsorted times", mutated([](json& j) { j["keyframes"][2]["time"] = 0.0; }),
       "s.json: keyframes[2].time: 0.0 is before the previous key frame's"},
      {"missing camera", mutated([](json& j) { j["keyframes"][1].erase("camera"); }),
       "s.json: keyframes[1].camera: missing"},
      {"bad q_rot", mutated([](json& j) {
         j["keyframes"][2]["camera"]["q_rot"] = {1, 2, 3};
       }),
       "s.json: keyframes[2].camera.q_rot: expected [x, y, z, w]"},
      {"eye behind L", mutated([](json& j) { j["bookmarks"]["front"]["z_eye"] = -2; }),
       "s.json: bookmarks.front.z_eye: must be positive"},
      {"short matrix", mutated([](json& j) { j["keyframes"][0]["objects"]["3"].erase(15); }),
       "s.json: keyframes[0].objects.3: expected 16 numbers"},
      {"matrix entry", mutated([](json& j) { j["keyframes"][0]["objects"]["3"][3] = nullptr; }),
       "s.json: keyframes[0].objects.3[3]: expected a number, got null"},
      {"misspelt field", mutated([](json& j) { j["keyframes"][0]["eas"] = "in"; }),
       "s.json: keyframes[0].eas: unknown field"},
      {"keyframes not an array", mutated([](json& j) { j["keyframes"] = json::object(); }),
       "s.json: keyframes: expected an array, got object"},
      {"keyframe not an object", mutated([](json& j) { j["keyframes"][4] = 7; }),
       "s.json: keyframes[4]: expected an object, got number"},
      {"mesh without path", mutated([](json& j) { j["meshes"][1].erase("path"); }),
       "s.json: meshes[1].path: missing"},
      {"mesh without id", mutated([](json& j) { j["meshes"][1].erase("id"); }),
       "s.json: meshes[1].id: missing"},
      {"mesh id zero", mutated([](json& j) { j["meshes"][0]["id"] = 0; }),
       "s.json: meshes[0].id: expected a mesh id (a whole number from 1), got 0"},
      {"mesh id twice", mutated([](json& j) { j["meshes"][1]["id"] = kBunny; }),
       "s.json: meshes[1]: the id 3 is used twice"},
      {"key naming no mesh", mutated([](json& j) {
         j["keyframes"][0]["objects"]["12"] = j["keyframes"][0]["objects"]["3"];
       }),
       "s.json: keyframes[0]: object 12 is none of the meshes"},
      {"key by name", mutated([](json& j) {
         j["keyframes"][0]["objects"]["bunny"] = j["keyframes"][0]["objects"]["3"];
       }),
       "s.json: keyframes[0].objects.bunny: expected a mesh id (a whole number from 1)"},
      {"path and shape", mutated([](json& j) { j["meshes"][0]["generated"] = "trefoil"; }),
       "s.json: meshes[0]: a path or a generated shape, not both"},
      {"unknown shape", mutated([](json& j) {
         j["meshes"][0].erase("path");
         j["meshes"][0]["generated"] = "teapot";
       }),
       "s.json: meshes[0].generated: unknown shape \"teapot\" (expected trefoil)"},
      {"zero size", mutated([](json& j) {
         j["metadata"]["size"] = {0, 720};
       }),
       "s.json: metadata.size[0]: expected a whole number of pixels"},
      {"too many key frames", manyKeys,
       "s.json: keyframes: 100001 key frames, more than the 100000"},
  };
  for (const Malformed& c : cases) {
    const std::string message = errorOf(c.text);
    EXPECT_NE(message.find(c.message), std::string::npos)
        << c.what << ": got \"" << message << "\", expected \"" << c.message << "\"";
    EXPECT_EQ(message.rfind("s.json: ", 0), 0u) << c.what << ": the source is named first";
  }
  EXPECT_GE(cases.size(), 12u);
}

TEST(SessionJson, LoadingAMissingFileNamesIt) {
  const std::string dir = scratchDir();
  const std::string path = dir + "/nothing-here.json";
  try {
    loadSession(path);
    FAIL() << "loaded a missing file";
  } catch (const SessionError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadSession(dir), SessionError); // a folder
  fs::remove_all(dir);
}

TEST(SessionJson, OversizedFilesAreRefusedBeforeReading) {
  const std::string dir = scratchDir();
  const std::string path = dir + "/huge.json";
  { std::ofstream(path) << "{"; }
  fs::resize_file(path, kMaxSessionFileBytes + 1); // sparse: costs no disk
  try {
    loadSession(path);
    FAIL() << "loaded an oversized file";
  } catch (const SessionError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": 67108865 bytes"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(SessionJson, LoadErrorsNameTheFile) {
  const std::string dir = scratchDir();
  const std::string path = dir + "/bad.json";
  { std::ofstream(path) << R"({"format": "quatview-session", "version": 3})"; }
  try {
    loadSession(path);
    FAIL();
  } catch (const SessionError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": version 3 is newer than this quatview understands (2)");
  }
  fs::remove_all(dir);
}

TEST(SessionJson, MeshPathsAreWrittenRelativeToTheSessionFile) {
  const std::string dir = scratchDir();
  const std::string path = dir + "/sessions/s.json";
  fs::create_directories(dir + "/sessions");
  Session s = richSession();
  s.meshes = {{"bunny", dir + "/sessions/meshes/bunny.ply"},
              {"cow", dir + "/shared/cow.obj"},
              {"kept", "already/relative.off"}};
  s.meshes[0].id = kBunny;
  s.meshes[1].id = kCow;
  s.meshes[2].id = 9;
  saveSession(s, path);
  const Session back = loadSession(path);
  ASSERT_EQ(back.meshes.size(), 3u);
  EXPECT_EQ(back.meshes[0].path, "meshes/bunny.ply");
  EXPECT_EQ(back.meshes[1].path, "../shared/cow.obj");
  EXPECT_EQ(back.meshes[2].path, "already/relative.off");
  const auto resolved = resolveMeshPaths(back, path);
  EXPECT_EQ(resolved[0].path, dir + "/sessions/meshes/bunny.ply");
  EXPECT_EQ(resolved[1].path, dir + "/shared/cow.obj");
  EXPECT_EQ(resolved[2].path, dir + "/sessions/already/relative.off");
  EXPECT_EQ(resolved[1].name, "cow");
  fs::remove_all(dir);
}

TEST(SessionJson, InvalidSessionsAreNotWritten) {
  const std::string dir = scratchDir();
  Session s = richSession();
  s.keyframes[1].time = -5.0; // out of order
  EXPECT_THROW(saveSession(s, dir + "/x.json"), SessionError);
  EXPECT_FALSE(fs::exists(dir + "/x.json"));
  s = richSession();
  s.keyframes[0].camera.center.x = std::nan("");
  EXPECT_THROW(sessionToJson(s), SessionError);
  fs::remove_all(dir);
}

// Version 1 named objects by the names the scene gave them; reading one
// migrates it to ids (SessionJson.cpp: migrateVersion1), and what it becomes
// is an ordinary version 2 session.
TEST(SessionJson, VersionOneFilesAreMigratedToMeshIds) {
  const json identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  json moved = identity;
  moved[3] = 2.5; // x translation
  const json key = {{"time", 0},
                    {"interpolation", "linear"},
                    {"camera",
                     {{"q_rot", {0, 0, 0, 1}},
                      {"center", {0, 0, 0}},
                      {"z_eye", 4},
                      {"t", {0, 0, 0}},
                      {"view_angle", 30},
                      {"parallel", false}}}};
  json v1 = {
      {"format", "quatview-session"}, {"version", 1},      {"cycle", "once"}, {"closed", false},
      {"keyframe_spacing", 1},        {"keyframes", {key}}};
  // Two files of one name: the scene called the second "cube (2)".
  v1["meshes"] = {{{"name", "cube"}, {"path", "a/cube.off"}},
                  {{"name", "cube"}, {"path", "b/cube.off"}},
                  {{"name", "knot"}, {"path", "knot.ply"}}};
  v1["keyframes"][0]["objects"] = {{"cube", identity}, {"cube (2)", moved}, {"ghost", moved}};
  const auto measurement = [](const char* name, const char* a, const char* b) {
    return json{{"name", name},    {"a", {0, 0, 0}}, {"b", {1, 0, 0}},
                {"distance", 1.0}, {"a_object", a},  {"b_object", b}};
  };
  v1["measurements"] = {measurement("m1", "cube (2)", "knot"), measurement("m2", "ghost", "knot")};
  const Session s = sessionFromJson(v1.dump(), "old.json");
  ASSERT_EQ(s.meshes.size(), 3u);
  EXPECT_EQ(s.meshes[0].id, 1u);
  EXPECT_EQ(s.meshes[1].id, 2u);
  EXPECT_EQ(s.meshes[2].id, 3u);
  EXPECT_EQ(s.meshes[1].path, "b/cube.off");
  const auto& objects = s.keyframes[0].objects;
  ASSERT_EQ(objects.size(), 2u) << "\"ghost\" named no mesh: nothing replayed it";
  EXPECT_EQ(objects.at(1), Mat4(1.0));
  EXPECT_EQ(objects.at(2)[3].x, 2.5) << "the second cube keeps its own key";
  ASSERT_EQ(s.measurements.size(), 1u) << "the measurement on no mesh is dropped";
  EXPECT_EQ(s.measurements[0].a.object, 2u);
  EXPECT_EQ(s.measurements[0].b.object, 3u);
  // Written again it is version 2, and reads back as it was.
  const std::string text = sessionToJson(s);
  EXPECT_NE(text.find("\"version\": 2"), std::string::npos);
  EXPECT_EQ(sessionFromJson(text, "new.json"), s);

  // A version 1 session of the trefoil a start with no file shows: the
  // shape is listed, so replaying the file shows and moves it again.
  json trefoil = v1;
  trefoil.erase("meshes");
  trefoil.erase("measurements");
  trefoil["keyframes"][0]["objects"] = {{"trefoil", moved}};
  const Session t = sessionFromJson(trefoil.dump(), "trefoil.json");
  ASSERT_EQ(t.meshes.size(), 1u);
  EXPECT_EQ(t.meshes[0].generated, kGeneratedTrefoil);
  EXPECT_TRUE(t.meshes[0].path.empty());
  EXPECT_EQ(t.keyframes[0].objects.at(t.meshes[0].id)[3].x, 2.5);
  EXPECT_EQ(sessionFromJson(sessionToJson(t), "t.json"), t);
}
