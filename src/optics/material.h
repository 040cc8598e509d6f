#pragma once
// Surface materials: a weighted set of at most three lobes (optics/lobe.h), in the manner
// of pbrt-v4's BxDFs. Each lobe k carries a share w_k (eq. 21's a and 1 - a for `mix`,
// 1 for the parts of a layered material); the material scatters as sum_k w_k lobe_k.
//
//   lambert         Lambertian (an ideal depolarizer)
//   fresnel         specular Fresnel reflection, eq. 7 (metals with complex ior)
//   mirror          constant reflectance, polarization-neutral
//   mix             eq. 21: a * (Fresnel or mirror, smooth or rough) + (1 - a) * Lambertian
//   dielectric      smooth interface that reflects and refracts
//   thin_dielectric window pane: reflection + undeviated transmission
//   polarizer, retarder   thin direction-preserving sheets
//   rough_fresnel   GGX microfacet reflection
//   coated_diffuse  glossy paint: a coating's reflection over a Lambertian base
//
// Sampling chooses a lobe with probability w_k (materials whose lobes sum to a mixture,
// eq. 21: the weight of the sampled lobe is then its own, docs/physics.md, the mixture), or,
// for layered materials whose parts trade energy with the angle (dielectric, pane, paint),
// with probability proportional to w_k times the lobe's hint at this incidence.
//
// Lobes are held in a std::variant: calling one is a jump, not a virtual call, and a
// material is a value without allocation.

#include <array>
#include <variant>

#include "optics/bxdf.h"
#include "optics/coated_base_lobe.h"
#include "optics/dielectric_lobe.h"
#include "optics/ggx_lobe.h"
#include "optics/lambert_lobe.h"
#include "optics/sheet_lobe.h"
#include "optics/specular_lobe.h"
#include "optics/thin_dielectric_lobe.h"

namespace stokeslux {

using Lobe = std::variant<LambertLobe, SpecularLobe, DielectricLobe, ThinDielectricLobe, SheetLobe,
                          GgxLobe, CoatedBaseLobe>;

// Below this GGX alpha a rough lobe is treated as the smooth delta lobe: its peak would
// be narrower than double precision resolves in a connection.
inline constexpr double kSmoothRoughness = 1e-3;

struct Material {
  static constexpr int kMaxLobes = 3;
  std::array<Lobe, kMaxLobes> lobes{};
  std::array<double, kMaxLobes> share{};
  int count = 0;
  bool adaptive = false;  // lobe choice in proportion to share x hint (else share)

  static Material lambert(double reflectance);
  static Material fresnel(Complex ior);
  static Material mirror(double reflectance);
  // eq. 21 with a Fresnel specular lobe (the paper's surfaces); roughness > 0 makes the
  // specular lobe GGX.
  static Material mix(double specular_fraction, Complex ior, double diffuse_reflectance,
                      double roughness = 0);
  // eq. 21 with a constant-reflectance mirror lobe.
  static Material mix_mirror(double specular_fraction, double specular_reflectance,
                             double diffuse_reflectance);
  static Material dielectric(double ior, double ior_outside);
  static Material thin_dielectric(double ior, double absorptance);
  static Material polarizer(const Vec3& axis, double transmittance, double extinction);
  static Material retarder(const Vec3& axis, double retardance_radians);
  static Material rough_fresnel(Complex ior, double roughness);
  static Material coated_diffuse(double ior, double roughness, double diffuse_reflectance);

  unsigned lobe_flags(int k) const { return summary_.lobe_flags[k]; }
  // Flags of every lobe with a non-zero share, or'ed.
  unsigned flags() const { return summary_.flags; }
  bool has(unsigned flag) const { return flags() & flag; }
  bool has_delta() const { return summary_.delta; }  // null lobes excluded
  bool has_delta_reflection() const { return summary_.delta_reflection; }
  bool has_nondelta() const { return summary_.nondelta; }
  bool has_null() const { return summary_.null; }
  bool refracts() const { return summary_.refraction; }  // a delta transmission that bends
  bool transmits() const { return has(kTransmission); }
  // Every non-delta lobe is Lambertian: what leaves towards any direction on the lit side
  // is the same depolarized intensity, brdf_lambert() per steradian.
  bool lambertian_only() const { return summary_.lambertian_only; }
  double brdf_lambert() const { return summary_.brdf_lambert; }

  // Recomputes what the queries above read; call after changing lobes or shares by hand.
  void refresh();

  // The non-delta lobes summed: the kernel of the local estimate and of next-event
  // estimation (eq. 20; expected-value scoring, docs/physics.md, the local estimate, note 2).
  LobeValue eval(const SurfaceFrame& sf, const Vec3& d_in, const Vec3& d_out) const;
  // The density with which sample() yields the non-delta tracing direction `next`.
  double pdf(const SurfaceFrame& sf, const Vec3& dir, const Vec3& next) const;

  // Chooses a lobe, then a direction. u_lobe, u1, u2 uniform in [0, 1).
  BxdfSample sample(const SurfaceFrame& sf, const Vec3& dir, double u_lobe, double u1, double u2,
                    TransportMode mode) const;
  // Lobe k's own sample, no choice and without its share (the weight a mixture's chosen
  // lobe has: share / choice = 1).
  BxdfSample sample_lobe(int k, const SurfaceFrame& sf, const Vec3& dir, double u1, double u2,
                         TransportMode mode) const;
  // Lobe k forced, no choice: its share times its own sample (complete's specular pass, a
  // pinhole's view split at a pane: every lobe followed, the material's whole weight).
  BxdfSample forced_lobe(int k, const SurfaceFrame& sf, const Vec3& dir, double u1, double u2,
                         TransportMode mode) const;

  // Direction-preserving transmission (null lobes) for light along d, shares included.
  LobeValue null_transmission(const SurfaceFrame& sf, const Vec3& d) const;
  // Delta reflection for light arriving along d_in, towards reflect(d_in, n).
  LobeValue delta_reflection(const SurfaceFrame& sf, const Vec3& d_in) const;

  // The probabilities of choosing each lobe for a path arriving along dir.
  std::array<double, kMaxLobes> choices(const SurfaceFrame& sf, const Vec3& dir) const;

 private:
  void add(const Lobe& lobe, double w);
  // sample_lobe() for every lobe but the Lambertian and smooth Fresnel ones.
  void sample_other_lobe(int k, const SurfaceFrame& sf, const Vec3& dir, double u1, double u2,
                         TransportMode mode, BxdfSample& out) const;
  // An interface's reflection and transmission halves, each of share 1, chosen by their
  // albedo at the incidence.
  template <class L>
  static Material reflect_and_transmit(L lobe);
  bool has_flag_where(unsigned all_of, unsigned none_of) const;

  // Queried at every collision: computed once, not by visiting the lobes each time.
  struct Summary {
    std::array<unsigned, kMaxLobes> lobe_flags{};
    unsigned flags = 0;
    bool delta = false, delta_reflection = false, nondelta = false, null = false;
    bool refraction = false;
    bool lambertian_only = true;
    double brdf_lambert = 0;
    double lambert_share = 0;  // sum of the Lambertian lobes' shares
  } summary_;
};

}  // namespace stokeslux
