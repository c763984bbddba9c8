#!/usr/bin/env bash
# Submits a servotree evaluation to Slurm: N shards as a job array, and a merge job that runs
# when all of them succeeded. Prints the two job ids. docs/eval.md, "On a Slurm cluster".
#   scripts/slurm/eval_array.sh --shards N --out DIR [--servotree BIN] [--sbatch "OPTIONS"] -- EVAL-ARGS...
# EVAL-ARGS are servotree eval's (--tree, --scene, --seeds, --demos, --variant, ...) without
# --out, --shard and -j. DIR, the pool and the tree must be on a file system every node sees.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
shards="" out="" servotree="$(cd "$here/../.." && pwd)/build/bin/servotree" extra=""
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --servotree) servotree="$2"; shift 2 ;;
    --sbatch) extra="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "eval_array.sh: unknown option '$1' (give the eval arguments after --)" >&2; exit 2 ;;
  esac
done
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]] || [ -z "$out" ] || [ $# -eq 0 ]; then
  echo "usage: eval_array.sh --shards N --out DIR [--servotree BIN] [--sbatch \"OPTIONS\"] -- EVAL-ARGS..." >&2
  exit 2
fi
mkdir -p "$out"
out="$(cd "$out" && pwd)"
# shellcheck disable=SC2086  # $extra is a list of sbatch options
array=$(sbatch --parsable $extra --chdir="$out" --array="1-$shards" "$here/eval_shard.sbatch" "$servotree" "$shards" "$out" "$@")
array="${array%%;*}"
# shellcheck disable=SC2086
merge=$(sbatch --parsable $extra --chdir="$out" --dependency="afterok:$array" "$here/eval_merge.sbatch" "$servotree" "$shards" "$out")
echo "array job $array ($shards shards), merge job ${merge%%;*}: results in $out/merged"
