#include "ooe/common/numbers.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

namespace ooe {
namespace {

TEST(Numbers, ParsesWholeTextOnly) {
  std::string why;
  double d = 0;
  EXPECT_TRUE(parseNumber("2.5", &d, &why));
  EXPECT_EQ(d, 2.5);
  EXPECT_TRUE(parseNumber("+1e3", &d, &why));
  EXPECT_EQ(d, 1000.0);
  EXPECT_TRUE(parseNumber("-.5", &d, &why));
  EXPECT_EQ(d, -0.5);
  for (const char* bad : {"", "+", "abc", "1.5x", " 1", "1 ", "0x10", "++1", "+-1", "1,5"}) {
    d = 7;
    EXPECT_FALSE(parseNumber(bad, &d, &why)) << bad;
    EXPECT_EQ(d, 7) << "changed on failure: " << bad;
  }
  EXPECT_FALSE(parseNumber("abc", &d, &why));
  EXPECT_EQ(why, "'abc' is not a number");
  EXPECT_FALSE(parseNumber("inf", &d, &why));
  EXPECT_EQ(why, "'inf' is not finite");
  EXPECT_FALSE(parseNumber("nan", &d, &why));
  EXPECT_EQ(why, "'nan' is not finite");
  EXPECT_FALSE(parseNumber("1e308000", &d, &why));
  EXPECT_EQ(why, "'1e308000' is out of range for a double");
  EXPECT_FALSE(parseNumber("1e-400", &d, &why));  // Underflow: not the number written.
  EXPECT_TRUE(parseNumber("1.7976931348623157e308", &d, &why));

  int i = 0;
  EXPECT_TRUE(parseNumber("-2147483648", &i, &why));
  EXPECT_EQ(i, std::numeric_limits<int>::min());
  EXPECT_FALSE(parseNumber("2147483648", &i, &why));
  EXPECT_EQ(why, "'2147483648' is out of range for a 32-bit integer");
  EXPECT_FALSE(parseNumber("2.0", &i, &why));
  EXPECT_EQ(why, "'2.0' is not an integer");
  int64_t l = 0;
  EXPECT_TRUE(parseNumber("9223372036854775807", &l, &why));
  EXPECT_FALSE(parseNumber("9223372036854775808", &l, &why));
  uint64_t u = 0;
  EXPECT_TRUE(parseNumber("18446744073709551615", &u, &why));
  EXPECT_EQ(u, std::numeric_limits<uint64_t>::max());
  EXPECT_FALSE(parseNumber("-1", &u, &why));
  EXPECT_EQ(why, "'-1' is negative");
  EXPECT_FALSE(parseNumber("18446744073709551616", &u, &why));
}

TEST(Numbers, DecodedNumbersAreCheckedBeforeConversion) {
  std::string why;
  int i = 5;
  EXPECT_TRUE(checkedNumber(20.0, &i, &why));
  EXPECT_EQ(i, 20);
  EXPECT_FALSE(checkedNumber(20.5, &i, &why));
  EXPECT_EQ(why, "20.5 is not a whole number");
  EXPECT_FALSE(checkedNumber(1e300, &i, &why));  // Undefined behaviour if converted.
  EXPECT_EQ(why, "1e+300 is out of range for a 32-bit integer");
  EXPECT_FALSE(checkedNumber(2147483648.0, &i, &why));
  EXPECT_TRUE(checkedNumber(-2147483648.0, &i, &why));
  EXPECT_EQ(i, std::numeric_limits<int>::min());
  EXPECT_FALSE(checkedNumber(std::numeric_limits<double>::quiet_NaN(), &i, &why));
  EXPECT_EQ(why, "nan is not finite");
  int64_t l = 0;
  EXPECT_FALSE(checkedNumber(9223372036854775808.0, &l, &why));  // 2^63.
  EXPECT_TRUE(checkedNumber(-9223372036854775808.0, &l, &why));
  double d = 0;
  EXPECT_FALSE(checkedNumber(std::numeric_limits<double>::infinity(), &d, &why));
  EXPECT_EQ(why, "inf is not finite");
  EXPECT_TRUE(numberInRange(0.5, 0.1, 1.0, &why));
  EXPECT_FALSE(numberInRange(1e308, 0.1, 1e6, &why));
  EXPECT_EQ(why, "must be in [0.1, 1e+06], got 1e+308");
  EXPECT_FALSE(numberInRange(std::numeric_limits<double>::quiet_NaN(), 0, 1, &why));
}

}  // namespace
}  // namespace ooe
