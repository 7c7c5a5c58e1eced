#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The long GUI soak (issue 15): the seeded random driver of tests/ui/soak/gui_soak_test.cpp
# run for many actions on an optimised build under xvfb-run, to find crashes, invariant
# violations and memory growth that the bounded CI run (a few hundred actions) cannot.
#
#   tests/soak/run_long_soak.sh [ACTIONS] [SEED]
#
#   ACTIONS     default 20000 (about 1 h on a 2-core machine in the dev build)
#   SEED        default: the test's fixed seed; use e.g. $(date +%s) for a new walk
#   BUILD_DIR   default build/dev (RelWithDebInfo: -O2 with symbols; the release preset
#               builds no tests). Configured with the dev preset if missing.
#   JOBS        build parallelism, default 1 (the machine is shared)
#   MOTIONCUTS_SHARED_DATA  real CMU clips (default ../shared/data beside the checkout);
#               without them the soak uses only the bundled demo clip.
#   LOG         where the full output goes (default $BUILD_DIR/gui_soak_<seed>_<actions>.log)
#
# It prints the resident memory (VmRSS) sampled every 500 actions, and at the end the
# actions done, per-kind counts, elapsed time and first vs last RSS. Exit status: the test's
# (0 = no crash, no invariant violation). On a violation or crash the log holds the seed,
# the action index and the last 20 actions: re-run with the same SEED and ACTIONS = index+1.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
actions=${1:-20000}
seed=${2:-}
build=${BUILD_DIR:-$root/build/dev}
jobs=${JOBS:-1}
shared=${MOTIONCUTS_SHARED_DATA:-$root/../shared/data}

if [ ! -f "$build/CMakeCache.txt" ]; then
  (cd "$root" && cmake --preset dev -DMOTIONCUTS_SHARED_DATA="$shared")
fi
cmake --build "$build" -j "$jobs" --target ui_gui_soak_test
binary=$build/tests/ui/ui_gui_soak_test
command -v xvfb-run >/dev/null || { echo "run_long_soak.sh: xvfb-run is needed (apt-get install xvfb xauth)" >&2; exit 1; }

log=${LOG:-$build/gui_soak_${seed:-default}_${actions}.log}
echo "== GUI soak: $actions actions, seed ${seed:-default}, $(nproc) cores, log $log"
started=$SECONDS
set +e
env MOTIONCUTS_SOAK_ACTIONS="$actions" ${seed:+MOTIONCUTS_SOAK_SEED="$seed"} \
  xvfb-run -a -s "-screen 0 1280x1024x24" "$binary" 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
set -e
echo "== GUI soak finished: exit $status after $((SECONDS - started)) s"
echo "== VmRSS samples:"
grep -E "^GUI soak: [0-9]+ actions|VmRSS" "$log" || true
exit "$status"
