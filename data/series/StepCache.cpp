// SPDX-License-Identifier: BSD-3-Clause
#include "series/StepCache.h"

#include "mesh/MeshBridge.h"
#include "meshio/MeshLoadError.h"
#include "series/SeriesFiles.h"

#include <vtkDataSet.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <unistd.h>

namespace qv {

std::shared_ptr<const StepData> loadStep(const std::string& file) {
  if (isSeriesListingExtension(meshExtension(file))) {
    throw MeshLoadError(file, "is a time series itself; a step is one mesh file");
  }
  auto step = std::make_shared<StepData>();
  step->mesh = loadMesh(file);
  step->polyData = toPolyData(*step->mesh.mesh);
  step->bytes = estimateStepBytes(*step);
  return step;
}

std::size_t estimateStepBytes(const StepData& step) {
  std::size_t bytes = 0;
  if (const PolyMesh* m = step.mesh.mesh.get()) {
    // OpenMesh's arrays: a point, a normal, a status and a halfedge per
    // vertex; two halfedges (next, prev, vertex, face) and a status per
    // edge; a halfedge, a normal and a status per face.
    bytes += m->n_vertices() * (12 + 12 + 4 + 4) + m->n_edges() * (2 * 16 + 4) +
             m->n_faces() * (4 + 12 + 4);
  }
  for (const FieldArray& f : step.mesh.fields) {
    bytes += f.values.size() * sizeof(double);
  }
  if (step.polyData) {
    bytes += static_cast<std::size_t>(step.polyData->GetActualMemorySize()) * 1024;
  }
  if (step.mesh.volume) {
    bytes += static_cast<std::size_t>(step.mesh.volume->GetActualMemorySize()) * 1024;
  }
  return bytes;
}

std::size_t defaultStepCacheBudget() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || size <= 0) {
    return std::size_t{2} << 30;
  }
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(size) / 4;
}

namespace {
std::atomic<std::size_t> chosenBudget{0}; // 0: the default
} // namespace

std::size_t stepCacheBudget() {
  const std::size_t b = chosenBudget.load();
  return b > 0 ? b : defaultStepCacheBudget();
}

void setStepCacheBudget(std::size_t bytes) {
  chosenBudget.store(bytes);
}

StepCache::StepCache(std::vector<std::string> files, std::size_t budgetBytes, Loader loader)
    : files_(std::move(files)), loader_(std::move(loader)), budget_(budgetBytes) {
  // Loading a step is mostly one thread's work (parse, halfedges, polydata):
  // a worker per core, up to the steps a request asks for, keeps them all busy.
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned i = 0; i < std::min(cores, 3u); ++i) {
    workers_.emplace_back([this] { run(); });
  }
}

StepCache::~StepCache() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  for (std::thread& w : workers_) {
    w.join();
  }
}

std::shared_ptr<const StepData> StepCache::cached(std::size_t step) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(step);
  if (it == entries_.end()) {
    return nullptr;
  }
  it->second.lastUse = ++clock_;
  return it->second.data;
}

void StepCache::want(std::size_t step, int direction, std::size_t prefetch) {
  if (step >= files_.size()) {
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    queue_.clear();
    window_.clear();
    head_ = step;
    const std::size_t n = files_.size();
    const std::size_t ahead = std::min(prefetch, n - 1);
    for (std::size_t k = 0; k <= ahead; ++k) {
      const std::size_t offset = direction < 0 ? (n - k % n) % n : k;
      const std::size_t s = (step + offset) % n;
      window_.insert(s);
      const auto it = entries_.find(s);
      if (it != entries_.end()) {
        it->second.lastUse = ++clock_ + (ahead - k); // the window stays newest
      } else if (problems_.count(s) == 0 && loading_.count(s) == 0) {
        queue_.push_back(s);
      }
    }
  }
  changed_.notify_all();
}

std::shared_ptr<const StepData> StepCache::wait(std::size_t step) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (step >= files_.size()) {
    throw std::out_of_range("StepCache::wait: no step " + std::to_string(step));
  }
  head_ = step;
  window_.insert(step);
  // Asked again whenever it is neither held nor loading: another worker's
  // step may have pushed it out of a small budget before it was taken.
  while (entries_.count(step) == 0 && problems_.count(step) == 0) {
    if (loading_.count(step) == 0 &&
        std::find(queue_.begin(), queue_.end(), step) == queue_.end()) {
      queue_.push_front(step);
      changed_.notify_all();
    }
    changed_.wait(lock);
  }
  const auto p = problems_.find(step);
  if (p != problems_.end()) {
    throw MeshLoadError(files_[step], p->second);
  }
  Entry& e = entries_.at(step);
  e.lastUse = ++clock_;
  return e.data;
}

std::string StepCache::problem(std::size_t step) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto p = problems_.find(step);
  return p == problems_.end() ? std::string() : p->second;
}

std::size_t StepCache::budget() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return budget_;
}

void StepCache::setBudget(std::size_t bytes) {
  const std::lock_guard<std::mutex> lock(mutex_);
  budget_ = bytes;
  evict(static_cast<std::size_t>(-1));
}

std::size_t StepCache::bytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

std::size_t StepCache::peakBytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return peak_;
}

std::size_t StepCache::loads() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return loads_;
}

void StepCache::evict(std::size_t keep) {
  while (bytes_ > budget_ && !entries_.empty()) {
    auto oldest = entries_.end();
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      // Never the step just loaded, nor the one last asked for (a caller
      // may be about to take it).
      const bool kept = it->first == keep || it->first == head_;
      if (!kept && (oldest == entries_.end() || it->second.lastUse < oldest->second.lastUse)) {
        oldest = it;
      }
    }
    if (oldest == entries_.end()) {
      return; // only the steps kept: they stay, over budget or not
    }
    bytes_ -= oldest->second.data->bytes;
    entries_.erase(oldest); // a step on screen lives on in its object
  }
}

void StepCache::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (stopping_) {
      return;
    }
    const std::size_t step = queue_.front();
    queue_.pop_front();
    if (entries_.count(step) != 0 || problems_.count(step) != 0 || loading_.count(step) != 0) {
      continue;
    }
    // A prefetch (not the step asked for) only while it fits beside the
    // request's other steps: it must not push out a step about to be shown.
    if (step != head_) {
      std::size_t windowBytes = 0;
      for (const std::size_t w : window_) {
        const auto it = entries_.find(w);
        windowBytes += it == entries_.end() ? 0 : it->second.data->bytes;
      }
      if (windowBytes + lastStepBytes_ > budget_) {
        continue;
      }
    }
    loading_.insert(step);
    lock.unlock();
    std::shared_ptr<const StepData> data;
    std::string problem;
    try {
      data = loader_(files_[step]);
    } catch (const FileError& e) {
      problem = e.problem();
    } catch (const std::exception& e) {
      problem = e.what();
    }
    lock.lock();
    loading_.erase(step);
    ++loads_;
    if (!data) {
      problems_[step] = problem.empty() ? "could not be loaded" : problem;
    } else {
      lastStepBytes_ = data->bytes;
      bytes_ += data->bytes;
      entries_[step] = Entry{std::move(data), ++clock_};
      peak_ = std::max(peak_, bytes_);
      evict(step);
    }
    changed_.notify_all();
  }
}

} // namespace qv
