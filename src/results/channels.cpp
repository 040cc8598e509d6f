#include "results/channels.h"

namespace stokeslux {

namespace {

constexpr Source base(Base b) {
  return {Source::base, static_cast<int>(b)};
}
constexpr Source primary(Base b) {
  return {Source::primary, static_cast<int>(b)};
}
constexpr Source channel(Channel c) {
  return {Source::channel, static_cast<int>(c)};
}

constexpr std::array<ChannelDef, kChannelCount> kDefs{{
    {Channel::pol, "E_pol", base(Base::pol), {}},
    {Channel::scalar, "E_scalar", base(Base::scalar), {}},
    {Channel::diff, "dE", base(Base::pol), base(Base::scalar)},
    {Channel::direct, "E_direct", base(Base::direct), {}},
    {Channel::indirect, "E_indirect", primary(Base::pol), base(Base::direct)},
    {Channel::local_pol, "E_pol_local", base(Base::local_pol), {}},
    {Channel::local_scalar, "E_scalar_local", base(Base::local_scalar), {}},
    {Channel::missed, "missed_by_local", primary(Base::pol), primary(Base::local_pol)},
    {Channel::split, "split", primary(Base::split_pol), {}},
    {Channel::rest, "rest", primary(Base::pol), primary(Base::split_pol)},
    {Channel::split_diff, "split_dE", base(Base::split_pol), base(Base::split_scalar)},
    {Channel::rest_diff, "rest_dE", channel(Channel::diff), channel(Channel::split_diff)},
    {Channel::reweighted, "E_mirror", base(Base::reweighted), {}},
    {Channel::reweighted_diff, "dE_angular", base(Base::scalar), base(Base::reweighted)},
    {Channel::s1, "S1", base(Base::s1), {}},
    {Channel::s2, "S2", base(Base::s2), {}},
    {Channel::s3, "S3", base(Base::s3), {}},
}};

}  // namespace

const std::array<ChannelDef, kChannelCount>& channel_defs() {
  return kDefs;
}

const ChannelDef& channel_def(Channel c) {
  return kDefs[static_cast<int>(c)];
}

TallyLayout make_layout(bool polarized, bool scalar, bool local, bool split, bool reweighted,
                        bool stokes) {
  TallyLayout l;
  l.polarized = polarized;
  l.paired = polarized && scalar;
  l.col.fill(-1);
  for (const ChannelDef& d : kDefs) {
    const Channel c = d.id;
    const bool kept = c == Channel::local_pol || c == Channel::local_scalar || c == Channel::missed
                          ? local
                      : c == Channel::split || c == Channel::rest || c == Channel::split_diff ||
                              c == Channel::rest_diff
                          ? split
                      : c == Channel::reweighted || c == Channel::reweighted_diff ? reweighted
                      : c == Channel::s1 || c == Channel::s2 || c == Channel::s3  ? stokes
                                                                                  : true;
    if (!kept) continue;
    l.col[static_cast<int>(c)] = static_cast<int>(l.channels.size());
    l.channels.push_back(c);
  }
  return l;
}

}  // namespace stokeslux
