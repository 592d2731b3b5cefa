// SPDX-License-Identifier: BSD-3-Clause
// Time series from the command line, as a user runs them: the step shown at
// a time (picture and --dump-state), an orbit that plays the series saved
// as a session and replayed to the same frames, --info over every step, and
// a series with a missing step.
#include "BatchHarness.h"
#include "PngImage.h"
#include "SeriesFixture.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

using namespace qvtest;
namespace fs = std::filesystem;

namespace {

const std::vector<double> kTimes = {0.0, 1.0, 2.0, 3.0};

// run.pvd, run.vtp.series and numbered run_0000.vtp ... with temp = time.
void writeRun(const TempDir& dir) {
  const auto files = writeNumbered(dir.path().string(), kTimes);
  std::vector<std::string> names;
  for (const auto& f : files) {
    names.push_back(fs::path(f).filename().string());
  }
  writeFile(dir.file("run.pvd"), pvdText(names, kTimes));
  writeFile(dir.file("run.vtp.series"), seriesText(names, kTimes));
}

std::vector<std::string> colored(std::vector<std::string> args) {
  for (const char* a : {"--batch", "--size", "200x150", "--color-by", "temp", "--range", "0,3"}) {
    args.emplace_back(a);
  }
  return args;
}

std::array<int, 3> centre(const std::string& png) {
  const Png p = readPng(png);
  const unsigned char* c = p.at(p.w / 2, p.h / 2);
  return {c[0], c[1], c[2]};
}

int distance(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

} // namespace

TEST(SeriesBatch, TheStepShownAtATimeIsThatStepsFile) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  writeRun(dir);
  std::vector<std::array<int, 3>> alone;
  for (std::size_t k = 0; k < kTimes.size(); ++k) {
    const std::string png = dir.file("alone" + std::to_string(k) + ".png");
    const auto r = runQuatview(
        colored({dir.file("run_000" + std::to_string(k) + ".vtp"), "--screenshot", png}));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    alone.push_back(centre(png));
  }
  ASSERT_GT(distance(alone[0], alone[3]), 60) << "the colours must tell the steps apart";
  struct Case {
    std::vector<std::string> args;
    std::size_t step;
  };
  const std::vector<Case> cases = {
      {{dir.file("run.pvd"), "--time-step", "2"}, 2},
      {{dir.file("run.pvd"), "--data-time", "2.5"}, 2},
      {{dir.file("run.pvd")}, 0},
      {{dir.file("run.vtp.series"), "--data-time", "3"}, 3},
      {{"--series", dir.file("run_0000.vtp"), "--time-step", "1"}, 1},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.end(),
                {"--screenshot", dir.file("s.png"), "--dump-state", dir.file("s.json")});
    const auto r = runQuatview(colored(args));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_LE(distance(centre(dir.file("s.png")), alone[c.step]), 3) << args[0] << " " << c.step;
    const auto state = readJson(dir.file("s.json"));
    ASSERT_EQ(state["objects"].size(), 1u);
    EXPECT_EQ(state["objects"][0]["series"]["step"], c.step) << r.out;
    EXPECT_EQ(state["objects"][0]["series"]["steps"], 4);
    EXPECT_EQ(state["objects"][0]["name"], "run");
    EXPECT_DOUBLE_EQ(state["objects"][0]["series"]["time"].get<double>(), kTimes[c.step]);
  }
  const auto small = runQuatview(colored({dir.file("run.pvd"), "--series-cache", "1", "--time-step",
                                          "3", "--dump-state", dir.file("c.json")}));
  ASSERT_EQ(small.exitCode, 0) << small.out;
  const auto cache = readJson(dir.file("c.json"))["objects"][0]["series"];
  EXPECT_EQ(cache["cache_budget_bytes"], 1u << 20);
  EXPECT_LE(cache["cache_bytes"].get<double>(), double(1u << 20) + 200000.0)
      << "over the budget by more than the step just asked for";
  const auto bad = runQuatview(colored({dir.file("run.pvd"), "--time-step", "4"}));
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.out.find("the series have 4 steps (0..3)"), std::string::npos) << bad.out;
  const auto none = runQuatview(colored({dir.file("run_0001.vtp"), "--data-time", "1"}));
  EXPECT_NE(none.exitCode, 0);
  EXPECT_NE(none.out.find("need a time series"), std::string::npos) << none.out;
  const auto hint =
      runQuatview(colored({dir.file("run_0001.vtp"), "--screenshot", dir.file("h.png")}));
  EXPECT_NE(hint.out.find("is file 2 of 4 numbered files; --series opens them"), std::string::npos)
      << hint.out;
}

