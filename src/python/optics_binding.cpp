// The optics core for Python, to check things by hand: Fresnel amplitudes and Mueller
// matrices (the engine's own functions, not copies), polarizing elements and changes of
// a Stokes vector's reference frame. Angles are in degrees, as in scene files.

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/frame.h"
#include "core/stokes.h"
#include "io/input_error.h"
#include "io/ior_text.h"
#include "optics/fresnel.h"
#include "optics/polarizers.h"
#include "python/bindings.h"

namespace stokeslux::python {

namespace py = pybind11;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

py::array_t<double> to_numpy(const Mueller& m) {
  py::array_t<double> a({4, 4});
  auto v = a.mutable_unchecked<2>();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      v(i, j) = m(i, j) + 0.0;  // no negative zeros
  return a;
}

// 1.5, 0.96+6.69j, "0.96+6.69i" or "aluminium", checked as a scene file's ior is.
Complex ior_of(const py::object& ior) {
  if (py::isinstance<py::str>(ior)) {
    const IorParse p = parse_ior(ior.cast<std::string>());
    if (!p.error.empty()) throw InputError("ior: " + p.error);
    return p.value;
  }
  const Complex n = ior.cast<Complex>();
  const std::string error = check_ior(n);
  if (!error.empty()) throw InputError("ior: " + error);
  return n;
}

double cos_of_angle(double deg) {
  if (!(deg >= 0 && deg <= 90))
    throw InputError("angle: " + std::to_string(deg) + " is outside 0..90 degrees");
  return std::cos(deg * kDeg);
}

Vec3 vec_of(const std::vector<double>& v, const char* what) {
  if (v.size() != 3) throw InputError(std::string(what) + ": expected 3 components");
  return {v[0], v[1], v[2]};
}

}  // namespace

void bind_optics(py::module_& m) {
  m.def(
      "fresnel_reflection",
      [](const py::object& ior, double angle) {
        const FresnelAmplitudes a = fresnel_amplitudes(ior_of(ior), cos_of_angle(angle));
        return py::make_tuple(a.Rs(), a.Rp(), to_numpy(fresnel_mueller(a)), a.rs, a.rp);
      },
      py::arg("ior"), py::arg("angle"),
      "R_s, R_p, the Mueller matrix (eq. 7, in the plane-of-incidence frames), r_s, r_p "
      "for light from outside onto a medium of relative index `ior` at `angle` degrees");
  m.def(
      "fresnel_transmission",
      [](double eta, double angle) {
        if (!(eta > 0) || !std::isfinite(eta))
          throw InputError("ior: a transmitting interface needs a real index above 0");
        const FresnelTransmission t = fresnel_transmission(eta, cos_of_angle(angle));
        return py::make_tuple(t.total ? 0.0 : t.Ts(), t.total ? 0.0 : t.Tp(),
                              to_numpy(fresnel_transmission_mueller(t)), t.total);
      },
      py::arg("ior"), py::arg("angle"),
      "T_s, T_p, the transmission Mueller matrix and whether the reflection is total");
  m.def(
      "brewster_angle", [](const py::object& ior) { return brewster_angle(ior_of(ior)) / kDeg; },
      py::arg("ior"), "Brewster's angle (degrees); a metal's pseudo-Brewster angle");
  m.def(
      "rotator", [](double phi) { return to_numpy(rotator(phi * kDeg)); }, py::arg("phi"),
      "R(phi) of eq. 2-3: the reference axis turned by phi degrees about the direction");
  m.def(
      "linear_polarizer", [](double theta) { return to_numpy(linear_polarizer(theta * kDeg)); },
      py::arg("theta"), "an ideal linear polarizer, axis at theta degrees from x towards y");
  m.def(
      "linear_diattenuator",
      [](double theta, double t_axis, double t_cross) {
        return to_numpy(linear_diattenuator(theta * kDeg, t_axis, t_cross));
      },
      py::arg("theta"), py::arg("t_axis"), py::arg("t_cross"),
      "a sheet polarizer passing t_axis along its axis and t_cross across it");
  m.def(
      "linear_retarder",
      [](double theta, double retardance) {
        return to_numpy(linear_retarder(theta * kDeg, retardance * kDeg));
      },
      py::arg("theta"), py::arg("retardance"),
      "a linear retarder, fast axis at theta degrees, retardance in degrees");
  m.def(
      "depolarizer", [](double rho) { return to_numpy(depolarizer(rho)); }, py::arg("rho"),
      "an ideal depolarizer of reflectance rho (Lambertian reflection)");
  m.def(
      "change_frame",
      [](const std::vector<double>& stokes, const std::vector<double>& direction,
         const std::vector<double>& reference, const std::vector<double>& new_reference) {
        if (stokes.size() != 4) throw InputError("stokes: expected 4 components");
        const Vec3 raw = vec_of(direction, "direction");
        if (!(length(raw) > 0) || !std::isfinite(length(raw)))
          throw InputError("direction: must be a non-zero, finite vector");
        const Vec3 d = normalize(raw);
        const Frame from = make_frame(d, vec_of(reference, "reference"));
        const Vec3 to = perpendicular_to(d, vec_of(new_reference, "new_reference"));
        const Stokes s{{stokes[0], stokes[1], stokes[2], stokes[3]}, from};
        const Stokes t = s.in_frame(to);
        return std::vector<double>(t.L.begin(), t.L.end());
      },
      py::arg("stokes"), py::arg("direction"), py::arg("reference"), py::arg("new_reference"),
      "the same light's Stokes components with another reference axis (both projected onto "
      "the plane perpendicular to the direction)");
}

}  // namespace stokeslux::python
