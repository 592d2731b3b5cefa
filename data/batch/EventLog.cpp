// SPDX-License-Identifier: BSD-3-Clause
#include "batch/EventLog.h"

#include <array>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace qv {
namespace {
constexpr std::size_t kMaxLineLength = 4096;
constexpr std::size_t kMaxEvents = 10'000'000;
constexpr std::uintmax_t kMaxFileSize = 512ull << 20;
constexpr long kMaxCoordinate = 1'000'000;

const std::array<const char*, 16> kPlayed = {"MouseMoveEvent",
                                             "LeftButtonPressEvent",
                                             "LeftButtonReleaseEvent",
                                             "MiddleButtonPressEvent",
                                             "MiddleButtonReleaseEvent",
                                             "RightButtonPressEvent",
                                             "RightButtonReleaseEvent",
                                             "LeftButtonDoubleClickEvent",
                                             "MouseWheelForwardEvent",
                                             "MouseWheelBackwardEvent",
                                             "KeyPressEvent",
                                             "KeyReleaseEvent",
                                             "CharEvent",
                                             "TimerEvent",
                                             "EnterEvent",
                                             "LeaveEvent"};
const std::array<const char*, 5> kIgnored = {"ExposeEvent", "ConfigureEvent", "RenderEvent",
                                             "StartEvent", "EndEvent"};

template <std::size_t N>
bool contains(const std::array<const char*, N>& list, const std::string& s) {
  for (const char* n : list) {
    if (s == n) {
      return true;
    }
  }
  return false;
}

bool parseInt(const std::string& token, long lo, long hi, long& out) {
  if (token.empty() || token.size() > 20) {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(token.c_str(), &end, 10);
  if (errno != 0 || end != token.c_str() + token.size() || v < lo || v > hi) {
    return false;
  }
  out = v;
  return true;
}
} // namespace

bool isPlayedEvent(const std::string& name) {
  return contains(kPlayed, name);
}
bool isIgnoredEvent(const std::string& name) {
  return contains(kIgnored, name);
}

std::vector<LoggedEvent> parseEventLog(const std::string& text, const std::string& source) {
  std::vector<LoggedEvent> events;
  std::size_t lineNo = 0, pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) {
      end = text.size();
    }
    ++lineNo;
    const std::string where = source + ":" + std::to_string(lineNo) + ": ";
    if (end - pos > kMaxLineLength) {
      throw EventLogError(where + "line is longer than " + std::to_string(kMaxLineLength) +
                          " characters");
    }
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.find('\0') != std::string::npos) {
      throw EventLogError(where + "contains a NUL byte (not a text event log)");
    }
    std::istringstream in(line);
    std::vector<std::string> tok;
    for (std::string t; in >> t;) {
      tok.push_back(t);
    }
    if (tok.empty() || tok[0][0] == '#') {
      continue;
    }
    const std::string& name = tok[0];
    if (!isPlayedEvent(name) && !isIgnoredEvent(name)) {
      throw EventLogError(where + "unknown event '" + name.substr(0, 64) + "'");
    }
    // 7 fields (StreamVersion 1.1), or 8 with VTK 9.2's trailing data type 0.
    if (tok.size() != 7 && !(tok.size() == 8 && tok[7] == "0")) {
      throw EventLogError(where + "expected 'EventName x y modifiers keycode repeat keysym', got " +
                          std::to_string(tok.size()) + " fields");
    }
    long v[5];
    const char* fields[5] = {"x", "y", "modifiers", "keycode", "repeat count"};
    const long lo[5] = {-kMaxCoordinate, -kMaxCoordinate, 0, 0, 0};
    const long hi[5] = {kMaxCoordinate, kMaxCoordinate, 7, 255, 1000};
    for (int i = 0; i < 5; ++i) {
      if (!parseInt(tok[static_cast<std::size_t>(i) + 1], lo[i], hi[i], v[i])) {
        throw EventLogError(where + "field '" + fields[i] + "' must be an integer in [" +
                            std::to_string(lo[i]) + ", " + std::to_string(hi[i]) + "], got '" +
                            tok[static_cast<std::size_t>(i) + 1].substr(0, 32) + "'");
      }
    }
    if (events.size() >= kMaxEvents) {
      throw EventLogError(where + "more than " + std::to_string(kMaxEvents) + " events");
    }
    if (isIgnoredEvent(name)) {
      continue;
    }
    LoggedEvent e;
    e.name = name;
    e.x = static_cast<int>(v[0]);
    e.y = static_cast<int>(v[1]);
    e.modifiers = static_cast<int>(v[2]);
    e.keyCode = static_cast<int>(v[3]);
    e.repeatCount = static_cast<int>(v[4]);
    e.keySym = tok[6].substr(0, 64);
    events.push_back(std::move(e));
  }
  return events;
}

std::vector<LoggedEvent> readEventLog(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw EventLogError(path + ": cannot be opened for reading");
  }
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uintmax_t>(in.tellg());
  if (size > kMaxFileSize) {
    throw EventLogError(path + ": event log is larger than 512 MiB");
  }
  in.seekg(0);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  return parseEventLog(text, path);
}

std::string formatEvent(const LoggedEvent& e) {
  std::ostringstream out;
  out << e.name << ' ' << e.x << ' ' << e.y << ' ' << e.modifiers << ' ' << e.keyCode << ' '
      << e.repeatCount << ' ' << (e.keySym.empty() ? std::string("0") : e.keySym);
  return out.str();
}

} // namespace qv
