// base::decimal: the shortest decimal that reads back as the same double.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "base/decimal.hpp"

namespace meshspline::base {
namespace {

double read_back(const std::string& text) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  EXPECT_EQ(error, std::errc()) << text;
  EXPECT_EQ(end, text.data() + text.size()) << text;
  return value;
}

TEST(Decimal, NamesWhatSixDecimalsHide) {
  EXPECT_EQ(decimal(1 + std::numeric_limits<double>::epsilon()), "1.0000000000000002");
  EXPECT_EQ(decimal(-1e-9), "-1e-09");
  EXPECT_EQ(decimal(0.1), "0.1");
  EXPECT_EQ(decimal(-0.0), "-0");
  EXPECT_EQ(decimal(2.0), "2");
}

TEST(Decimal, ReadsBackBitForBit) {
  const std::vector<double> values = {std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::min(),
                                      std::numeric_limits<double>::max(),
                                      -std::numeric_limits<double>::max(),
                                      1.0 / 3.0,
                                      std::nextafter(1.0, 0.0),
                                      6.02214076e23,
                                      -123456789.123456789};
  for (const double value : values) {
    EXPECT_EQ(read_back(decimal(value)), value) << decimal(value);
  }
}

TEST(Decimal, NamesNonFiniteValues) {
  EXPECT_EQ(decimal(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(decimal(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(decimal(std::numeric_limits<double>::quiet_NaN()), "nan");
}

}  // namespace
}  // namespace meshspline::base
