#include "optics/metals.h"

#include <array>
#include <utility>

namespace stokeslux {

namespace {

const std::array<std::pair<std::string_view, Complex>, 6> kMetals{{
    {"aluminium", {1.02, 6.56}},
    {"aluminum", {1.02, 6.56}},
    {"silver", {0.25, 3.61}},
    {"gold", {0.66, 2.53}},
    {"copper", {0.90, 2.60}},
    {"chromium", {2.94, 4.24}},
}};

}  // namespace

const Complex* named_metal(std::string_view name) {
  for (const auto& [n, v] : kMetals)
    if (n == name) return &v;
  return nullptr;
}

std::string metal_names() {
  return "aluminium, silver, gold, copper, chromium";
}

}  // namespace stokeslux
