#!/usr/bin/env bash
# The efficiency benchmark: builds in Release and prints the figures (about a minute with
# the default 4 s per measurement). Arguments pass to bench_estimators (--seconds S).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/tools/setup.sh"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
install_missing_packages
build_stokeslux "$BUILD_DIR" >/dev/null
"$BUILD_DIR/bench/bench_estimators" "$@"
