// The compact store's 16-bit float: decoding against the format's definition for every code,
// encoding against an exhaustive nearest-code search, the documented error bound, and the
// array conversions against the one-value ones.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "mvc/float16_weights.h"

namespace cagedeform {
namespace {

// (−1)^s · 2^(e − 25) · (1 + m/1024), from the header's definition.
double definedValue(uint16_t code) {
  const int s = code >> 15, e = (code >> 10) & 31, m = code & 1023;
  const double magnitude = std::ldexp(1.0 + m / 1024.0, e - 25);
  return s ? -magnitude : magnitude;
}

TEST(Float16Weights, DecodesEveryCodeExactly) {
  for (uint32_t code = 0; code < 65536; ++code)
    ASSERT_EQ(static_cast<double>(weight16ToFloat(static_cast<uint16_t>(code))), definedValue(static_cast<uint16_t>(code)))
        << std::hex << code;
}

TEST(Float16Weights, EveryCodeRoundTrips) {
  for (uint32_t code = 0; code < 65536; ++code)
    ASSERT_EQ(floatToWeight16(weight16ToFloat(static_cast<uint16_t>(code))), code) << std::hex << code;
}

// The nearest code to f by search over all positive codes (ties to the even code); the sign
// is f's, so ±0 become ±2^-25.
uint16_t nearestCode(float f) {
  const double x = std::abs(static_cast<double>(f));
  uint16_t best = 0;
  double bestError = INFINITY;
  for (uint32_t code = 0; code < 0x8000; ++code) {
    const double error = std::abs(definedValue(static_cast<uint16_t>(code)) - x);
    if (error < bestError || (error == bestError && (code & 1) == 0)) best = static_cast<uint16_t>(code), bestError = error;
  }
  return static_cast<uint16_t>(best | (std::signbit(f) ? 0x8000 : 0));
}

TEST(Float16Weights, EncodesToTheNearestCodeTiesToEvenSeed5) {
  std::mt19937 rng(5);
  std::vector<float> values = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 127.9375f, 127.96f, 127.97f, 128.0f, 1e9f, -1e9f,
                               std::ldexp(1.0f, -25), std::ldexp(0.75f, -25), std::ldexp(1.0f, -40), 1e-30f,
                               0.1f, 1.0f / 3.0f, -0.002f, 3e-5f};
  // Exact midpoints between neighbouring codes: the tie rule decides.
  for (uint16_t code : {0x0000, 0x0001, 0x03ff, 0x0400, 0x3555, 0x6400, 0x6401, 0x7ffe})
    values.push_back(static_cast<float>(0.5 * (definedValue(code) + definedValue(code + 1))));
  std::uniform_real_distribution<float> exponent(-30.0f, 8.0f), mantissa(1.0f, 2.0f);
  for (int i = 0; i < 3000; ++i) values.push_back((i % 2 ? -1.0f : 1.0f) * std::ldexp(mantissa(rng), static_cast<int>(exponent(rng))));
  for (float f : values) {
    const uint16_t expected = std::isfinite(f) ? nearestCode(f) : (f > 0 ? 0x7fff : 0xffff);
    ASSERT_EQ(floatToWeight16(f), expected) << f;
  }
  EXPECT_EQ(floatToWeight16(INFINITY), 0x7fff);
  EXPECT_EQ(floatToWeight16(-INFINITY), 0xffff);
}

TEST(Float16Weights, ErrorIsWithinTheDocumentedBoundSeed6) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> unit(-1.5f, 1.5f);
  for (int i = 0; i < 300000; ++i) {
    const float w = i % 3 == 0 ? unit(rng) : unit(rng) * std::ldexp(1.0f, -static_cast<int>(rng() % 32));
    const double error = std::abs(static_cast<double>(weight16ToFloat(floatToWeight16(w))) - w);
    ASSERT_LE(error, std::max(std::ldexp(std::abs(static_cast<double>(w)), -11), std::ldexp(1.0, -25))) << w;
  }
}

TEST(Float16Weights, ArrayConversionsMatchTheOneValueFunctionsSeed7) {
  std::mt19937 rng(7);
  std::normal_distribution<float> normal(0.0f, 0.3f);
  for (size_t count : {0u, 1u, 3u, 4u, 5u, 1027u}) {
    std::vector<float> in(count);
    for (float& f : in) f = normal(rng);
    std::vector<uint16_t> codes(count + 1, 0xabcd);
    floatsToWeights16(in.data(), count, codes.data());
    EXPECT_EQ(codes[count], 0xabcd) << "wrote past the end";
    std::vector<float> back(count);
    weights16ToFloats(codes.data(), count, back.data());
    for (size_t i = 0; i < count; ++i) {
      ASSERT_EQ(codes[i], floatToWeight16(in[i])) << i;
      ASSERT_EQ(back[i], weight16ToFloat(codes[i])) << i;
    }
  }
}

}  // namespace
}  // namespace cagedeform
