// The `fresnel` command end to end: runs the real executable.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace {

struct Result {
  int status;
  std::string output;  // stdout and stderr together
};

Result run(const std::string& args) {
  const std::string cmd = std::string(STOKESLUX_EXE) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe.get()))
    out.append(buf.data(), n);
  const int raw = pclose(pipe.release());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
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
}

}  // namespace
