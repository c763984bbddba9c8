#!/usr/bin/env bash
# Experiment 5, scene permutations: the tower (trees/tower.xml) in every stacking order, with
# demos recorded on two development scenes only (seeds 0 and 1: square on top, then circle on
# top). The order of each evaluated seed is in its episode record; docs/tower.md lists them.
set -euo pipefail
source "$(dirname "$0")/common.sh"
demos=$(pool tower 0-1 tower-0-1)
timed tower "$SERVOTREE" eval --tree "$ROOT/trees/tower.xml" --scene tower --seeds "${TOWER_SEEDS:-1000-1119}" \
  --demos "$demos" --out "$RESULTS/tower" --variant two-orders -j "$JOBS"
