#include "io/scene_file.h"

#include "io/yaml_document.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "core/rotation.h"
#include "io/daylight_input.h"
#include "io/input_file.h"
#include "io/mtl_material.h"
#include "io/obj_file.h"
#include "io/photometric_file.h"
#include "scene/light_report.h"
#include "scene/mirror_model.h"
#include "scene/scene_check.h"
#include "scene/specular_chains.h"

namespace stokeslux {

namespace {

// The scene's limits (README, "Scene files"): beyond them the arithmetic of a scene of
// lights and rooms over- or underflows, and no lighting problem needs them.
constexpr double kMaxCoordinate = 1e6;  // m
constexpr double kMinSize = 1e-6;       // m
constexpr double kMaxFlux = 1e12;       // lm
// Counts: each detector point takes about 1.6 kB of tallies, each camera pixel 250 bytes,
// so a million points or 4 megapixels in all stay within 2 GB; more lights or surface
// entries than these are mistakes.
constexpr std::size_t kMaxDetectorPoints = 1'000'000;
constexpr std::size_t kMaxLights = 100'000;
constexpr std::size_t kMaxSurfaces = 1'000'000;
constexpr int kMaxChainDepth = 8;  // the mirror images' deepest chain (BackwardWalker::kMaxChain)
// auto's cost bound where chains do not end (facets facing each other): the chains of every
// depth, summed, at each vertex (a box of six specular faces: 936 chains, depth 4).
constexpr double kAutoChainsPerVertex = 1000;

// Whether any surface (an analytic primitive, a light's body or a mesh triangle) is of
// material m.
bool material_used(const Scene& scene, std::size_t m) {
  const int id = static_cast<int>(m);
  for (const Primitive& p : scene.primitives)
    if (p.material == id) return true;
  for (const TriangleMesh& mesh : scene.meshes)
    if (std::find(mesh.materials.begin(), mesh.materials.end(), id) != mesh.materials.end())
      return true;
  return false;
}

class SceneBuilder {
  // Sheet materials: their axis node and key path, for messages.
  std::map<int, std::pair<YAML::Node, std::string>> sheet_nodes_;
  const std::vector<Material>* materials_ = nullptr;
  int next_material_ = 0;

 public:
  SceneBuilder(const YamlReader& r, std::filesystem::path base_dir)
      : r_(r), base_dir_(std::move(base_dir)) {}

  SceneFile build(const YAML::Node& root) {
    SceneFile out;
    if (!root.IsMap())
      r_.fail(root, "", "a scene must be a map with materials, surfaces, lights, detectors");
    r_.check_map(root, "", {"materials", "surfaces", "lights", "detectors", "simulation"});
    if (root["materials"]) materials(root["materials"], out.scene);
    if (root["surfaces"]) surfaces(root["surfaces"], out.scene);
    lights(r_.require(root, "", "lights"), out.scene);
    detectors(r_.require(root, "", "detectors"), out.scene);
    if (root["simulation"]) simulation(root["simulation"], out.settings, out.scene);
    if (glare_node_ && dark_light_)
      r_.fail(dark_light_->first, dark_light_->second,
              fmt::format("a glare observer ('{}') needs the luminous opening of every point-like "
                          "light, and this one has none: give it opening: {{width, length, "
                          "height}} or {{diameter, height}} in m",
                          out.scene.observers.front().name));
    const bool point_like = std::any_of(out.scene.lights.begin(), out.scene.lights.end(),
                                        [](const Light& l) { return l.point_like(); });
    const EstimatorKind est = out.settings.estimator;
    if (luminance_node_ && (est == EstimatorKind::local || est == EstimatorKind::direct))
      r_.fail(*luminance_node_, "detectors",
              fmt::format("a luminance detector needs estimator complete or backward (the {} "
                          "estimator cannot score a pinhole)",
                          estimator_name(est)));
    if (est == EstimatorKind::local) {
      // The paper's pure local estimate scores at diffuse vertices only: light whose last
      // reflection (or refraction) before the detector is specular never reaches its tally.
      std::vector<std::string> specular;
      for (std::size_t m = 0; m < out.scene.materials.size(); ++m) {
        const Material& mat = out.scene.materials[m];
        if ((mat.has_delta_reflection() || mat.refracts()) && material_used(out.scene, m))
          specular.push_back(out.scene.material_names[m]);
      }
      if (!specular.empty()) {
        std::string list;
        for (const std::string& n : specular)
          list += (list.empty() ? "'" : ", '") + n + "'";
        warnings_.push_back(fmt::format(
            "estimator local misses the light whose last reflection before a detector is "
            "specular (materials {}): estimator complete (the default) or backward finds it",
            list));
      }
    }
    if (point_like && !unreachable_.empty() &&
        (est == EstimatorKind::complete || est == EstimatorKind::backward)) {
      std::string list, lights;
      for (const std::string& u : unreachable_)
        list += (list.empty() ? "" : ", ") + u;
      for (std::size_t i = 0; i < out.scene.lights.size(); ++i)
        if (out.scene.lights[i].point_like())
          lights += fmt::format("{}lights.{} ({})", lights.empty() ? "" : ", ", i,
                                light_kind_name(out.scene.lights[i].kind));
      warnings_.push_back(fmt::format(
          "point-like lights seen through refraction or in curved specular surfaces are out of "
          "reach of the {} estimator, which leaves that light out: {} through {}; estimator: "
          "direct finds it",
          out.settings.estimator_label(), lights, list));
    }
    if (out.settings.transport.reweighted) {
      if (!out.settings.transport.scalar)
        r_.fail(root["simulation"], "simulation.compare_mirror",
                "the mirror model is scalar: it needs polarization 'both' or 'off'");
      out.scene.reweighted =
          ReweightedModel(out.scene.materials,
                          constant_mirror_model(out.scene.materials, out.settings.compare_mirror));
    }
    // Maintained values (EN 12464-1): every light's flux times the maintenance factor, so
    // every illuminance, luminance and intensity reported is the maintained one.
    for (Light& l : out.scene.lights)
      if (!l.at_infinity()) l.flux *= out.settings.maintenance_factor;
    out.scene.build();
    if (!out.scene.openings.empty() && out.scene.infinite_lights.empty())
      warnings_.push_back(
          "the openings (surfaces with portal: true and no material) serve only a sky or the "
          "sun, and the scene has neither: they do nothing");
    leave_out_blocked_grid_points(out.scene, root["detectors"]);
    // Only a set sun can leave a scene without light (every other light has a flux > 0).
    if (!(out.scene.total_flux() > 0))
      r_.fail(root["lights"], "lights",
              "no light reaches the scene: the sun is below the horizon (give a sky, or "
              "another time)");
    // A light whose flux cannot leave it: mounted above the ceiling, inside a wall, or
    // facing a surface right in front of it.
    // 1024 rays a light (the fraction's standard error at most 1.6 %; the warning is for
    // lights more than half stopped), fewer when there are thousands (at least 256: below
    // 3.2 %): 100,000 point lights took 52 s to read with 4096 each, and this check was
    // 40 % of reading a small scene, every value of a sweep.
    const std::size_t n_lights = out.scene.lights.size();
    const int rays =
        n_lights <= 1000 ? 1024 : std::max(256, static_cast<int>(1'024'000 / n_lights));
    for (std::size_t i = 0; i < out.scene.lights.size(); ++i) {
      const double blocked = blocked_fraction(out.scene, static_cast<int>(i), rays);
      if (blocked > 0.5)
        warnings_.push_back(fmt::format(
            "lights.{} ({}): {:.0f} % of its flux is stopped at once, by a surface closer than "
            "1 cm or by the back of a one-sided surface: is it above the ceiling or inside a "
            "wall?",
            i, light_kind_name(out.scene.lights[i].kind), 100 * blocked));
    }
    choose_chain_depths(out);
    out.warnings = warnings_;
    out.mtl_materials = mtl_descriptions_;
    out.inputs = inputs_;
    return out;
  }

