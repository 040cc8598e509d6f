#pragma once
// Output files appear whole or not at all: content goes to a temporary file in the same
// folder, which is renamed over the target once complete.

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace stokeslux {

// An output file that could not be written (the message names it). Not an input error:
// the scene was fine.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throw OutputError naming the file if it cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);
// The content written by `write` into the stream, without holding it all in memory.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);
// Several files that belong together (a sweep's tables): all are written to temporary
// names, then renamed; a failure before the renames leaves none of them.
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace stokeslux
