#!/usr/bin/env bash
# Quick start, part 2: install what is missing, build, run the whole test suite via ctest.
#   ./test.sh [--compiler gcc|clang] [--sanitize] [CTEST ARGUMENTS...]
# --compiler clang (or STOKESLUX_COMPILER=clang) builds with clang++ in build-clang/;
# --sanitize builds with clang++, AddressSanitizer and UndefinedBehaviorSanitizer in
# build-sanitize/. The default is g++ in build/ (BUILD_DIR overrides the folder).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$ROOT/tools/setup.sh"

compiler="${STOKESLUX_COMPILER:-gcc}"
sanitize=0
while [ $# -gt 0 ]; do
  case "$1" in
    --compiler) compiler="$2"; shift 2 ;;
    --compiler=*) compiler="${1#--compiler=}"; shift ;;
    --sanitize) sanitize=1; compiler=clang; shift ;;
    *) break ;;
  esac
done
case "$compiler" in
  gcc) default_dir="$ROOT/build" ;;
  clang) default_dir="$ROOT/build-clang"; STOKESLUX_PACKAGES+=(clang libomp-dev)
         export CC=clang CXX=clang++ ;;
  *) echo "test.sh: --compiler must be gcc or clang, got '$compiler'" >&2; exit 2 ;;
esac
cmake_args=()
if [ "$sanitize" = 1 ]; then
  default_dir="$ROOT/build-sanitize"
  cmake_args+=(-DSTOKESLUX_SANITIZE=ON)
  # Leaks are not errors here: Embree and OpenMP keep their pools until exit.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
fi
BUILD_DIR="${BUILD_DIR:-$default_dir}"

install_missing_packages
build_stokeslux "$BUILD_DIR" "${cmake_args[@]}"
cd "$BUILD_DIR"
ctest --output-on-failure --parallel "$(nproc)" "$@"
