#include "io/output_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>

#include <fmt/format.h>
#include <ext/stdio_filebuf.h>

namespace stokeslux {

namespace fs = std::filesystem;

namespace {

// This host's name as it goes into temporary names: letters, digits, '.' and '_' only, at
// most 32 of them (a folder shared over the network is cleaned by each host of its own).
const std::string& host_tag() {
  static const std::string tag = [] {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0) return std::string("host");
    std::string t;
    for (const char* c = name; *c && t.size() < 32; ++c)
      if (std::isalnum(static_cast<unsigned char>(*c)) || *c == '.' || *c == '_') t += *c;
    return t.empty() ? std::string("host") : t;
  }();
  return tag;
}

// ".stokeslux-KIND-HOST-PID-": what mkstemp's XXXXXX follow.
std::string temporary_stem(const char* kind) {
  return fmt::format(".stokeslux-{}-{}-{}-", kind, host_tag(), ::getpid());
}

std::string folder_or_dot(const std::string& folder) {
  return folder.empty() ? std::string(".") : folder;
}

std::string cannot_write(const std::string& shown, int e) {
  return fmt::format("{}: cannot write: {}", shown, std::strerror(e));
}

// SIGINT and SIGTERM held while the files of a commit are moved: a commit is not cut in
// half by a signal (a handler that ends the process runs once it is done).
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

 private:
  sigset_t old_;
};

}  // namespace

unsigned output_file_mode() {
  static const unsigned mode = [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666u & ~static_cast<unsigned>(mask);
  }();
  return mode;
}

// Removes the temporary files and staging folders that processes of this host, no longer
// alive, left in `folder` (once per folder and process).
static void remove_stale_temporaries(const std::string& folder) {
  static std::mutex lock;
  static std::set<std::string> done;
  std::error_code ec;
  const fs::path dir = fs::absolute(folder_or_dot(folder), ec);
  {
    const std::lock_guard<std::mutex> hold(lock);
    if (ec || !done.insert(dir.string()).second) return;
  }
  const std::string mine = fmt::format("-{}-", host_tag());
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::string rest;
    for (const char* kind : {".stokeslux-tmp", ".stokeslux-staging"})
      if (name.rfind(kind, 0) == 0) rest = name.substr(std::strlen(kind));
    // rest: -HOST-PID-XXXXXX, this host's only.
    if (rest.size() < mine.size() + 8 || rest.compare(0, mine.size(), mine) != 0) continue;
    const std::string pid_text = rest.substr(mine.size(), rest.size() - mine.size() - 7);
    if (rest[rest.size() - 7] != '-' || pid_text.empty() ||
        pid_text.find_first_not_of("0123456789") != std::string::npos || pid_text.size() > 9)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    // Ours only, never through a link: remove_all removes a link, not what it names.
    struct stat st;
    if (::lstat(it->path().c_str(), &st) != 0 || st.st_uid != ::getuid()) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

PrivateFile create_private_file(const std::string& folder, const std::string& shown) {
  remove_stale_temporaries(folder);
  std::string name = (fs::path(folder_or_dot(folder)) / temporary_stem("tmp")).string() + "XXXXXX";
  // mkstemp: O_RDWR | O_CREAT | O_EXCL, mode 0600; O_CLOEXEC so no plotting child holds it.
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0) throw OutputError(cannot_write(shown, errno));
  return {fd, name};
}