 private:
  // The mirror-image depths. `auto` (the default): area lights through single facets (the
  // best measured; longer chains find them by hitting), point-like lights through the
  // longest chain the setup analysis finds (scene/specular_chains.h), at most
  // kMaxChainDepth. Chains of k >= 2 planar reflections are tried over every sequence of
  // mirror planes, P (P - 1)^(k - 1) of them at each vertex: a curved glossy mesh (one
  // plane per triangle) would make a run hang, so a depth is lowered to the largest whose
  // chains stay within kMaxChainsPerVertex, and said; single reflections go through the
  // mirror tree and stay.
  void choose_chain_depths(SceneFile& out) {
    TransportOptions& t = out.settings.transport;
    const int fits_area = affordable_chain_depth(out.scene.mirrors.size(), t.specular_chain_depth);
    if (fits_area < t.specular_chain_depth) {
      warnings_.push_back(fmt::format(
          "simulation.specular_chain_depth {} lowered to {}: the scene's {} mirror planes make "
          "{:.3g} chains of {} reflections at every vertex; longer chains reach area lights "
          "only by hitting them, and point-like lights not at all (estimator: direct finds "
          "them)",
          t.specular_chain_depth, fits_area, out.scene.mirrors.size(),
          chains_per_vertex(out.scene.mirrors.size(), fits_area + 1), fits_area + 1));
      t.specular_chain_depth = fits_area;
    }
    if (!chain_depth_auto_) {
      t.point_chain_depth = std::max(1, t.specular_chain_depth);
      return;
    }
    const ChainAnalysis chains = analyse_specular_chains(out.scene, kMaxChainDepth);
    const std::size_t planes = out.scene.mirrors.size();
    const int fits = affordable_chain_depth(planes, kMaxChainDepth);
    // Point-like lights: every chain where chains end (no other route finds that light);
    // where facets face each other and chains do not end, as deep as kAutoChainsPerVertex
    // allows, the light of longer chains (a reflectance to the power of the depth) said
    // to be left out.
    int bounded = 1;
    double total = 0;
    for (int k = 1; k <= fits; ++k) {
      total += chains_per_vertex(planes, k);
      if (total > kAutoChainsPerVertex) break;
      bounded = k;
    }
    const int point = chains.depth(kMaxChainDepth);
    t.point_chain_depth =
        std::max(1, std::min(chains.unbounded() ? std::min(point, bounded) : point, fits));
    // Area lights are found by hitting them too, so their depth is a matter of variance:
    // the longest chain where chains end; where they do not end, one (every longer chain
    // enumerated at every vertex costs more than it saves: the paper room's figures in
    // docs/physics.md).
    if (!chains.unbounded(true))
      t.specular_chain_depth = std::max(1, std::min(chains.depth(kMaxChainDepth, true), fits));
    // Point-like lights whose chains go deeper than the images reach: that light is lost.
    for (std::size_t i = 0; i < chains.lights.size(); ++i) {
      const LightChains& l = chains.lights[i];
      if (l.area || l.depth <= t.point_chain_depth) continue;
      std::string facets;
      for (std::size_t k = 0; k < l.planes.size(); ++k)
        facets += (k ? ", " : "") + mirror_name(out.scene, l.planes[k]);
      warnings_.push_back(fmt::format(
          "lights.{} ({}) can reach the detectors through chains of more than {} specular "
          "reflections (as {}{}), beyond the mirror images ({}): that light is left out "
          "(estimator: direct finds it; or give simulation.specular_chain_depth)",
          i, light_kind_name(out.scene.lights[i].kind), t.point_chain_depth, facets,
          l.planes.size() >= static_cast<std::size_t>(chains.searched) ? ", ..." : "",
          t.point_chain_depth == kMaxChainDepth
              ? fmt::format("at most {} deep", kMaxChainDepth)
              : fmt::format("the scene's {} mirror planes make {:.3g} chains of {} at every "
                            "vertex",
                            planes, chains_per_vertex(planes, t.point_chain_depth + 1),
                            t.point_chain_depth + 1)));
    }
    if (chains.cut_short)
      warnings_.push_back(fmt::format(
          "the search for chains of specular facets from point-like lights through the scene's "
          "{} mirror planes stopped before its end; chains longer than {} may exist and would "
          "be left out (give simulation.specular_chain_depth to choose)",
          out.scene.mirrors.size(), t.point_chain_depth));
  }

  // A mirror plane as the scene file names it: its surface entry and material.
  std::string mirror_name(const Scene& scene, int plane) const {
    const MirrorPlane& f = scene.mirrors[plane];
    std::string where = "a light's body";
    if (f.primitive >= 0) {
      if (static_cast<std::size_t>(f.primitive) < surface_paths_.size())
        where = surface_paths_[f.primitive];
    } else if (!f.triangle_ids.empty()) {
      std::size_t t = static_cast<std::size_t>(f.triangle_ids.front()) - scene.primitives.size();
      for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        if (t < scene.meshes[m].triangles.size()) {
          if (m < mesh_paths_.size()) where = mesh_paths_[m];
          break;
        }
        t -= scene.meshes[m].triangles.size();
      }
    }
    return fmt::format("{} '{}'", where, scene.material_names[f.material]);
  }

  void materials(const YAML::Node& node, Scene& scene) {
    const std::string path = "materials";
    materials_ = &scene.materials;
    if (!node.IsMap()) r_.fail(node, path, "expected a map from material names to materials");
    for (const auto& kv : node) {
      const std::string name = r_.key(kv.first, path);
      if (names_.count(name))
        r_.fail(kv.first, path, fmt::format("duplicate material '{}'", shortened(name)));
      names_[name] = static_cast<int>(scene.materials.size());
      scene.material_names.push_back(name);
      next_material_ = static_cast<int>(scene.materials.size());
      scene.materials.push_back(material(kv.second, join(path, name)));
    }
  }

