#pragma once
// The progress line of a run on stderr: histories done, elapsed time and an estimate of
// the time left. Redrawn in place on a terminal; on a pipe or log, a line every few
// seconds.

#include <cstdio>
#include <string>

#include "results/format.h"
#include "run/runner.h"

namespace stokeslux {

class ProgressReporter {
 public:
  explicit ProgressReporter(std::string label = {}, std::FILE* out = stderr);
  void operator()(const Progress& p);
  // Ends the line on a terminal.
  void finish();

 private:
  std::string label_;
  std::FILE* out_;
  bool tty_;
  double last_print_ = -1e9;
  bool drawn_ = false;
};

}  // namespace stokeslux
