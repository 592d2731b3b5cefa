// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Commands by name, as f3d's interactor registers them once and binds keys to
// them: a key binding (KeyBindings.h) names a command and its words
// ("view +x", "turn left"), and whoever carries the command out registers it
// (the style its camera commands, ViewController the inspection tools, the
// window and batch the key frame). Adding a key is one binding and, when it
// does something new, one command. A binding that names a command nobody
// registered fails a test (tests/interactors); at run time it is a warning,
// not a key that silently does nothing.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace qv {

class CommandRegistry {
public:
  // The command's words after its name; false when it refuses them.
  using Handler = std::function<bool(const std::vector<std::string>& args)>;

  // Registers (or replaces) `name`.
  void add(const std::string& name, Handler handler);
  // A command with no words.
  void add(const std::string& name, std::function<void()> action);
  void remove(const std::string& name);
  bool has(const std::string& name) const;
  std::vector<std::string> names() const;

  // Runs "name word ...": false when no command has that name or it refuses
  // its words.
  bool run(const std::string& command) const;

private:
  std::map<std::string, Handler> handlers_;
};

// "view +x" -> {"view", "+x"}; runs of spaces separate words.
std::vector<std::string> splitCommand(const std::string& command);

} // namespace qv
