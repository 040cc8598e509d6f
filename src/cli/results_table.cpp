#include "cli/results_table.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/sweep_output.h"
#include "results/quantities.h"
#include "run/progress_reporter.h"

namespace stokeslux {

namespace {

// Characters as a terminal shows them (UTF-8: "±" is one), for the columns' widths.
std::size_t display_width(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

// E by light, a column per light, at the detectors that are not grid points: each cell
// the light's whole part with its error and, for a point-like light, its direct part
// (exact) in brackets. As many lights as fit `width`; the rest are in the results JSON.
std::string light_breakdown_table(const Scene& scene, const RunResult& r, std::size_t width) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < r.detectors.size(); ++i)
    if (!r.detectors[i].by_light.empty()) rows.push_back(i);
  if (rows.empty()) return "";
  std::vector<std::vector<std::string>> cols;  // [0]: names; then a column per light
  cols.push_back({"detector"});
  for (std::size_t i : rows)
    cols[0].push_back(scene.detectors[i].name);
  for (std::size_t j = 0; j < scene.lights.size(); ++j) {
    std::vector<std::string> c{fmt::format("light {}", j)};
    for (std::size_t i : rows) {
      const Estimate& e = r.detectors[i].by_light[j];
      std::string cell = format_with_error(e.mean, e.err);
      if (j < r.direct_by_light.size() && !r.direct_by_light[j].empty())
        cell += fmt::format(" ({:.5g})", r.direct_by_light[j][i]);
      c.push_back(cell);
    }
    cols.push_back(c);
  }
  std::vector<std::size_t> w(cols.size(), 0);
  for (std::size_t c = 0; c < cols.size(); ++c)
    for (const std::string& x : cols[c])
      w[c] = std::max(w[c], display_width(x));
  std::size_t n = 1, used = w[0];
  while (n < cols.size() && used + 2 + w[n] <= width)
    used += 2 + w[n++];
  const bool polarized = r.settings.transport.polarized;
  std::string s =
      fmt::format("{} by light (lx; a point-like light's direct part, exact, in brackets):\n",
                  polarized ? "E_pol" : "E_scalar");
  for (std::size_t row = 0; row < cols[0].size(); ++row) {
    for (std::size_t c = 0; c < n; ++c) {
      const std::string& x = cols[c][row];
      const std::string pad(w[c] - display_width(x), ' ');
      s += c == 0 ? x + pad : "  " + pad + x;
    }
    s += "\n";
  }
  if (n < cols.size())
    s += fmt::format("(lights {} to {} not shown, to fit {} characters: they are in --out)\n",
                     n - 1, cols.size() - 2, width);
  return s;
}

}  // namespace

std::string camera_line(const Camera& cam, const CameraResult& c) {
  const std::size_t centre = static_cast<std::size_t>(c.height / 2) * c.width + c.width / 2;
  const bool pol = !c.stokes[0].empty();
  const Estimate mean = c.mean_luminance();
  std::string s = fmt::format(
      "camera {} ({} x {} {}, {} samples per pixel) in {}: mean {} {} cd/m^2; centre pixel "
      "({}, {}):",
      c.name, c.width, c.height,
      cam.projection == Camera::Projection::fisheye ? std::string("fisheye")
                                                    : fmt::format("perspective {:g} deg", cam.fov),
      c.samples, format_duration(c.seconds), pol ? "S0" : "L_scalar",
      format_with_error(mean.mean, mean.err), c.width / 2, c.height / 2);
  if (pol)
    for (int i = 0; i < 4; ++i)
      s += fmt::format(" S{} {}", i,
                       format_with_error(c.stokes[i][centre].mean, c.stokes[i][centre].err));
  if (!c.scalar.empty())
    s +=
        fmt::format(" L_scalar {}", format_with_error(c.scalar[centre].mean, c.scalar[centre].err));
  return s + " cd/m^2\n";
}

std::string units_line(const Scene& scene, const SimulationSettings& s) {
  const double mf = s.maintenance_factor;
  if (maintenance_applies(scene, mf))
    return fmt::format(
        "Illuminance in lx, ± one standard error; maintained values (maintenance factor {:g} "
        "applied to every {}light's flux{}).",
        mf, has_daylight(scene) ? "electric " : "",
        has_daylight(scene) ? "; daylight is not maintained" : "");
  if (mf < 1)
    return fmt::format(
        "Illuminance in lx, ± one standard error; values as they are: the maintenance factor "
        "{:g} applies to electric lights, and this scene's light is daylight only.",
        mf);
  return "Illuminance in lx, ± one standard error; values as new (maintenance factor 1).";
}

