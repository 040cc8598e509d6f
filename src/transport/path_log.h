#pragma once
// The path of one history, written as it is traced when someone asks for it
// (`run --replay-history I`): where it started, every vertex, how it ended. Off (a null
// pointer, one test per vertex) in every other run.

#include <string>
#include <vector>

#include "core/fast_tls.h"
#include "core/vec3.h"

namespace stokeslux {

struct PathEvent {
  std::string what;  // "emitted", "collision", "left the scene", "absorbed", "detector walk"
  Vec3 point;
  int primitive = -1;  // Hit::primitive (mesh triangles after the primitives), -1: none
  int material = -1;   // index into Scene::materials, -1: none
  int lobe = -1;       // the lobe sampled there, -1: none
  double weight_pol = 0, weight_scalar = 0;  // L0 of the Stokes weight and the scalar one after
};

struct PathLog {
  std::vector<PathEvent> events;
};

// This thread's log, null when no one is listening.
inline PathLog*& path_log() {
  STOKESLUX_FAST_TLS thread_local PathLog* log = nullptr;
  return log;
}

inline void log_path_event(const char* what, const Vec3& p, int primitive = -1, int material = -1,
                           int lobe = -1, double pol = 0, double scalar = 0) {
  if (PathLog* log = path_log())
    log->events.push_back({what, p, primitive, material, lobe, pol, scalar});
}

}  // namespace stokeslux
