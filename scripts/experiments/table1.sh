#!/usr/bin/env bash
# Experiment 1, the paper's Table 1: the selection distances compared on the same scenes.
# FlowControl-C (trees/shape_sorting.xml) over $SEEDS (100 scenes x 3 blocks), demos of every
# block of scenes 0-9 (the default pool; no evaluated scene is a demo's). Results: $RESULTS/table1.
# The learned distance uses the shipped weights (weights/selector.mlp) unless WEIGHTS names another file.
set -euo pipefail
source "$(dirname "$0")/common.sh"
demos=$(pool shape_sorting 0-9 shape_sorting-0-9)
variants=(--variant random:distance=random --variant point_quality:distance=point_quality
          --variant colour_quality:distance=colour_quality --variant reprojection:distance=reprojection
          --variant "learned:distance=learned${WEIGHTS:+,weights=$WEIGHTS}")
timed table1 "$SERVOTREE" eval --tree "$ROOT/trees/shape_sorting.xml" --scene shape_sorting --seeds "$SEEDS" \
  --demos "$demos" --out "$RESULTS/table1" "${variants[@]}" -j "$JOBS"