  Material material(const YAML::Node& m, const std::string& path) {
    if (!m.IsMap()) r_.fail(m, path, "expected a map with a 'type'");
    const int type =
        r_.choice(r_.require(m, path, "type"), join(path, "type"),
                  {"lambert", "fresnel", "mirror", "mix", "dielectric", "thin_dielectric",
                   "polarizer", "retarder", "rough_fresnel", "coated_diffuse"});
    auto reflectance = [&](const char* key) {
      return r_.in_range(r_.require(m, path, key), join(path, key), 0, 1);
    };
    auto ior = [&] { return r_.ior(r_.require(m, path, "ior"), join(path, "ior")); };
    // A dielectric's index: real (a complex index would be an absorbing medium, whose
    // transmitted wave is not a ray).
    auto real_ior = [&](const char* key, double fallback) {
      if (!m[key]) return fallback;
      const Complex n = r_.ior(m[key], join(path, key));
      if (n.imag() != 0)
        r_.fail(m[key], join(path, key),
                "a transmitting material needs a real refractive index (no absorption term)");
      return n.real();
    };
    auto roughness = [&](bool required) {
      if (!required && !m["roughness"]) return 0.0;
      const YAML::Node n = r_.require(m, path, "roughness");
      const double r = r_.number(n, join(path, "roughness"));
      if (r < 0 || r > 1)
        r_.fail(n, join(path, "roughness"),
                fmt::format("roughness (GGX alpha) must be in [0, 1], got {}", r));
      return r;
    };
    auto axis = [&] { return r_.direction(r_.require(m, path, "axis"), join(path, "axis")); };
    switch (type) {
      case 0:
        r_.check_map(m, path, {"type", "reflectance"});
        return Material::lambert(reflectance("reflectance"));
      case 1:
        r_.check_map(m, path, {"type", "ior"});
        return Material::fresnel(ior());
      case 2:
        r_.check_map(m, path, {"type", "reflectance"});
        return Material::mirror(reflectance("reflectance"));
      case 4: {
        r_.check_map(m, path, {"type", "ior", "ior_outside"});
        r_.require(m, path, "ior");
        return Material::dielectric(real_ior("ior", 1.5), real_ior("ior_outside", 1.0));
      }
      case 5: {
        r_.check_map(m, path, {"type", "ior", "absorptance"});
        r_.require(m, path, "ior");
        const double a =
            m["absorptance"] ? r_.in_range(m["absorptance"], join(path, "absorptance"), 0, 1) : 0.0;
        if (a >= 1)
          r_.fail(m["absorptance"], join(path, "absorptance"), "absorptance must be below 1");
        return Material::thin_dielectric(real_ior("ior", 1.52), a);
      }
      case 6: {
        r_.check_map(m, path, {"type", "axis", "transmittance", "extinction"});
        const double t = m["transmittance"] ? reflectance("transmittance") : 1.0;
        const double e = m["extinction"] ? reflectance("extinction") : 0.0;
        sheet_nodes_[next_material_] = {m["axis"], join(path, "axis")};
        return Material::polarizer(axis(), t, e);
      }
      case 7: {
        r_.check_map(m, path, {"type", "axis", "retardance"});
        // Degrees; a retardance is periodic, and beyond 10^6 degrees its cosine is noise.
        const double deg =
            r_.in_range(r_.require(m, path, "retardance"), join(path, "retardance"), -1e6, 1e6);
        sheet_nodes_[next_material_] = {m["axis"], join(path, "axis")};
        return Material::retarder(axis(), deg * std::numbers::pi / 180);
      }
      case 8:
        r_.check_map(m, path, {"type", "ior", "roughness"});
        return Material::rough_fresnel(ior(), roughness(true));
      case 9: {
        r_.check_map(m, path, {"type", "ior", "roughness", "diffuse_reflectance"});
        r_.require(m, path, "ior");
        return Material::coated_diffuse(real_ior("ior", 1.5), roughness(false),
                                        reflectance("diffuse_reflectance"));
      }
      default: {
        r_.check_map(m, path,
                     {"type", "specular_fraction", "diffuse_reflectance", "specular", "ior",
                      "specular_reflectance", "roughness"});
        const double a = reflectance("specular_fraction");
        const double rho_d = reflectance("diffuse_reflectance");
        const bool mirror = m["specular"] && r_.choice(m["specular"], join(path, "specular"),
                                                       {"fresnel", "mirror"}) == 1;
        if (mirror) {
          if (m["ior"])
            r_.fail(m["ior"], path, "'ior' belongs to a Fresnel lobe, not 'specular: mirror'");
          if (m["roughness"])
            r_.fail(m["roughness"], path,
                    "'roughness' needs a Fresnel lobe, not 'specular: mirror'");
          return Material::mix_mirror(a, reflectance("specular_reflectance"), rho_d);
        }
        if (m["specular_reflectance"])
          r_.fail(m["specular_reflectance"], path,
                  "'specular_reflectance' needs 'specular: mirror'; a Fresnel lobe takes 'ior'");
        return Material::mix(a, ior(), rho_d, roughness(false));
      }
    }
  }

  // A sheet (polarizer, retarder) needs an axis that has a direction on the sheet: not
  // along the normal of the surface it lies on.
  void check_sheet_axis(int material, const Vec3& normal, const std::string& surface) {
    const auto it = sheet_nodes_.find(material);
    if (it == sheet_nodes_.end()) return;
    const Vec3 axis = std::get<SheetLobe>(materials_->at(material).lobes[0]).axis;
    if (length(cross(axis, normalize(normal))) < 1e-6)
      r_.fail(it->second.first, it->second.second,
              fmt::format("the sheet's axis is parallel to the normal of {} it lies on: give an "
                          "axis within the sheet",
                          surface));
  }

  int material_ref(const YAML::Node& s, const std::string& path) {
    return material_ref_at(r_.require(s, path, "material"), join(path, "material"));
  }

  int material_ref_at(const YAML::Node& n, const std::string& key_path) {
    const std::string name = r_.string(n, key_path);
    const auto it = names_.find(name);
    if (it == names_.end()) {
      std::string known;
      for (const auto& [k, v] : names_)
        known += (known.empty() ? "" : ", ") + k;
      r_.fail(n, key_path,
              fmt::format("unknown material '{}' (defined: {})", shortened(name),
                          known.empty() ? "none" : shortened(known)));
    }
    return it->second;
  }

  bool facing_inward(const YAML::Node& s, const std::string& path) {
    return r_.choice(r_.require(s, path, "facing"), join(path, "facing"), {"inward", "outward"}) ==
           0;
  }

  // Positions and extents: within 10^6 m of the origin (the scene's limits, README).
  Vec3 point(const YAML::Node& s, const std::string& path, const char* key) {
    const YAML::Node n = r_.require(s, path, key);
    const Vec3 v = r_.vec3(n, join(path, key));
    if (std::fabs(v.x) > kMaxCoordinate || std::fabs(v.y) > kMaxCoordinate ||
        std::fabs(v.z) > kMaxCoordinate)
      r_.fail(n, join(path, key),
              fmt::format("coordinates must be within {:g} m of the origin", kMaxCoordinate));
    return v;
  }
  // A size (a radius): from 10^-6 to 10^6 m.
  double size(const YAML::Node& n, const std::string& path) const {
    r_.positive(n, path);
    return r_.in_range(n, path, kMinSize, kMaxCoordinate);
  }

  // A surface's `portal` (scene/portals.h): -1 absent (a thin sheet is one), 0 false, 1 true.
  signed char portal_flag(const YAML::Node& s, const std::string& path) const {
    if (!s["portal"]) return -1;
    return static_cast<signed char>(
        r_.choice(s["portal"], join(path, "portal"), {"false", "true"}));
  }
  // A rect or disc with `portal: true` and no material is an opening: a portal, no surface.
  static bool opening(const YAML::Node& s, signed char portal) {
    return portal == 1 && !s["material"];
  }

