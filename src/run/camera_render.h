#pragma once
// Rendering a camera (scene/camera.h): `samples` backward walks per pixel, each from the
// camera through a uniform point of the pixel (a box filter), carrying the whole Mueller
// product of its path (BackwardWalker::look_along), tallied per pixel in the channels x
// bins tallies (S0 = E_pol's channel, E_scalar, the direct part, S1, S2, S3).
//
// Reproducibility: sample s of pixel p draws from its own stream, Rng(camera seed,
// p * samples + s), and each pixel's samples are summed in order by one thread, so the
// image does not depend on the number of threads.
//
// With sampler: rqmc each pixel's samples are camera_randomizations() randomizations of
// scrambled Sobol' points (core/history_streams.h's scheme within the pixel: sample s is
// point s / R of randomization s mod R), the first pair placing the sample in the pixel,
// and a pixel's error is the scatter of its randomizations' means.

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>

#include "results/results.h"
#include "run/runner.h"
#include "run/team.h"
#include "scene/scene.h"

namespace stokeslux {

// A pixel's randomizations with sampler: rqmc. Its samples are few (tens), and two
// needs pull apart: a randomization's points stratify the pixel and the light only when
// they are several (measured on a wall lit by a disc at 64 samples: 8 randomizations of 8
// points gave errors 8 times smaller in variance than independent samples, 32 of 2 only
// 1.07 times), while a pixel's error from R randomizations has R - 1 degrees of freedom
// (±27 % at 8). So: one randomization per kCameraPointsPerRandomization samples, at
// least kCameraRandomizations and at most simulation.randomizations, never more than the
// samples, and within the memory bound kMaxRandomizationBins (pixels x randomizations);
// 0 (independent samples) where fewer than 2 fit.
inline constexpr std::size_t kCameraPointsPerRandomization = 8;
inline constexpr std::size_t kCameraRandomizations = 8;
int camera_randomizations(const Camera& cam, const SimulationSettings& sim);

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
