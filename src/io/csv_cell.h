#pragma once
// A text as one cell of a CSV file (RFC 4180): as it is, or quoted, its quotes doubled,
// when it holds a comma, a quote or a line break. Shared by every CSV the program writes.

#include <string>

namespace stokeslux {

std::string csv_cell(const std::string& s);

}  // namespace stokeslux