  void surfaces(const YAML::Node& node, Scene& scene) {
    r_.sequence(node, "surfaces");
    if (node.size() > kMaxSurfaces)
      r_.fail(node, "surfaces",
              fmt::format("{} surfaces is more than the {} a scene may have (meshes hold more)",
                          node.size(), kMaxSurfaces));
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node s = node[i];
      const std::string path = join("surfaces", i);
      if (!s.IsMap()) r_.fail(s, path, "expected a map with a 'type'");
      const int type = r_.choice(r_.require(s, path, "type"), join(path, "type"),
                                 {"box", "rect", "disc", "sphere", "mesh"});
      const std::size_t first_primitive = scene.primitives.size();
      if (type == 4) {
        mesh(s, path, scene);
        note_reach(scene, first_primitive, path, s["file"].as<std::string>());
        continue;
      }
      switch (type) {
        case 0: {
          r_.check_map(s, path, {"type", "min", "max", "material", "facing"});
          const Vec3 lo = point(s, path, "min"), hi = point(s, path, "max");
          for (int a = 0; a < 3; ++a)
            if (!(hi[a] > lo[a]))
              r_.fail(s["max"], join(path, "max"),
                      "the box must have positive size: every component of max must exceed min");
          const int mat = material_ref(s, path);
          for (const Vec3& n : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}})
            check_sheet_axis(mat, n, fmt::format("{} (a face)", path));
          add_box(scene, lo, hi, mat, facing_inward(s, path));
          break;
        }
        case 1: {
          r_.check_map(s, path, {"type", "center", "u", "v", "material", "portal"});
          const Vec3 c = point(s, path, "center"), u = point(s, path, "u"), v = point(s, path, "v");
          check_rect_axes(s, path, u, v);
          const signed char portal = portal_flag(s, path);
          Primitive body = make_rect(c, u, v, -1, true);
          if (opening(s, portal)) {
            scene.openings.push_back(Portal::of(body));
            continue;
          }
          body.material = material_ref(s, path);
          body.portal = portal;
          check_sheet_axis(body.material, cross(u, v), path);
          scene.primitives.push_back(body);
          break;
        }
        case 2: {
          r_.check_map(s, path, {"type", "center", "normal", "radius", "material", "portal"});
          const Vec3 c = point(s, path, "center");
          const Vec3 n = r_.direction(r_.require(s, path, "normal"), join(path, "normal"));
          const double radius = size(r_.require(s, path, "radius"), join(path, "radius"));
          const signed char portal = portal_flag(s, path);
          Primitive body = make_disc(c, n, radius, -1);
          if (opening(s, portal)) {
            scene.openings.push_back(Portal::of(body));
            continue;
          }
          body.material = material_ref(s, path);
          body.portal = portal;
          check_sheet_axis(body.material, n, path);
          scene.primitives.push_back(body);
          break;
        }
        default: {
          r_.check_map(s, path, {"type", "center", "radius", "material", "facing"});
          const Vec3 c = point(s, path, "center");
          const double radius = size(r_.require(s, path, "radius"), join(path, "radius"));
          scene.primitives.push_back(
              make_sphere(c, radius, facing_inward(s, path), material_ref(s, path)));
          break;
        }
      }
      note_reach(scene, first_primitive, path, r_.string(s["type"], join(path, "type")));
    }
  }

  // Surfaces through which a point-like light can only be seen by a path that no
  // estimator but `direct` builds: refracting ones, and curved ones with a delta
  // reflection (planar facets are reached by mirror images). Called after each surface.
  void note_reach(const Scene& scene, std::size_t first_primitive, const std::string& path,
                  const std::string& what) {
    surface_paths_.resize(scene.primitives.size(), path);
    mesh_paths_.resize(scene.meshes.size(), path);
    bool refracts = false, curved_mirror = false;
    for (std::size_t i = first_primitive; i < scene.primitives.size(); ++i) {
      const Primitive& p = scene.primitives[i];
      if (p.material < 0) continue;
      const Material& m = scene.materials[p.material];
      refracts = refracts || m.refracts();
      curved_mirror = curved_mirror || (!p.planar() && m.has_delta_reflection());
    }
    if (!scene.meshes.empty() && reach_meshes_ < scene.meshes.size()) {
      for (; reach_meshes_ < scene.meshes.size(); ++reach_meshes_)
        for (int mat : scene.meshes[reach_meshes_].materials)
          refracts = refracts || (mat >= 0 && scene.materials[mat].refracts());
    }
    if (refracts || curved_mirror)
      unreachable_.push_back(
          fmt::format("{} ({}, {})", path, what, refracts ? "refracting" : "curved specular"));
  }

  // {type: mesh, file, material | materials: {NAME: material} + default_material, transform}
  void mesh(const YAML::Node& s, const std::string& path, Scene& scene) {
    r_.check_map(s, path,
                 {"type", "file", "material", "materials", "default_material", "transform",
                  "facing", "portal"});
    const YAML::Node file = r_.require(s, path, "file");
    const std::string full = (base_dir_ / r_.string(file, join(path, "file"))).string();
    inputs_.push_back(full);
    if (s["material"] && (s["materials"] || s["default_material"]))
      r_.fail(s["material"], join(path, "material"),
              "give either one material or a materials map with a default_material");
    const int single = s["material"] ? material_ref(s, path) : -2;
    const int fallback = s["default_material"] ? material_ref_at(s["default_material"],
                                                                 join(path, "default_material"))
                                               : -2;
    std::map<std::string, int> map;
    // materials: from_mtl: each usemtl name its own material, built from the MTL file.
    const bool from_mtl =
        s["materials"] && s["materials"].IsScalar() && s["materials"].Scalar() == "from_mtl";
    if (s["materials"] && !from_mtl) {
      const YAML::Node m = s["materials"];
      if (!m.IsMap())
        r_.fail(m, join(path, "materials"),
                "expected a map from OBJ groups or usemtl names to materials");
      for (const auto& kv : m) {
        const std::string name = r_.key(kv.first, join(path, "materials"));
        map[name] = material_ref_at(kv.second, join(join(path, "materials"), name));
      }
    }
    if (single == -2 && map.empty() && fallback == -2 && !from_mtl)
      r_.fail(s, path, "missing key 'material' (or 'materials' with 'default_material')");
    MeshTransform t;
    if (s["transform"]) {
      const YAML::Node tr = s["transform"];
      const std::string tp = join(path, "transform");
      r_.check_map(tr, tp, {"scale", "rotate", "translate"});
      if (tr["scale"]) {
        if (tr["scale"].IsSequence()) {
          t.scale = r_.vec3(tr["scale"], join(tp, "scale"));
          if (t.scale.x <= 0 || t.scale.y <= 0 || t.scale.z <= 0)
            r_.fail(tr["scale"], join(tp, "scale"), "scale factors must be positive");
        } else {
          const double k = r_.in_range(tr["scale"], join(tp, "scale"), kMinSize, kMaxCoordinate);
          t.scale = {k, k, k};
        }
      }
      if (tr["rotate"])
        t.rotate = Rotation::from_degrees(r_.vec3(tr["rotate"], join(tp, "rotate")));
      if (tr["translate"]) t.translate = r_.vec3(tr["translate"], join(tp, "translate"));
    }
    TriangleMesh mesh;
    try {
      mesh = read_obj(
          full, t,
          [&](const std::string& usemtl, const std::string& group, const MtlMaterial* mtl) {
            if (single != -2) return single;
            if (from_mtl && mtl) return mtl_material(*mtl, scene);
            if (auto it = map.find(usemtl); !usemtl.empty() && it != map.end()) return it->second;
            if (auto it = map.find(group); it != map.end()) return it->second;
            return fallback;
          },
          kMaxSceneTriangles - triangles_);
    } catch (const InputError& e) {
      r_.fail(file, join(path, "file"), e.what());
    }
    if (s["facing"] && facing_inward(s, path)) {
      // The winding's normals point into the solid: turn every triangle over.
      for (auto& tri : mesh.triangles)
        std::swap(tri[1], tri[2]);
      for (Vec3& n : mesh.normals)
        n = -n;
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      check_sheet_axis(mesh.materials[t], mesh.normals[t],
                       fmt::format("{} (triangle {})", path, t));
    if (const std::size_t open = mesh.open_edges())
      warnings_.push_back(
          fmt::format("{}: {} open edges: the surface is not closed, light may "
                      "leave the scene (the run counts the rays that do)",
                      full, open));
    triangles_ += static_cast<long>(mesh.triangles.size());
    mesh.portal = portal_flag(s, path);
    scene.meshes.push_back(std::move(mesh));
  }

  // The scene's material for an MTL material, made the first time a face uses it.
  int mtl_material(const MtlMaterial& m, Scene& scene) {
    const std::string name = "mtl:" + m.name;
    if (auto it = names_.find(name); it != names_.end()) return it->second;
    std::string what;
    const int index = static_cast<int>(scene.materials.size());
    scene.materials.push_back(material_from_mtl(m, what));
    scene.material_names.push_back(name);
    names_[name] = index;
    mtl_descriptions_.push_back(name + ": " + what);
    return index;
  }

  void lights(const YAML::Node& node, Scene& scene) {
    r_.sequence(node, "lights");
    if (node.size() == 0) r_.fail(node, "lights", "at least one light is needed");
    if (node.size() > kMaxLights)
      r_.fail(
          node, "lights",
          fmt::format("{} lights is more than the {} a scene may have", node.size(), kMaxLights));
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node l = node[i];
      const std::string path = join("lights", i);
      if (!l.IsMap()) r_.fail(l, path, "expected a map with a 'type'");
      const int type = r_.choice(r_.require(l, path, "type"), join(path, "type"),
                                 {"disc", "rect", "point", "luminaire", "sky", "sun"});
      // Flux: up to 10^12 lm (a stadium's lighting is 10^8).
      auto flux = [&] {
        const YAML::Node f = r_.require(l, path, "flux");
        const double v = r_.positive(f, join(path, "flux"));
        if (v > kMaxFlux)
          r_.fail(f, join(path, "flux"),
                  fmt::format("must be at most {:g} lm, got {}", kMaxFlux, v));
        return v;
      };
      const int index = static_cast<int>(scene.lights.size());
      Light light;
      switch (type) {
        case 0: {
          r_.check_map(l, path,
                       {"type", "center", "normal", "radius", "flux", "material", "polarization"});
          const Vec3 c = point(l, path, "center");
          const Vec3 n = r_.direction(r_.require(l, path, "normal"), join(path, "normal"));
          const double radius = size(r_.require(l, path, "radius"), join(path, "radius"));
          light = Light::disc(c, n, radius, flux());
          // The light's body absorbs unless it is given a material.
          Primitive body = make_disc(c, n, radius, l["material"] ? material_ref(l, path) : -1);
          body.light = index;
          scene.primitives.push_back(body);
          break;
        }
        case 1: {
          r_.check_map(l, path, {"type", "center", "u", "v", "flux", "material", "polarization"});
          const Vec3 c = point(l, path, "center"), u = point(l, path, "u"), v = point(l, path, "v");
          check_rect_axes(l, path, u, v);
          light = Light::rect(c, u, v, flux());
          Primitive body = make_rect(c, u, v, l["material"] ? material_ref(l, path) : -1, true);
          body.light = index;
          scene.primitives.push_back(body);
          break;
        }
        case 2:
          r_.check_map(l, path, {"type", "position", "flux", "polarization", "opening"});
          light = Light::point(point(l, path, "position"), flux());
          break;
        case 4:
          scene.lights.push_back(read_sky_light(r_, l, path));
          continue;
        case 5:
          scene.lights.push_back(read_sun_light(r_, l, path));
          continue;
        default: {
          r_.check_map(l, path,
                       {"type", "file", "position", "rotate", "flux", "polarization", "opening",
                        "lamp_set"});
          const YAML::Node file = r_.require(l, path, "file");
          const std::string rel = r_.string(file, join(path, "file"));
          const std::string full = (base_dir_ / rel).string();
          inputs_.push_back(full);
          const int lamp_set =
              l["lamp_set"]
                  ? static_cast<int>(r_.integer(l["lamp_set"], join(path, "lamp_set"), 1, 20))
                  : 1;
          // Luminaires that name the same file and lamp set share one table (its sampling
          // grid is 1.5 MB: 1,500 copies of one file took 2.25 GB).
          std::error_code canon_ec;
          const std::filesystem::path canonical = std::filesystem::weakly_canonical(full, canon_ec);
          std::shared_ptr<const Photometry>& p =
              photometry_cache_[(canon_ec ? full : canonical.string()) + "\n" +
                                std::to_string(lamp_set)];
          try {
            if (!p) p = read_photometric_file(full, lamp_set);
          } catch (const LampSetError& e) {
            r_.fail(l["lamp_set"], join(path, "lamp_set"), e.what());
          } catch (const InputError& e) {
            r_.fail(file, join(path, "file"), e.what());
          }
          if (!(p->flux() > 0)) r_.fail(file, join(path, "file"), "the luminaire emits no light");
          if (!(p->flux() <= kMaxFlux) && !l["flux"])
            r_.fail(file, join(path, "file"),
                    fmt::format("the luminaire's table emits {:g} lm, more than the {:g} lm a "
                                "light may have (give `flux`)",
                                p->flux(), kMaxFlux));
          const Rotation rot =
              l["rotate"] ? Rotation::from_degrees(r_.vec3(l["rotate"], join(path, "rotate")))
                          : Rotation{};
          const Vec3 x = rot * Vec3{1, 0, 0}, y = rot * Vec3{0, 1, 0};
          light =
              Light::luminaire(point(l, path, "position"), x, y, p, l["flux"] ? flux() : p->flux());
          break;
        }
      }
      if (l["polarization"]) polarization(l["polarization"], join(path, "polarization"), light);
      if (l["opening"]) light.opening = opening(l["opening"], join(path, "opening"));
      if (light.point_like() && light.opening.empty() && !dark_light_) dark_light_ = {l, path};
      scene.lights.push_back(light);
    }
  }

  // {width, length, height} or {diameter, height} in m: a point-like light's luminous
  // opening (overrides the photometric file's), for the luminance an observer sees.
  LuminousOpening opening(const YAML::Node& node, const std::string& path) const {
    r_.check_map(node, path, {"width", "length", "diameter", "height"});
    const auto size = [&](const char* key) {
      if (!node[key]) return 0.0;
      const double v = r_.in_range(node[key], join(path, key), 0, 1e3);
      if (v > 0 && v < kMinSize)
        r_.fail(node[key], join(path, key),
                fmt::format("must be 0 (none) or at least {:g} m", kMinSize));
      return v;
    };
    LuminousOpening o;
    o.height = size("height");
    if (node["diameter"]) {
      if (node["width"] || node["length"])
        r_.fail(node, path, "give either a diameter or a width and a length");
      o.round = true;
      o.width = size("diameter");
    } else {
      o.width = size("width");
      o.length = size("length");
    }
    if (o.empty()) r_.fail(node, path, "the opening has no luminous area");
    return o;
  }

  // {stokes: [1, s1, s2, s3], axis: [x, y, z]}: a normalized Stokes vector in the frame whose
  // reference axis is the projection of `axis` onto the plane perpendicular to each ray.
  void polarization(const YAML::Node& node, const std::string& path, Light& light) {
    r_.check_map(node, path, {"stokes", "axis"});
    const YAML::Node s = r_.require(node, path, "stokes");
    if (!s.IsSequence() || s.size() != 4)
      r_.fail(s, join(path, "stokes"), "expected [L0, L1, L2, L3]");
    StokesVector v;
    for (int k = 0; k < 4; ++k)
      v[k] = r_.number(s[k], join(path, "stokes"));
    if (v[0] <= 0) r_.fail(s, join(path, "stokes"), "L0 must be positive");
    if (std::sqrt(v[1] * v[1] + v[2] * v[2] + v[3] * v[3]) > v[0] * (1 + 1e-9))
      r_.fail(s, join(path, "stokes"), "not physical: the polarized part exceeds L0");
    for (int k = 3; k >= 0; --k)
      v[k] /= v[0];
    light.polarization = v;
    light.polarization_axis = r_.direction(r_.require(node, path, "axis"), join(path, "axis"));
  }

  void check_rect_axes(const YAML::Node& s, const std::string& path, const Vec3& u, const Vec3& v) {
    for (const auto& [key, e] : {std::pair{"u", u}, std::pair{"v", v}}) {
      if (length(e) == 0) r_.fail(s[key], join(path, key), "half-extent must not be zero");
      if (!(length(e) >= kMinSize))
        r_.fail(s[key], join(path, key),
                fmt::format("half-extent must be at least {:g} m", kMinSize));
    }
    if (std::fabs(dot(u, v)) > 1e-9 * length(u) * length(v))
      r_.fail(s["v"], join(path, "v"), "u and v must be perpendicular");
  }

  void detectors(const YAML::Node& node, Scene& scene) {
    r_.sequence(node, "detectors");
    if (node.size() == 0) r_.fail(node, "detectors", "at least one detector is needed");
    if (node.size() > kMaxDetectorPoints)
      r_.fail(node, "detectors",
              fmt::format("{} detectors is more than the {} points a scene may have", node.size(),
                          kMaxDetectorPoints));
    std::map<std::string, int> seen;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node d = node[i];
      const std::string path = join("detectors", i);
      if (!d.IsMap()) r_.fail(d, path, "expected a map with a position and a normal");
      const int type = d["type"] ? r_.choice(d["type"], join(path, "type"),
                                             {"point", "grid", "luminance", "glare", "camera"})
                                 : 0;
      if (type == 1) {
        grid(d, path, scene, seen);
        continue;
      }
      if (type == 4) {
        camera(d, path, scene, seen);
        continue;
      }
      // {type: luminance, name, position, direction}: what an eye at position sees along
      // direction, in cd/m^2.
      if (type == 2)
        r_.check_map(d, path, {"type", "name", "position", "direction"});
      else if (type == 3)
        r_.check_map(d, path, {"type", "name", "position", "direction", "up"});
      else
        r_.check_map(d, path, {"type", "name", "position", "normal", "radius", "exclusion_radius"});
      if (scene.detectors.size() >= kMaxDetectorPoints)
        r_.fail(d, path,
                fmt::format("the detectors have more than the {} points a scene may have",
                            kMaxDetectorPoints));
      PointDetector det;
      det.name = d["name"] ? r_.string(d["name"], join(path, "name")) : fmt::format("P{}", i);
      if (det.name.empty()) r_.fail(d["name"], join(path, "name"), "must not be empty");
      if (!seen.emplace(det.name, 1).second)
        r_.fail(d["name"], join(path, "name"),
                fmt::format("duplicate detector name '{}'", shortened(det.name)));
      det.position = point(d, path, "position");
      if (type == 2) {
        if (!luminance_node_) luminance_node_ = d;
        det.kind = PointDetector::Kind::luminance;
        det.normal = r_.direction(r_.require(d, path, "direction"), join(path, "direction"));
        scene.detectors.push_back(det);
        continue;
      }
      if (type == 3) {
        // {type: glare, name, position, direction, up}: an observer's eye (UGR); its
        // detector measures the illuminance at the eye facing the view.
        det.normal = r_.direction(r_.require(d, path, "direction"), join(path, "direction"));
        GlareObserver o;
        o.name = det.name;
        o.detector = scene.detectors.size();
        if (d["up"]) o.up = r_.direction(d["up"], join(path, "up"));
        if (length(cross(o.up, det.normal)) < 1e-6)
          r_.fail(d["up"] ? d["up"] : d["direction"], join(path, d["up"] ? "up" : "direction"),
                  "the view must not be vertical: give an `up` across it");
        if (!glare_node_) glare_node_ = d;
        scene.observers.push_back(o);
        scene.detectors.push_back(det);
        continue;
      }
      det.normal = r_.direction(r_.require(d, path, "normal"), join(path, "normal"));
      if (d["radius"]) det.radius = size(d["radius"], join(path, "radius"));
      det.exclusion_radius = exclusion_radius(d, path);
      scene.detectors.push_back(det);
    }
    // A grid's points are named GRID/i/j: no other detector may take a name of that form,
    // whichever comes first in the file (a target would match both).
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node d = node[i];
      if (!d["name"] || !d["name"].IsScalar()) continue;
      const std::string name = d["name"].Scalar();
      const std::size_t slash = name.find('/');
      if (slash == std::string::npos) continue;
      const std::string grid = name.substr(0, slash);
      for (const DetectorGrid& g : scene.grids)  // (a grid's own name has no '/')
        if (g.name == grid)
          r_.fail(d["name"], join(join("detectors", i), "name"),
                  fmt::format("'{}' is a name of the form {}/i/j that grid {}'s points have",
                              shortened(name), grid, grid));
    }
  }

  // {type: camera, name, position, look_at, up, fov, width, height, projection, samples}
  void camera(const YAML::Node& d, const std::string& path, Scene& scene,
              std::map<std::string, int>& seen) {
    r_.check_map(d, path,
                 {"type", "name", "position", "look_at", "up", "fov", "width", "height",
                  "projection", "samples"});
    Camera c;
    c.name = r_.string(r_.require(d, path, "name"), join(path, "name"));
    if (c.name.empty() || c.name.find_first_of("/\\") != std::string::npos)
      r_.fail(d["name"], join(path, "name"), "must be a non-empty name without '/'");
    if (!seen.emplace(c.name, 1).second)
      r_.fail(d["name"], join(path, "name"),
              fmt::format("duplicate detector name '{}'", shortened(c.name)));
    c.position = point(d, path, "position");
    const Vec3 look_at = point(d, path, "look_at");
    const Vec3 up = d["up"] ? r_.direction(d["up"], join(path, "up")) : Vec3{0, 0, 1};
    if (!c.aim(look_at, up))
      r_.fail(d["look_at"], join(path, "look_at"),
              "the camera must look somewhere other than its position, and not along `up`");
    if (d["projection"])
      c.projection =
          r_.choice(d["projection"], join(path, "projection"), {"perspective", "fisheye"}) == 0
              ? Camera::Projection::perspective
              : Camera::Projection::fisheye;
    if (d["fov"]) {
      if (c.projection == Camera::Projection::fisheye)
        r_.fail(d["fov"], join(path, "fov"), "a fisheye always sees 180 degrees");
      c.fov = r_.in_range(d["fov"], join(path, "fov"), 1e-3, 179);
    }
    // At most 4096 pixels a side and 2^20 samples each: beyond that a mistake.
    if (d["width"])
      c.width = static_cast<int>(r_.integer(d["width"], join(path, "width"), 1, 4096));
    if (d["height"])
      c.height = static_cast<int>(r_.integer(d["height"], join(path, "height"), 1, 4096));
    if (d["samples"])
      c.samples = static_cast<int>(r_.integer(d["samples"], join(path, "samples"), 1, 1 << 20));
    // A pixel's tallies and results take about 250 bytes: at most 4 megapixels (1 GB).
    if (c.pixels() > kMaxCameraPixels)
      r_.fail(d["width"] ? d["width"] : d, join(path, "width"),
              fmt::format("{} x {} pixels is more than the {} a camera may have", c.width, c.height,
                          kMaxCameraPixels));
    camera_pixels_ += c.pixels();
    if (camera_pixels_ > kMaxCameraPixels)
      r_.fail(d, path,
              fmt::format("the cameras have {} pixels in all, more than the {} a scene may have",
                          camera_pixels_, kMaxCameraPixels));
    scene.cameras.push_back(c);
  }

  double exclusion_radius(const YAML::Node& d, const std::string& path) const {
    return d["exclusion_radius"]
               ? r_.in_range(d["exclusion_radius"], join(path, "exclusion_radius"), 0, 1e6)
               : 0.0;
  }

  void grid(const YAML::Node& d, const std::string& path, Scene& scene,
            std::map<std::string, int>& seen) {
    r_.check_map(
        d, path,
        {"type", "name", "corner", "u", "v", "nx", "ny", "radius", "exclusion_radius", "exclude"});
    DetectorGrid g;
    g.name = r_.string(r_.require(d, path, "name"), join(path, "name"));
    if (g.name.empty() || g.name.find('/') != std::string::npos)
      r_.fail(d["name"], join(path, "name"), "must be a non-empty name without '/'");
    if (!seen.emplace(g.name, 1).second)
      r_.fail(d["name"], join(path, "name"),
              fmt::format("duplicate detector name '{}'", shortened(g.name)));
    g.corner = point(d, path, "corner");
    g.u = point(d, path, "u");
    g.v = point(d, path, "v");
    if (length(cross(g.u, g.v)) == 0)
      r_.fail(d["v"], join(path, "v"), "u and v must be non-zero and not parallel");
    // At most a million points: beyond that a grid is a mistake, not a calculation.
    g.nx = static_cast<int>(r_.integer(r_.require(d, path, "nx"), join(path, "nx"), 1, 1000));
    g.ny = static_cast<int>(r_.integer(r_.require(d, path, "ny"), join(path, "ny"), 1, 1000));
    if (scene.detectors.size() + std::size_t(g.nx) * g.ny > kMaxDetectorPoints)
      r_.fail(d, path,
              fmt::format("with this grid's {} points the detectors have {} in all, more than the "
                          "{} a scene may have",
                          g.nx * g.ny, scene.detectors.size() + std::size_t(g.nx) * g.ny,
                          kMaxDetectorPoints));
    const double radius = d["radius"] ? size(d["radius"], join(path, "radius")) : 0.02;
    const double exclusion = exclusion_radius(d, path);
    const Vec3 normal = normalize(cross(g.u, g.v));
    g.first = scene.detectors.size();
    for (int i = 0; i < g.nx; ++i)
      for (int j = 0; j < g.ny; ++j) {
        PointDetector p;
        p.name = fmt::format("{}/{}/{}", g.name, i, j);
        p.position = g.corner + ((i + 0.5) / g.nx) * g.u + ((j + 0.5) / g.ny) * g.v;
        p.normal = normal;
        p.radius = radius;
        p.exclusion_radius = exclusion;
        scene.detectors.push_back(p);
      }
    if (d["exclude"]) exclude_regions(d["exclude"], join(path, "exclude"), scene, g);
    scene.grids.push_back(g);
  }

  // A grid's `exclude`: a list of boxes {min, max} (points inside are left out) and
  // polygons {polygon: [[x, y, z], ...]} (points whose projection along the grid's normal
  // falls inside the polygon's are left out), in scene coordinates.
  void exclude_regions(const YAML::Node& node, const std::string& path, const Scene& scene,
                       DetectorGrid& g) {
    r_.sequence(node, path);
    const Vec3 eu = normalize(g.u), ev = normalize(cross(cross(g.u, g.v), g.u));
    const auto plane = [&](const Vec3& p) {
      return std::pair{dot(p - g.corner, eu), dot(p - g.corner, ev)};
    };
    for (std::size_t r = 0; r < node.size(); ++r) {
      const YAML::Node e = node[r];
      const std::string at = join(path, r);
      if (!e.IsMap()) r_.fail(e, at, "expected {min, max} (a box) or {polygon: [points]}");
      if (e["polygon"]) {
        r_.check_map(e, at, {"polygon"});
        const YAML::Node poly = e["polygon"];
        r_.sequence(poly, join(at, "polygon"));
        if (poly.size() < 3 || poly.size() > 10000)
          r_.fail(poly, join(at, "polygon"), "a polygon needs 3 to 10000 corners");
        std::vector<std::pair<double, double>> c;
        for (std::size_t k = 0; k < poly.size(); ++k)
          c.push_back(plane(r_.vec3(poly[k], join(join(at, "polygon"), k))));
        for (std::size_t k = 0; k < g.points(); ++k) {
          const auto [x, y] = plane(scene.detectors[g.first + k].position);
          // Even-odd rule: a ray along +x crosses the outline an odd number of times.
          bool in = false;
          for (std::size_t a = 0, b = c.size() - 1; a < c.size(); b = a++)
            if ((c[a].second > y) != (c[b].second > y) &&
                x < c[b].first +
                        (y - c[b].second) * (c[a].first - c[b].first) / (c[a].second - c[b].second))
              in = !in;
          if (in) g.leave_out(k);
        }
        continue;
      }
      r_.check_map(e, at, {"min", "max"});
      const Vec3 lo = r_.vec3(r_.require(e, at, "min"), join(at, "min"));
      const Vec3 hi = r_.vec3(r_.require(e, at, "max"), join(at, "max"));
      for (int a = 0; a < 3; ++a)
        if (!(hi[a] >= lo[a]))
          r_.fail(e["max"], join(at, "max"), "every component of max must be at least min's");
      for (std::size_t k = 0; k < g.points(); ++k) {
        const Vec3 p = scene.detectors[g.first + k].position;
        if (p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z)
          g.leave_out(k);
      }
    }
  }

  // Grid points inside solids or facing into a surface (scene/scene_check.h) are left out
  // of their grid's metrics, said in one warning per grid; a grid left with no point is an
  // error. After the scene is built (the rays need it).
  void leave_out_blocked_grid_points(Scene& scene, const YAML::Node& detectors) {
    const bool empty_room = inside_an_empty_room(scene);
    std::size_t all_points = 0;
    for (const DetectorGrid& grid : scene.grids)
      all_points += grid.points();
    const int rays = grid_check_rays(all_points);
    for (std::size_t g = 0; g < scene.grids.size(); ++g) {
      DetectorGrid& grid = scene.grids[g];
      std::size_t blocked = 0;
      std::string first;
      for (std::size_t k = 0; k < grid.points(); ++k) {
        if (grid.is_left_out(k) ||
            !grid_point_blocked(scene, scene.detectors[grid.first + k], rays, empty_room))
          continue;
        grid.leave_out(k);
        if (blocked++ == 0) first = scene.detectors[grid.first + k].name;
      }
      if (blocked)
        warnings_.push_back(fmt::format(
            "grid {}: {} of its {} points are inside a solid or face into a surface closer than "
            "{:g} mm (first: {}); they are left out of the grid's metrics (E_avg, E_min, U0, "
            "DF) and marked in its CSV",
            grid.name, blocked, grid.points(), 1e3 * kFacingGap, first));
      if (grid.counted() == 0)
        r_.fail(detectors, "detectors",
                fmt::format("grid {} has no point left to measure: every one is inside a solid, "
                            "faces into a surface (is u x v, its normal, the wrong way round?) "
                            "or is in an exclude region",
                            grid.name));
    }
  }

  // sampler: random | rqmc, and RQMC's randomizations (kDefaultRandomizations).
  void sampler(const YAML::Node& s, const std::string& path, SimulationSettings& rs,
               const Scene& scene) {
    const bool rqmc =
        s["sampler"] && r_.choice(s["sampler"], join(path, "sampler"), {"random", "rqmc"}) == 1;
    if (s["randomizations"] && !rqmc)
      r_.fail(s["randomizations"], join(path, "randomizations"),
              "randomizations are those of the rqmc sampler: set simulation.sampler: rqmc");
    rs.randomizations = 0;
    if (!rqmc) return;
    rs.randomizations =
        s["randomizations"]
            ? static_cast<int>(r_.integer(s["randomizations"], join(path, "randomizations"), 2,
                                          kMaxRandomizations))
            : kDefaultRandomizations;
    // Each randomization keeps its own sums of every channel and bin: bounded like the
    // per-history sums of a million-point grid.
    const std::size_t bins = std::max<std::size_t>(scene.detectors.size(), 1);
    if (bins * static_cast<std::size_t>(rs.randomizations) > kMaxRandomizationBins) {
      const YAML::Node& n = s["randomizations"] ? s["randomizations"] : s["sampler"];
      r_.fail(n, join(path, s["randomizations"] ? "randomizations" : "sampler"),
              fmt::format("rqmc keeps each randomization's sums: {} detectors x {} "
                          "randomizations is more than {} (use at most {} randomizations, "
                          "or sampler: random)",
                          bins, rs.randomizations, kMaxRandomizationBins,
                          kMaxRandomizationBins / bins));
    }
  }

  void simulation(const YAML::Node& s, SimulationSettings& rs, const Scene& scene) {
    const std::string path = "simulation";
    r_.check_map(
        s, path,
        {"histories", "seed", "polarization", "estimator", "roulette_threshold", "roulette_depth",
         "specular_chain_depth", "specular_split", "max_bounces", "target_rel_error",
         "target_quantity", "target_detectors", "time_limit", "compare_mirror",
         "maintenance_factor", "near_field", "sampler", "randomizations"});
    if (s["maintenance_factor"])
      rs.maintenance_factor =
          r_.in_range(s["maintenance_factor"], join(path, "maintenance_factor"), 1e-6, 1);
    if (s["histories"]) {
      rs.histories = r_.integer(s["histories"], join(path, "histories"), 1, std::uint64_t(1) << 53);
      rs.histories_given = true;
    }
    if (s["target_rel_error"])
      rs.target_rel_error =
          r_.in_range(s["target_rel_error"], join(path, "target_rel_error"), 1e-9, 1);
    if (s["time_limit"])
      rs.time_limit = r_.in_range(s["time_limit"], join(path, "time_limit"), 1e-3, 1e7);
    if (s["compare_mirror"]) {
      rs.compare_mirror = r_.in_range(s["compare_mirror"], join(path, "compare_mirror"), 0, 1);
      rs.transport.reweighted = rs.compare_mirror > 0;
    }
    if (s["seed"]) rs.seed = r_.integer(s["seed"], join(path, "seed"), 0, std::uint64_t(1) << 53);
    sampler(s, path, rs, scene);
    if (s["polarization"])
      rs.set_polarization(static_cast<PolarizationMode>(
          r_.choice(s["polarization"], join(path, "polarization"), {"on", "off", "both"})));
    if (s["estimator"]) {
      const int k = r_.choice(s["estimator"], join(path, "estimator"),
                              {"local", "complete", "backward", "direct", "auto"});
      // auto: checked as complete, which finds everything that backward does.
      rs.estimator_auto = k == 4;
      rs.estimator = rs.estimator_auto ? EstimatorKind::complete : static_cast<EstimatorKind>(k);
    }
    if (s["roulette_threshold"])
      rs.transport.roulette_threshold =
          r_.in_range(s["roulette_threshold"], join(path, "roulette_threshold"), 1e-6, 1);
    if (s["roulette_depth"])
      rs.transport.roulette_depth =
          static_cast<int>(r_.integer(s["roulette_depth"], join(path, "roulette_depth"), 0, 1000));
    if (s["specular_chain_depth"]) {
      const YAML::Node& n = s["specular_chain_depth"];
      chain_depth_auto_ = n.IsScalar() && n.Scalar() == "auto";
      if (!chain_depth_auto_)
        rs.transport.specular_chain_depth =
            static_cast<int>(r_.integer(n, join(path, "specular_chain_depth"), 0, kMaxChainDepth));
    }
    if (s["specular_split"]) {
      const YAML::Node& n = s["specular_split"];
      const bool is_auto = n.IsScalar() && n.Scalar() == "auto";
      rs.transport.specular_split =
          is_auto ? 0 : r_.in_range(n, join(path, "specular_split"), 1.0 / 64, 64);
    }
    if (s["near_field"]) {
      const YAML::Node& n = s["near_field"];
      if (n.IsScalar() && (n.Scalar() == "auto" || n.Scalar() == "off"))
        rs.transport.near_field_radius = n.Scalar() == "auto" ? -1 : 0;
      else
        rs.transport.near_field_radius = r_.in_range(n, join(path, "near_field"), 1e-9, 1e6);
    }
    if (s["max_bounces"])
      rs.transport.max_bounces =
          static_cast<int>(r_.integer(s["max_bounces"], join(path, "max_bounces"), 1, 1000000));
    if (s["target_quantity"]) {
      const YAML::Node& n = s["target_quantity"];
      rs.target_quantity = static_cast<TargetQuantity>(
          r_.choice(n, join(path, "target_quantity"), {"E", "E_pol", "E_scalar", "dE"}));
      const bool pol = rs.transport.polarized, scalar = rs.transport.scalar;
      const TargetQuantity q = rs.target_quantity;
      if ((q == TargetQuantity::pol && !pol) || (q == TargetQuantity::scalar && !scalar) ||
          (q == TargetQuantity::diff && !(pol && scalar)))
        r_.fail(n, join(path, "target_quantity"),
                fmt::format("{} is not computed with polarization: {}", target_quantity_name(q),
                            polarization_name(rs.polarization)));
    }
    if (s["target_detectors"]) {
      const YAML::Node& n = s["target_detectors"];
      const std::string p = join(path, "target_detectors");
      r_.sequence(n, p);
      for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string name = r_.string(n[i], join(p, i));
        const bool known = std::any_of(scene.detectors.begin(), scene.detectors.end(),
                                       [&](const PointDetector& d) { return d.name == name; });
        if (!known)
          r_.fail(n[i], join(p, i), fmt::format("no detector is named '{}'", shortened(name)));
        rs.target_detectors.push_back(name);
      }
    }
  }

  const YamlReader& r_;
  std::filesystem::path base_dir_;   // relative file names start here
  std::vector<std::string> inputs_;  // the files the scene names
  std::size_t camera_pixels_ = 0;    // of the cameras read so far
  std::vector<std::string> warnings_;
  long triangles_ = 0;  // in the meshes read so far (io/obj_file.h's kMaxSceneTriangles)
  std::vector<std::string> mtl_descriptions_;  // materials built from MTL files
  std::optional<YAML::Node> luminance_node_;   // the first luminance detector, for messages
  std::optional<YAML::Node> glare_node_;       // the first glare observer
  // The first point-like light without a luminous opening, and its path.
  std::optional<std::pair<YAML::Node, std::string>> dark_light_;
  std::vector<std::string> unreachable_;  // see note_reach()
  // Per primitive and per mesh, the surface entry it came from (note_reach()).
  std::vector<std::string> surface_paths_, mesh_paths_;
  bool chain_depth_auto_ = true;  // simulation.specular_chain_depth: auto (or not given)
  // Photometric tables read so far, by canonical path and lamp set (shared by luminaires).
  std::map<std::string, std::shared_ptr<const Photometry>> photometry_cache_;
  std::size_t reach_meshes_ = 0;
  std::map<std::string, int> names_;
};

