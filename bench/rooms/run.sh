#!/usr/bin/env bash
# The rooms benchmark (bench/rooms/README.md): time to 1 % and 0.3 % RMS error over each
# room's work plane, per estimator, one thread, medians of alternated runs. Builds in
# Release; OLD=path/to/an/older/stokeslux alternates its runs with this build's and prints
# the ratio; RQMC=1 instead alternates this build without and with simulation.sampler=rqmc.
# Arguments pass to time_to_error.py (e.g. --runs 5).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$HERE/../.."
source "$ROOT/tools/setup.sh"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
install_missing_packages
build_stokeslux "$BUILD_DIR" >/dev/null
EXE="$BUILD_DIR/src/cli/stokeslux"
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
python3 "$HERE/make_rooms.py" "$OUT" >/dev/null
python3 "$ROOT/bench/many_lights/make_halls.py" "$OUT" >/dev/null
AGAINST=()
[ -n "${OLD:-}" ] && AGAINST=(--against "$OLD")
[ -n "${RQMC:-}" ] && AGAINST=(--against-set simulation.sampler=rqmc)
t2e() { python3 "$HERE/time_to_error.py" "$EXE" "$@" "${AGAINST[@]}"; }
t2e "$OUT/luminaire_room.yaml" --histories 4000 --estimators complete,backward,local "$@"
t2e "$ROOT/examples/classroom/classroom.yaml" --histories 4000 --estimators complete,backward "$@"
t2e "$ROOT/examples/daylight/daylight.yaml" --histories 20000 --estimators complete,backward,local "$@"
t2e "$ROOT/examples/daylight/daylight_overcast.yaml" --histories 20000 \
  --estimators complete,backward,local "$@"
# The halls of 10 and 1,000 luminaires: what many lights cost per history and to an error.
t2e "$OUT/hall_10.yaml" --histories 4000 --estimators backward "$@"
t2e "$OUT/hall_1000.yaml" --histories 4000 --estimators backward "$@"
# The cameras: seconds per million pixel samples (the office's among them).
CAM_OLD=()
[ -n "${OLD:-}" ] && CAM_OLD=(--old "$OLD")
python3 "$ROOT/bench/camera_speed.py" "$EXE" "${CAM_OLD[@]}"
