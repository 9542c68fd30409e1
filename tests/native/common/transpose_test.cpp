// transposeFloats against the definition, on shapes around and across the tile size, and
// twice gives back the input.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "common/transpose.h"

namespace cagedeform {
namespace {

TEST(TransposeFloats, MatchesTheDefinitionOnEveryShape) {
  for (int rows : {0, 1, 3, 31, 32, 33, 70}) {
    for (int cols : {0, 1, 5, 32, 64, 97}) {
      std::vector<float> in(static_cast<size_t>(rows) * cols), out(in.size(), -1.0f);
      for (size_t i = 0; i < in.size(); ++i) in[i] = static_cast<float>(i) * 0.5f + 1.0f;
      transposeFloats(in.data(), rows, cols, out.data());
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
          ASSERT_EQ(out[static_cast<size_t>(c) * rows + r], in[static_cast<size_t>(r) * cols + c]) << rows << "x" << cols;
      std::vector<float> back(in.size(), -1.0f);
      transposeFloats(out.data(), cols, rows, back.data());
      EXPECT_EQ(back, in) << rows << "x" << cols;
    }
  }
}

TEST(TransposeFloats, ReadsRowsAStrideApartAndNothingBetweenThem) {
  for (int rows : {1, 4, 33, 70}) {
    for (int cols : {1, 5, 64, 97}) {
      for (int pad : {1, 16, 19}) {
        const int stride = cols + pad;
        // The gaps hold NaN: read by mistake, they would fail the comparison.
        std::vector<float> in(static_cast<size_t>(rows) * stride, std::numeric_limits<float>::quiet_NaN());
        for (int r = 0; r < rows; ++r)
          for (int c = 0; c < cols; ++c) in[static_cast<size_t>(r) * stride + c] = static_cast<float>(r * 1000 + c);
        std::vector<float> out(static_cast<size_t>(rows) * cols, -1.0f);
        transposeFloats(in.data(), rows, cols, out.data(), stride);
        for (int r = 0; r < rows; ++r)
          for (int c = 0; c < cols; ++c)
            ASSERT_EQ(out[static_cast<size_t>(c) * rows + r], static_cast<float>(r * 1000 + c)) << rows << "x" << cols << " stride " << stride;
      }
    }
  }
}

TEST(TransposeFloats, WritesNothingForAStrideBelowTheColumns) {
  std::vector<float> in = {1, 2, 3, 4, 5, 6}, out = {7, 7, 7, 7, 7, 7};
  transposeFloats(in.data(), 2, 3, out.data(), 2);
  EXPECT_EQ(out, (std::vector<float>{7, 7, 7, 7, 7, 7}));
}

TEST(TransposeFloats, WritesNothingForEmptyOrNegativeCounts) {
  std::vector<float> in = {1, 2, 3}, out = {7, 7, 7};
  transposeFloats(in.data(), 0, 3, out.data());
  transposeFloats(in.data(), 3, -1, out.data());
  EXPECT_EQ(out, (std::vector<float>{7, 7, 7}));
}

}  // namespace
}  // namespace cagedeform
