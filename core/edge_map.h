#pragma once
/// A flat open-addressing hash map from directed point pairs to 32-bit values:
/// no node allocation per edge, backward-shift deletion (no tombstones).
#include <cstdint>
#include <vector>

#include "core/huge_pages.h"

namespace sdmesh::detail {

/// Key of the directed edge a -> b.
inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

/// Hash map uint64 -> uint32 with linear probing; the key ~0 is reserved.
class EdgeMap {
 public:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};

  /// Prepares for about expected entries.
  explicit EdgeMap(std::size_t expected = 16) { rehash(capacity_for(expected)); }

  /// The value stored for key, or kNone.
  std::uint32_t find(std::uint64_t key) const {
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (entries_[i].key == key) return entries_[i].value;
      if (entries_[i].key == kEmpty) return kNone;
    }
  }

  /// Inserts or overwrites key.
  void insert(std::uint64_t key, std::uint32_t value) {
    if ((size_ + 1) * 2 > entries_.size()) rehash(entries_.size() * 2);
    std::size_t i = slot(key);
    for (; entries_[i].key != kEmpty; i = (i + 1) & mask_) {
      if (entries_[i].key == key) {
        entries_[i].value = value;
        return;
      }
    }
    entries_[i] = {key, value};
    ++size_;
  }

  /// Removes key; returns whether it was present.
  bool erase(std::uint64_t key) {
    std::size_t i = slot(key);
    for (; entries_[i].key != key; i = (i + 1) & mask_) {
      if (entries_[i].key == kEmpty) return false;
    }
    // Backward-shift: move later entries of the probe run into the hole.
    std::size_t hole = i;
    for (std::size_t j = (i + 1) & mask_; entries_[j].key != kEmpty; j = (j + 1) & mask_) {
      const std::size_t home = slot(entries_[j].key);
      // Entry j may move to hole if hole lies cyclically in [home, j).
      const bool movable = hole <= j ? (home <= hole || home > j) : (home <= hole && home > j);
      if (movable) {
        entries_[hole] = entries_[j];
        hole = j;
      }
    }
    entries_[hole].key = kEmpty;
    --size_;
    return true;
  }

  std::size_t size() const { return size_; }

 private:
  static std::size_t capacity_for(std::size_t n) {
    std::size_t c = 16;
    while (c < n * 2) c *= 2;
    return c;
  }
  std::size_t slot(std::uint64_t key) const {
    key ^= key >> 29;
    key *= 0xbf58476d1ce4e5b9ULL;
    key ^= key >> 32;
    return static_cast<std::size_t>(key) & mask_;
  }
  void rehash(std::size_t capacity) {
    std::vector<Entry> old;
    assign_huge(old, capacity, Entry{});
    old.swap(entries_);
    mask_ = capacity - 1;
    size_ = 0;
    for (const Entry& e : old)
      if (e.key != kEmpty) insert(e.key, e.value);
  }

  // A key beside its value: a lookup that hits reads one cache line, not two.
  struct Entry {
    std::uint64_t key = kEmpty;
    std::uint32_t value = 0;
  };
  std::vector<Entry> entries_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace sdmesh::detail