std::vector<std::string> table_column_keys() {
  std::vector<std::string> keys;
  for (const Quantity& q : reported_quantities())
    if (q.tabled) keys.push_back(q.key);
  keys.push_back("R");
  keys.push_back("FOM");
  return keys;
}

std::string results_table(const Scene& scene, const RunResult& r,
                          const std::vector<std::string>& columns) {
  const TransportOptions& t = r.settings.transport;
  if (scene.detectors.empty()) {
    // Cameras alone: no histories, no table.
    std::string s;
    for (std::size_t c = 0; c < r.cameras.size(); ++c)
      s += camera_line(scene.cameras[c], r.cameras[c]);
    return s + "Luminance in cd/m^2, ± one standard error.\n";
  }
  const std::vector<int> grid_of = grid_of_detectors(scene);
  const auto in_grid = [&](std::size_t k) { return grid_of[k] >= 0; };
  // Every column the run can show, each with its key, heading and cells: the tabled
  // quantities (results/quantities.h), then R and the FOM.
  struct Column {
    std::string key;
    std::vector<std::string> cells;  // the heading, then a cell per detector row
    std::size_t width = 0;
  };
  std::vector<Column> all;
  for (const Quantity* q : table_quantities(r)) {
    Column c{q->key, {table_heading(*q)}};
    for (std::size_t i = 0; i < r.detectors.size(); ++i)
      if (!in_grid(i)) {
        const Estimate e = table_value(*q, r.detectors[i], r);
        c.cells.push_back(format_with_error(e.mean, e.err));
      }
    all.push_back(c);
  }
  Column rc{"R", {"R (%)"}}, fom{"FOM", {"FOM (1/s)"}};
  for (std::size_t i = 0; i < r.detectors.size(); ++i)
    if (!in_grid(i)) {
      const double R = relative_error(r.detectors[i], t.polarized);
      rc.cells.push_back(fmt::format("{:.3g}", 100 * R));
      fom.cells.push_back(fmt::format("{:.3g}", figure_of_merit(R, r.seconds)));
    }
  all.push_back(rc);
  all.push_back(fom);
  Column names{"detector", {"detector"}};
  for (std::size_t i = 0; i < r.detectors.size(); ++i)
    if (!in_grid(i)) names.cells.push_back(scene.detectors[i].name);
  for (Column* c : {&names})
    for (const std::string& x : c->cells)
      c->width = std::max(c->width, display_width(x));
  for (Column& c : all)
    for (const std::string& x : c.cells)
      c.width = std::max(c.width, display_width(x));
  // The columns shown: those asked for, in their order ("all": every one), or by default
  // E, R and the FOM and then the others in table order while the line fits kWidth.
  constexpr std::size_t kWidth = 120;
  std::vector<const Column*> shown{&names};
  std::vector<std::string> left_out;
  const bool every = columns.size() == 1 && columns[0] == "all";
  if (!columns.empty() && !every) {
    for (const std::string& key : columns)
      for (const Column& c : all)
        if (c.key == key) shown.push_back(&c);
  } else {
    const std::string primary = t.polarized ? "E_pol" : "E_scalar";
    std::size_t used = names.width;
    for (const Column& c : all)
      if (c.key == primary || c.key == "R" || c.key == "FOM") used += 2 + c.width;
    for (const Column& c : all) {
      const bool needed = c.key == primary || c.key == "R" || c.key == "FOM";
      if (needed || every || used + 2 + c.width <= kWidth) {
        if (!needed) used += 2 + c.width;
        shown.push_back(&c);
      } else {
        left_out.push_back(c.key);
      }
    }
  }
  std::string s;
  for (std::size_t row = 0; row < names.cells.size(); ++row) {
    for (std::size_t k = 0; k < shown.size(); ++k) {
      const std::string& x = shown[k]->cells[row];
      const std::string pad(shown[k]->width - display_width(x), ' ');
      s += k == 0 ? fmt::format("{}{}", x, pad) : fmt::format("  {}{}", pad, x);
    }
    s += "\n";
  }
  std::string lum;
  for (std::size_t i = 0; i < scene.detectors.size(); ++i)
    if (!in_grid(i) && scene.detectors[i].luminance())
      lum += (lum.empty() ? "" : ", ") + scene.detectors[i].name;
  if (!lum.empty())
    s += fmt::format("(luminance detectors, their values in cd/m^2, not lx: {})\n", lum);
  if (!left_out.empty()) {
    std::string list;
    for (const std::string& k : left_out)
      list += (list.empty() ? "" : ",") + k;
    s += fmt::format(
        "(not shown, to fit {} characters: {}; run --columns all, or --columns "
        "KEY,..., and every value is in --out)\n",
        kWidth, list);
  }
  s += light_breakdown_table(scene, r, kWidth);
  for (std::size_t g = 0; g < r.grids.size(); ++g) {
    const GridResult& m = r.grids[g];
    auto line = [&](const char* what, const GridMetrics& x) {
      std::string l = fmt::format(
          "  {}: E_avg {} lx, E_min {} lx, E_max {} lx, U0 {}", what,
          format_with_error(x.avg.mean, x.avg.err), format_with_error(x.min.mean, x.min.err),
          format_with_error(x.max.mean, x.max.err), format_with_error(x.u0.mean, x.u0.err));
      if (x.has_df)
        l += fmt::format(", DF_avg {} %, DF_median {} %, DF_95 {} %",
                         format_with_error(x.df_avg.mean, x.df_avg.err),
                         format_with_error(x.df_median.mean, x.df_median.err),
                         format_with_error(x.df_95.mean, x.df_95.err));
      return l + "\n";
    };
    const DetectorGrid& grid = scene.grids[g];
    s += fmt::format(
        "grid {} ({} x {} points{}){}:\n", grid.name, grid.nx, grid.ny,
        grid.left_out_count ? fmt::format(", {} left out of the metrics", grid.left_out_count)
                            : std::string(),
        r.daylight_reference > 0
            ? fmt::format(", daylight factors of {:.6g} lx outside", r.daylight_reference)
            : std::string());
    if (t.polarized) s += line("with polarization   ", m.pol);
    if (t.scalar) s += line("without polarization", m.scalar);
    if (m.has_diff && m.scalar.avg.mean > 0) {
      s += fmt::format("  polarization changes E_avg by {} lx ({} %)",
                       format_with_error(m.diff.mean, m.diff.err),
                       format_with_error(100 * m.diff.mean / m.scalar.avg.mean,
                                         100 * m.diff.err / m.scalar.avg.mean));
      if (r.daylight_reference > 0)
        s += fmt::format(", DF_avg by {} points",
                         format_with_error(100 * m.diff.mean / r.daylight_reference,
                                           100 * m.diff.err / r.daylight_reference));
      s += "\n";
    }
  }
  for (std::size_t c = 0; c < r.cameras.size(); ++c)
    s += camera_line(scene.cameras[c], r.cameras[c]);
  for (const GlareResult& g : r.glare) {
    int counted = 0;
    for (const GlareSource& x : g.view.sources)
      counted += x.seen == GlareSource::Seen::counted;
    s += fmt::format("glare at {} (UGR, CIE 117): ", g.name);
    s += std::isnan(g.ugr.mean)
             ? (g.view.sum > 0 ? "not defined (no indirect light reached the eye)"
                               : "not defined (no luminaire in view)")
             : fmt::format("UGR {}", format_with_error(g.ugr.mean, g.ugr.err));
    s += fmt::format("; background {} cd/m^2; {} of {} lights seen",
                     format_with_error(g.background.mean, g.background.err), counted,
                     g.view.sources.size());
    if (g.view.outside_validity > 0)
      s += fmt::format(" ({} outside the formula's 3e-4 to 0.1 sr)", g.view.outside_validity);
    s += "\n";
  }
  s += fmt::format(
      "{} histories in {} ({:.3g} histories/s) on {} thread{}; estimator {}, polarization {}, "
      "seed {}; {} collisions, {} shadow rays, {} detector contributions, {} rays left the scene",
      r.histories, format_duration(r.seconds), r.histories / std::max(r.seconds, 1e-9), r.threads,
      r.threads == 1 ? "" : "s", estimator_name(r.settings.estimator),
      polarization_name(r.settings.polarization), r.settings.seed, r.counters.collisions,
      r.counters.shadow_rays, r.counters.contributions, r.counters.leaked);
  if (r.settings.randomizations > 0)
    s += fmt::format("; sampler rqmc, errors from {} randomizations", r.settings.randomizations);
  if (r.estimator_choice.made) {
    s += "; estimator auto picked it, its pilots predicting 1 % RMS in";
    for (const EstimatorTrial& t : r.estimator_choice.trials)
      s += fmt::format("{} {:.3g} s {}", &t == &r.estimator_choice.trials.front() ? "" : ",",
                       t.seconds_to_one_percent(), estimator_name(t.estimator));
    const auto& trials = r.estimator_choice.trials;
    const bool same = std::all_of(trials.begin(), trials.end(), [&](const EstimatorTrial& t) {
      return t.histories == trials.front().histories;
    });
    if (same) {
      s += fmt::format(" ({} histories each)", trials.front().histories);
    } else {
      s += " (";
      for (const EstimatorTrial& t : trials)
        s += fmt::format("{}{}", &t == &trials.front() ? "" : ", ", t.histories);
      s += " histories)";
    }
  }
  if (!r.specular_split.empty()) {
    const auto [lo, hi] = std::minmax_element(r.specular_split.begin(), r.specular_split.end());
    s += *lo == *hi ? fmt::format("; specular-part passes per history {:.3g}", *lo)
                    : fmt::format("; specular-part passes per history {:.3g} to {:.3g}", *lo, *hi);
  }
  if (r.stop_reason == StopReason::target_rel_error)
    s += fmt::format("; stopped at the target relative error {:.3g} %",
                     100 * r.settings.target_rel_error);
  if (r.stop_reason == StopReason::unscored)
    s += fmt::format(
        "; stopped short of the target relative error {:.3g} %: some target detectors were "
        "never scored (below)",
        100 * r.settings.target_rel_error);
  if (r.stop_reason == StopReason::time_limit)
    s += fmt::format("; stopped at the time limit of {}", format_duration(r.settings.time_limit));
  if (r.stop_reason == StopReason::interrupted)
    s += "; INTERRUPTED (a signal): the results of the histories done so far";
  if (r.counters.truncated)
    s += fmt::format("; WARNING: {} histories hit the bounce limit (biased low)",
                     r.counters.truncated);
  s += fmt::format("\n{}", units_line(scene, r.settings));
  return s + "\n";
}

