// SPDX-License-Identifier: BSD-3-Clause
#include "StartupProfile.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace qv {
namespace {

bool enabled() {
  static const bool on = [] {
    const char* v = std::getenv("QUATVIEW_STARTUP_PROFILE");
    return v != nullptr && std::strcmp(v, "1") == 0;
  }();
  return on;
}

double nowSinceBootMs() {
  timespec t{};
  clock_gettime(CLOCK_BOOTTIME, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// The process's start since boot, ms (field 22 of /proc/self/stat, after
// the parenthesised name, which may itself hold spaces), or -1.
double processStartMs() {
  std::ifstream in("/proc/self/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t close = stat.rfind(')');
  if (close == std::string::npos) {
    return -1.0;
  }
  std::istringstream fields(stat.substr(close + 2));
  std::string f;
  for (int i = 3; i <= 22 && fields >> f; ++i) {
    if (i == 22) {
      const long ticks = sysconf(_SC_CLK_TCK);
      return ticks > 0 ? 1e3 * std::strtod(f.c_str(), nullptr) / static_cast<double>(ticks) : -1.0;
    }
  }
  return -1.0;
}

} // namespace

void startupMark(const char* phase) {
  if (!enabled()) {
    return;
  }
  static const double start = processStartMs();
  static double last = start;
  const double now = nowSinceBootMs();
  std::fprintf(stderr, "quatview: startup: %s at %.0f ms (+%.0f ms)\n", phase, now - start,
               now - last);
  last = now;
}

} // namespace qv
