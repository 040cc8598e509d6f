#include "io/input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

namespace stokeslux {

void check_readable(const std::string& path, const char* what, std::uintmax_t most_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  std::string reason;
  if (ec) {
    reason = ec.message();
  } else if (fs::is_directory(st)) {
    reason = "it is a directory";
  } else if (!fs::is_regular_file(st)) {
    reason = "not a regular file";
  } else if (const std::uintmax_t size = fs::file_size(path, ec);
             most_bytes > 0 && !ec && size > most_bytes) {
    reason =
        fmt::format("{} MB, more than the {} MB a {} may have", size >> 20, most_bytes >> 20, what);
  } else {
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) reason = errno ? std::strerror(errno) : "cannot be opened";
  }
  if (reason.empty()) return;
  std::error_code ec2;
  const std::string resolved = fs::absolute(path, ec2).lexically_normal().string();
  throw InputError(fmt::format("{}: cannot read the {}{}: {}", path, what,
                               ec2 || resolved == path ? std::string() : " (" + resolved + ")",
                               reason));
}

}  // namespace stokeslux
