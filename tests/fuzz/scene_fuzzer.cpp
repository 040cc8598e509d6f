// libFuzzer target: the scene file reader (io/scene_file.h), from YAML text to a checked
// Scene. The scene stands in tests/fuzz/files/, so the meshes and photometric files the
// seed scenes name are found.

#include "io/scene_file.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    stokeslux::load_scene_text(text, STOKESLUX_FUZZ_FILES "/fuzz.yaml");
  } catch (const stokeslux::InputError&) {
  }
  return 0;
}
