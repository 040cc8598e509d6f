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

// A set of files made by several steps (pictures drawn by the Python tools) that must
// appear together or not at all: each step writes into a hidden staging folder beside
// the final one (path_for), and commit() moves every file made there into the final
// folder. Destroyed without commit() (a step failed), the staging folder and all in it
// are removed.
class StagedFiles {
 public:
  explicit StagedFiles(const std::string& final_folder);  // OutputError if not creatable
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  // Where a step writes the file that will be final_folder/name.
  std::string path_for(const std::string& name) const;
  const std::string& folder() const { return staging_; }
  // Moves the files into the final folder (renames: same file system); OutputError on a
  // failure, with the files not yet moved removed.
  void commit();

 private:
  std::string final_, staging_;
};

}  // namespace stokeslux
