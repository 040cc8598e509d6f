#include "io/results_json.h"

#include <fmt/format.h>

#include "results/quantities.h"

namespace stokeslux {

namespace {

nlohmann::ordered_json vec(const Vec3& v) {
  return {v.x, v.y, v.z};
}

void put(nlohmann::ordered_json& j, const std::string& key, const Estimate& e) {
  j[key] = e.mean;
  j[key + "_err"] = e.err;
}

}  // namespace

nlohmann::ordered_json checks_to_json(const TallyChecks& c) {
  nlohmann::ordered_json j;
  j["passed"] = c.passed;
  j["scored"] = c.scored;
  j["exact"] = c.exact;
  j["mean"] = c.mean;
  j["R"] = c.R;
  j["R_ok"] = c.r_ok;
  j["VOV"] = c.vov;
  j["VOV_ok"] = c.vov_ok;
  j["FOM"] = c.fom;
  j["tail_slope"] = c.tail_slope;
  j["tail_points"] = c.tail_points;
  j["tail_slope_ok"] = c.tail_ok;
  j["trend_points"] = c.trend_points;
  // Not judged (null) with fewer than four snapshots in the run's second half.
  j["R_decline"] = c.trends_judged() ? nlohmann::ordered_json(c.r_decline) : nullptr;
  j["R_decline_ok"] = c.trends_judged() ? nlohmann::ordered_json(c.r_decline_ok) : nullptr;
  j["FOM_trend"] = c.trends_judged() ? nlohmann::ordered_json(c.fom_trend) : nullptr;
  j["FOM_trend_ok"] = c.trends_judged() ? nlohmann::ordered_json(c.fom_trend_ok) : nullptr;
  return j;
}

namespace {

// Everything but `detectors` and `grids`.
nlohmann::ordered_json results_head(const Scene& scene, const RunResult& r,
                                    const std::string& scene_path) {
  const TransportOptions& t = r.settings.transport;
  nlohmann::ordered_json j;
  j["scene"] = scene_path;
  j["histories"] = r.histories;
  j["seconds"] = r.seconds;
  j["threads"] = r.threads;
  j["ranks"] = r.ranks;
  if (r.daylight_reference > 0) j["outside_horizontal_illuminance"] = r.daylight_reference;
  j["seed"] = r.settings.seed;
  j["sampler"] = r.settings.randomizations > 0 ? "rqmc" : "random";
  if (r.settings.randomizations > 0) j["randomizations"] = r.settings.randomizations;
  // What an error bar rests on: its degrees of freedom (a confidence interval's t-factor).
  if (r.histories > 1)
    j["error_degrees_of_freedom"] =
        r.settings.randomizations > 0
            ? std::min<std::uint64_t>(r.histories, r.settings.randomizations) - 1
            : r.histories - 1;
  j["estimator"] = estimator_name(r.settings.estimator);
  if (r.estimator_choice.made) {
    // estimator: auto (run/estimator_choice.h): what each pilot measured.
    nlohmann::ordered_json pilots = nlohmann::ordered_json::array();
    for (const EstimatorTrial& t : r.estimator_choice.trials)
      pilots.push_back({{"estimator", estimator_name(t.estimator)},
                        {"histories", t.histories},
                        {"seconds", t.seconds},
                        {"rms_rel_error", t.rms_rel_error},
                        {"seconds_to_1_percent", t.seconds_to_one_percent()}});
    j["estimator_choice"] = {{"picked", estimator_name(r.estimator_choice.picked)},
                             {"pilots", pilots}};
  }
  j["polarization"] = polarization_name(r.settings.polarization);
  j["stop_reason"] = stop_reason_name(r.stop_reason);
  if (r.settings.target_rel_error > 0) {
    j["target_rel_error"] = r.settings.target_rel_error;
    j["target_quantity"] = target_quantity_name(r.settings.target_quantity);
    if (!r.settings.target_detectors.empty()) j["target_detectors"] = r.settings.target_detectors;
  }
  if (r.settings.time_limit > 0) j["time_limit"] = r.settings.time_limit;
  if (t.reweighted) j["mirror_reflectance"] = r.settings.compare_mirror;
  // The mirror-image chains' depths the run used (specular_chain_depth: auto or given).
  j["specular_chain_depth"] = {{"area_lights", t.specular_chain_depth},
                               {"point_like_lights", t.point_chain_depth}};
  j["maintenance_factor"] = r.settings.maintenance_factor;
  j["units"] = {{"illuminance", "lx"},
                {"luminance", "cd/m^2"},
                {"intensity", "cd"},
                {"flux", "lm"},
                {"length", "m"},
                {"angle", "degree"},
                {"values", maintenance_applies(scene, r.settings.maintenance_factor) ? "maintained"
                                                                                     : "as new"}};
  j["histories_per_second"] = r.seconds > 0 ? static_cast<double>(r.histories) / r.seconds : 0.0;
  j["counters"] = {
      {"collisions", r.counters.collisions},       {"shadow_rays", r.counters.shadow_rays},
      {"contributions", r.counters.contributions}, {"leaked", r.counters.leaked},
      {"truncated", r.counters.truncated},         {"mirror_tree_nodes", r.counters.mirror_nodes}};
  if (!r.specular_split.empty()) j["specular_split"] = r.specular_split;
  return j;
}

nlohmann::ordered_json detector_json(const Scene& scene, const RunResult& r, std::size_t i) {
  const TransportOptions& t = r.settings.transport;
  const DetectorResult& d = r.detectors[i];
  const PointDetector& p = scene.detectors[i];
  nlohmann::ordered_json o;
  o["name"] = p.name;
  o["position"] = vec(p.position);
  if (p.luminance()) {
    // Its quantities are luminances (cd/m^2) of what it sees along `direction`.
    o["type"] = "luminance";
    o["direction"] = vec(p.normal);
    o["unit"] = "cd/m^2";
  } else {
    o["normal"] = vec(p.normal);
  }
  for (const Quantity& q : reported_quantities())
    if (in_json(q, r)) put(o, q.key, q.get(d));
  // MCNP's convention: R of the primary quantity and FOM = 1 / (R^2 T).
  const double R = relative_error(d, t.polarized);
  o["R"] = R;
  o["FOM"] = figure_of_merit(R, r.seconds);
  if (!r.direct_by_light.empty()) {
    // Computed exactly, without error; null for area lights (their direct light is in the
    // histories).
    nlohmann::ordered_json by = nlohmann::ordered_json::array();
    for (const std::vector<double>& light : r.direct_by_light)
      by.push_back(light.empty() ? nlohmann::ordered_json(nullptr)
                                 : nlohmann::ordered_json(light[i]));
    o["E_direct_by_light"] = by;
  }
  if (!d.by_light.empty()) {
    // E (E_pol, or E_scalar without polarized transport) from each light; they add up to E.
    nlohmann::ordered_json mean = nlohmann::ordered_json::array(),
                           err = nlohmann::ordered_json::array();
    for (const Estimate& e : d.by_light) {
      mean.push_back(e.mean);
      err.push_back(e.err);
    }
    o["E_by_light"] = mean;
    o["E_by_light_err"] = err;
  }
  o["checks"] = checks_to_json(d.checks);
  if (d.diff_checks) o["checks"]["dE"] = checks_to_json(*d.diff_checks);
  return o;
}

nlohmann::ordered_json grids_json(const Scene& scene, const RunResult& r) {
  const TransportOptions& t = r.settings.transport;
  nlohmann::ordered_json grids = nlohmann::ordered_json::array();
  for (std::size_t g = 0; g < r.grids.size(); ++g) {
    const DetectorGrid& grid = scene.grids[g];
    nlohmann::ordered_json o;
    o["name"] = grid.name;
    o["nx"] = grid.nx;
    o["ny"] = grid.ny;
    o["corner"] = vec(grid.corner);
    o["u"] = vec(grid.u);
    o["v"] = vec(grid.v);
    o["first_detector"] = grid.first;
    // Points left out of the metrics (inside solids, facing into surfaces, in exclude
    // regions), as indices i * ny + j.
    o["points_counted"] = grid.counted();
    nlohmann::ordered_json left = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < grid.points(); ++k)
      if (grid.is_left_out(k)) left.push_back(k);
    o["left_out"] = std::move(left);
    auto metrics = [&](const GridMetrics& m, const std::string& suffix) {
      put(o, "E_avg_" + suffix, m.avg);
      put(o, "E_min_" + suffix, m.min);
      put(o, "E_max_" + suffix, m.max);
      put(o, "U0_" + suffix, m.u0);
      if (m.has_df) {
        put(o, "DF_avg_" + suffix, m.df_avg);
        put(o, "DF_median_" + suffix, m.df_median);
        put(o, "DF_95_" + suffix, m.df_95);
      }
    };
    if (t.polarized) metrics(r.grids[g].pol, "pol");
    if (t.scalar) metrics(r.grids[g].scalar, "scalar");
    if (r.grids[g].has_diff) put(o, "dE_avg", r.grids[g].diff);
    o["checks"] = checks_to_json(r.grids[g].checks);  // of E_avg
    grids.push_back(o);
  }
  return grids;
}

const char* seen_name(GlareSource::Seen s) {
  switch (s) {
    case GlareSource::Seen::counted:
      return "counted";
    case GlareSource::Seen::behind_eye:
      return "behind the eye";
    case GlareSource::Seen::hidden:
      return "hidden";
    case GlareSource::Seen::dark:
      return "dark";
    case GlareSource::Seen::daylight:
      return "daylight (not rated)";
  }
  return "";
}

nlohmann::ordered_json glare_json(const Scene& scene, const RunResult& r) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.glare.size(); ++k) {
    const GlareResult& g = r.glare[k];
    const PointDetector& eye = scene.detectors[g.detector];
    nlohmann::ordered_json o;
    o["name"] = g.name;
    o["position"] = vec(eye.position);
    o["direction"] = vec(eye.normal);
    o["up"] = vec(scene.observers[k].up);
    put(o, "UGR", g.ugr);  // null where not defined
    put(o, "background_luminance", g.background);
    o["sum"] = g.view.sum;  // of L^2 omega / p^2 over the counted luminaires, exact
    o["outside_validity"] = g.view.outside_validity;
    nlohmann::ordered_json sources = nlohmann::ordered_json::array();
    for (const GlareSource& s : g.view.sources)
      sources.push_back({{"light", s.light},
                         {"seen", seen_name(s.seen)},
                         {"distance", s.distance},
                         {"sigma", s.sigma},
                         {"tau", s.tau},
                         {"luminance", s.luminance},
                         {"solid_angle", s.solid_angle},
                         {"position_index", s.position_index},
                         {"term", s.term}});
    o["sources"] = sources;
    all.push_back(o);
  }
  return all;
}

