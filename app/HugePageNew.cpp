// SPDX-License-Identifier: BSD-3-Clause
// quatview's global operator new: the C++ runtime's, but a block of 4 MiB or
// more is advised onto transparent huge pages before anything touches it.
//
// Why: opening a mesh touches a few hundred MiB of fresh memory (the file's
// bytes, the parsed arrays, OpenMesh's halfedge structure, VTK's arrays), and
// each first touch of a 4 KiB page is a page fault. On the virtual machines
// quatview is measured on a fault costs 13-14 µs, so at 1M triangles faults
// were a third of file-to-first-frame. Debian's kernels default to huge pages
// "madvise": only memory advised with MADV_HUGEPAGE gets 2 MiB pages, one
// fault each. glibc can do this for all of malloc (the tunable
// glibc.malloc.hugetlb=1), but tunables are read before main() and cannot be
// set by the program itself; this covers every C++ allocation instead (ours,
// OpenMesh's vectors, Qt's and VTK's `new`), since the executable's operator
// new replaces the runtime's in every library.
//
// Small blocks are untouched (malloc as before); delete is the runtime's
// (free), which is correct since every block still comes from malloc. Only
// the whole 2 MiB pages inside a block are advised, so no byte outside it
// changes. QUATVIEW_HUGE_PAGES=0 turns it off (the benchmark compares both).
// Not built with the sanitizers, whose own operator new must stay in place.
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define QUATVIEW_SANITIZED_NEW 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define QUATVIEW_SANITIZED_NEW 1
#endif

#ifndef QUATVIEW_SANITIZED_NEW // (flags given by hand: the runtime's stays)
#include <sys/mman.h>

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kAdviseFrom = std::size_t(4) << 20;

bool enabled() {
  static std::atomic<int> state{-1}; // -1: not read yet
  int s = state.load(std::memory_order_relaxed);
  if (s < 0) {
    const char* env = std::getenv("QUATVIEW_HUGE_PAGES");
    s = env != nullptr && std::strcmp(env, "0") == 0 ? 0 : 1;
    state.store(s, std::memory_order_relaxed);
  }
  return s == 1;
}

void adviseHugePages(void* p, std::size_t size) {
  const auto begin = (reinterpret_cast<std::uintptr_t>(p) + kHugePage - 1) & ~(kHugePage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + size) & ~(kHugePage - 1);
  if (end > begin) {
    // Advice only: when the kernel has no huge pages (or THP is "never"),
    // it fails or does nothing and the block is used as it is.
    (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
}

} // namespace

void* operator new(std::size_t size) {
  if (size == 0) {
    size = 1;
  }
  for (;;) {
    if (void* p = std::malloc(size)) {
      if (size >= kAdviseFrom && enabled()) {
        adviseHugePages(p, size);
      }
      return p;
    }
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) {
      throw std::bad_alloc();
    }
    handler();
  }
}

#endif // QUATVIEW_SANITIZED_NEW
