// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Page faults per iteration as a Google Benchmark counter. On some virtual
// machines a first touch of a fresh page costs tens of microseconds, so how
// much new memory a case touches can matter more than what it computes.
#include "BenchInputs.h"

#include <benchmark/benchmark.h>
#include <functional>
#include <string>
#include <sys/resource.h>

namespace qvbench {

inline long minorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// Create before the timing loop; call report() after it.
class FaultCounter {
public:
  FaultCounter() : start_(minorFaults()) {}
  void report(benchmark::State& state) const {
    const auto n = static_cast<double>(state.iterations());
    state.counters["faults"] = n > 0 ? static_cast<double>(minorFaults() - start_) / n : 0.0;
  }

private:
  long start_;
};

// A case of one input size, in milliseconds of real time, with its page
// faults and the size's triangle and vertex counts as counters.
inline void registerSizedCase(const std::string& name, const GridSize& g,
                              std::function<void(benchmark::State&)> body) {
  benchmark::RegisterBenchmark(name.c_str(),
                               [g, body](benchmark::State& state) {
                                 const FaultCounter faults;
                                 body(state);
                                 faults.report(state);
                                 state.counters["triangles"] = static_cast<double>(g.triangles());
                                 state.counters["vertices"] = static_cast<double>(g.vertices());
                               })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

} // namespace qvbench
