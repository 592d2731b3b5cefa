// SPDX-License-Identifier: BSD-3-Clause
// Plays a time series as the window's Play Time does (issue 31): the scene
// asks for each step in turn through the series' cache (a worker loads it,
// and prefetches the next), and shows it as soon as it is there. Prints one
// line of JSON: steps, seconds, steps per second, the cache's peak bytes,
// the steps shown without waiting (prefetched in time), and the process's
// peak resident memory.
//   bench_series_play SERIES.pvd [BUDGET_MIB]
// bench_series.sh runs it beside ParaView's pvbatch on the same files.
#include "meshio/MeshLoadError.h"
#include "scene/FileObjects.h"
#include "scene/SceneTime.h"
#include "scene/SessionScene.h"
#include "series/StepCache.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/resource.h>
#include <thread>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_series_play SERIES.pvd [BUDGET_MIB]\n");
    return 2;
  }
  const std::size_t budget =
      argc > 2 ? std::strtoull(argv[2], nullptr, 10) << 20 : qv::defaultStepCacheBudget();
  try {
    const auto t0 = std::chrono::steady_clock::now();
    qv::Scene scene;
    const std::vector<qv::MeshEntry> entries = qv::objectsInFile(argv[1]);
    qv::OpenedMesh opened = qv::openSessionMesh(entries.at(0));
    opened.series->cache->setBudget(budget);
    qv::addOpened(scene, entries[0].name, argv[1], std::move(opened));
    const std::vector<double> times = qv::sceneTimes(scene);
    std::size_t ready = 0;
    for (std::size_t i = 1; i < times.size(); ++i) {
      const qv::StepShow r = qv::showDataTime(scene, times[i], false);
      if (r.pending.empty()) {
        ++ready; // prefetched: shown within the frame it was asked in
        continue;
      }
      while (!qv::showArrivedSteps(scene).pending.empty()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    std::printf("{\"steps\": %zu, \"seconds\": %.3f, \"steps_per_second\": %.2f, "
                "\"cache_peak_mib\": %.1f, \"prefetched\": %zu, \"peak_rss_mib\": %.1f}\n",
                times.size(), seconds, static_cast<double>(times.size()) / seconds,
                static_cast<double>(scene.at(0).series->cache->peakBytes()) / (1 << 20), ready,
                static_cast<double>(u.ru_maxrss) / 1024.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_series_play: %s\n", e.what());
    return 1;
  }
  return 0;
}
