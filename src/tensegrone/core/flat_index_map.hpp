#pragma once
// A map from voxel index to a value with open addressing (linear probing, a power-of-two table at
// most half full). The aerial A* state, its free-voxel cache and the lazy distance field hold only
// the few thousand voxels a leg touches; std::unordered_map's node per entry made their lookups
// most of those planners' time. Looked up, never iterated: its order decides nothing.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace tensegrone {

/// Keys are any std::size_t but SIZE_MAX (the empty slot's mark).
template <class T>
class FlatIndexMap {
 public:
  explicit FlatIndexMap(std::size_t expected = 1024) { rehash(capacityFor(expected)); }

  /// The value of `key`, nullptr when absent. Valid until the next insertion.
  T* find(std::size_t key) {
    std::size_t i = slot(key);
    while (keys_[i] != kEmpty) {
      if (keys_[i] == key) return &values_[i];
      i = (i + 1) & mask_;
    }
    return nullptr;
  }
  const T* find(std::size_t key) const { return const_cast<FlatIndexMap*>(this)->find(key); }

  /// The value of `key`, inserted as `init` when absent (second: whether it was). Valid until the
  /// next insertion.
  std::pair<T*, bool> tryEmplace(std::size_t key, const T& init) {
    if (2 * (size_ + 1) > keys_.size()) rehash(2 * keys_.size());
    std::size_t i = slot(key);
    while (keys_[i] != kEmpty) {
      if (keys_[i] == key) return {&values_[i], false};
      i = (i + 1) & mask_;
    }
    keys_[i] = key;
    values_[i] = init;
    ++size_;
    return {&values_[i], true};
  }
  T& operator[](std::size_t key) { return *tryEmplace(key, T{}).first; }
  std::size_t size() const { return size_; }

 private:
  static constexpr std::size_t kEmpty = std::numeric_limits<std::size_t>::max();
  static std::size_t capacityFor(std::size_t n) {
    std::size_t c = 16;
    while (c < 2 * n) c *= 2;
    return c;
  }
  std::size_t slot(std::size_t key) const {
    return static_cast<std::size_t>((static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ull) >>
                                    shift_);
  }
  void rehash(std::size_t capacity) {
    std::vector<std::size_t> keys(capacity, kEmpty);
    std::vector<T> values(capacity);
    keys.swap(keys_);
    values.swap(values_);
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    size_ = 0;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] != kEmpty) tryEmplace(keys[i], values[i]);
  }
  std::vector<std::size_t> keys_;
  std::vector<T> values_;
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 64;
};

}  // namespace tensegrone
