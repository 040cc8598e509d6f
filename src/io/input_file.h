#pragma once
// Whether a file the user named can be read, and if not why, in one message: the path as
// given, the path it resolved to, and the system's reason ("No such file or directory",
// "Permission denied", "it is a directory").

#include <cstdint>
#include <string>

#include "io/input_error.h"

namespace stokeslux {

// Throws InputError "PATH: cannot read the WHAT (RESOLVED): REASON" unless path is a
// readable regular file, and, where most_bytes > 0, no larger than that (a file read
// whole is refused before it is read: a sparse gigabyte of NULs takes no memory).
void check_readable(const std::string& path, const char* what, std::uintmax_t most_bytes = 0);

}  // namespace stokeslux
