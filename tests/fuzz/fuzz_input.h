#pragma once
// The readers under fuzzing read files by path (as the command line does), so each input
// goes through a scratch file first: one per fuzzing process, in memory where /dev/shm
// exists.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace stokeslux::fuzz {

// Writes the input to this process's scratch file with the given extension; returns its
// path.
inline std::string scratch_file(const uint8_t* data, size_t size, const char* extension) {
  const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path =
      std::string(dir) + "/stokeslux_fuzz_" + std::to_string(getpid()) + extension;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace stokeslux::fuzz
