#pragma once
// Whether a file the user named can be read, and if not why, in one message: the path as
// given, the path it resolved to, and the system's reason ("No such file or directory",
// "Permission denied", "it is a directory").

#include <string>

#include "io/input_error.h"

namespace stokeslux {

// Throws InputError "PATH: cannot read the WHAT (RESOLVED): REASON" unless path is a
// readable regular file.
void check_readable(const std::string& path, const char* what);

}  // namespace stokeslux