// Each camera's settings and a summary (the pixels are in OUT_NAME.exr): the image's mean
// luminance and its centre pixel (width / 2, height / 2 from the top) with errors.
nlohmann::ordered_json cameras_json(const Scene& scene, const RunResult& r) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.cameras.size(); ++k) {
    const Camera& cam = scene.cameras[k];
    const CameraResult& c = r.cameras[k];
    nlohmann::ordered_json o;
    o["name"] = c.name;
    o["projection"] = cam.projection == Camera::Projection::fisheye ? "fisheye" : "perspective";
    if (cam.projection == Camera::Projection::perspective) o["fov"] = cam.fov;
    o["width"] = c.width;
    o["height"] = c.height;
    o["samples"] = c.samples;
    if (c.randomizations > 0) o["randomizations"] = c.randomizations;
    o["position"] = vec(cam.position);
    o["forward"] = vec(cam.forward);
    o["right"] = vec(cam.right);
    o["up"] = vec(cam.up);
    o["seconds"] = c.seconds;
    o["counters"] = {{"collisions", c.counters.collisions},
                     {"shadow_rays", c.counters.shadow_rays}};
    const bool pol = !c.stokes[0].empty();
    put(o, "mean_luminance", c.mean_luminance());
    const std::size_t centre = static_cast<std::size_t>(c.height / 2) * c.width + c.width / 2;
    nlohmann::ordered_json p;
    p["x"] = c.width / 2;
    p["y"] = c.height / 2;
    if (pol)
      for (int i = 0; i < 4; ++i)
        put(p, fmt::format("S{}", i), c.stokes[i][centre]);
    if (!c.scalar.empty()) put(p, "L_scalar", c.scalar[centre]);
    o["centre"] = p;
    all.push_back(o);
  }
  return all;
}

}  // namespace

