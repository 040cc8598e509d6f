// Fixed-seed regression over the outputs: every result `run` (JSON and console table) and
// `sweep` (CSV and Markdown) wrote before tallies became channels x bins is still there,
// with the same value, for the same seed and one thread. The files in golden/ were written
// by the build before that change. Left out: times and what follows from them (seconds,
// histories/s, FOM), and the error of dE / E_scalar, which now carries the covariance of
// dE and E_scalar.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "cli/cli_test_support.h"

namespace {

namespace fs = std::filesystem;
using stokeslux::testing::run_stokeslux;

const std::string kSource = STOKESLUX_SOURCE_DIR;
const fs::path kGolden = fs::path(kSource) / "src/cli/golden";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// Every key of `old` is in `now` with the same value, but the ones skipped.
void expect_contains(const nlohmann::json& old, const nlohmann::json& now,
                     const std::string& path) {
  static const std::set<std::string> skip = {"seconds", "histories_per_second", "FOM",
                                             "rel_diff_err", "scene"};
  if (old.is_object()) {
    for (auto it = old.begin(); it != old.end(); ++it) {
      if (skip.count(it.key())) continue;
      ASSERT_TRUE(now.contains(it.key())) << path << "." << it.key();
      expect_contains(it.value(), now[it.key()], path + "." + it.key());
    }
  } else if (old.is_array()) {
    ASSERT_EQ(old.size(), now.size()) << path;
    for (std::size_t i = 0; i < old.size(); ++i)
      expect_contains(old[i], now[i], path + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_EQ(old, now) << path;
  }
}

TEST(Regression, RunJsonAndTableKeepEveryResult) {
  const fs::path out = fs::temp_directory_path() / "stokeslux_regression_run.json";
  const auto r = run_stokeslux("run " + kSource +
                               "/examples/paper_room.yaml --histories 4096 --threads 1 --set "
                               "simulation.compare_mirror=0.5 --out " +
                               out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  expect_contains(nlohmann::json::parse(read(kGolden / "run.json")),
                  nlohmann::json::parse(read(out)), "");
  // The table's detector rows, token by token, but dE/E_scalar's error (token 12) and the
  // FOM (token 17).
  const std::vector<std::string> old_lines = split(read(kGolden / "run_table.txt"), '\n');
  std::size_t rows = 0;
  for (const std::string& line : old_lines) {
    if (line.rfind("P", 0) != 0) continue;
    std::string key(1, '\n');
    key.append(line, 0, 4);
    const std::size_t at = r.output.find(key);
    ASSERT_NE(at, std::string::npos) << line;
    const std::string now = r.output.substr(at + 1, r.output.find('\n', at + 1) - at - 1);
    std::istringstream a(line), b(now);
    std::vector<std::string> ta, tb;
    for (std::string t; a >> t;)
      ta.push_back(t);
    for (std::string t; b >> t;)
      tb.push_back(t);
    ASSERT_EQ(ta.size(), tb.size()) << now;
    for (std::size_t i = 0; i < ta.size(); ++i)
      if (i != 12 && i != 17) {
        EXPECT_EQ(ta[i], tb[i]) << ta[0] << " token " << i;
      }
    ++rows;
  }
  EXPECT_EQ(rows, 9u);
  fs::remove(out);
}

TEST(Regression, SweepCsvAndMarkdownKeepEveryResult) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_regression_sweep";
  fs::remove_all(dir);
  const auto r = run_stokeslux("sweep " + kSource +
                               "/examples/paper_room.yaml --param "
                               "materials.wall.specular_fraction=0,1 --histories 2048 "
                               "--threads 1 --out " +
                               dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<std::string> old_rows = split(read(kGolden / "sweep.csv"), '\n');
  const std::vector<std::string> new_rows = split(read(dir / "sweep.csv"), '\n');
  ASSERT_EQ(old_rows.size(), new_rows.size());
  const std::vector<std::string> header = split(old_rows[0], ',');
  const std::vector<std::string> new_header = split(new_rows[0], ',');
  for (std::size_t row = 1; row < old_rows.size(); ++row) {
    const std::vector<std::string> a = split(old_rows[row], ','), b = split(new_rows[row], ',');
    for (std::size_t c = 0; c < a.size(); ++c) {
      if (header[c] == "seconds" || header[c] == "rel_diff_err") continue;
      const auto col = std::find(new_header.begin(), new_header.end(), header[c]);
      ASSERT_NE(col, new_header.end()) << header[c];
      EXPECT_EQ(a[c], b[col - new_header.begin()]) << "row " << row << " " << header[c];
    }
  }
  // The Markdown table's rows of results, cell by cell; of dE / E_scalar only the value.
  const std::vector<std::string> old_md = split(read(kGolden / "table.md"), '\n');
  const std::vector<std::string> new_md = split(read(dir / "table.md"), '\n');
  std::size_t rows = 0;
  for (const std::string& line : old_md) {
    if (line.rfind("| 0 | P", 0) != 0 && line.rfind("| 1 | P", 0) != 0) continue;
    const auto now = std::find_if(new_md.begin(), new_md.end(), [&](const std::string& l) {
      return l.substr(0, 12) == line.substr(0, 12);
    });
    ASSERT_NE(now, new_md.end()) << line;
    const std::vector<std::string> a = split(line, '|'), b = split(*now, '|');
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t c = 0; c < a.size(); ++c)
      EXPECT_EQ(c == 6 ? a[c].substr(0, a[c].find("±")) : a[c],
                c == 6 ? b[c].substr(0, b[c].find("±")) : b[c])
          << line.substr(0, 12) << " cell " << c;
    ++rows;
  }
  EXPECT_EQ(rows, 18u);
  fs::remove_all(dir);
}

}  // namespace
