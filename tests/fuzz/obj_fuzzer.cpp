// libFuzzer target: the Wavefront OBJ loader (io/obj_file.h), every face mapped to one
// material, as a scene with a default material maps them.

#include "fuzz_input.h"
#include "io/obj_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    stokeslux::read_obj(
        stokeslux::fuzz::scratch_file(data, size, ".obj"), {},
        [](const std::string&, const std::string&, const stokeslux::MtlMaterial*) { return 0; });
  } catch (const stokeslux::InputError&) {
  }
  return 0;
}