bool folder_takes_new_files(const std::string& folder) {
  try {
    const PrivateFile probe = create_private_file(folder, folder);
    ::close(probe.fd);
    ::unlink(probe.path.c_str());
    return true;
  } catch (const OutputError&) {
    return false;
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  write_file_atomically(path, [&](std::ostream& out) { out << content; });
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           const std::string& shown_name, bool synced) {
  const std::string& shown = shown_name.empty() ? path : shown_name;
  const std::string folder = fs::path(path).parent_path().string();
  const PrivateFile tmp = create_private_file(folder, shown);
  const auto fail = [&](int e) {
    ::unlink(tmp.path.c_str());
    throw OutputError(e ? cannot_write(shown, e) : fmt::format("{}: cannot write", shown));
  };
  {
    __gnu_cxx::stdio_filebuf<char> buffer(tmp.fd, std::ios::out | std::ios::binary);
    std::ostream out(&buffer);
    try {
      write(out);
    } catch (...) {
      buffer.close();
      ::unlink(tmp.path.c_str());
      throw;
    }
    out.flush();
    const int e = errno;
    if (!out) {
      buffer.close();
      fail(e);
    }
    if (::fchmod(tmp.fd, static_cast<mode_t>(output_file_mode())) != 0 ||
        (synced && ::fsync(tmp.fd) != 0) || !buffer.close())
      fail(errno);
  }
  if (std::rename(tmp.path.c_str(), path.c_str()) != 0) fail(errno);
  if (!synced) return;
  // The rename itself survives a crash only once the folder is synced.
  const int dir = ::open(folder_or_dot(folder).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

StagedFiles::StagedFiles(const std::string& final_folder) : final_(folder_or_dot(final_folder)) {
  remove_stale_temporaries(final_);
  std::string name = (fs::path(final_) / temporary_stem("staging")).string() + "XXXXXX";
  if (::mkdtemp(name.data()) == nullptr)
    throw OutputError(fmt::format("{}: cannot write: {}", final_, std::strerror(errno)));
  staging_ = name;
}

StagedFiles::~StagedFiles() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

std::string StagedFiles::path_for(const std::string& name) const {
  return (fs::path(staging_) / name).string();
}

std::string StagedFiles::final_path(const std::string& name) const {
  return final_ == "." ? name : (fs::path(final_) / name).string();
}

void StagedFiles::write(const std::string& name,
                        const std::function<void(std::ostream&)>& content) {
  write_file_atomically(path_for(name), content, final_path(name));
}

void StagedFiles::write(const std::string& name, const std::string& content) {
  write(name, [&](std::ostream& out) { out << content; });
}

std::vector<std::string> StagedFiles::names() const {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::directory_iterator(staging_, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    const std::string n = it->path().filename().string();
    // A staged file's own temporary (a step still writing) is not a result.
    if (n.rfind(".stokeslux-", 0) != 0) out.push_back(n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void StagedFiles::commit() {
  commit(names());
}

void StagedFiles::commit(const std::vector<std::string>& only) {
  // Nothing moves unless every target can take its file.
  for (const std::string& n : only) {
    struct stat st;
    if (::lstat(path_for(n).c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      throw OutputError(fmt::format("{}: cannot write: it was not made", final_path(n)));
    if (::lstat(final_path(n).c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      throw OutputError(fmt::format("{}: cannot write: it is a folder", final_path(n)));
  }
  const SignalsHeld held;
  // The files replaced are kept (hard links in the staging folder) until every move is done.
  const fs::path kept = fs::path(staging_) / ".stokeslux-replaced";
  std::error_code ec;
  fs::create_directory(kept, ec);
  std::vector<int> had(only.size(), 0);  // 1: a file was replaced and kept; 2: one was, unkept
  for (std::size_t i = 0; i < only.size(); ++i) {
    struct stat st;
    if (::lstat(final_path(only[i]).c_str(), &st) != 0) continue;
    had[i] = ::link(final_path(only[i]).c_str(), (kept / only[i]).c_str()) == 0 ? 1 : 2;
  }
  for (std::size_t i = 0; i < only.size(); ++i) {
    if (std::rename(path_for(only[i]).c_str(), final_path(only[i]).c_str()) == 0) continue;
    const int e = errno;
    for (std::size_t j = 0; j < i; ++j)
      if (had[j] == 1)
        std::rename((kept / only[j]).c_str(), final_path(only[j]).c_str());
      else if (had[j] == 0)
        ::unlink(final_path(only[j]).c_str());
    throw OutputError(cannot_write(final_path(only[i]), e));
  }
}

}  // namespace stokeslux
