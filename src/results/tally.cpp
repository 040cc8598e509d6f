#include "results/tally.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace stokeslux {

TallyArray::TallyArray(const TallyLayout& layout, std::size_t bins, bool tails)
    : layout_(layout),
      bins_(bins),
      sums_(bins * layout.size()),
      powers_(bins),
      by_randomization_(static_cast<std::size_t>(std::max(layout.randomizations, 0)) * bins *
                        layout.size()),
      tail_bins_(tails ? std::min(bins, kTailBins) : 0) {
  for (int c = 0; c < kCheckedCount; ++c) {
    const std::size_t n = c == 0 || layout.paired ? tail_bins_ : 0;
    tail_[c].resize(n * kTailSize);
    tail_count_[c].resize(n);
    tail_floor_[c].assign(n, -std::numeric_limits<double>::infinity());
  }
  primary_col_ = layout.column(layout.primary());
  diff_col_ = layout.column(Channel::diff);
  scalar_col_ = layout.column(Channel::scalar);
  const int shift = layout.polarized ? 0 : 1;  // E's base score: the scalar one of a pair
  const auto slot = [&](const Source& s) {
    switch (s.kind) {
      case Source::base:
        return s.index;
      case Source::primary:
        return s.index + shift;
      case Source::channel:
        return kFirstChannelSlot + s.index;
      default:
        return kZeroSlot;
    }
  };
  for (std::size_t c = 0; c < layout.size(); ++c) {
    const ChannelDef& d = channel_def(layout.channels[c]);
    sources_[c] = {slot(d.a), slot(d.b), kFirstChannelSlot + static_cast<int>(d.id)};
  }
}

namespace {

// Randomization r's histories among the first n (history i belongs to i mod R).
double histories_of(std::uint64_t r, std::uint64_t n, std::uint64_t R) {
  return static_cast<double>(n / R + (r < n % R ? 1 : 0));
}

}  // namespace

double TallyArray::standard_error(std::size_t bin, Channel c, std::uint64_t n) const {
  if (by_randomization_.empty()) return sum(bin, c).standard_error(n);
  const double var = mean_covariance(bin, c, c, n);
  return var > 0 ? std::sqrt(var) : 0;
}

double TallyArray::mean_covariance(std::size_t bin, Channel a, Channel b, std::uint64_t n) const {
  // Each randomization's mean is an unbiased estimate of its own; their scatter, over the
  // randomizations that have histories, gives the error of their average. (The reported
  // mean weights them by their histories, which differ by at most one.)
  const auto R = static_cast<std::uint64_t>(layout_.randomizations);
  const std::uint64_t used = std::min(n, R);
  if (by_randomization_.empty() || used < 2) return 0;
  const std::size_t cols = layout_.size();
  const auto ca = static_cast<std::size_t>(layout_.column(a));
  const auto cb = static_cast<std::size_t>(layout_.column(b));
  double sa = 0, sb = 0, sab = 0;
  for (std::uint64_t r = 0; r < used; ++r) {
    const double* row = &by_randomization_[(bin * R + r) * cols];
    const double h = histories_of(r, n, R);
    const double ma = row[ca] / h, mb = row[cb] / h;
    sa += ma;
    sb += mb;
    sab += ma * mb;
  }
  const double k = static_cast<double>(used);
  return (sab / k - (sa / k) * (sb / k)) / (k - 1);
}

void TallyArray::set_offsets(const TallyArray& exact) {
  offsets_.resize(sums_.size());
  for (std::size_t i = 0; i < sums_.size(); ++i)
    offsets_[i] = exact.sums_[i].sum;
}

std::vector<double> TallyArray::largest(std::size_t bin, Checked checked) const {
  const int c = static_cast<int>(checked);
  if (bin >= tail_count_[c].size()) return {};
  const double* h = &tail_[c][bin * kTailSize];
  return {h, h + tail_count_[c][bin]};
}

void TallyArray::clear() {
  std::fill(sums_.begin(), sums_.end(), SampleSum{});
  std::fill(powers_.begin(), powers_.end(), PowerSums{});
  std::fill(by_randomization_.begin(), by_randomization_.end(), 0.0);
  for (auto& count : tail_count_)
    std::fill(count.begin(), count.end(), 0);
}

void TallyArray::set_tail_floor(const TallyArray& total) {
  for (int c = 0; c < kCheckedCount; ++c)
    for (std::size_t b = 0; b < tail_floor_[c].size(); ++b)
      tail_floor_[c][b] = total.tail_count_[c][b] == kTailSize
                              ? total.tail_[c][b * kTailSize]
                              : -std::numeric_limits<double>::infinity();
}

