#!/usr/bin/env bash
# Builds the libFuzzer targets (clang++, ASan, UBSan) in build-fuzz/ and runs each for the
# given seconds, one after another, on one core:
#   tests/fuzz/run.sh [SECONDS] [TARGET...]      (default 60 s; targets scene obj ies ldt)
# Each starts from its seed corpus (tests/fuzz/corpus/TARGET) and the inputs it found in
# earlier runs (build-fuzz/corpus/TARGET). A crash, a sanitizer report, an exception other
# than InputError, an input taking over 10 s or a process over 2 GB stops the target and
# leaves the input in build-fuzz/artifacts/TARGET/; the script then fails.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$ROOT/tools/setup.sh"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene obj ies ldt)

STOKESLUX_PACKAGES+=(clang libomp-dev)
install_missing_packages
BUILD="${FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
CC=clang CXX=clang++ build_stokeslux "$BUILD" -DSTOKESLUX_FUZZ=ON -DSTOKESLUX_TESTS=OFF
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"

failed=0
for t in "${targets[@]}"; do
  mkdir -p "$BUILD/corpus/$t" "$BUILD/artifacts/$t"
  echo "== fuzz_$t for $seconds s"
  if ! "$BUILD/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=8192 -print_final_stats=1 -artifact_prefix="$BUILD/artifacts/$t/" \
      "$BUILD/corpus/$t" "$ROOT/tests/fuzz/corpus/$t" 2>"$BUILD/fuzz_$t.log"; then
    echo "fuzz_$t FAILED: $(ls "$BUILD/artifacts/$t")" >&2
    tail -40 "$BUILD/fuzz_$t.log" >&2
    failed=1
  fi
  grep -E "^stat::(number_of_executed_units|peak_rss_mb)|^#[0-9]+ *DONE" "$BUILD/fuzz_$t.log" || true
done
exit $failed
