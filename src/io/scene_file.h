#pragma once
// The YAML scene format of docs/scene-format.md: materials, surfaces, lights, detectors and the
// simulation block, checked completely before anything runs.

#include <string>
#include <vector>

#include "io/yaml_reader.h"
#include "results/simulation.h"
#include "scene/scene.h"

namespace stokeslux {

struct SceneFile {
  std::string path;
  Scene scene;
  SimulationSettings settings;        // the simulation block, defaults where it is silent
  std::vector<std::string> warnings;  // e.g. meshes with open edges
  // Materials built from meshes' MTL files (materials: from_mtl): "mtl:NAME: what".
  std::vector<std::string> mtl_materials;
  std::vector<std::string> inputs;  // the files it names (meshes, photometric files)
};

// Reads and checks the scene file after applying the overrides in order. Throws InputError
// naming the file, line and column (or the --set option) for every bad input.
SceneFile load_scene_file(const std::string& path, const std::vector<Override>& overrides = {});

// The same from YAML text, `name` standing for the file in messages (tests, sweeps).
SceneFile load_scene_text(const std::string& text, const std::string& name,
                          const std::vector<Override>& overrides = {});

}  // namespace stokeslux