void TallyArray::merge(const TallyArray& o) {
  for (std::size_t i = 0; i < sums_.size(); ++i)
    sums_[i].merge(o.sums_[i]);
  for (std::size_t b = 0; b < bins_; ++b) {
    for (int c = 0; c < kCheckedCount; ++c) {
      powers_[b].sum3[c] += o.powers_[b].sum3[c];
      powers_[b].sum4[c] += o.powers_[b].sum4[c];
    }
    powers_[b].diff_scalar += o.powers_[b].diff_scalar;
  }
  for (std::size_t i = 0; i < by_randomization_.size(); ++i)
    by_randomization_[i] += o.by_randomization_[i];
  for (int c = 0; c < kCheckedCount; ++c)
    for (std::size_t b = 0; b < tail_count_[c].size(); ++b)
      for (std::size_t i = 0; i < o.tail_count_[c][b]; ++i)
        keep_large(c, b, o.tail_[c][b * kTailSize + i]);
}

void TallyArray::write(ByteWriter& out) const {
  out.put<std::uint64_t>(bins_);
  out.put<std::uint64_t>(layout_.size());
  out.put_vector(sums_);
  out.put_vector(powers_);
  if (!by_randomization_.empty()) out.put_vector(by_randomization_);  // RQMC alone
  for (int c = 0; c < kCheckedCount; ++c) {
    out.put_vector(tail_count_[c]);
    // Each bin's heap as it is (its order too), the bins one after another.
    std::vector<double> kept;
    for (std::size_t b = 0; b < tail_count_[c].size(); ++b)
      kept.insert(
          kept.end(), tail_[c].begin() + static_cast<std::ptrdiff_t>(b * kTailSize),
          tail_[c].begin() + static_cast<std::ptrdiff_t>(b * kTailSize + tail_count_[c][b]));
    out.put_vector(kept);
  }
}

void TallyArray::read(ByteReader& in) {
  if (in.get<std::uint64_t>() != bins_ || in.get<std::uint64_t>() != layout_.size())
    throw BadBytes("the tallies are of another layout");
  in.get_exact(sums_.data(), sums_.size());
  in.get_exact(powers_.data(), powers_.size());
  if (!by_randomization_.empty()) in.get_exact(by_randomization_.data(), by_randomization_.size());
  // Sums of finite scores are finite (a checkpoint is user input).
  for (const SampleSum& x : sums_)
    if (!std::isfinite(x.sum) || !std::isfinite(x.sum2) || x.sum2 < 0)
      throw BadBytes("a sum is not finite");
  for (const PowerSums& p : powers_)
    if (!std::isfinite(p.sum3[0] + p.sum3[1] + p.sum4[0] + p.sum4[1] + p.diff_scalar) ||
        p.sum4[0] < 0 || p.sum4[1] < 0)
      throw BadBytes("a power sum is not finite");
  for (double x : by_randomization_)
    if (!std::isfinite(x)) throw BadBytes("a randomization's sum is not finite");
  for (int c = 0; c < kCheckedCount; ++c) {
    in.get_exact(tail_count_[c].data(), tail_count_[c].size());
    std::size_t total = 0;
    for (std::uint16_t n : tail_count_[c]) {
      if (n > kTailSize) throw BadBytes("a tail holds too many scores");
      total += n;
    }
    const std::vector<double> kept = in.get_vector<double>(total);
    if (kept.size() != total) throw BadBytes("a tail has the wrong size");
    std::size_t at = 0;
    for (std::size_t b = 0; b < tail_count_[c].size(); ++b) {
      double* h = &tail_[c][b * kTailSize];
      for (std::size_t i = 0; i < tail_count_[c][b]; ++i)
        h[i] = kept[at++];
      // keep_large relies on the heap's order (a checkpoint is user input).
      if (!std::is_heap(h, h + tail_count_[c][b], std::greater<>()) ||
          !std::all_of(h, h + tail_count_[c][b], [](double x) { return std::isfinite(x); }))
        throw BadBytes("a tail is not in order");
    }
  }
}

void TallyArray::write_bins(ByteWriter& out, std::size_t first, std::size_t n) const {
  out.put_array(&sums_[first * layout_.size()], n * layout_.size());
  out.put_array(&powers_[first], n);
  const std::size_t per_bin = by_randomization_.size() / std::max<std::size_t>(bins_, 1);
  if (per_bin > 0) out.put_array(&by_randomization_[first * per_bin], n * per_bin);
}

void TallyArray::read_bins(ByteReader& in, std::size_t first, std::size_t n) {
  if (first + n > bins_) throw BadBytes("bins past the array's end");
  in.get_exact(&sums_[first * layout_.size()], n * layout_.size());
  in.get_exact(&powers_[first], n);
  const std::size_t per_bin = by_randomization_.size() / std::max<std::size_t>(bins_, 1);
  if (per_bin > 0) in.get_exact(&by_randomization_[first * per_bin], n * per_bin);
}

std::vector<double> TallyArray::tail_floors(const TallyArray& total) {
  std::vector<double> f;
  for (int c = 0; c < kCheckedCount; ++c)
    for (std::size_t b = 0; b < total.tail_count_[c].size(); ++b)
      f.push_back(total.tail_count_[c][b] == kTailSize ? total.tail_[c][b * kTailSize]
                                                       : -std::numeric_limits<double>::infinity());
  return f;
}

