#include "io/output_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

namespace stokeslux {

void write_file_atomically(const std::string& path, const std::string& content) {
  write_file_atomically(path, [&](std::ostream& out) { out << content; });
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  const std::string tmp = fmt::format("{}.tmp-{}", path, ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
    write(out);
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw OutputError(fmt::format("{}: cannot write", path));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw OutputError(fmt::format("{}: cannot write: {}", path, std::strerror(e)));
  }
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  // Every file to its temporary name first; only when all are whole, the renames.
  std::vector<std::string> tmps;
  const auto drop = [&] {
    for (const std::string& t : tmps)
      std::remove(t.c_str());
  };
  for (const auto& [path, content] : files) {
    const std::string tmp = fmt::format("{}.tmp-{}", path, ::getpid());
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) tmps.push_back(tmp);
    out << content;
    out.flush();
    if (!out) {
      const int e = errno;
      drop();
      throw OutputError(fmt::format("{}: cannot write: {}", path, std::strerror(e)));
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i)
    if (std::rename(tmps[i].c_str(), files[i].first.c_str()) != 0) {
      const int e = errno;
      drop();
      throw OutputError(fmt::format("{}: cannot write: {}", files[i].first, std::strerror(e)));
    }
}

}  // namespace stokeslux
