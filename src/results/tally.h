#pragma once
// Tallies over histories: for every bin (detectors, then one per grid for its average)
// and every channel of the run's layout (channels.h) the sums of the per-history scores
// and of their squares, and for the checked channels (E: E_pol, or E_scalar without
// polarized transport; and dE where both are computed) what the statistical checks need
// (checks.h): the third and fourth power sums (the variance of the variance) and, for the
// first kTailBins bins, the kTailSize largest scores (of |dE| for dE: the slope of the
// tail of the score distribution). Memory: channels x bins sums.
//
// With randomized quasi-Monte Carlo (TallyLayout::randomizations R > 0) the histories are
// not independent within a randomization, so the per-history variance no longer gives the
// error of the mean: the array also keeps each randomization's sums (R x channels x bins),
// and standard_error() is the scatter of the R randomizations' means. The power sums and
// kept scores stay per history (the checks' view of the score distribution).

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/bytes.h"
#include "core/stats.h"
#include "results/channels.h"
#include "results/history.h"
#include "scene/detectors.h"

namespace stokeslux {

// Where the pure local estimate's share of a history's score is.
enum class LocalPart {
  none,      // not an estimator built on the local estimate (backward)
  whole,     // the score is the local estimate (local)
  separate,  // in HistoryScores::local_* (complete)
};

// The channels whose statistics are checked.
enum class Checked : int { E = 0, dE = 1 };
constexpr int kCheckedCount = 2;

struct PowerSums {
  std::array<double, kCheckedCount> sum3{}, sum4{};  // of E and of dE
  double diff_scalar = 0;                            // of dE * E_scalar, for their covariance
};

class TallyArray {
 public:
  static constexpr std::size_t kTailSize = 100;
  static constexpr std::size_t kTailBins = 1 << 14;

  TallyArray() = default;
  // tails: keep the largest scores of the first kTailBins bins (the checks' tail slope);
  // cameras' pixels do without.
  TallyArray(const TallyLayout& layout, std::size_t bins, bool tails = true);

  const TallyLayout& layout() const { return layout_; }
  std::size_t bins() const { return bins_; }
  const SampleSum& sum(std::size_t bin, Channel c) const {
    return sums_[bin * layout_.size() + layout_.column(c)];
  }
  // Zero sums for a channel the layout does not keep.
  SampleSum sum_or_zero(std::size_t bin, Channel c) const {
    return layout_.has(c) ? sum(bin, c) : SampleSum{};
  }
  // A constant per bin and channel that belongs to every history but is not in the sums:
  // what the estimator computes exactly (Estimator::exact_part), taken from the sums of
  // `exact`, an array of the same layout holding that part as its one history. Only the
  // run's total has offsets; merging leaves them alone.
  void set_offsets(const TallyArray& exact);
  double offset(std::size_t bin, Channel c) const {
    return offsets_.empty() || !layout_.has(c) ? 0.0
                                               : offsets_[bin * layout_.size() + layout_.column(c)];
  }
  // The channel's mean after n histories, its offset included.
  double mean(std::size_t bin, Channel c, std::uint64_t n) const {
    return sum(bin, c).mean(n) + offset(bin, c);
  }
  // The standard error of that mean: from the per-history variance, or with RQMC from the
  // scatter of the randomizations' means (the histories merged being 0 .. n-1, history i
  // of randomization i mod R).
  double standard_error(std::size_t bin, Channel c, std::uint64_t n) const;
  int randomizations() const { return layout_.randomizations; }
  // RQMC: the covariance of two channels' means, from the randomizations' means.
  double mean_covariance(std::size_t bin, Channel a, Channel b, std::uint64_t n) const;
  const PowerSums& power_sums(std::size_t bin) const { return powers_[bin]; }
  // The checked channel's largest scores so far in the bin (|dE| for dE; at most
  // kTailSize, in no particular order); empty past kTailBins, and for dE unless paired.
  std::vector<double> largest(std::size_t bin, Checked c = Checked::E) const;
  // The channel a checked one is.
  Channel channel(Checked c) const { return c == Checked::E ? layout_.primary() : Channel::diff; }

  // Each column as value[a] - value[b] over one array (add_history): the base scores, a
  // zero, then the channels by id; fixed by the layout.
  static constexpr int kZeroSlot = kBaseCount, kFirstChannelSlot = kBaseCount + 1;
  struct ColumnSource {
    int a = kZeroSlot, b = kZeroSlot, out = kFirstChannelSlot;
  };
  const std::array<ColumnSource, kChannelCount>& column_sources() const { return sources_; }

