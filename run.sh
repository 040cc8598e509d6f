#!/usr/bin/env bash
# Quick start, part 1: install what is missing, build in Release, run the main job.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$ROOT/tools/setup.sh"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"

install_missing_packages
build_stokeslux "$BUILD_DIR"

# The main job. Until the transport engine lands this inspects the optics core: Fresnel
# reflection of the paper's n = 1.5 surfaces, and of a metal at 45 degrees.
"$BUILD_DIR/src/cli/stokeslux" fresnel --ior 1.5
"$BUILD_DIR/src/cli/stokeslux" fresnel --ior 0.96+6.69i --angle 45
