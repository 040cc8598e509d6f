#include "run/camera_render.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>

#include "results/tally.h"
#include "transport/backward_walk.h"

namespace stokeslux {

namespace {

// A seed of the camera's own: its streams differ from the histories' and other cameras'.
std::uint64_t camera_seed(std::uint64_t seed, std::size_t camera) {
  std::uint64_t z = seed + 0x632BE59BD9B4E019ULL * (camera + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

int camera_randomizations(const Camera& cam, const SimulationSettings& sim) {
  if (sim.randomizations <= 0) return 0;
  const std::size_t fit = kMaxRandomizationBins / std::max<std::size_t>(cam.pixels(), 1);
  const auto samples = static_cast<std::size_t>(std::max(cam.samples, 0));
  const std::size_t wanted =
      std::clamp<std::size_t>(samples / kCameraPointsPerRandomization, kCameraRandomizations,
                              static_cast<std::size_t>(sim.randomizations));
  const std::size_t r = std::min({wanted, samples, fit});
  return r >= 2 ? static_cast<int>(r) : 0;
}

std::optional<CameraResult> render_camera(const Scene& scene, std::size_t index,
                                          const SimulationSettings& sim, int threads,
                                          const std::function<void(const Progress&)>& progress,
                                          const std::atomic<bool>* interrupt, Team& team) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const Camera& cam = scene.cameras[index];
  const TransportOptions& t = sim.transport;
  const BackwardWalker walker(scene, t);
  TallyLayout layout = make_layout(t.polarized, t.scalar, false, false, false, t.polarized);
  layout.randomizations = camera_randomizations(cam, sim);
  TallyArray tallies(layout, cam.pixels(), /*tails=*/false);
  const std::uint64_t seed = camera_seed(sim.seed, index);
  const auto R = static_cast<std::uint64_t>(layout.randomizations);
  const std::uint64_t samples = static_cast<std::uint64_t>(cam.samples);
  std::vector<PathCounters> counters(threads);
  std::atomic<std::uint64_t> rows_done{0};
  std::mutex report;
  double last_report = 0;
  const int ranks = team.size(), me = team.rank();
  const int my_rows = (cam.height - me + ranks - 1) / ranks;  // rows me, me + ranks, ...

#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int i = 0; i < my_rows; ++i) {
    const int y = me + i * ranks;
    if (interrupt && interrupt->load()) continue;
    PathCounters& mine = counters[omp_get_thread_num()];
    for (int x = 0; x < cam.width; ++x) {
      const std::size_t pixel = static_cast<std::size_t>(y) * cam.width + x;
      for (std::uint64_t s = 0; s < samples; ++s) {
        // RQMC: sample s is point s / R of the pixel's randomization s mod R, the point's
        // first pair its place in the pixel.
        Rng rng =
            R > 0 ? Rng::with_point(seed, pixel * samples + s, static_cast<std::uint32_t>(s / R),
                                    Rng(seed ^ 0x5049584ELL, pixel * R + s % R).next_u64())
                  : Rng(seed, pixel * samples + s);
        std::array<double, kBaseCount> base{};
        Vec3 dir;
        // With a point, its first pair (dimensions 0 and 1).
        const double px = x + rng.uniform(), py = y + rng.uniform();
        if (cam.ray(px, py, dir)) {
          WalkScore score;
          walker.look_pixel(cam.position, dir, cam.pixel_frame(dir), rng, score, mine);
          base[static_cast<int>(Base::pol)] = score.pol;
          base[static_cast<int>(Base::scalar)] = score.scalar;
          base[static_cast<int>(Base::direct)] = score.direct;
          base[static_cast<int>(Base::s1)] = score.more[0];
          base[static_cast<int>(Base::s2)] = score.more[1];
          base[static_cast<int>(Base::s3)] = score.more[2];
        }
        add_sample(tallies, pixel, base, R > 0 ? static_cast<int>(s % R) : 0);
      }
    }
    const std::uint64_t done = ++rows_done;
    if (progress) {
      std::lock_guard lock(report);
      const double now = elapsed();
      if (now - last_report >= 1 || done == static_cast<std::uint64_t>(my_rows)) {
        last_report = now;
        Progress p;
        // This rank's share, as a share of the whole.
        p.done = std::min<std::uint64_t>(done * ranks, cam.height) * cam.width;
        p.total = cam.pixels();
        p.elapsed = now;
        p.unit = "pixels";
        p.label = cam.name;
        progress(p);
      }
    }
  }

  std::vector<std::int64_t> stopped = {interrupt && interrupt->load() ? 1 : 0};
  team.max_all(stopped);
  if (stopped[0]) return std::nullopt;
  PathCounters all;
  for (const PathCounters& c : counters)
    all.merge(c);
  if (ranks > 1) {
    // The other ranks' rows to the root (in rank order: the counters' sum is then
    // reproducible), then the whole image to every rank.
    const auto put_rows = [&](ByteWriter& out, int rank) {
      for (int y = rank; y < cam.height; y += ranks)
        tallies.write_bins(out, static_cast<std::size_t>(y) * cam.width, cam.width);
    };
    const auto get_rows = [&](ByteReader& in, int rank) {
      for (int y = rank; y < cam.height; y += ranks)
        tallies.read_bins(in, static_cast<std::size_t>(y) * cam.width, cam.width);
    };
    std::vector<std::uint8_t> bytes;
    if (team.root()) {
      for (int rank = 1; rank < ranks; ++rank) {
        team.receive_from(rank, bytes);
        ByteReader in(bytes);
        all.merge(in.get<PathCounters>());
        get_rows(in, rank);
      }
    } else {
      ByteWriter out;
      out.put(all);
      put_rows(out, me);
      team.send_to_root(out.bytes());
    }
    ByteWriter whole;
    if (team.root()) {
      whole.put(all);
      for (int rank = 0; rank < ranks; ++rank)
        put_rows(whole, rank);
    }
    team.broadcast(whole.bytes());
    if (!team.root()) {
      ByteReader in(whole.bytes());
      all = in.get<PathCounters>();
      for (int rank = 0; rank < ranks; ++rank)
        get_rows(in, rank);
    }
  }

  CameraResult r;
  r.name = cam.name;
  r.width = cam.width;
  r.height = cam.height;
  r.samples = cam.samples;
  r.randomizations = layout.randomizations;
  r.counters = all;
  const auto image = [&](Channel c) {
    std::vector<Estimate> out(cam.pixels());
    for (std::size_t p = 0; p < out.size(); ++p) {
      // One sample tells nothing of its spread: the error is unknown (NaN: "± unknown" in
      // the table, null in the JSON), never 0.
      out[p] = {tallies.mean(p, c, samples), samples < 2 ? std::numeric_limits<double>::quiet_NaN()
                                                         : tallies.standard_error(p, c, samples)};
    }
    return out;
  };
  if (t.polarized) {
    r.stokes[0] = image(Channel::pol);
    r.stokes[1] = image(Channel::s1);
    r.stokes[2] = image(Channel::s2);
    r.stokes[3] = image(Channel::s3);
  }
  if (t.scalar) r.scalar = image(Channel::scalar);
  if (t.polarized && t.scalar) r.diff = image(Channel::diff);
  r.seconds = elapsed();
  return r;
}

}  // namespace stokeslux
