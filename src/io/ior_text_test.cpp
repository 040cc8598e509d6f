#include "io/ior_text.h"

#include <gtest/gtest.h>

namespace stokeslux {
namespace {

TEST(IorText, RealAndComplexForms) {
  EXPECT_EQ(parse_ior("1.5").value, Complex(1.5, 0));
  EXPECT_EQ(parse_ior(" 1.5 ").value, Complex(1.5, 0));
  EXPECT_EQ(parse_ior("0.96+6.69i").value, Complex(0.96, 6.69));
  EXPECT_EQ(parse_ior("0.96+6.69j").value, Complex(0.96, 6.69));
  EXPECT_EQ(parse_ior("1.5e0+2e-1i").value, Complex(1.5, 0.2));
  EXPECT_EQ(parse_ior("1.5-0i").value, Complex(1.5, 0));
  EXPECT_TRUE(parse_ior("0.96+6.69i").error.empty());
}

TEST(IorText, MalformedTextIsRefused) {
  for (const char* bad : {"", "abc", "1.5x", "1.5+", "1.5+i", "1.5+2", "1.5+2k", "1.5++2i", "1..5",
                          "+", "1.5+2i3", "1e400"})
    EXPECT_NE(parse_ior(bad).error.find("malformed"), std::string::npos) << bad;
}

TEST(IorText, UnphysicalIndicesAreRefused) {
  EXPECT_FALSE(parse_ior("0").error.empty());
  EXPECT_FALSE(parse_ior("-1.5").error.empty());
  EXPECT_FALSE(parse_ior("1.5-2i").error.empty());
  EXPECT_FALSE(parse_ior("nan").error.empty());
  EXPECT_FALSE(parse_ior("inf").error.empty());
  EXPECT_TRUE(check_ior(Complex(1.5, 0)).empty());
}

}  // namespace
}  // namespace stokeslux
