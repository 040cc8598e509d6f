#pragma once
// Photometric files of catalogue luminaires: IES LM-63 (1986, 1991, 1995, 2002; type C
// photometry) and EULUMDAT (.ldt). Both become a Photometry (scene/photometry.h) over the
// full C range. Errors (malformed or truncated files, negative or non-finite candela
// values, absurd sizes, unsupported photometry types) throw InputError naming the file and
// line.

#include <memory>
#include <string>

#include "io/input_error.h"

#include "scene/photometry.h"

namespace stokeslux {

std::shared_ptr<const Photometry> read_ies(const std::string& path);
std::shared_ptr<const Photometry> read_eulumdat(const std::string& path);
// By extension: .ies or .ldt (any case).
std::shared_ptr<const Photometry> read_photometric_file(const std::string& path);

}  // namespace stokeslux
