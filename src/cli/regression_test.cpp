// Fixed-seed regression over the outputs: every result `run` (JSON and console table) and
// `sweep` (CSV and Markdown) wrote is still there, with the same value, for the same seed
// and one thread. The files in golden/ were first written by the build before tallies
// became channels x bins (the renamed headings below map that format), and rewritten when
// the backward walks of `complete` and `backward` got a random stream per detector (a
// detector's result no longer depends on the other detectors: the new values agreed with
// the old within 2.1 standard errors at every detector). The run's 4,096 histories end
// inside the pilot, which no longer balances `complete`'s split where a run stops (only at
// the pilot's end): its specular_split is 1 everywhere, the numbers unchanged. Rewritten
// twice since for the mirror images' roulettes (past a walk's first vertex: every value
// within 0.62 standard errors of the old; each chain by its bound against next-event
// estimation's light, with every point-like light connected at a walk's first two vertices:
// within 0.91). Left out: times and
// what follows from them (seconds, histories/s, FOM), and the error of dE / E_scalar.
// `complete`'s near fields (on by default since) are turned off here: the files hold the
// estimate without them, history by history (CrossValidation.NearFields* checks them).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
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

// A console table: its headings and its rows by detector name, the cells split where two
// or more spaces separate them (a cell holds single spaces only: "305.29 ± 0.76").
struct Table {
  std::vector<std::string> header;
  std::map<std::string, std::vector<std::string>> rows;
};

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  int spaces = 0;
  for (char c : line) {
    if (c == ' ') {
      ++spaces;
      continue;
    }
    if (spaces >= 2 && !cur.empty()) {
      out.push_back(cur);
      cur.clear();
    } else if (spaces == 1 && !cur.empty()) {
      cur += ' ';
    }
    spaces = 0;
    cur += c;
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

Table console_table(const std::string& text) {
  Table t;
  for (const std::string& line : split(text, '\n')) {
    if (line.rfind("detector ", 0) == 0) t.header = cells(line);
    if (line.rfind("P", 0) == 0 && !t.header.empty()) {
      const std::vector<std::string> c = cells(line);
      t.rows[c[0]] = c;
    }
  }
  return t;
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
  const auto r = run_stokeslux(
      "run " + kSource +
      "/examples/paper_room.yaml --histories 4096 --threads 1 --set "
      "simulation.compare_mirror=0.5 --set simulation.near_field=off --columns all --out " +
      out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  expect_contains(nlohmann::json::parse(read(kGolden / "run.json")),
                  nlohmann::json::parse(read(out)), "");
  std::size_t rows = 0;
  // The table's detector rows, column by column (the columns named by their headings, which
  // now come from the quantities table), but the FOM and dE/E_scalar's error. The local
  // estimate's misses and the angular effect were in lux; they are now in % of E_pol and of
  // E_mirror: compared with the old values so converted, to the digits shown.
  const std::map<std::string, std::string> renamed = {
      {"dE/E_scalar (%)", "dE / E_scalar (%)"},
      {"local estimate (lx)", "E_pol local (lx)"},
      {"missed by local", "missed by local (% of E)"},
      {"E_scalar - E_mirror", "E_scalar - E_mirror (% of E_mirror)"}};
  const Table old_table = console_table(read(kGolden / "run_table.txt"));
  const Table new_table = console_table(r.output);
  ASSERT_EQ(old_table.rows.size(), 9u);
  for (const auto& [name, old_row] : old_table.rows) {
    ASSERT_TRUE(new_table.rows.count(name)) << name;
    const auto& now = new_table.rows.at(name);
    for (std::size_t c = 0; c < old_table.header.size(); ++c) {
      const std::string& h = old_table.header[c];
      if (h == "FOM (1/s)") continue;
      const std::string nh = renamed.count(h) ? renamed.at(h) : h;
      const auto at = std::find(new_table.header.begin(), new_table.header.end(), nh);
      ASSERT_NE(at, new_table.header.end()) << nh;
      const std::string& cell = now[at - new_table.header.begin()];
      if (h == "dE/E_scalar (%)") {
        EXPECT_EQ(old_row[c].substr(0, old_row[c].find("±")), cell.substr(0, cell.find("±")))
            << name << " " << h;
      } else if (h == "missed by local" || h == "E_scalar - E_mirror") {
        const std::string whole = h == "missed by local" ? "E_pol (lx)" : "E_mirror (lx)";
        const std::size_t w = std::find(old_table.header.begin(), old_table.header.end(), whole) -
                              old_table.header.begin();
        const double expected = 100 * std::stod(old_row[c]) / std::stod(old_row[w]);
        EXPECT_NEAR(std::stod(cell), expected, 0.01 * std::fabs(expected) + 1e-3)
            << name << " " << h;
      } else {
        EXPECT_EQ(old_row[c], cell) << name << " " << h;
      }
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
                               "--threads 1 --set simulation.near_field=off --out " +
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
  // The Markdown table's rows of results, cell by cell by heading (renamed with their units);
  // of dE / E_scalar only the value.
  const std::map<std::string, std::string> md_renamed = {
      {"E_pol", "E_pol (lx)"},
      {"E_scalar", "E_scalar (lx)"},
      {"dE", "dE (lx)"},
      {"E_pol local", "E_pol local (lx)"},
      {"E_scalar local", "E_scalar local (lx)"},
      {"missed (%)", "missed by local (% of E)"},
      {"E_mirror", "E_mirror (lx)"},
      {"E_scalar - E_mirror (%)", "E_scalar - E_mirror (% of E_mirror)"},
      {"E_direct", "E_direct (lx)"}};
  const std::vector<std::string> old_md = split(read(kGolden / "table.md"), '\n');
  const std::vector<std::string> new_md = split(read(dir / "table.md"), '\n');
  const auto md_header = [](const std::vector<std::string>& lines) {
    const auto h = std::find_if(lines.begin(), lines.end(), [](const std::string& l) {
      return l.rfind("| materials", 0) == 0;
    });
    std::vector<std::string> out;
    for (const std::string& c : split(*h, '|'))
      out.push_back(c.size() >= 2 ? c.substr(1, c.size() - 2) : c);
    return out;
  };
  const std::vector<std::string> old_h = md_header(old_md), new_h = md_header(new_md);
  std::size_t rows = 0;
  for (const std::string& line : old_md) {
    if (line.rfind("| 0 | P", 0) != 0 && line.rfind("| 1 | P", 0) != 0) continue;
    const auto now = std::find_if(new_md.begin(), new_md.end(), [&](const std::string& l) {
      return l.substr(0, 12) == line.substr(0, 12);
    });
    ASSERT_NE(now, new_md.end()) << line;
    const std::vector<std::string> a = split(line, '|'), b = split(*now, '|');
    ASSERT_EQ(a.size(), old_h.size());
    ASSERT_EQ(b.size(), new_h.size());
    for (std::size_t c = 0; c < a.size(); ++c) {
      const std::string h = md_renamed.count(old_h[c]) ? md_renamed.at(old_h[c]) : old_h[c];
      const auto at = std::find(new_h.begin(), new_h.end(), h);
      ASSERT_NE(at, new_h.end()) << h;
      const std::string& cell = b[at - new_h.begin()];
      const bool value_only = h == "dE / E_scalar (%)";
      EXPECT_EQ(value_only ? a[c].substr(0, a[c].find("±")) : a[c],
                value_only ? cell.substr(0, cell.find("±")) : cell)
          << line.substr(0, 12) << " " << h;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 18u);
  fs::remove_all(dir);
}

}  // namespace
