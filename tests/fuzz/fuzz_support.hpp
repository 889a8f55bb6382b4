#pragma once
// What the fuzz targets share: an invariant check that libFuzzer reports as a crash, and a reader
// that turns the input bytes into decisions, front to back (so that hand-written seeds are easy).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

/// A broken invariant: says which, then traps (libFuzzer writes the input as a crash artifact).
#define FUZZ_CHECK(condition, what)                                                         \
  do {                                                                                      \
    if (!(condition)) {                                                                     \
      std::fprintf(stderr, "fuzz invariant violated: %s [%s] at %s:%d\n", what, #condition, \
                   __FILE__, __LINE__);                                                     \
      __builtin_trap();                                                                     \
    }                                                                                       \
  } while (0)

namespace trustalloc::fuzz {

/// The input, consumed front to back. Past its end every read gives 0.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : p_(data), left_(size) {}

  bool empty() const { return left_ == 0; }
  std::size_t left() const { return left_; }

  std::uint8_t byte() {
    if (left_ == 0) return 0;
    --left_;
    return *p_++;
  }
  template <typename T>
  T raw() {  // sizeof(T) bytes as they are (zeros past the end)
    unsigned char b[sizeof(T)] = {};
    for (auto& c : b) c = byte();
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  bool flag() { return byte() & 1; }

  /// Mostly numbers in [0, 1]; sometimes one of the values that break arithmetic.
  double value() {
    const std::uint8_t b = byte();
    if (b < 160) return b / 159.0;
    constexpr double inf = std::numeric_limits<double>::infinity();
    constexpr double special[] = {0.0,
                                  -0.0,
                                  1.0,
                                  -1.0,
                                  2.0,
                                  1e308,
                                  -1e308,
                                  4.9e-324,
                                  1e-300,
                                  std::numeric_limits<double>::max(),
                                  std::numeric_limits<double>::lowest(),
                                  std::numeric_limits<double>::quiet_NaN(),
                                  inf,
                                  -inf,
                                  1e15,
                                  0.5 + 1e-12};
    constexpr unsigned kSpecial = sizeof(special) / sizeof(special[0]);
    const unsigned k = b - 160u;
    if (k < kSpecial) return special[k];
    if (k < 2 * kSpecial) return -special[k - kSpecial];
    return raw<double>();  // any bit pattern
  }

 private:
  const std::uint8_t* p_;
  std::size_t left_;
};

}  // namespace trustalloc::fuzz