SceneFile load(const std::string& text, const std::string& name,
               const std::vector<Override>& overrides) {
  const YamlReader reader(name, overrides);
  YAML::Node root = load_one_document(text, name);
  if (!root.IsDefined() || root.IsNull())
    throw InputError(
        fmt::format("{}:1:1: the scene file is empty: a scene is a map with lights, "
                    "detectors and surfaces",
                    name));
  if (!root.IsMap())
    reader.fail(root, "", "a scene must be a map with lights, detectors and surfaces");
  for (const Override& o : overrides)
    apply_override(root, o);
  try {
    return SceneBuilder(reader, std::filesystem::path(name).parent_path()).build(root);
  } catch (const YAML::Exception& e) {
    // A structural surprise the checks above did not foresee still names the place.
    throw InputError(fmt::format("{}:{}:{}: {}", name, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
}

}  // namespace

SceneFile load_scene_text(const std::string& text, const std::string& name,
                          const std::vector<Override>& overrides) {
  SceneFile f = load(text, name, overrides);
  f.path = name;
  return f;
}

SceneFile load_scene_file(const std::string& path, const std::vector<Override>& overrides) {
  // 1,000,000 surface entries and 100,000 lights (the limits) are about 100 MB of text.
  check_readable(path, "scene file", std::uintmax_t(256) << 20);
  std::ifstream in(path, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  if (!in) throw InputError(fmt::format("{}: cannot read the scene file", path));
  return load_scene_text(buf.str(), path, overrides);
}

}  // namespace stokeslux
