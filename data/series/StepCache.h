// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A series' steps, loaded on threads of their own (one per core, up to three) and kept while they
// fit in a memory budget (issue 31): the step asked for first, then the next ones in the direction
// of play, so a step played in order is usually there before it is shown. Asking never waits (the
// window scrubs freely); wait() is for batch runs, which must show the step they render.
#include "meshio/MeshLoader.h"

#include <vtkSmartPointer.h>

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

class vtkPolyData;

namespace qv {

// One loaded step: its mesh and arrays, and the polydata drawn from it.
struct StepData {
  LoadedMesh mesh;
  vtkSmartPointer<vtkPolyData> polyData;
  std::size_t bytes = 0; // what it holds (estimateStepBytes)
};

// loadMesh, then the polydata; throws MeshLoadError.
std::shared_ptr<const StepData> loadStep(const std::string& file);
// The bytes a step holds: the halfedge mesh, the polydata, the arrays and
// the volume's cells.
std::size_t estimateStepBytes(const StepData& step);
// A quarter of the machine's memory (the default of the cache's budget).
std::size_t defaultStepCacheBudget();
// The budget new series get: the default, or what the user set
// (--series-cache MIB, the window's setting series/cacheMiB); 0 restores
// the default.
std::size_t stepCacheBudget();
void setStepCacheBudget(std::size_t bytes);

class StepCache {
public:
  using Loader = std::function<std::shared_ptr<const StepData>(const std::string& file)>;

  StepCache(std::vector<std::string> files, std::size_t budgetBytes, Loader loader = loadStep);
  ~StepCache(); // stops the workers after the steps they are loading
  StepCache(const StepCache&) = delete;
  StepCache& operator=(const StepCache&) = delete;

  std::size_t size() const { return files_.size(); }

  // The step if it is loaded (it counts as just used), else null.
  std::shared_ptr<const StepData> cached(std::size_t step);
  // Loads `step` next, then up to `prefetch` steps after it in `direction`
  // (+1 forwards, -1 backwards, wrapping), while they fit in the budget.
  // What was queued before is dropped: the newest request wins.
  void want(std::size_t step, int direction = 1, std::size_t prefetch = 2);
  // The step, loading it first if need be. Throws the step's MeshLoadError.
  std::shared_ptr<const StepData> wait(std::size_t step);
  // Why the step could not be loaded ("" when it could, or is not tried yet).
  std::string problem(std::size_t step) const;

  std::size_t budget() const;
  void setBudget(std::size_t bytes); // evicts what no longer fits
  std::size_t bytes() const;         // held now
  std::size_t peakBytes() const;     // the most held at once
  std::size_t loads() const;         // steps loaded so far (a reload counts)

private:
  void run();
  void evict(std::size_t keep); // least recently used first, never `keep`

  struct Entry {
    std::shared_ptr<const StepData> data;
    std::uint64_t lastUse = 0;
  };

  const std::vector<std::string> files_;
  const Loader loader_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::size_t, Entry> entries_;
  std::map<std::size_t, std::string> problems_;
  std::deque<std::size_t> queue_;
  std::set<std::size_t> window_;  // the latest request's steps
  std::size_t head_ = 0;          // the step it asked for
  std::set<std::size_t> loading_; // being loaded by a worker
  std::size_t budget_;
  std::size_t bytes_ = 0;
  std::size_t peak_ = 0;
  std::size_t loads_ = 0;
  std::size_t lastStepBytes_ = 0; // the last load's size: what the next is likely to cost
  std::uint64_t clock_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

} // namespace qv
