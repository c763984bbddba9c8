# Shared by the experiment scripts (docs/results.md): where the binary, the results and the
# demonstration pools are. Override with the environment:
#   SERVOTREE  the servotree binary (default: build/bin/servotree of this checkout)
#   RESULTS    where each experiment writes its folder (default: results/ of this checkout)
#   JOBS       worker processes per evaluation (default 2)
#   SEEDS      the evaluation scenes (default 1000-1099; quote results on 1000-1999 only)
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
SERVOTREE="${SERVOTREE:-$ROOT/build/bin/servotree}"
RESULTS="${RESULTS:-$ROOT/results}"
JOBS="${JOBS:-2}"
SEEDS="${SEEDS:-1000-1099}"
if [ ! -x "$SERVOTREE" ]; then
  echo "$0: no servotree binary at $SERVOTREE (build it, or set SERVOTREE)" >&2
  exit 2
fi
mkdir -p "$RESULTS"

# pool SCENE SEEDS NAME: a demonstration pool of every block of SEEDS (never evaluation scenes),
# recorded once into $RESULTS/pools/NAME; a rerun keeps every finished demo.
pool() {
  local dir="$RESULTS/pools/$3"
  "$SERVOTREE" record --scene "$1" --seeds "$2" --objects all -j "$JOBS" --out "$dir" >&2
  echo "$dir"
}

# timed NAME COMMAND...: runs the command and appends its wall time to $RESULTS/NAME.time.
timed() {
  local name="$1"; shift
  local start end
  start=$(date +%s)
  "$@"
  end=$(date +%s)
  echo "$name: $((end - start)) s wall time, $(date -u +%FT%TZ), JOBS=$JOBS SEEDS=$SEEDS" >> "$RESULTS/$name.time"
}
