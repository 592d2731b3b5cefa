// SPDX-License-Identifier: BSD-3-Clause
#include "view/ViewOptions.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace qv {
namespace {

std::optional<double> unitNumber(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !(v >= 0.0 && v <= 1.0)) {
    return std::nullopt;
  }
  return v;
}

std::optional<Vec3> hexColor(std::string_view t) {
  if (t.size() != 7 || t[0] != '#') {
    return std::nullopt;
  }
  Vec3 c(0.0);
  for (int i = 0; i < 3; ++i) {
    int v = 0;
    for (int k = 0; k < 2; ++k) {
      const char ch = t[1 + 2 * i + k];
      const int d = ch >= '0' && ch <= '9'   ? ch - '0'
                    : ch >= 'a' && ch <= 'f' ? ch - 'a' + 10
                    : ch >= 'A' && ch <= 'F' ? ch - 'A' + 10
                                             : -1;
      if (d < 0) {
        return std::nullopt;
      }
      v = 16 * v + d;
    }
    c[i] = v / 255.0;
  }
  return c;
}

std::optional<Vec3> tripleColor(std::string_view t) {
  std::string parts[3];
  int n = 0;
  for (const char ch : t) {
    if (ch == ',') {
      if (++n > 2) {
        return std::nullopt;
      }
    } else {
      parts[n] += ch;
    }
  }
  if (n != 2) {
    return std::nullopt;
  }
  Vec3 c(0.0);
  for (int i = 0; i < 3; ++i) {
    const auto v = unitNumber(parts[i]);
    if (!v) {
      return std::nullopt;
    }
    c[i] = *v;
  }
  return c;
}

} // namespace

std::optional<Background> parseBackground(std::string_view text) {
  if (text == "gradient") {
    return Background{};
  }
  // The View > Background presets, by name.
  const std::string_view presets[][2] = {
      {"dark", "#202226"}, {"black", "#000000"}, {"white", "#ffffff"}};
  for (const auto& p : presets) {
    if (text == p[0]) {
      text = p[1];
    }
  }
  std::optional<Vec3> c = hexColor(text);
  if (!c) {
    c = tripleColor(text);
  }
  if (!c) {
    return std::nullopt;
  }
  return Background{*c, *c};
}

std::string backgroundName(const Background& b) {
  if (b == Background{}) {
    return "gradient";
  }
  char name[8];
  const auto byte = [](double v) {
    return static_cast<int>(std::lround(255.0 * v));
  };
  std::snprintf(name, sizeof name, "#%02x%02x%02x", byte(b.bottom.x), byte(b.bottom.y),
                byte(b.bottom.z));
  return name;
}

std::optional<EdgeDisplay> parseEdgeDisplay(std::string_view text) {
  for (EdgeDisplay e : {EdgeDisplay::None, EdgeDisplay::Feature, EdgeDisplay::All}) {
    if (text == edgeDisplayName(e)) {
      return e;
    }
  }
  return std::nullopt;
}

const char* edgeDisplayName(EdgeDisplay e) {
  switch (e) {
  case EdgeDisplay::Feature:
    return "feature";
  case EdgeDisplay::All:
    return "all";
  case EdgeDisplay::None:
    break;
  }
  return "none";
}

} // namespace qv
