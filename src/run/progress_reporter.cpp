#include "run/progress_reporter.h"

#include <unistd.h>

#include <cmath>

#include <fmt/format.h>

namespace stokeslux {

std::string format_duration(double s) {
  if (s < 60) return fmt::format("{:.1f} s", s);
  if (s < 3600) return fmt::format("{} min {:02d} s", int(s / 60), int(std::fmod(s, 60)));
  return fmt::format("{} h {:02d} min", int(s / 3600), int(std::fmod(s, 3600) / 60));
}

ProgressReporter::ProgressReporter(std::string label, std::FILE* out)
    : label_(std::move(label)), out_(out), tty_(::isatty(::fileno(out)) != 0) {}

void ProgressReporter::operator()(const Progress& p) {
  const bool done = p.done >= p.total;
  if (!tty_ && !done && p.elapsed - last_print_ < 5) return;
  last_print_ = p.elapsed;
  const double frac = p.total ? double(p.done) / double(p.total) : 1;
  const double left = frac > 0 ? p.elapsed * (1 - frac) / frac : 0;
  const std::string line =
      fmt::format("{}{:3.0f}% {}/{} histories, {} elapsed, ~{} left", label_, 100 * frac, p.done,
                  p.total, format_duration(p.elapsed), format_duration(left));
  if (tty_) {
    fmt::print(out_, "\r{:<90}", line);
    drawn_ = true;
  } else {
    fmt::print(out_, "{}\n", line);
  }
  std::fflush(out_);
}

void ProgressReporter::finish() {
  if (tty_ && drawn_) fmt::print(out_, "\n");
  drawn_ = false;
}

}  // namespace stokeslux
