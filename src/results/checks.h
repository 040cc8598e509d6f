#pragma once
// Whether a tally's error can be trusted (MCNP's ten statistical checks, those that apply
// to a point detector): a standard error alone says nothing about a detector close to a
// lit surface, where a rare collision a millimetre away scores a million times the
// average and the variance may not exist at all. For E of every bin (E_pol, or E_scalar
// without polarized transport):
//  - scored: some history scored (a bin never scored counts as unconverged);
//  - R < 0.05, MCNP's bound for point detectors;
//  - VOV < 0.1, the relative variance of the variance,
//    VOV = sum (x - m)^4 / (sum (x - m)^2)^2 - 1 / N;
//  - tail slope >= 3: the largest scores' density falls as x^-n with n >= 3 (otherwise the
//    variance, or the variance of the mean's error, is infinite), n = 1 + the Hill
//    estimate of the tail index over the largest scores kept (TallyArray::largest),
//    capped at 10 as MCNP does; judged from 50,000 histories on (before, the largest
//    scores are the distribution's top few per cent, not its tail);
//  - R falls as 1 / sqrt(N) over the second half of the run: the slope of ln R against
//    ln N, fitted over snapshots taken as chunks are merged, within [-0.75, -0.25];
//  - FOM stable over the second half: the slope of ln FOM against ln N within +-0.5.
// The trend checks need four snapshots in the second half; with fewer (short runs) they
// are not judged and do not fail the bin.
// An exact bin (every history scored the same to round-off: the spread of the scores below
// 1e-6 of the mean, e.g. a detector lit only by point-like lights through mirror images,
// which draw no random number) passes: its R, VOV and trends measure round-off, not
// convergence. It is reported as `exact`.
// dE (where E_pol and E_scalar are both computed) gets the same figures, its tail from the
// largest |dE| and its trends for the first TallyArray::kTailBins bins; its `passed`
// leaves R < 0.05 out (a difference may be zero in truth, so its R may be anything: the
// other checks say whether its error can be trusted), and a dE that is zero in every
// history passes (nothing to check).

#include <algorithm>
#include <cstdint>
#include <vector>

#include "results/results.h"
#include "results/tally.h"

namespace stokeslux {

// Snapshots of every bin's R of E (and of dE's for the first kTailBins bins, when paired)
// as chunks are merged: at every `step` chunks, thinned by half (step doubled) when 32 are
// held, so 16 to 32 snapshots span the run evenly.
class ErrorHistory {
 public:
  explicit ErrorHistory(std::size_t bins = 0, bool paired = false)
      : bins_(bins), diff_bins_(paired ? std::min(bins, TallyArray::kTailBins) : 0) {}
  // After `chunks` chunks (n histories, t seconds) merged into `total`.
  void chunk_merged(std::uint64_t chunks, std::uint64_t n, double t, const TallyArray& total);
  // The snapshots, for an MPI broadcast or a checkpoint; read() into one of the same bins.
  void write(ByteWriter& out) const;
  void read(ByteReader& in);
  std::size_t size() const { return n_.size(); }
  std::uint64_t histories(std::size_t i) const { return n_[i]; }
  double seconds(std::size_t i) const { return t_[i]; }
  // The R snapshot i holds for the bin; NaN where none is kept (dE past diff_bins_).
  float rel_error(std::size_t i, std::size_t bin, Checked c = Checked::E) const;

 private:
  static constexpr std::size_t kMaxSnapshots = 32;
  std::size_t bins_, diff_bins_;
  std::uint64_t step_ = 1;
  std::vector<std::uint64_t> n_;
  std::vector<double> t_;
  std::vector<float> r_;  // snapshot i: bins_ of E, then diff_bins_ of dE
};

// R of a checked channel in a bin after n histories (0 where its mean is 0): the run's
// (with RQMC, the randomizations'), or with per_history the per-history variance's, as if
// the histories were independent. The trend checks follow the latter: it is what shows
// rare large scores, and the randomizations' error is too uncertain (13 % for 32) to fit
// a slope to over half a run.
double bin_rel_error(const TallyArray& t, std::size_t bin, std::uint64_t n, Checked c = Checked::E,
                     bool per_history = false);

// seconds: the run's, for the FOM; traced_seconds: since the first history, the clock of
// the snapshots.
TallyChecks check_tally(const TallyArray& t, std::size_t bin, std::uint64_t n, double seconds,
                        double traced_seconds, const ErrorHistory& history,
                        Checked which = Checked::E);

}  // namespace stokeslux
