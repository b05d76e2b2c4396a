// The open-addressing voxel map against std::unordered_map as the oracle, on seeded random keys.
#include "tensegrone/core/flat_index_map.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <unordered_map>

#include "tensegrone/core/random.hpp"

namespace tensegrone {
namespace {

/// Interleaved insertions, overwrites and lookups of keys drawn by `draw`, checked against the
/// oracle after every step; growth from the smallest table through many rehashes.
template <class Draw>
void checkAgainstOracle(Rng& rng, Draw draw, int steps) {
  FlatIndexMap<double> map(1);
  std::unordered_map<std::size_t, double> oracle;
  for (int s = 0; s < steps; ++s) {
    const std::size_t key = draw();
    const double value = rng.uniform01();
    switch (rng.uniformInt(3)) {
      case 0: {  // insert unless present
        const auto [got, inserted] = map.tryEmplace(key, value);
        const auto [it, oracleInserted] = oracle.try_emplace(key, value);
        ASSERT_EQ(inserted, oracleInserted) << "step " << s;
        ASSERT_EQ(*got, it->second) << "step " << s;
        break;
      }
      case 1:  // insert or overwrite
        map[key] = value;
        oracle[key] = value;
        break;
      default: {  // look up only
        const double* got = map.find(key);
        const auto it = oracle.find(key);
        ASSERT_EQ(got != nullptr, it != oracle.end()) << "step " << s;
        if (got) {
          ASSERT_EQ(*got, it->second) << "step " << s;
        }
      }
    }
    ASSERT_EQ(map.size(), oracle.size()) << "step " << s;
  }
  for (const auto& [key, value] : oracle) {
    const double* got = map.find(key);
    ASSERT_NE(got, nullptr);
    EXPECT_EQ(*got, value);
  }
}

TEST(FlatIndexMap, MatchesUnorderedMapOnDenseKeys) {
  Rng rng(7);
  // Few distinct keys: most steps hit a present key.
  checkAgainstOracle(
      rng, [&] { return static_cast<std::size_t>(rng.uniformInt(3000)); }, 20000);
}

TEST(FlatIndexMap, MatchesUnorderedMapOnPackedVoxelKeys) {
  Rng rng(11);
  // 21 bits per axis as the lazy distance field packs them, voxels of a thin box around a line
  // (keys that differ in the high bits only, the case a weak hash would cluster).
  auto draw = [&] {
    const auto axis = [&](std::uint64_t n) {
      return static_cast<std::size_t>(rng.uniformInt(n) + (1u << 20)) & 0x1fffff;
    };
    const std::size_t z = axis(8), y = axis(8), x = axis(400);  // in this order: reproducible
    return (z << 42) | (y << 21) | x;
  };
  checkAgainstOracle(rng, draw, 20000);
}

TEST(FlatIndexMap, MatchesUnorderedMapOnWideKeys) {
  Rng rng(13);
  // Any key but the empty mark: mostly absent lookups.
  auto draw = [&] {
    return static_cast<std::size_t>(rng.uniformInt(std::numeric_limits<std::uint64_t>::max()));
  };
  checkAgainstOracle(rng, draw, 20000);
}

}  // namespace
}  // namespace tensegrone
