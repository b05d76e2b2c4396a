#pragma once
// Seeded random streams with our own distributions: the standard library's distributions are
// implementation-defined, and the same seed must give the same plan on every build.
#include <cstdint>
#include <vector>

namespace tensegrone {

/// xoshiro256** seeded through SplitMix64 (public-domain algorithms by Vigna and Blackman).
class Rng {
 public:
  /// A stream is a seed plus a stream number, so stages draw independently of each other.
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0);

  std::uint64_t next();
  /// Uniform in [0, 1), 53 random bits.
  double uniform01();
  /// Uniform in [a, b).
  double uniform(double a, double b);
  /// Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t uniformInt(std::uint64_t n);
  /// Standard normal, by the Marsaglia polar method.
  double normal();
  /// Fisher–Yates shuffle of indices.
  template <typename T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) {
      std::size_t j = static_cast<std::size_t>(uniformInt(i));
      std::swap(v[i - 1], v[j]);
    }
  }

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace tensegrone
