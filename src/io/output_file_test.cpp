// Outputs appear whole or not at all, and files that belong together all or none.

#include "io/output_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace stokeslux {
namespace {

namespace fs = std::filesystem;

TEST(OutputFile, FilesThatBelongTogetherAreWrittenAllOrNone) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_output_files";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string a = (dir / "a.md").string(), b = (dir / "b.csv").string();
  write_files_atomically({{a, "A"}, {b, "B"}});
  std::ifstream in(b);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "B");
  EXPECT_TRUE(fs::exists(a));
  // The second cannot be written: the first is not written either, and no temporary stays.
  const std::string c = (dir / "c.md").string(), bad = (dir / "missing" / "d.csv").string();
  EXPECT_THROW(write_files_atomically({{c, "C"}, {bad, "D"}}), OutputError);
  EXPECT_FALSE(fs::exists(c));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir))
    files += e.is_regular_file();
  EXPECT_EQ(files, 2u);  // a.md and b.csv
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stokeslux
