#!/usr/bin/env bash
# Quick start, part 1: install what is missing, build in Release, run the main job.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$ROOT/tools/setup.sh"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"

install_missing_packages
build_stokeslux "$BUILD_DIR"

# The main job: the paper experiment (README: the worked example). The paper room swept over the
# specular fraction a of its walls, with and without polarization on the same paths, by
# the complete estimate and, on the same histories, the paper's pure local estimate and a
# polarization-blind constant-reflectance mirror model (models.png, summary.md);
# table.md, sweep.csv, sweep.json and sweep.png land in results/paper_room/.
cd "$ROOT"
"$BUILD_DIR/src/cli/stokeslux" sweep examples/paper_room.yaml \
  --param materials.wall.specular_fraction=0,0.2,0.4,0.6,0.8,1 \
  --histories "${HISTORIES:-1000000}" --out results/paper_room
# What the paper's 20-30 % measures, in numbers: results/paper_room/summary.md.
/usr/bin/python3 tools/paper_summary.py results/paper_room/sweep.csv results/paper_room/summary.md
cat results/paper_room/summary.md
