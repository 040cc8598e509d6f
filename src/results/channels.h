#pragma once
// What a run tallies, as data: channels (quantities scored per history) times bins
// (detectors, then grid averages). An estimator writes a few base scores per history and
// bin (HistoryScores); every channel is one source minus another, a source being a base
// score or an earlier channel, so a quantity and the difference of two quantities on the
// same paths (dE = E_pol - E_scalar) are tallied alike, each with its own per-history
// variance. The run keeps only the channels its estimator and settings produce
// (TallyLayout): memory is channels x bins, and a writer asks a layout which channels it
// has and reads each channel's key (the results' names: E_pol, dE, ...).

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

namespace stokeslux {

// The base scores (rows of HistoryScores).
enum class Base : int {
  pol,           // illuminance with polarization, lux
  scalar,        // without, on the same paths
  direct,        // the part straight from a light (of pol, or scalar without polarization)
  reweighted,    // the reweighted scalar model (TransportOptions::reweighted)
  local_pol,     // the pure local estimate's share (complete; local: the score itself)
  local_scalar,  //
  split_pol,     // complete's split specular passes' share (CompleteEstimator::balance)
  split_scalar,  //
  // Cameras: a pixel's S1, S2, S3 beside pol = S0 (a history's HistoryScores has none).
  s1,
  s2,
  s3,
};
constexpr int kBaseCount = 11;
constexpr int kHistoryBaseCount = 8;  // the bases HistoryScores holds

enum class Channel : int {
  pol,              // E_pol
  scalar,           // E_scalar
  diff,             // dE = E_pol - E_scalar
  direct,           // E_direct
  indirect,         // E - E_direct (E: E_pol, or E_scalar without polarized transport)
  local_pol,        // E_pol_local
  local_scalar,     // E_scalar_local
  missed,           // E - E_local: what the local estimate misses
  split,            // complete: E's split specular part, and the rest, for balancing
  rest,             //
  split_diff,       // the same for dE
  rest_diff,        //
  reweighted,       // E_mirror: the reweighted scalar model (the constant mirror)
  reweighted_diff,  // dE_angular = E_scalar - E_mirror, the two scalar models' difference
  s1,               // cameras: the pixel's Stokes components S1, S2, S3 (S0 is E_pol)
  s2,               //
  s3,               //
};
constexpr int kChannelCount = 17;

// A source: a base score, E's own base score (pol, or scalar without polarized transport)
// among pol / local / split, or an earlier channel.
struct Source {
  enum Kind { none, base, primary, channel } kind = none;
  int index = 0;  // Base, Channel, or for `primary` the Base of the polarized variant
};

struct ChannelDef {
  Channel id;
  std::string_view key;  // the results' name
  Source a, b;           // value = a - b (b none: a)
};

// Every channel, in tally order (a channel's sources come before it).
const std::array<ChannelDef, kChannelCount>& channel_defs();
const ChannelDef& channel_def(Channel c);

// Which channels a run keeps, and their column in a bin's row.
struct TallyLayout {
  std::vector<Channel> channels;       // in tally order
  std::array<int, kChannelCount> col;  // column of each channel, -1 if not kept
  bool polarized = true;               // E is E_pol (else E_scalar)
  bool paired = false;                 // E_pol and E_scalar both computed: dE is checked too
  // Randomized quasi-Monte Carlo's independent randomizations (HistoryStreams), whose
  // means give the standard errors; 0: independent histories.
  int randomizations = 0;

  bool has(Channel c) const { return col[static_cast<int>(c)] >= 0; }
  int column(Channel c) const { return col[static_cast<int>(c)]; }
  Channel primary() const { return polarized ? Channel::pol : Channel::scalar; }
  std::size_t size() const { return channels.size(); }
};

// polarized / scalar: which transports the run computes (E is E_pol when polarized);
// local: the estimate contains the local estimate (local, complete); split: complete's
// split passes; reweighted: a reweighted scalar model rides along.
// stokes: a camera's pixels, with S1..S3.
TallyLayout make_layout(bool polarized, bool scalar, bool local, bool split, bool reweighted,
                        bool stokes = false);

}  // namespace stokeslux
