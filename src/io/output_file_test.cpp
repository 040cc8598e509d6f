// Outputs appear whole or not at all, and files that belong together all or none.

#include "io/output_file.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace stokeslux {
namespace {

namespace fs = std::filesystem;

TEST(OutputFile, FilesThatBelongTogetherAreWrittenAllOrNone) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_output_files";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string a = (dir / "a.md").string(), b = (dir / "b.csv").string();
  {
    StagedFiles staged(dir.string());
    staged.write("a.md", "A");
    staged.write("b.csv", "B");
    staged.commit();
  }
  std::ifstream in(b);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "B");
  EXPECT_TRUE(fs::exists(a));
  // The second cannot be written: the first is not written either, and no temporary stays.
  const std::string c = (dir / "c.md").string();
  const auto both = [&] {
    StagedFiles staged(dir.string());
    staged.write("c.md", "C");
    staged.write("d.csv", [](std::ostream& out) { out.setstate(std::ios::badbit); });
    staged.commit();
  };
  EXPECT_THROW(both(), OutputError);
  EXPECT_FALSE(fs::exists(c));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir))
    files += e.is_regular_file();
  EXPECT_EQ(files, 2u);  // a.md and b.csv
  fs::remove_all(dir);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("stokeslux_output_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(OutputFile, TemporaryFilesAreNewPrivateAndRandomlyNamed) {
  const fs::path dir = fresh_folder("private");
  std::set<std::string> names;
  for (int i = 0; i < 20; ++i) {
    const PrivateFile f = create_private_file(dir.string(), "shown");
    struct stat st;
    ASSERT_EQ(::fstat(f.fd, &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    EXPECT_TRUE(S_ISREG(st.st_mode));
    EXPECT_EQ(fs::path(f.path).parent_path(), dir);
    EXPECT_EQ(fs::path(f.path).filename().string().rfind(".stokeslux-tmp-", 0), 0u) << f.path;
    names.insert(f.path);
    ::close(f.fd);
  }
  EXPECT_EQ(names.size(), 20u);
  fs::remove_all(dir);
}

TEST(OutputFile, AnOutputThatIsALinkIsReplacedNotWrittenThrough) {
  const fs::path dir = fresh_folder("link");
  std::ofstream(dir / "victim") << "precious";
  fs::create_symlink(dir / "victim", dir / "out.json");
  write_file_atomically((dir / "out.json").string(), "results");
  EXPECT_EQ(read_text(dir / "victim"), "precious");
  EXPECT_FALSE(fs::is_symlink(dir / "out.json"));
  EXPECT_EQ(read_text(dir / "out.json"), "results");
  // The mode a file the user makes gets, not the temporary's 0600.
  EXPECT_EQ(static_cast<unsigned>(fs::status(dir / "out.json").permissions()) & 0777,
            output_file_mode());
  fs::remove_all(dir);
}

TEST(OutputFile, ErrorsNameTheFileAskedForNotTheStagedOne) {
  const fs::path dir = fresh_folder("shown");
  StagedFiles staged(dir.string());
  try {
    staged.write("r.json", [](std::ostream& out) { out.setstate(std::ios::badbit); });
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "r.json").string() + ": cannot write", 0), 0u)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("staging"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(staged.names().empty());
}

TEST(OutputFile, NothingIsPublishedWhenOneTargetIsAFolder) {
  const fs::path dir = fresh_folder("folder_target");
  fs::create_directories(dir / "r.csv");
  {
    StagedFiles staged(dir.string());
    staged.write("r.json", "{}");
    staged.write("r.csv", "a,b");
    EXPECT_THROW(staged.commit(), OutputError);
  }
  EXPECT_FALSE(fs::exists(dir / "r.json"));
  EXPECT_TRUE(fs::is_directory(dir / "r.csv"));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir))
    ++entries;
  EXPECT_EQ(entries, 1u);  // r.csv, the folder: no staging folder is left
  fs::remove_all(dir);
}

TEST(OutputFile, ACommitOfSomeNamesDropsTheOthers) {
  const fs::path dir = fresh_folder("some");
  {
    StagedFiles staged(dir.string());
    staged.write("r.json", "{}");
    staged.write("r_pic.png", "png");
    staged.commit({"r.json"});
  }
  EXPECT_TRUE(fs::exists(dir / "r.json"));
  EXPECT_FALSE(fs::exists(dir / "r_pic.png"));
  fs::remove_all(dir);
}

TEST(OutputFile, WhatDeadProcessesOfThisHostLeftIsRemoved) {
  const fs::path dir = fresh_folder("stale");
  char host[256] = {};
  ASSERT_EQ(::gethostname(host, sizeof host - 1), 0);
  std::string tag;
  for (const char* c = host; *c && tag.size() < 32; ++c)
    if (std::isalnum(static_cast<unsigned char>(*c)) || *c == '.' || *c == '_') tag += *c;
  // 999999999: above any pid_max, so no such process.
  const fs::path dead_staging = dir / (".stokeslux-staging-" + tag + "-999999999-abcdef");
  const fs::path dead_tmp = dir / (".stokeslux-tmp-" + tag + "-999999999-ghijkl");
  const fs::path alive =
      dir / (".stokeslux-staging-" + tag + "-" + std::to_string(getppid()) + "-mnopqr");
  const fs::path other_host = dir / ".stokeslux-staging-elsewhere-999999999-stuvwx";
  for (const fs::path& p : {dead_staging, alive, other_host})
    fs::create_directories(p / "inside");
  std::ofstream(dead_tmp) << "half";
  write_file_atomically((dir / "r.json").string(), "{}");
  EXPECT_FALSE(fs::exists(dead_staging));
  EXPECT_FALSE(fs::exists(dead_tmp));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(other_host));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stokeslux
