// Decoding of libFuzzer bytes into small meshes, shared by the fuzz targets. Every read past
// the end yields zeros, so any byte string is a valid input. Coordinates come in three
// encodings chosen by the input itself: raw doubles (NaN, Inf, denormals, 1e300 all reachable),
// a coarse lattice (so points land exactly on vertices, edges and planes), and the lattice
// scaled by 10^k (tiny and huge cages).
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

namespace cagedeform::fuzz {

class FuzzInput {
 public:
  FuzzInput(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  int32_t int32() {
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= static_cast<uint32_t>(byte()) << (8 * k);
    return static_cast<int32_t>(v);
  }

  double rawDouble() {
    uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits |= static_cast<uint64_t>(byte()) << (8 * k);
    double x;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  }

  // encoding 0: raw double; 1: lattice (int8 / 4); 2: lattice times `scale`.
  double coordinate(int encoding, double scale) {
    if (encoding == 0) return rawDouble();
    const double lattice = static_cast<int8_t>(byte()) / 4.0;
    return encoding == 1 ? lattice : lattice * scale;
  }

  // An index into [0, n), or now and then one just outside or far outside it.
  int32_t index(int encoding, int n) {
    if (encoding == 0) return int32();
    const uint8_t b = byte();
    switch (b) {
      case 255: return -1;
      case 254: return n;
      case 253: return std::numeric_limits<int32_t>::max();
      case 252: return std::numeric_limits<int32_t>::min();
      default: return n > 0 ? b % n : b;
    }
  }

  bool exhausted() const { return pos_ >= size_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

// 10^k for k in [-12, 12]: cage scales from 1e-12 to 1e12.
inline double decodeScale(uint8_t b) { return std::pow(10.0, static_cast<int>(b % 25) - 12); }

// Stops the fuzzer with a message: libFuzzer records the input as a crash.
[[noreturn]] inline void fail(const char* what, double value = 0.0) {
  std::fprintf(stderr, "fuzz check failed: %s (%.17g)\n", what, value);
  std::abort();
}

inline void require(bool ok, const char* what, double value = 0.0) {
  if (!ok) fail(what, value);
}

}  // namespace cagedeform::fuzz