nlohmann::ordered_json light_json(const LightReport& l) {
  nlohmann::ordered_json o;
  o["type"] = l.kind;
  if (l.daylight) {
    // A light at infinity: its flux is what crosses the scene's bounding disc.
    o["flux"] = l.flux;
    o["horizontal_illuminance"] = l.horizontal_illuminance;
    if (!l.model.empty()) {
      o["model"] = l.model;
      o["zenith_luminance"] = l.zenith_luminance;
      o["dop_max"] = l.dop_max;
    } else {
      o["direct_normal_illuminance"] = l.normal_illuminance;
    }
    if (l.sun_known) o["sun"] = {{"azimuth", l.sun_azimuth}, {"altitude", l.sun_altitude}};
    return o;
  }
  o["position"] = vec(l.position);
  o["flux"] = l.flux;
  o["I_max"] = l.i_max;
  o["I_max_direction"] = vec(l.i_max_direction);
  o["beam_angle"] = {l.beam_angle[0], l.beam_angle[1]};
  o["field_angle"] = {l.field_angle[0], l.field_angle[1]};
  if (l.file) {
    o["file"] = l.file->file;
    o["format"] = l.file->format;
    o["table_flux"] = l.table_flux;
    o["lamp_lumens"] = l.file->lamp_lumens > 0 ? nlohmann::ordered_json(l.file->lamp_lumens)
                                               : nlohmann::ordered_json(nullptr);
    o["light_output_ratio"] =
        l.lor > 0 ? nlohmann::ordered_json(l.lor) : nlohmann::ordered_json(nullptr);
    if (l.file->declared_lor > 0) o["declared_light_output_ratio"] = l.file->declared_lor;
    if (!l.file->lamp_sets.empty()) {
      o["lamp_set"] = l.file->lamp_set;
      nlohmann::ordered_json sets = nlohmann::ordered_json::array();
      for (const LampSet& ls : l.file->lamp_sets)
        sets.push_back({{"lamps", ls.count},
                        {"type", ls.type},
                        {"flux", ls.flux},
                        {"color_temperature", ls.color_temperature},
                        {"color_rendering", ls.color_rendering},
                        {"watts", ls.watts}});
      o["lamp_sets"] = std::move(sets);
    }
    o["ballast_factor"] = l.file->ballast_factor;
    o["I_max_C"] = l.i_max_c;
    o["I_max_gamma"] = l.i_max_gamma;
    o["opening"] = {{"shape", l.file->round ? "round" : "rectangular"},
                    {"width", l.file->width},
                    {"length", l.file->length},
                    {"height", l.file->height}};
  }
  if (l.area > 0) {
    o["area"] = l.area;
    o["luminance"] = l.luminance;
    o["size"] = {l.size_u, l.size_v};
  }
  return o;
}

