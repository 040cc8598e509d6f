#pragma once
// Output files appear whole or not at all: content goes to a temporary file in the same
// folder, which is renamed over the target once complete.

#include <string>

namespace stokeslux {

// Throws InputError (io/yaml_reader.h) naming the file if it cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace stokeslux
