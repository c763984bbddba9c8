#!/usr/bin/env bash
# Experiment 3, recovery: the fingers open during the carry with probability 0.25 per grasp
# (seeded per episode); after the drop, select again (trees/shape_sorting_recovery.xml) or
# retrack the demo that was followed (trees/shape_sorting_retrack.xml). Paper: 59 % vs 27 %.
set -euo pipefail
source "$(dirname "$0")/common.sh"
demos=$(pool shape_sorting 0-9 shape_sorting-0-9)
for tree in recovery retrack; do
  timed "recovery-$tree" "$SERVOTREE" eval --tree "$ROOT/trees/shape_sorting_$tree.xml" --scene shape_sorting \
    --seeds "$SEEDS" --demos "$demos" --out "$RESULTS/recovery-$tree" --variant "$tree" --fault drop:p=0.25 -j "$JOBS"
done