  void clear();
  // Scores at or below the smallest of `total`'s kept ones cannot enter its largest once
  // merged into it (its smallest only grows): a chunk's array need not keep them. The
  // merged result is the same; only the work changes.
  void set_tail_floor(const TallyArray& total);
  // Adds another array's histories (after this one's, for reproducible sums).
  void merge(const TallyArray& o);
  // The sums, power sums and kept scores (not the offsets: those come from the estimator
  // on every rank), for an MPI message or a checkpoint; read() takes them into an array of
  // the same layout and bins (BadBytes where they do not fit), leaving it bit-identical to
  // the one written.
  void write(ByteWriter& out) const;
  void read(ByteReader& in);
  // Bins [first, first + n) alone (their sums and power sums, not kept scores): the
  // pieces of one array filled on several ranks (a camera's rows).
  void write_bins(ByteWriter& out, std::size_t first, std::size_t n) const;
  void read_bins(ByteReader& in, std::size_t first, std::size_t n);
  // The floors of set_tail_floor as numbers (those of `total`), for ranks that do not hold
  // the merged total.
  static std::vector<double> tail_floors(const TallyArray& total);
  void set_tail_floor(const std::vector<double>& floors);
  // One history's values for a bin, one per layout column; with RQMC, of that
  // randomization (ignored without).
  void add(std::size_t bin, const double* values, std::size_t randomization = 0) {
    SampleSum* row = &sums_[bin * layout_.size()];
    for (std::size_t c = 0; c < layout_.size(); ++c)
      row[c].add(values[c]);
    if (!by_randomization_.empty()) {
      const auto R = static_cast<std::size_t>(layout_.randomizations);
      double* r = &by_randomization_[(bin * R + randomization) * layout_.size()];
      for (std::size_t c = 0; c < layout_.size(); ++c)
        r[c] += values[c];
    }
    const double e = values[primary_col_], e2 = e * e;
    const double d = values[diff_col_], d2 = d * d;
    PowerSums& p = powers_[bin];
    p.sum3[0] += e2 * e;
    p.sum4[0] += e2 * e2;
    p.sum3[1] += d2 * d;
    p.sum4[1] += d2 * d2;
    p.diff_scalar += d * values[scalar_col_];
    if (bin < tail_bins_) {
      offer(0, bin, e);
      if (layout_.paired) offer(1, bin, std::fabs(d));
    }
  }

 private:
  // Most scores are below the smallest kept one (the heap's root), or below the floor:
  // one comparison.
  void offer(int c, std::size_t bin, double x) {
    if (x > tail_floor_[c][bin] &&
        (tail_count_[c][bin] < kTailSize || x > tail_[c][bin * kTailSize]))
      keep_large(c, bin, x);
  }
  void keep_large(int c, std::size_t bin, double x);

  TallyLayout layout_;
  int primary_col_ = 0, diff_col_ = 0, scalar_col_ = 0;

  std::array<ColumnSource, kChannelCount> sources_{};
  std::size_t bins_ = 0;
  std::vector<SampleSum> sums_;
  std::vector<double> offsets_;  // bins x columns, or empty
  std::vector<PowerSums> powers_;
  // RQMC: per bin, randomization and column the sum of the scores ([bin][r][column]: a
  // range of bins is one piece, for write_bins).
  std::vector<double> by_randomization_;
  // Per checked channel and tail bin a min-heap of up to kTailSize scores; tail_count_ how
  // many it holds.
  std::size_t tail_bins_ = 0;
  std::array<std::vector<double>, kCheckedCount> tail_;
  std::array<std::vector<std::uint16_t>, kCheckedCount> tail_count_;
  // Per tail bin: keep only scores above (set_tail_floor).
  std::array<std::vector<double>, kCheckedCount> tail_floor_;
};

// The sources of a history's channels: the rows of its HistoryScores, the local estimate's
// share being the score itself for `local` (LocalPart::whole).
struct ScoreRows {
  std::array<const double*, kBaseCount> row{};
  ScoreRows(const HistoryScores& h, LocalPart local);
};

// Adds one sample's base scores (a camera pixel's: pol = S0, scalar, direct, s1..s3) to one
// bin, its channels computed as add_history does; with RQMC, to its randomization.
void add_sample(TallyArray& tallies, std::size_t bin, const std::array<double, kBaseCount>& base,
                int randomization = 0);

// Adds one history to `tallies`: a bin per detector, then one per grid whose pol and
// scalar channels take the history's average over the grid's points, then one per entry of
// its breakdown by light (HistoryScores::by_light) in its primary channel. Returns false if a
// score is not finite (a bug: the tallies are then not to be used). With RQMC, to its
// randomization (HistoryStreams::randomization).
bool add_history(const HistoryScores& h, LocalPart local, const std::vector<DetectorGrid>& grids,
                 TallyArray& tallies, int randomization = 0);

}  // namespace stokeslux
