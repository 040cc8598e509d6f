// The `fresnel` command end to end: runs the real executable.

#include <gtest/gtest.h>

#include <string>

#include "cli/cli_test_support.h"

namespace {

using Result = stokeslux::testing::CommandResult;
Result run(const std::string& args) {
  return stokeslux::testing::run_stokeslux(args);
}

TEST(FresnelCommand, OneAngle) {
  const Result r = run("fresnel --ior 1.5 --angle 60");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("R_s = 0.176571"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("R_p = 0.001802"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Brewster angle: 56.3099"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Mueller"), std::string::npos) << r.output;
}

TEST(FresnelCommand, TableOverAnglesIncludesBrewster) {
  const Result r = run("fresnel --ior 1.5");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("(Brewster)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("90.0000"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0.040000"), std::string::npos) << r.output;
}

TEST(FresnelCommand, Metal) {
  const Result r = run("fresnel --ior 0.96+6.69i --angle 45");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("metal"), std::string::npos) << r.output;
  // A metal has no Brewster angle, only the minimum of R_p: its table row says so.
  const Result t = run("fresnel --ior 0.96+6.69i");
  EXPECT_NE(t.output.find("(pseudo-Brewster)"), std::string::npos) << t.output;
  EXPECT_EQ(t.output.find("  (Brewster)"), std::string::npos) << t.output;
}

TEST(FresnelCommand, BadInputExitsWithStatusTwoAndAMessage) {
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"fresnel --ior 0", "positive real part"},
      {"fresnel --ior -1.5", "positive real part"},
      {"fresnel --ior 1.5+", "malformed"},
      {"fresnel --ior 0.96+6.69k", "malformed"},
      {"fresnel --ior abc", "malformed"},
      {"fresnel --ior 1.5-2i", "non-negative imaginary"},
      {"fresnel --ior 1.5 --angle 91", "outside 0..90"},
      {"fresnel --ior 1.5 --angle -1", "outside 0..90"},
      {"fresnel --ior 1.5 --angle ten", "not a number"},
      {"fresnel --ior 1.5 --angle nan", "not a number"},
      {"fresnel", "--ior"},
      {"fresnel --ior 1.5 --bogus", "bogus"},
      {"", "subcommand"},
  };
  for (const auto& c : cases) {
    const Result r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
  // Nothing is printed before the error.
  const Result r = run("fresnel --ior 1.5 --angle 95");
  EXPECT_EQ(r.output.rfind("stokeslux: error:", 0), 0u) << r.output;
}

}  // namespace
