// libFuzzer target: the EULUMDAT reader (io/photometric_file.h).

#include "fuzz_input.h"
#include "io/photometric_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    stokeslux::read_eulumdat(stokeslux::fuzz::scratch_file(data, size, ".ldt"));
  } catch (const stokeslux::InputError&) {
    // Refused with a message: what a reader should do with bad bytes.
  }
  return 0;
}
