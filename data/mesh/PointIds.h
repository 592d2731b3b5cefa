// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Numbers points by exact bit pattern in order of first appearance, as STL
// corners are merged into shared vertices (OpenMesh's STL reader numbers them
// the same way). An open-addressing table: std::unordered_map spent more time
// allocating its nodes than the rest of the STL load together.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace qv {

class PointIds {
public:
  // `expected`: a guess of the number of distinct points (the table grows).
  explicit PointIds(std::size_t expected);

  // The id of the point with these bits (x, y, z as float bit patterns; the
  // caller makes -0 into +0 first), a new one if not seen before.
  std::uint32_t id(const std::uint32_t key[3]);
  std::size_t size() const { return size_; }

  // Asks the cache for the slot id(key) will look at first. A merge that
  // calls this some points ahead waits for memory far less: the table is
  // bigger than the cache and each point's slot is anywhere in it.
  void prefetch(const std::uint32_t key[3]) const {
    __builtin_prefetch(table_.data() + (hash(key) & (table_.size() - 1)));
  }

private:
  struct Slot {
    std::uint32_t key[3];
    std::uint32_t id; // 0: empty, else id + 1
  };
  static std::size_t hash(const std::uint32_t key[3]);
  void grow();

  std::vector<Slot> table_;
  std::size_t size_ = 0;
};

} // namespace qv
