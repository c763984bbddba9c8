#!/usr/bin/env bash
# Joins the shards of a servotree evaluation once every array task has succeeded (eval_array.sh
# submits it with --dependency=afterok:ARRAY_JOB). Writes OUT/merged.
#   sbatch eval_merge.sbatch SERVOTREE N OUT
#SBATCH --job-name=servotree-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%j.out
set -euo pipefail
servotree="$1" shards="$2" out="$3"
dirs=()
for i in $(seq 1 "$shards"); do dirs+=("$out/shard-$i"); done
exec "$servotree" eval merge "${dirs[@]}" --out "$out/merged"
