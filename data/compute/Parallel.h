// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Splitting a loop over a few std::threads, for the computed fields (issue 15)
// and the OBJ reader's chunks (meshio/formats/ObjChunks.h); header-only, so
// using it links nothing. The callers decide who writes what, so that
// results never depend on how many threads ran.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace qv::compute {

// Threads worth starting for `items` units of work: one below a size where
// starting a thread costs more than it saves, else the cores (at most 8).
inline int defaultThreadCount(std::size_t items) {
  constexpr std::size_t kMinItemsPerThread = 20000;
  if (items < 2 * kMinItemsPerThread) {
    return 1;
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t byWork = items / kMinItemsPerThread;
  return static_cast<int>(std::min<std::size_t>({cores, 8u, byWork}));
}

// The part [begin, end) of n items that worker `index` of `count` takes:
// contiguous, in order, sizes differing by at most one.
struct Range {
  std::size_t begin, end;
};
inline Range rangeOf(std::size_t n, int index, int count) {
  const auto i = static_cast<std::size_t>(index);
  const auto c = static_cast<std::size_t>(count);
  return {n * i / c, n * (i + 1) / c};
}

// Runs fn(range, index) for index 0..threads-1 over n items, the last part on
// the calling thread; rethrows the first exception a worker threw, after
// every worker has finished.
template <class Fn> void parallelFor(std::size_t n, int threads, Fn&& fn) {
  threads = std::max(1, threads);
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  auto run = [&](int index) {
    try {
      fn(rangeOf(n, index, threads), index);
    } catch (...) {
      errors[static_cast<std::size_t>(index)] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(threads - 1));
  int started = 0;
  try {
    for (; started < threads - 1; ++started) {
      workers.emplace_back(run, started);
    }
  } catch (...) {
    // No thread to spare: the parts that did not start run here.
  }
  for (int index = started; index < threads; ++index) {
    run(index);
  }
  for (auto& w : workers) {
    w.join();
  }
  for (const auto& e : errors) {
    if (e) {
      std::rethrow_exception(e);
    }
  }
}

} // namespace qv::compute
