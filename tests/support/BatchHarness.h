// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs the real quatview executable the way a user (or a script) would, and
// reads back what it wrote. Header-only, shared by the end-to-end tests.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace qvtest {

struct RunResult {
  int exitCode = -1;
  std::string out; // stdout and stderr together
};

inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  }
  return q + "'";
}

// Runs a shell command line; stdout and stderr together.
inline RunResult runShell(std::string cmd) {
  cmd += " 2>&1";
  RunResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) {
    return r;
  }
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) {
    r.out.append(buf, n);
  }
  const int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

inline RunResult runQuatview(const std::vector<std::string>& args) {
  std::string cmd = shellQuote(QUATVIEW_EXECUTABLE);
  for (const auto& a : args) {
    cmd += " " + shellQuote(a);
  }
  return runShell(cmd);
}

// A fresh folder of its own, removed at the end: named after the test, made
// unique by mkdtemp (two in one test, or the suite run twice at once on a
// shared machine, never share one).
class TempDir {
public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string pattern = (std::filesystem::temp_directory_path() /
                           (std::string("quatview-") + (info ? info->test_suite_name() : "t") +
                            "-" + (info ? info->name() : "x") + "-XXXXXX"))
                              .string();
    if (!::mkdtemp(pattern.data())) {
      throw std::runtime_error("mkdtemp failed for " + pattern);
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline nlohmann::json readJson(const std::string& path) {
  return nlohmann::json::parse(readText(path));
}

// Tests that render need an X server (dev.sh runs CTest under xvfb-run).
// QUATVIEW_REQUIRE_DISPLAY=1 turns a missing display into a failure, so CI
// cannot pass by skipping.
#define QV_REQUIRE_DISPLAY()                                                                       \
  do {                                                                                             \
    if (!std::getenv("DISPLAY")) {                                                                 \
      if (std::getenv("QUATVIEW_REQUIRE_DISPLAY")) {                                               \
        FAIL() << "no X display (DISPLAY unset) but QUATVIEW_REQUIRE_DISPLAY is set";              \
      }                                                                                            \
      GTEST_SKIP() << "no X display: run under xvfb-run -a (./dev.sh test does)";                  \
    }                                                                                              \
  } while (0)

// An event log in vtkInteractorEventRecorder's format, built line by line.
class EventLogBuilder {
public:
  EventLogBuilder() { text_ = "# StreamVersion 1.1\n"; }
  EventLogBuilder& event(const std::string& name, int x, int y, int modifiers = 0, int key = 0,
                         const std::string& sym = "0", int repeat = 0) {
    text_ += name + " " + std::to_string(x) + " " + std::to_string(y) + " " +
             std::to_string(modifiers) + " " + std::to_string(key) + " " + std::to_string(repeat) +
             " " + sym + "\n";
    return *this;
  }
  EventLogBuilder& drag(const std::string& button, int x0, int y0, int x1, int y1, int steps,
                        int modifiers = 0) {
    event(button + "ButtonPressEvent", x0, y0, modifiers);
    for (int i = 1; i <= steps; ++i) {
      event("MouseMoveEvent", x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps, modifiers);
    }
    return event(button + "ButtonReleaseEvent", x1, y1, modifiers);
  }
  EventLogBuilder& ticks(int n, int x = 0, int y = 0) {
    for (int i = 0; i < n; ++i) {
      event("TimerEvent", x, y);
    }
    return *this;
  }
  EventLogBuilder& key(char c, int x = 0, int y = 0) {
    const std::string sym(1, c);
    event("KeyPressEvent", x, y, 0, static_cast<unsigned char>(c), sym);
    event("CharEvent", x, y, 0, static_cast<unsigned char>(c), sym);
    return event("KeyReleaseEvent", x, y, 0, static_cast<unsigned char>(c), sym);
  }
  const std::string& text() const { return text_; }

private:
  std::string text_;
};

// Starts the window (not batch) with `args`, waits until it has written
// --dump-state, then closes it. The settings stay in the test's folder.
inline RunResult runWindowUntilDumped(const TempDir& dir, const std::vector<std::string>& args,
                                      const std::string& state) {
  std::string cmd =
      "cd " + shellQuote(dir.path().string()) + " && HOME=" + shellQuote(dir.path().string()) +
      " XDG_CONFIG_HOME=" + shellQuote(dir.file("config")) + " " + shellQuote(QUATVIEW_EXECUTABLE);
  for (const std::string& a : args) {
    cmd += " " + shellQuote(a);
  }
  cmd += " --dump-state " + shellQuote(state) + " & pid=$!; for i in $(seq 300); do [ -s " +
         shellQuote(state) + " ] && break; kill -0 $pid 2>/dev/null || break; sleep 0.1; done; " +
         "kill $pid 2>/dev/null; wait $pid; exit 0";
  return runShell(cmd);
}

// Plays `log` in an 800x600 batch view (with `extra` options) and returns
// the dumped state; the log and the state are kept in `dir` under `tag`.
inline nlohmann::json playAndDump(const TempDir& dir, const EventLogBuilder& log,
                                  const std::string& tag,
                                  const std::vector<std::string>& extra = {}) {
  const std::string logPath = dir.file(tag + ".log"), statePath = dir.file(tag + ".json");
  writeText(logPath, log.text());
  std::vector<std::string> args = {"--batch", "--size",       "800x600", "--play-events",
                                   logPath,   "--dump-state", statePath};
  args.insert(args.end(), extra.begin(), extra.end());
  const RunResult r = runQuatview(args);
  EXPECT_EQ(r.exitCode, 0) << r.out;
  return readJson(statePath);
}

} // namespace qvtest
