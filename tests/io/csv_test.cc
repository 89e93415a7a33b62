// The numbers of the output files (src/io/csv.h, docs/method.md section 9):
// AppendExact and Exact against printf's "%.17g".
#include "ifd/io/csv.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace ifd {
namespace csv_test {
namespace {

// The files' numbers are printf's "%.17g" (docs/method.md section 9): the
// faster std::to_chars writes the same characters, checked against
// snprintf on doubles of every kind (random bit patterns: normal,
// subnormal, both zeros, infinities, NaNs; and round values) - and they
// read back exactly.
TEST(AppendExactTest, WritesWhatPrintfWrites) {
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                1e-300,
                                1e300,
                                6.0,
                                1e16,
                                1e17,
                                123.5,
                                4.9e-324,
                                2.2250738585072014e-308};
  values.push_back(std::numeric_limits<double>::infinity());
  values.push_back(-std::numeric_limits<double>::infinity());
  values.push_back(std::numeric_limits<double>::quiet_NaN());
  uint64_t bits = 0x9E3779B97F4A7C15ull;
  for (int k = 0; k < 20000; ++k) {
    bits ^= bits << 13, bits ^= bits >> 7, bits ^= bits << 17;  // xorshift
    double v;
    std::memcpy(&v, &bits, sizeof(v));
    values.push_back(v);
  }
  for (double v : values) {
    char expected[40];
    std::snprintf(expected, sizeof(expected), "%.17g", v);
    std::string text = "x";
    AppendExact(v, &text, true);
    ASSERT_EQ(text, std::string("x,") + expected);
    ASSERT_EQ(Exact(v), expected);
    if (std::isfinite(v)) {
      ASSERT_EQ(std::strtod(expected, nullptr), v) << expected;
    }
  }
}

}  // namespace
}  // namespace csv_test
}  // namespace ifd
