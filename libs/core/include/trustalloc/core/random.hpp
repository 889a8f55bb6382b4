#pragma once
/// Seeded randomness with the same draws on every platform (std distributions differ between
/// standard libraries; the engine does not).

#include <cstdint>
#include <random>

namespace trustalloc {

/// A seeded generator; every random choice in the core takes one by reference.
class Rng {
 public:
  /// A generator whose draws are fixed by `seed`.
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform on [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform on [0, n).
  std::size_t index(std::size_t n) {
    return static_cast<std::size_t>(uniform() * static_cast<double>(n)) % n;
  }
  /// Standard normal (Box–Muller; no cached second value, so draws stay aligned per call).
  double normal();

  /// A well-mixed seed for the `stream`-th independent sub-generator of `seed` (splitmix64).
  static std::uint64_t derive(std::uint64_t seed, std::uint64_t stream);

 private:
  std::mt19937_64 engine_;
};

}  // namespace trustalloc
