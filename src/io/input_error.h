#pragma once
// The error every reader of user input throws: a scene file, an OBJ or photometric file,
// a --set option. The command line turns it into exit status 2.

#include <stdexcept>

namespace stokeslux {

// what() is the complete message, location first (FILE:LINE:COLUMN: key.path: ...).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace stokeslux
