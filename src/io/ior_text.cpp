#include "io/ior_text.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "optics/metals.h"

namespace stokeslux {

namespace {

// Parses a floating-point number at the front of `s`, advancing it; false if none.
bool take_number(std::string_view& s, double& value) {
  const char* first = s.data();
  if (!s.empty() && s.front() == '+') ++first;  // from_chars rejects a leading '+'
  const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), value);
  if (ec != std::errc()) return false;
  s.remove_prefix(static_cast<std::size_t>(ptr - s.data()));
  return true;
}

}  // namespace

std::string check_ior(Complex n) {
  if (!std::isfinite(n.real()) || !std::isfinite(n.imag()))
    return "refractive index must be finite";
  if (n.real() <= 0)
    return fmt::format("refractive index must have a positive real part, got {}", n.real());
  if (n.imag() < 0)
    return fmt::format(
        "refractive index must have a non-negative imaginary part (extinction), got {}", n.imag());
  // Beyond these the Fresnel formulas over- or underflow; no material is near them.
  if (std::abs(n) > 1000 || n.real() < 1e-3)
    return fmt::format(
        "refractive index {}{:+}i is outside the range stokeslux accepts (real "
        "part at least 0.001, magnitude at most 1000)",
        n.real(), n.imag());
  return {};
}

IorParse parse_ior(std::string_view text) {
  IorParse out;
  const std::string original(text);
  auto malformed = [&] {
    out.error = fmt::format(
        "malformed refractive index '{}': expected a number like 1.5 or a complex number "
        "like 0.96+6.69i",
        original);
    return out;
  };
  while (!text.empty() && text.front() == ' ')
    text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ')
    text.remove_suffix(1);
  if (!text.empty() && std::isalpha(static_cast<unsigned char>(text.front()))) {
    if (const Complex* metal = named_metal(text)) {
      out.value = *metal;
      return out;
    }
    out.error = fmt::format(
        "malformed refractive index '{}': not a number and not a known metal (unknown metal; "
        "known: {})",
        original, metal_names());
    return out;
  }
  double re = 0, im = 0;
  if (!take_number(text, re)) return malformed();
  if (!text.empty()) {
    if (text.front() != '+' && text.front() != '-') return malformed();
    const bool negative = text.front() == '-';
    text.remove_prefix(1);
    if (text.empty() || text.front() == '+' || text.front() == '-') return malformed();
    if (!take_number(text, im)) return malformed();
    if (text != "i" && text != "j") return malformed();
    if (negative) im = -im;
  }
  out.value = Complex(re, im);
  out.error = check_ior(out.value);
  return out;
}

}  // namespace stokeslux