nlohmann::ordered_json lights_json(const Scene& scene) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const Light& l : scene.lights)
    a.push_back(light_json(describe_light(l)));
  return a;
}

nlohmann::ordered_json results_to_json(const Scene& scene, const RunResult& r,
                                       const std::string& scene_path) {
  nlohmann::ordered_json j = results_head(scene, r, scene_path);
  j["lights"] = lights_json(scene);
  nlohmann::ordered_json dets = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.detectors.size(); ++i)
    dets.push_back(detector_json(scene, r, i));
  j["detectors"] = dets;
  j["grids"] = grids_json(scene, r);
  j["glare"] = glare_json(scene, r);
  j["cameras"] = cameras_json(scene, r);
  return j;
}

void write_results_json(std::ostream& out, const Scene& scene, const RunResult& r,
                        const std::string& scene_path) {
  // The head as results_to_json().dump(2) writes it, less its closing brace.
  std::string head = results_head(scene, r, scene_path).dump(2);
  head.erase(head.size() - 2);  // "\n}"
  const auto indented = [](const std::string& text, const char* pad) {
    std::string out = pad;
    for (char c : text) {
      out += c;
      if (c == '\n') out += pad;
    }
    return out;
  };
  const std::string lights = indented(lights_json(scene).dump(2), "  ");
  out << head << ",\n  \"lights\": " << lights.substr(2) << ",\n  \"detectors\": [";
  for (std::size_t i = 0; i < r.detectors.size(); ++i)
    out << (i ? ",\n" : "\n") << indented(detector_json(scene, r, i).dump(2), "    ");
  out << (r.detectors.empty() ? "],\n" : "\n  ],\n");
  const std::string grids = indented(grids_json(scene, r).dump(2), "  ");
  const std::string glare = indented(glare_json(scene, r).dump(2), "  ");
  const std::string cameras = indented(cameras_json(scene, r).dump(2), "  ");
  out << "  \"grids\": " << grids.substr(2) << ",\n  \"glare\": " << glare.substr(2)
      << ",\n  \"cameras\": " << cameras.substr(2) << "\n}\n";
}

}  // namespace stokeslux
