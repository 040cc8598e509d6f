#include "cli/check_command.h"

#include <filesystem>

#include <fmt/format.h>

#include "cli/light_table.h"
#include "cli/python_tool.h"
#include "cli/run_options.h"
#include "cli/usage_error.h"
#include "io/output_file.h"
#include "io/scene_geometry.h"
#include "scene/glare.h"
#include "scene/scene_check.h"

namespace stokeslux {

namespace {

namespace fs = std::filesystem;

struct CheckArgs {
  std::string scene;
  std::string out;
  std::vector<std::string> sets;
};

int check(const CheckArgs& a) {
  RunOptions options;
  options.sets = a.sets;
  const SceneFile file = load_scene_or_usage_error(a.scene, options.overrides());
  const Scene& scene = file.scene;
  const SceneSummary s = summarize(scene);
  fmt::print("{}: the scene reads without errors\n", a.scene);
  if (s.bounded)
    fmt::print("extent: x {:.4g} .. {:.4g}, y {:.4g} .. {:.4g}, z {:.4g} .. {:.4g} m\n", s.lo.x,
               s.hi.x, s.lo.y, s.hi.y, s.lo.z, s.hi.z);
  fmt::print(
      "{} surfaces, {} meshes ({} triangles, {} open edges), {} lights, {} detectors, {} grids "
      "({} points), {} materials\n",
      s.surfaces, s.meshes, s.triangles, s.open_edges, s.lights, s.detectors, s.grids,
      s.grid_points, scene.materials.size());
  for (const std::string& m : file.mtl_materials)
    fmt::print("material {} (from the MTL file)\n", m);
  if (!scene.mirrors.empty()) {
    const TransportOptions& t = file.settings.transport;
    fmt::print(
        "{} planar specular surface{}: mirror-image chains of up to {} facet{} for area lights, "
        "{} for point-like lights\n",
        scene.mirrors.size(), scene.mirrors.size() == 1 ? "" : "s", t.specular_chain_depth,
        t.specular_chain_depth == 1 ? "" : "s", t.point_chain_depth);
  }
  fmt::print("{}", light_table(scene));
  for (const Camera& c : scene.cameras)
    fmt::print(
        "camera {} at ({:g}, {:g}, {:g}) looking ({:.3g}, {:.3g}, {:.3g}): {} x {} {}, {} samples "
        "per pixel ({:.3g} million pixel samples)\n",
        c.name, c.position.x, c.position.y, c.position.z, c.forward.x, c.forward.y, c.forward.z,
        c.width, c.height,
        c.projection == Camera::Projection::fisheye ? std::string("fisheye")
                                                    : fmt::format("perspective {:g} deg", c.fov),
        c.samples, static_cast<double>(c.pixels()) * c.samples / 1e6);
  for (const GlareObserver& o : scene.observers) {
    // What the UGR's sum needs is known before the run; the background comes from it.
    const GlareView v = glare_view(scene, o);
    const PointDetector& eye = scene.detectors[o.detector];
    int seen = 0;
    for (const GlareSource& g : v.sources)
      seen += g.seen == GlareSource::Seen::counted;
    fmt::print(
        "glare observer {} at ({:g}, {:g}, {:g}) looking ({:.3g}, {:.3g}, {:.3g}): {} of {} "
        "lights seen, sum of L^2 omega / p^2 {:.4g}{}\n",
        o.name, eye.position.x, eye.position.y, eye.position.z, eye.normal.x, eye.normal.y,
        eye.normal.z, seen, v.sources.size(), v.sum,
        v.outside_validity > 0
            ? fmt::format(" ({} outside the formula's 3e-4 to 0.1 sr)", v.outside_validity)
            : std::string());
  }
  // The scene's own warnings were printed as it was read; the detectors' follow.
  std::vector<std::string> warnings = file.warnings;
  for (const std::string& w : detector_warnings(scene)) {
    fmt::print(stderr, "stokeslux: warning: {}\n", w);
    warnings.push_back(w);
  }
  const std::string dir = a.out.empty() ? fs::path(a.scene).parent_path().string() : a.out;
  const std::string prefix =
      (fs::path(dir.empty() ? "." : dir) / fs::path(a.scene).stem()).string();
  const std::string geometry = prefix + "_geometry.json";
  // The views never replace the scene or a file it reads.
  std::vector<std::string> inputs = file.inputs;
  inputs.push_back(a.scene);
  const std::string stem = fs::path(a.scene).stem().string();
  check_output_names(dir, inputs, {stem + "_geometry.json", stem + "_top.png", stem + "_side.png"});
  try {
    if (!a.out.empty()) fs::create_directories(a.out);
    write_file_atomically(geometry, scene_geometry_json(scene).dump() + "\n");
  } catch (const OutputError& e) {
    throw UsageError(e.what());
  } catch (const fs::filesystem_error& e) {
    throw UsageError(fmt::format("--out {}: {}", a.out, e.what()));
  }
  // The two views appear together or not at all.
  try {
    StagedFiles views(fs::path(prefix).parent_path().string());
    if (!run_python_tool("plot_scene.py",
                         {geometry, views.path_for(fs::path(a.scene).stem().string())}))
      return 1;
    views.commit();
  } catch (const OutputError& e) {
    throw UsageError(e.what());
  }
  fmt::print("views written to {}_top.png and {}_side.png ({} warning{})\n", prefix, prefix,
             warnings.size(), warnings.size() == 1 ? "" : "s");
  return 0;
}

}  // namespace

void add_check_command(CLI::App& app, int& status) {
  CLI::App* cmd = app.add_subcommand(
      "check", "Validate a scene without running it: extent, counts, lights, warnings, views");
  auto args = std::make_shared<CheckArgs>();
  cmd->add_option("scene", args->scene, "scene file (YAML)")->required();
  cmd->add_option("--out", args->out,
                  "folder for SCENE_top.png, SCENE_side.png (default: the scene's folder)");
  cmd->add_option("--set", args->sets,
                  "override a scene key, as for run (repeatable; default: none)")
      ->take_all();
  cmd->callback([args, &status] { status = check(*args); });
}

}  // namespace stokeslux
