// SPDX-License-Identifier: BSD-3-Clause
#include "mesh/PointIds.h"

namespace qv {

PointIds::PointIds(std::size_t expected) {
  std::size_t cap = 16;
  while (cap < 2 * expected) {
    cap <<= 1;
  }
  table_.assign(cap, Slot{{0, 0, 0}, 0});
}

std::size_t PointIds::hash(const std::uint32_t key[3]) {
  std::uint64_t h = (key[0] * 0x9e3779b97f4a7c15ull) ^ (key[1] * 0xc2b2ae3d27d4eb4full) ^
                    (key[2] * 0x165667b19e3779f9ull);
  return static_cast<std::size_t>(h ^ (h >> 29));
}

std::uint32_t PointIds::id(const std::uint32_t key[3]) {
  if (2 * (size_ + 1) > table_.size()) {
    grow(); // at most half full: short probes
  }
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
    Slot& s = table_[i];
    if (s.id == 0) {
      s = Slot{{key[0], key[1], key[2]}, static_cast<std::uint32_t>(++size_)};
      return s.id - 1;
    }
    if (s.key[0] == key[0] && s.key[1] == key[1] && s.key[2] == key[2]) {
      return s.id - 1;
    }
  }
}

void PointIds::grow() {
  std::vector<Slot> old(2 * table_.size(), Slot{{0, 0, 0}, 0});
  old.swap(table_);
  const std::size_t mask = table_.size() - 1;
  for (const Slot& s : old) {
    if (s.id != 0) {
      std::size_t i = hash(s.key) & mask;
      while (table_[i].id != 0) {
        i = (i + 1) & mask;
      }
      table_[i] = s;
    }
  }
}

} // namespace qv
