#pragma once
// Output files appear whole or not at all: content goes to a new temporary file in the same
// folder, which is renamed over the target once complete. Temporary files and staging
// folders are created with O_CREAT | O_EXCL (mkstemp, mkdtemp: random names, mode 0600 and
// 0700), so a name planted in a shared folder, a symbolic link included, is never opened
// or written through. Their names, .stokeslux-tmp-HOST-PID-XXXXXX and
// .stokeslux-staging-HOST-PID-XXXXXX, say which process made them: what a killed process
// (SIGKILL, a power cut) left is removed by the next run that writes into the folder.

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace stokeslux {

// An output file that could not be written (the message names it). Not an input error:
// the scene was fine.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A new file of a random name in `folder` (empty: the working folder), created with
// O_CREAT | O_EXCL (never an existing name, so never through a link), mode 0600. The caller owns
// the descriptor and the file. OutputError naming `shown` (the file the user asked for) if it
// cannot be made.
struct PrivateFile {
  int fd = -1;
  std::string path;
};
PrivateFile create_private_file(const std::string& folder, const std::string& shown);
// Whether a new file can be made in `folder` (one is made and removed): more than access()
// says, which root passes on a read-only file system.
bool folder_takes_new_files(const std::string& folder);
// The mode a file the user creates gets (0666 less the umask), for a temporary file that
// becomes an output.
unsigned output_file_mode();

// Throw OutputError naming the file if it cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);
// The content written by `write` into the stream, without holding it all in memory. Errors
// name `shown` (default: path). `synced`: the file is synced to disk before the rename and
// the folder after it, so that a crash at any moment leaves the old file or the new one
// (a checkpoint).
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           const std::string& shown = {}, bool synced = false);

// A set of files that must appear together or not at all (a run's results and pictures):
// each is written into a private staging folder beside the final one (write, or path_for
// for a tool that writes it itself), and commit() moves them into the final folder. A
// commit checks first that every target can take its file (none is a folder), keeps the
// files it replaces until all are moved, and puts them back if a move fails, with SIGINT
// and SIGTERM held meanwhile. Destroyed without commit() (a step failed, a signal), the
// staging folder and all in it are removed.
class StagedFiles {
 public:
  explicit StagedFiles(const std::string& final_folder);  // OutputError if not creatable
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  // Writes the file that will be final_folder/name; errors name that file.
  void write(const std::string& name, const std::function<void(std::ostream&)>& content);
  void write(const std::string& name, const std::string& content);
  // Where a step writes the file that will be final_folder/name.
  std::string path_for(const std::string& name) const;
  // The final file for `name`, for messages.
  std::string final_path(const std::string& name) const;
  const std::string& folder() const { return staging_; }
  // The names staged so far.
  std::vector<std::string> names() const;
  // Publishes every staged file, or only those in `only` (the others are dropped).
  void commit();
  void commit(const std::vector<std::string>& only);

 private:
  std::string final_, staging_;
};

}  // namespace stokeslux