std::string checks_table(const Scene& scene, const RunResult& r) {
  std::size_t width = 8;
  for (const PointDetector& d : scene.detectors)
    width = std::max(width, d.name.size());
  const auto mark = [](double v, bool ok, const char* f) {
    return fmt::format(fmt::runtime(f), v) + (ok ? " " : "!");
  };
  // One table per checked channel: E, then dE where the run has it.
  const auto table = [&](const char* what, auto&& checks_of, bool diff) {
    std::string s =
        fmt::format("{:<{}}  {:>6}  {:>9}  {:>9}  {:>9}  {:>10}  {:>10}  {:>9}\n", what, width,
                    "checks", "R", "VOV", "tail", "R decline", "FOM trend", "FOM");
    for (std::size_t i = 0; i < r.detectors.size(); ++i) {
      const TallyChecks& c = checks_of(r.detectors[i]);
      const bool t = c.trends_judged();
      s += fmt::format("{:<{}}  {:>6}  {:>9}  {:>9}  {:>9}  {:>10}  {:>10}  {:>9.3g}\n",
                       scene.detectors[i].name, width,
                       !c.scored  ? "never"
                       : c.exact  ? "exact"
                       : c.passed ? "passed"
                                  : "FAILED",
                       mark(c.R, c.r_ok || diff, "{:.3g}"), mark(c.vov, c.vov_ok, "{:.3g}"),
                       mark(c.tail_slope, c.tail_ok, "{:.2f}"),
                       t ? mark(c.r_decline, c.r_decline_ok, "{:.2f}") : std::string("-"),
                       t ? mark(c.fom_trend, c.fom_trend_ok, "{:.2f}") : std::string("-"), c.fom);
    }
    return s;
  };
  std::string s = table(
      "E", [](const DetectorResult& d) -> const TallyChecks& { return d.checks; }, false);
  if (!r.detectors.empty() && r.detectors[0].diff_checks)
    s += table(
        "dE", [](const DetectorResult& d) -> const TallyChecks& { return *d.diff_checks; }, true);
  return s +
         "(R < 0.05, VOV < 0.1, tail slope >= 3, R decline -0.75..-0.25, |FOM trend| <= "
         "0.5 over the second half; ! marks a failure, - not judged; dE passes whatever its R, "
         "and where it is zero in every history: \"never\"; \"exact\": every history scored "
         "the same, the error is round-off)\n";
}

