#!/usr/bin/env bash
# Experiment 4, failure causes: FlowControl (a random demo per step) and FlowControl-C
# (reprojection) on the same scenes, every failed step classified from its row (docs/eval.md,
# "Failure causes"). The paper classified 150 runs by hand, hence 150 scenes by default.
# Results: $RESULTS/failure-causes (the cause table is in its summary.md).
set -euo pipefail
source "$(dirname "$0")/common.sh"
SEEDS="${CAUSE_SEEDS:-1000-1149}"
demos=$(pool shape_sorting 0-9 shape_sorting-0-9)
timed failure-causes "$SERVOTREE" eval --tree "$ROOT/trees/shape_sorting.xml" --scene shape_sorting --seeds "$SEEDS" \
  --demos "$demos" --out "$RESULTS/failure-causes" --variant flowcontrol:distance=random \
  --variant flowcontrol-c:distance=reprojection -j "$JOBS"
