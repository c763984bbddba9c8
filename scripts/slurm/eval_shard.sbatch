#!/usr/bin/env bash
# One shard of a servotree evaluation, as one task of a Slurm job array (docs/eval.md, "On a
# Slurm cluster"). Submitted by eval_array.sh as
#   sbatch --array=1-N eval_shard.sbatch SERVOTREE N OUT EVAL-ARGS...
# Task I runs `servotree eval EVAL-ARGS --shard I/N --out OUT/shard-I`; a task that is run again
# (failed, preempted) resumes its shard.
#SBATCH --job-name=servotree-eval
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
servotree="$1" shards="$2" out="$3"
shift 3
i="${SLURM_ARRAY_TASK_ID:?run this as a job array task (sbatch --array=1-N)}"
exec "$servotree" eval "$@" --shard "$i/$shards" --out "$out/shard-$i" -j "${SLURM_CPUS_PER_TASK:-1}"
