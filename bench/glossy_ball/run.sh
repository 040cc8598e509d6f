#!/usr/bin/env bash
# The glossy-mesh benchmark: histories per second of `complete` with the ball silver and
# matte, alternated five times on one thread, medians and their ratio. Builds in Release.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$HERE/../.."
source "$ROOT/tools/setup.sh"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
install_missing_packages
build_stokeslux "$BUILD_DIR" >/dev/null
[ -f "$HERE/ball.obj" ] || python3 "$HERE/make_ball.py"
rate() {
  "$BUILD_DIR/src/cli/stokeslux" run "$HERE/ball_$1.yaml" --threads 1 2>&1 |
    sed -nE 's/.*histories in .* \(([0-9.e+]+) histories\/s\).*/\1/p'
}
python3 - "$(for i in 1 2 3 4 5; do echo "$(rate silver) $(rate matte)"; done)" <<'PY'
import statistics, sys
rows = [tuple(map(float, l.split())) for l in sys.argv[1].splitlines()]
s = statistics.median(r[0] for r in rows)
m = statistics.median(r[1] for r in rows)
print(f"glossy silver ball: {s:.3g} histories/s; matte: {m:.3g}; matte / silver = {m / s:.2f}")
PY
