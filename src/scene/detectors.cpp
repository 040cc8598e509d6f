#include "scene/detectors.h"

#include "core/hash.h"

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
    keys.push_back(Fnv1a().add(name).value());
  }
  return keys;
}

}  // namespace stokeslux
