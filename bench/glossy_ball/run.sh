#!/usr/bin/env bash
# The glossy-mesh benchmark: `complete` with the ball silver and matte, alternated five
# times on one thread; medians of histories per second and of the figure of merit of the
# worst floor point (FOM = 1 / (R^2 T), R its relative error of E_pol), and their ratios.
# Builds in Release.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$HERE/../.."
source "$ROOT/tools/setup.sh"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
install_missing_packages
build_stokeslux "$BUILD_DIR" >/dev/null
[ -f "$HERE/ball.obj" ] || python3 "$HERE/make_ball.py"
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
for i in 1 2 3 4 5; do
  for m in silver matte; do
    "$BUILD_DIR/src/cli/stokeslux" run "$HERE/ball_$m.yaml" --threads 1 \
      --out "$OUT/${m}_$i.json" >/dev/null 2>&1
  done
done
python3 - "$OUT" <<'PY'
import glob, json, statistics, sys
def figures(m):
    rate, fom = [], []
    for f in glob.glob(f"{sys.argv[1]}/{m}_*.json"):
        d = json.load(open(f))
        worst = max(x["E_pol_err"] / x["E_pol"] for x in d["detectors"])
        rate.append(d["histories"] / d["seconds"])
        fom.append(1 / (worst * worst * d["seconds"]))
    return statistics.median(rate), statistics.median(fom)
(rs, fs), (rm, fm) = figures("silver"), figures("matte")
print(f"histories/s: silver {rs:.3g}, matte {rm:.3g}, matte / silver {rm / rs:.2f}")
print(f"FOM of the worst point: silver {fs:.3g}, matte {fm:.3g}, matte / silver {fm / fs:.2f}")
PY
