// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Interaction logs in vtkInteractorEventRecorder's text format:
//   # StreamVersion 1.1
//   EventName x y modifiers keycode repeatCount keySym
// Parsed here, without VTK, so malformed logs are refused with a line number
// before anything is played (and the parser can be fuzzed alone).
#include <stdexcept>
#include <string>
#include <vector>

namespace qv {

struct LoggedEvent {
  std::string name; // e.g. "MouseMoveEvent"
  int x = 0;
  int y = 0;
  int modifiers = 0; // 1 shift, 2 control, 4 alt
  int keyCode = 0;   // 0..255
  int repeatCount = 0;
  std::string keySym; // "0" when none
  bool shift() const { return (modifiers & 1) != 0; }
  bool control() const { return (modifiers & 2) != 0; }
  bool alt() const { return (modifiers & 4) != 0; }
};

class EventLogError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Events that drive the interaction, played back in order.
bool isPlayedEvent(const std::string& name);
// Events a stock VTK recorder may write that carry no interaction; accepted
// and skipped.
bool isIgnoredEvent(const std::string& name);

// Parses a whole log; `source` names it in errors ("FILE:LINE: problem").
// Limits: 1 MiB lines are refused long before; at most 10^7 events.
std::vector<LoggedEvent> parseEventLog(const std::string& text, const std::string& source);
std::vector<LoggedEvent> readEventLog(const std::string& path);

// One line (without newline) in the same format.
std::string formatEvent(const LoggedEvent& e);
constexpr const char* kEventLogHeader = "# StreamVersion 1.1";

} // namespace qv
