// Bad photometric files: a message naming the file and line, never a crash.

#include "io/photometric_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/yaml_reader.h"

namespace stokeslux {
namespace {

namespace fs = std::filesystem;

const char* kGoodIes =
    "IESNA:LM-63-1995\n[TEST] test\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 45 90\n0\n"
    "100 80 0\n";

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("stokeslux_photometric_" + name);
  std::ofstream(p) << text;
  return p.string();
}

void expect_error(const std::string& name, const std::string& text, const std::string& where,
                  const std::string& what) {
  const std::string path = write(name, text);
  try {
    read_photometric_file(path);
    ADD_FAILURE() << name << ": no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + where, 0), 0u) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

TEST(PhotometricFile, ReadsAGoodIesFile) {
  const auto p = read_photometric_file(write("good.ies", kGoodIes));
  EXPECT_NEAR(p->intensity(Vec3{0, 0, -1}), 100, 1e-12);
  EXPECT_NEAR(p->intensity(normalize(Vec3{1, 0, -1})), 80, 1e-9);
  EXPECT_EQ(p->intensity(Vec3{0, 0, 1}), 0);
  EXPECT_GT(p->flux(), 0);
}

TEST(PhotometricFile, BadIesFiles) {
  std::string s = kGoodIes;
  expect_error("truncated.ies", s.substr(0, s.size() - 6), ":8:", "truncated");
  expect_error("negative.ies", std::string(kGoodIes).replace(s.find("100 80 0"), 8, "100 -8 0"),
               ":8:", "must not be negative");
  expect_error("nan.ies", std::string(kGoodIes).replace(s.find("100 80 0"), 8, "100 nan 0"),
               ":8:", "finite");
  expect_error("text.ies", std::string(kGoodIes).replace(s.find("0 45 90"), 7, "0 45 x"),
               ":6:", "got 'x'");
  expect_error("huge.ies",
               std::string(kGoodIes).replace(s.find("1 1000 1 3 1"), 12, "1 1000 1 1000000000 1"),
               ":4:", "number of vertical angles");
  expect_error("typeb.ies", std::string(kGoodIes).replace(s.find("1 1 2 0 0 0"), 11, "1 2 2 0 0 0"),
               ":4:", "type B");
  expect_error("order.ies", std::string(kGoodIes).replace(s.find("0 45 90"), 7, "0 90 45"),
               ":6:", "must increase");
  expect_error("notilt.ies", "IESNA:LM-63-2002\n[TEST] x\n", ":2:", "no TILT");
}

TEST(PhotometricFile, BadEulumdatFiles) {
  expect_error("short.ldt", "company\n1\n1\n24\n", ":4:", "truncated");
  expect_error("sym.ldt", "company\n1\n7\n24\n15\n37\n", ":3:", "symmetry indicator");
  expect_error("huge.ldt", "company\n1\n1\n24\n15\n1e9\n", ":6:", "number of intensities");
}

TEST(PhotometricFile, UnknownExtensionAndMissingFile) {
  expect_error("lamp.txt", kGoodIes, ":", "unknown photometric file type");
  EXPECT_THROW(read_photometric_file("/nonexistent/lamp.ies"), InputError);
}

}  // namespace
}  // namespace stokeslux