std::vector<std::string> failed_checks(const Scene& scene, const RunResult& r) {
  // dE's R is not judged (results/checks.h).
  const auto reasons = [](const TallyChecks& c, bool diff = false) {
    std::vector<std::string> why;
    if (!c.scored) return std::vector<std::string>{"no light reached it (never scored)"};
    if (!c.r_ok && !diff) why.push_back(fmt::format("R {:.3g} >= 0.05", c.R));
    if (!c.vov_ok) why.push_back(fmt::format("VOV {:.3g} >= 0.1", c.vov));
    if (!c.tail_ok) why.push_back(fmt::format("tail slope {:.2f} < 3", c.tail_slope));
    if (c.trends_judged() && !c.r_decline_ok)
      why.push_back(fmt::format("R falls as N^{:.2f}, not N^-0.5", c.r_decline));
    if (c.trends_judged() && !c.fom_trend_ok)
      why.push_back(fmt::format("FOM drifts as N^{:.2f}", c.fom_trend));
    return why;
  };
  const auto describe = [&](const std::string& name, const TallyChecks& c) {
    const std::vector<std::string> why = reasons(c);
    std::string s = "statistical checks failed at " + name + ": ";
    for (std::size_t k = 0; k < why.size(); ++k)
      s += (k ? ", " : "") + why[k];
    return s;
  };
  const auto line = [&](std::size_t i) {
    return describe(scene.detectors[i].name, r.detectors[i].checks);
  };
  std::vector<std::string> out;
  const std::vector<int> grid_of = grid_of_detectors(scene);
  for (std::size_t i = 0; i < r.detectors.size(); ++i)
    if (grid_of[i] < 0 && !r.detectors[i].checks.passed) out.push_back(line(i));
  // dE's, in one line: where its largest differences are few, its error is less certain
  // than E's.
  std::string diff;
  std::size_t diff_failed = 0;
  for (std::size_t i = 0; i < r.detectors.size(); ++i) {
    const auto& c = r.detectors[i].diff_checks;
    if (grid_of[i] >= 0 || !c || c->passed) continue;
    std::string why;
    for (const std::string& w : reasons(*c, true))
      why += (why.empty() ? "" : ", ") + w;
    if (diff_failed++ < 3)
      diff += fmt::format("{}{} ({})", diff_failed > 1 ? "; " : "", scene.detectors[i].name, why);
  }
  if (diff_failed > 3) diff += fmt::format("; and {} more", diff_failed - 3);
  if (diff_failed)
    out.push_back(fmt::format(
        "dE = E_pol - E_scalar fails its checks at {} detector{}, so its error is less certain "
        "than E's (more histories help; run --checks): {}",
        diff_failed, diff_failed == 1 ? "" : "s", diff));
  // A grid's points in one line: how many failed, and the first of them.
  for (std::size_t g = 0; g < scene.grids.size(); ++g) {
    std::size_t failed = 0, first = 0;
    const DetectorGrid& grid = scene.grids[g];
    for (std::size_t k = 0; k < grid.points(); ++k)
      if (!grid.is_left_out(k) && !r.detectors[grid.first + k].checks.passed && failed++ == 0)
        first = grid.first + k;
    if (failed)
      out.push_back(fmt::format(
          "statistical checks failed at {} of the {} points of grid {} (run --checks for each; "
          "first {})",
          failed, grid.counted(), grid.name,
          line(first).substr(std::string("statistical checks failed at ").size())));
    if (g < r.grids.size() && !r.grids[g].checks.passed)
      out.push_back(describe("the average E_avg of grid " + grid.name, r.grids[g].checks));
  }
  return out;
}

}  // namespace stokeslux
