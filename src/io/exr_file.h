#pragma once
// A camera's image as OpenEXR (Debian's libopenexr): 32-bit float channels S0, S1, S2, S3
// (the Stokes vector of the luminance in the camera's frame, cd/m^2), L_scalar (the
// luminance without polarization, same paths), dL = S0 - L_scalar (paired on the same
// paths) and each one's standard error (S0_err, ..., dL_err), for the transports the run
// computed. Rows from the top, as the image is
// seen. Written atomically (io/output_file.h).

#include <map>
#include <string>
#include <vector>

#include "results/results.h"

namespace stokeslux {

// The channel names the file holds for camera result c, in order.
std::vector<std::string> exr_channel_names(const CameraResult& c);
// Throws OutputError naming the file (or `shown`, the file the user asked for, when path is
// a staged one) if it cannot be written.
void write_camera_exr(const std::string& path, const CameraResult& c,
                      const std::string& shown = {});

// Every channel of an EXR file, row by row from the top; width and height set. Throws
// InputError naming the file if it cannot be read.
std::map<std::string, std::vector<float>> read_exr(const std::string& path, int& width,
                                                   int& height);

}  // namespace stokeslux