TEST(SeriesBatch, AnOrbitPlaysTheSeriesAndItsSessionReplaysTheSameFrames) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  writeRun(dir);
  const auto r = runQuatview(
      colored({dir.file("run.pvd"), "--orbit", "4", "--orbit-axis", "z", "--fps", "1",
               "--export-frames", dir.file("a"), "--save-session", dir.file("orbit.json")}));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::vector<std::string> frames;
  for (const auto& e : fs::directory_iterator(dir.file("a"))) {
    frames.push_back(e.path().filename().string());
  }
  std::sort(frames.begin(), frames.end());
  ASSERT_EQ(frames.size(), 5u) << r.out; // t = 0, 1, 2, 3, 4 s: the open orbit's ends
  // Data time 0 .. 3 over 4 s: 0, 0.75, 1.5, 2.25, 3 -> steps 0, 0, 1, 2, 3.
  const std::size_t expected[] = {0, 0, 1, 2, 3};
  std::vector<std::array<int, 3>> alone;
  for (std::size_t k = 0; k < kTimes.size(); ++k) {
    const std::string png = dir.file("alone" + std::to_string(k) + ".png");
    ASSERT_EQ(runQuatview(
                  colored({dir.file("run_000" + std::to_string(k) + ".vtp"), "--screenshot", png}))
                  .exitCode,
              0);
    alone.push_back(centre(png));
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    EXPECT_LE(distance(centre(dir.file("a/" + frames[f])), alone[expected[f]]), 3)
        << frames[f] << " should show step " << expected[f];
  }
  const std::string session = readText(dir.file("orbit.json"));
  EXPECT_NE(session.find("\"data_time\": 3"), std::string::npos) << session;
  EXPECT_NE(session.find("\"source\": \"listing\""), std::string::npos) << session;
  // Replayed from the session file: the same frames, byte for byte.
  const auto replay =
      runQuatview({"--batch", "--size", "200x150", "--session", dir.file("orbit.json"), "--fps",
                   "1", "--export-frames", dir.file("b")});
  ASSERT_EQ(replay.exitCode, 0) << replay.out;
  for (const std::string& f : frames) {
    EXPECT_EQ(readText(dir.file("a/" + f)), readText(dir.file("b/" + f))) << f;
  }
}

TEST(SeriesBatch, InfoListsTheStepsAndEachArraysRangeOverAllOfThem) {
  TempDir dir;
  writeRun(dir);
  const auto r = runQuatview({"--info", dir.file("run.pvd")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1u);
  const auto& s = j[0]["series"];
  EXPECT_EQ(s["kind"], "pvd");
  EXPECT_EQ(s["steps"], 4);
  EXPECT_EQ(s["missing_steps"], 0);
  ASSERT_EQ(s["step_list"].size(), 4u);
  EXPECT_EQ(s["step_list"][3]["vertices"], 36); // resolution 5: 6 x 6
  EXPECT_EQ(s["step_list"][3]["faces"], 50);
  EXPECT_EQ(s["step_list"][2]["time"], 2.0);
  ASSERT_EQ(s["arrays_over_all_steps"].size(), 1u);
  EXPECT_EQ(s["arrays_over_all_steps"][0]["name"], "temp");
  EXPECT_EQ(s["arrays_over_all_steps"][0]["range"], nlohmann::json::array({0.0, 3.0}));
  EXPECT_EQ(s["arrays_over_all_steps"][0]["steps"], 4);
  const auto numbered = runQuatview({"--info", "--series", dir.file("run_0002.vtp")});
  ASSERT_EQ(numbered.exitCode, 0) << numbered.out;
  EXPECT_EQ(nlohmann::json::parse(numbered.out)[0]["series"]["kind"], "numbered files");
}

TEST(SeriesBatch, AMissingStepIsNamedAndTheOthersStayUsable) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  writeRun(dir);
  fs::remove(dir.file("run_0002.vtp"));
  const auto r = runQuatview(
      colored({dir.file("run.pvd"), "--time-step", "2", "--dump-state", dir.file("s.json")}));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("run_0002.vtp"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("step 2 (t = 2) is missing"), std::string::npos) << r.out;
  // The step before it stays on screen.
  EXPECT_EQ(readJson(dir.file("s.json"))["objects"][0]["series"]["step"], 0);
  const auto info = runQuatview({"--info", dir.file("run.pvd")});
  ASSERT_EQ(info.exitCode, 0) << info.out;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j[0]["series"]["missing_steps"], 1);
  EXPECT_NE(j[0]["series"]["step_list"][2]["missing"].get<std::string>().find("does not exist"),
            std::string::npos);
}

TEST(SeriesBatch, TheReadmesCommandFilmsTheSeries) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  writeRun(dir);
  const auto r = runQuatview({"--batch", "--size", "160x120", dir.file("run.pvd"), "--orbit", "2",
                              "--fps", "4", "--export-video", dir.file("run.ogv")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_GT(fs::file_size(dir.file("run.ogv")), 1000u);
  EXPECT_EQ(readText(dir.file("run.ogv")).substr(0, 4), "OggS");
}

TEST(SeriesBatch, TheColourRangeOverAllStepsIsFixedOverTheRun) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  writeRun(dir);
  const auto r = runQuatview({"--batch", "--size", "160x120", dir.file("run.pvd"), "--color-by",
                              "temp", "--range-over-steps", "--time-step", "1", "--dump-state",
                              dir.file("s.json"), "--save-session", dir.file("s2.json")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const auto c = readJson(dir.file("s.json"))["objects"][0]["coloring"];
  EXPECT_EQ(c["drawn_range"], nlohmann::json::array({0.0, 3.0})) << c.dump();
  EXPECT_EQ(c["range_kind"], "fixed") << c.dump();
  // Without it the range is the step's own values (all 1 at step 1).
  const auto own = runQuatview({"--batch", "--size", "160x120", dir.file("run.pvd"), "--color-by",
                                "temp", "--time-step", "1", "--dump-state", dir.file("o.json")});
  ASSERT_EQ(own.exitCode, 0) << own.out;
  EXPECT_NE(readJson(dir.file("o.json"))["objects"][0]["coloring"]["drawn_range"],
            nlohmann::json::array({0.0, 3.0}));
}
