// SPDX-License-Identifier: BSD-3-Clause
#include "CommandRegistry.h"

#include <sstream>

namespace qv {

void CommandRegistry::add(const std::string& name, Handler handler) {
  handlers_[name] = std::move(handler);
}

void CommandRegistry::add(const std::string& name, std::function<void()> action) {
  handlers_[name] = [action = std::move(action)](const std::vector<std::string>& args) {
    if (!args.empty()) {
      return false;
    }
    action();
    return true;
  };
}

void CommandRegistry::remove(const std::string& name) {
  handlers_.erase(name);
}

bool CommandRegistry::has(const std::string& name) const {
  return handlers_.count(name) != 0;
}

std::vector<std::string> CommandRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, handler] : handlers_) {
    out.push_back(name);
  }
  return out;
}

bool CommandRegistry::run(const std::string& command) const {
  std::vector<std::string> words = splitCommand(command);
  if (words.empty()) {
    return false;
  }
  const auto it = handlers_.find(words.front());
  if (it == handlers_.end()) {
    return false;
  }
  words.erase(words.begin());
  return it->second(words);
}

std::vector<std::string> splitCommand(const std::string& command) {
  std::istringstream in(command);
  std::vector<std::string> words;
  for (std::string w; in >> w;) {
    words.push_back(w);
  }
  return words;
}

} // namespace qv
