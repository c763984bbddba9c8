#!/usr/bin/env bash
# Experiment 2, the simulation column of the paper's Table 2: FlowControl (a random demo per
# step, trees/flowcontrol.xml) against FlowControl-C (the best-matching demo,
# trees/shape_sorting.xml with reprojection) on the same scenes as table1.sh. Each tree is one
# evaluation (an evaluation runs one tree): $RESULTS/table2-flowcontrol, $RESULTS/table2-flowcontrol-c.
set -euo pipefail
source "$(dirname "$0")/common.sh"
demos=$(pool shape_sorting 0-9 shape_sorting-0-9)
timed table2-flowcontrol "$SERVOTREE" eval --tree "$ROOT/trees/flowcontrol.xml" --scene shape_sorting \
  --seeds "$SEEDS" --demos "$demos" --out "$RESULTS/table2-flowcontrol" --variant flowcontrol -j "$JOBS"
timed table2-flowcontrol-c "$SERVOTREE" eval --tree "$ROOT/trees/shape_sorting.xml" --scene shape_sorting \
  --seeds "$SEEDS" --demos "$demos" --out "$RESULTS/table2-flowcontrol-c" --variant flowcontrol-c:distance=reprojection -j "$JOBS"
