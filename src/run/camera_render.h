#pragma once
// Rendering a camera (scene/camera.h): `samples` backward walks per pixel, each from the
// camera through a uniform point of the pixel (a box filter), carrying the whole Mueller
// product of its path (BackwardWalker::look_along), tallied per pixel in the channels x
// bins tallies (S0 = E_pol's channel, E_scalar, the direct part, S1, S2, S3).
//
// Reproducibility: sample s of pixel p draws from its own stream, Rng(camera seed,
// p * samples + s), and each pixel's samples are summed in order by one thread, so the
// image does not depend on the number of threads.

#include <atomic>
#include <functional>
#include <optional>

#include "results/results.h"
#include "run/runner.h"
#include "run/team.h"
#include "scene/scene.h"

namespace stokeslux {

// progress: called now and then from one thread at a time, with done/total in pixels.
// interrupt: once set, the rows not yet begun are skipped, and the image is not returned.
// With MPI ranks (collective): row y is rendered by rank y mod ranks, the root gathers
// them, and every rank returns the image (none if any rank was interrupted).
std::optional<CameraResult> render_camera(const Scene& scene, std::size_t camera,
                                          const SimulationSettings& sim, int threads,
                                          const std::function<void(const Progress&)>& progress = {},
                                          const std::atomic<bool>* interrupt = nullptr,
                                          Team& team = solo_team());

}  // namespace stokeslux