void TallyArray::set_tail_floor(const std::vector<double>& floors) {
  std::size_t at = 0;
  for (int c = 0; c < kCheckedCount; ++c)
    for (std::size_t b = 0; b < tail_floor_[c].size(); ++b)
      tail_floor_[c][b] =
          at < floors.size() ? floors[at++] : -std::numeric_limits<double>::infinity();
}

void TallyArray::keep_large(int c, std::size_t bin, double x) {
  double* h = &tail_[c][bin * kTailSize];
  std::uint16_t& n = tail_count_[c][bin];
  if (n < kTailSize) {
    h[n++] = x;
    std::push_heap(h, h + n, std::greater<>());
  } else if (x > h[0]) {
    std::pop_heap(h, h + n, std::greater<>());
    h[n - 1] = x;
    std::push_heap(h, h + n, std::greater<>());
  }
}

ScoreRows::ScoreRows(const HistoryScores& h, LocalPart local) {
  row[static_cast<int>(Base::pol)] = h.pol.data();
  row[static_cast<int>(Base::scalar)] = h.scalar.data();
  row[static_cast<int>(Base::direct)] = h.direct.data();
  row[static_cast<int>(Base::reweighted)] = h.reweighted.data();
  const bool separate = local == LocalPart::separate;
  row[static_cast<int>(Base::local_pol)] = separate ? h.local_pol.data() : h.pol.data();
  row[static_cast<int>(Base::local_scalar)] = separate ? h.local_scalar.data() : h.scalar.data();
  row[static_cast<int>(Base::split_pol)] = h.split_pol.data();
  row[static_cast<int>(Base::split_scalar)] = h.split_scalar.data();
}

bool add_history(const HistoryScores& h, LocalPart local, const std::vector<DetectorGrid>& grids,
                 TallyArray& tallies, int randomization) {
  const auto r = static_cast<std::size_t>(randomization);
  const TallyLayout& layout = tallies.layout();
  const std::size_t n_det = h.pol.size(), n_col = layout.size();
  const ScoreRows rows(h, local);
  const auto& src = tallies.column_sources();
  std::array<double, TallyArray::kFirstChannelSlot + kChannelCount> value{};
  std::array<double, kChannelCount> column{};
  // A NaN or an infinity anywhere makes the sum of every value non-finite.
  double all = 0;
  for (std::size_t i = 0; i < n_det; ++i) {
    for (int k = 0; k < kHistoryBaseCount; ++k)
      value[k] = rows.row[k][i];
    for (std::size_t c = 0; c < n_col; ++c) {
      const double v = value[src[c].a] - value[src[c].b];
      value[src[c].out] = v;
      column[c] = v;
      all += v * 0;  // 0 for finite v, NaN for NaN or infinite v
    }
    tallies.add(i, column.data(), r);
  }
  const bool finite = all == 0;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    // The average over the points the grid counts (DetectorGrid::left_out).
    const DetectorGrid& grid = grids[g];
    const double n = static_cast<double>(std::max<std::size_t>(grid.counted(), 1));
    double pol = 0, scalar = 0;
    for (std::size_t k = 0; k < grid.points(); ++k) {
      if (grid.is_left_out(k)) continue;
      pol += h.pol[grid.first + k];
      scalar += h.scalar[grid.first + k];
    }
    column.fill(0);
    column[layout.column(Channel::pol)] = pol / n;
    column[layout.column(Channel::scalar)] = scalar / n;
    // The paired difference of the averages, with its own (small) error.
    if (layout.has(Channel::diff)) column[layout.column(Channel::diff)] = (pol - scalar) / n;
    tallies.add(n_det + g, column.data(), r);
  }
  // The breakdown by light, after the grids: each entry a bin of its own whose primary
  // channel holds it (the others zero, not read).
  const std::size_t first = n_det + grids.size();
  const int primary = layout.column(layout.primary());
  for (std::size_t e = 0; e < h.by_light.size(); ++e) {
    column.fill(0);
    column[primary] = h.by_light[e];
    tallies.add(first + e, column.data(), r);
  }
  return finite;
}

void add_sample(TallyArray& tallies, std::size_t bin, const std::array<double, kBaseCount>& base,
                int randomization) {
  const auto& src = tallies.column_sources();
  std::array<double, TallyArray::kFirstChannelSlot + kChannelCount> value{};
  std::array<double, kChannelCount> column{};
  std::copy(base.begin(), base.end(), value.begin());
  for (std::size_t c = 0; c < tallies.layout().size(); ++c) {
    const double v = value[src[c].a] - value[src[c].b];
    value[src[c].out] = v;
    column[c] = v;
  }
  tallies.add(bin, column.data(), static_cast<std::size_t>(randomization));
}

}  // namespace stokeslux
