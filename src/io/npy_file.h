#pragma once
// NumPy's .npy format (version 1.0, little-endian float32, C order): how a camera's planes
// reach the plotting tool (tools/plot_camera.py), which has numpy but no OpenEXR reader.

#include <string>
#include <vector>

namespace stokeslux {

// Throws OutputError naming the file if it cannot be written.
void write_npy(const std::string& path, const std::vector<std::size_t>& shape,
               const std::vector<float>& data);

}  // namespace stokeslux
