#include "io/output_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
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

StagedFiles::StagedFiles(const std::string& final_folder)
    : final_(final_folder.empty() ? "." : final_folder) {
  namespace fs = std::filesystem;
  const fs::path folder(final_);
  for (int attempt = 0;; ++attempt) {
    const fs::path p = folder / fmt::format(".stokeslux-staging-{}-{}", ::getpid(), attempt);
    std::error_code ec;
    if (fs::create_directory(p, ec)) {
      staging_ = p.string();
      return;
    }
    if (ec || attempt > 100)
      throw OutputError(
          fmt::format("{}: cannot write: {}", p.string(), ec ? ec.message() : "exists"));
  }
}

StagedFiles::~StagedFiles() {
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
}

std::string StagedFiles::path_for(const std::string& name) const {
  return (std::filesystem::path(staging_) / name).string();
}

void StagedFiles::commit() {
  namespace fs = std::filesystem;
  const fs::path folder(final_);
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(staging_, ec)) {
    fs::rename(e.path(), folder / e.path().filename(), ec);
    if (ec)
      throw OutputError(fmt::format("{}: cannot write: {}", (folder / e.path().filename()).string(),
                                    ec.message()));
  }
}

}  // namespace stokeslux
