#include "scene/detectors.h"

namespace stokeslux {

std::vector<std::uint64_t> detector_stream_keys(const std::vector<PointDetector>& detectors) {
  std::vector<std::uint64_t> keys;
  keys.reserve(detectors.size());
  for (std::size_t k = 0; k < detectors.size(); ++k) {
    const std::string& name = detectors[k].name;
    if (name.empty()) {
      keys.push_back(k);
      continue;
    }
    std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a, 64 bits
    for (unsigned char c : name)
      h = (h ^ c) * 0x100000001b3ULL;
    keys.push_back(h);
  }
  return keys;
}

}  // namespace stokeslux
