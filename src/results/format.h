#pragma once
// How numbers are written for people, in one place: every table, line and Markdown file
// of the program formats through here.

#include <string>

namespace stokeslux {

// "305.17 ± 0.05": the error to two significant digits, the mean to the same decimals.
std::string format_with_error(double mean, double err);

// "1.2 s", "3 min 20 s", "1 h 05 min".
std::string format_duration(double seconds);

}  // namespace stokeslux
