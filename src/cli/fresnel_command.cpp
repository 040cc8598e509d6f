#include "cli/fresnel_command.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "cli/usage_error.h"
#include "io/ior_text.h"
#include "optics/fresnel.h"

namespace stokeslux {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

double parse_angle(const std::string& text) {
  double deg = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, deg);
  if (ec != std::errc() || ptr != end || !std::isfinite(deg))
    throw UsageError(fmt::format("--angle: '{}' is not a number of degrees", text));
  if (deg < 0 || deg > 90)
    throw UsageError(fmt::format("--angle: {} is outside 0..90 degrees", text));
  return deg;
}

std::string format_ior(Complex n) {
  if (n.imag() == 0) return fmt::format("{}", n.real());
  return fmt::format("{}+{}i", n.real(), n.imag());
}

// Retardance arg(r_s conj(r_p)) in degrees: 180 for a dielectric below Brewster, 0 above.
double retardance_deg(const FresnelAmplitudes& a) {
  return std::arg(a.rs * std::conj(a.rp)) / kDeg;
}

// Degree of polarization of initially unpolarized light after one reflection.
double reflected_dop(const FresnelAmplitudes& a) {
  const double sum = a.Rs() + a.Rp();
  return sum > 0 ? (a.Rs() - a.Rp()) / sum : 0;
}

void print_one_angle(Complex n, double deg) {
  const FresnelAmplitudes a = fresnel_amplitudes(n, std::cos(deg * kDeg));
  fmt::print("angle of incidence: {} deg\n", deg);
  fmt::print("  R_s = {:.6f}   R_p = {:.6f}   R (unpolarized) = {:.6f}\n", a.Rs(), a.Rp(),
             a.unpolarized());
  fmt::print("  degree of polarization of reflected unpolarized light: {:.6f}\n", reflected_dop(a));
  fmt::print("  retardance arg(r_s conj(r_p)): {:.4f} deg\n", retardance_deg(a));
  fmt::print("Mueller matrix (eq. 7; reference axis perpendicular to the plane of incidence):\n");
  const Mueller m = fresnel_mueller(a);
  for (int i = 0; i < 4; ++i)
    // + 0.0 prints a negative zero as zero.
    fmt::print("  [{:+.6e} {:+.6e} {:+.6e} {:+.6e}]\n", m(i, 0) + 0.0, m(i, 1) + 0.0, m(i, 2) + 0.0,
               m(i, 3) + 0.0);
}

void print_table(Complex n, double brewster_deg, bool metal) {
  fmt::print("{:>9} {:>10} {:>10} {:>10} {:>8} {:>11}\n", "angle", "R_s", "R_p", "R", "DoP",
             "retardance");
  auto row = [&](double deg, const char* note) {
    const FresnelAmplitudes a = fresnel_amplitudes(n, std::cos(deg * kDeg));
    fmt::print("{:9.4f} {:10.6f} {:10.6f} {:10.6f} {:8.5f} {:11.4f}{}\n", deg, a.Rs(), a.Rp(),
               a.unpolarized(), reflected_dop(a), retardance_deg(a), note);
  };
  bool brewster_done = false;
  for (int deg = 0; deg <= 90; deg += 5) {
    if (!brewster_done && brewster_deg < deg) {
      row(brewster_deg, metal ? "  (pseudo-Brewster)" : "  (Brewster)");
      brewster_done = true;
    }
    row(deg, "");
  }
}

int run_fresnel(const std::string& ior_text, const std::string& angle_text) {
  const IorParse ior = parse_ior(ior_text);
  if (!ior.error.empty()) throw UsageError("--ior: " + ior.error);
  const Complex n = ior.value;
  const bool metal = n.imag() != 0;
  const double brewster_deg = brewster_angle(n) / kDeg;
  // Every check before the first line printed.
  const double angle = angle_text.empty() ? -1 : parse_angle(angle_text);
  fmt::print("Fresnel reflection from air into n = {} ({})\n", format_ior(n),
             metal ? "absorbing: metal" : "dielectric");
  fmt::print("{} angle: {:.4f} deg\n", metal ? "pseudo-Brewster (minimum R_p)" : "Brewster",
             brewster_deg);
  if (angle_text.empty())
    print_table(n, brewster_deg, metal);
  else
    print_one_angle(n, angle);
  return 0;
}

}  // namespace

void add_fresnel_command(CLI::App& app, int& status) {
  CLI::App* cmd = app.add_subcommand(
      "fresnel", "Print Fresnel reflectances, the Brewster angle and the Mueller matrix");
  auto ior = std::make_shared<std::string>();
  auto angle = std::make_shared<std::string>();
  cmd->add_option(
         "--ior", *ior,
         "refractive index: 1.5, complex for a metal (0.96+6.69i) or a metal's name (aluminium)")
      ->required();
  cmd->add_option("--angle", *angle,
                  "angle of incidence in degrees (0..90; default: none, a table over 0..90)");
  cmd->callback([ior, angle, &status] { status = run_fresnel(*ior, *angle); });
}

}  // namespace stokeslux
