#!/usr/bin/env bash
# Experiment 6, demo pool size: FlowControl-C (reprojection) with pools of every block of the
# first 1, 3, 10 and 30 development scenes (3, 9, 30 and 90 demos). Success per pool is in each
# folder's summary; selection time is the mean select_wall_s (SelectDemo's view and ranking) in the
# summary. POOL_SCENES picks some of the pool sizes (default "1 3 10 30": scenes per pool).
set -euo pipefail
source "$(dirname "$0")/common.sh"
for scenes in ${POOL_SCENES:-1 3 10 30}; do
  demos=$(pool shape_sorting "0-$((scenes - 1))" "shape_sorting-0-$((scenes - 1))")
  timed "pool-$((3 * scenes))" "$SERVOTREE" eval --tree "$ROOT/trees/shape_sorting.xml" --scene shape_sorting \
    --seeds "$SEEDS" --demos "$demos" --out "$RESULTS/pool-$((3 * scenes))" --variant "demos-$((3 * scenes))" -j "$JOBS"
done
