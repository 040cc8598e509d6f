#!/usr/bin/env bash
# Quick start, part 2: install what is missing, build, run the whole test suite via ctest.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$ROOT/tools/setup.sh"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"

install_missing_packages
build_stokeslux "$BUILD_DIR"
cd "$BUILD_DIR"
ctest --output-on-failure --parallel "$(nproc)" "$@"
