#!/usr/bin/env bash
# Robustness (issue 13, docs/robustness.md): FlowControl-C (trees/shape_sorting.xml) and the
# FlowControl baseline (trees/flowcontrol.xml) under each variation of the live scene and each
# strength, with the demonstrations recorded in the nominal scene (every block of scenes 0-9),
# for two optical flows. One evaluation folder per (variation, strength, tree, flow) under
# $RESULTS/robustness/runs, then $RESULTS/robustness/table.md (success on the first block and on
# all blocks with 95 % Wilson intervals, next to the nominal scene, and the failure causes) and
# $RESULTS/robustness/success.png (success against strength) and $RESULTS/robustness/reasons.md
# (why the steps failed).
#
# Besides common.sh's settings (SERVOTREE, RESULTS, JOBS, SEEDS; here SEEDS defaults to
# 1000-1049, 50 scenes x 3 blocks):
#   VARIATIONS  the variations (default: all of them; docs/robustness.md lists them); NAME+FIELD
#               also sets a true/false field of the variation, e.g. occluder+within_reach
#   STRENGTHS   the strengths of those that have one (default "0.25 0.5 1")
#   FLOWS       the optical flows (default "dis farneback"); FLOW+balance also balances the live
#               colours to the demos' (eval --colour-balance grey_world), e.g. dis+balance
#   TREES       NAME=FILE pairs, FILE under trees/ (default both trees above)
#   DEMOS       a demonstration pool to use instead of recording $RESULTS/pools/shape_sorting-0-9
#   TABLE_ONLY  1: run nothing, only write the table and the plot from the finished evaluations
# A rerun resumes: finished evaluations and episodes are kept.
set -euo pipefail
SEEDS="${SEEDS:-1000-1049}"
source "$(dirname "$0")/common.sh"
VARIATIONS="${VARIATIONS:-same_colour recolour texture light unseen_block distractors occluder occluder+within_reach depth_noise rgb_noise blur mounting}"
STRENGTHS="${STRENGTHS:-0.25 0.5 1}"
FLOWS="${FLOWS:-dis farneback}"
TREES="${TREES:-flowcontrol_c=shape_sorting.xml flowcontrol=flowcontrol.xml}"
if [ "${TABLE_ONLY:-0}" = 1 ]; then demos="${DEMOS:-$RESULTS/pools/shape_sorting-0-9}"
else demos="${DEMOS:-$(pool shape_sorting 0-9 shape_sorting-0-9)}"; fi
out="$RESULTS/robustness"
mkdir -p "$out/scenes" "$out/runs" "$out/plots"

# Whether a variation has a strength: the ones without take none (servotree says which).
has_strength() {
  case "${1%%+*}" in same_colour | unseen_block | depth_noise) return 1 ;; *) return 0 ;; esac
}

# The conditions: "nominal 0" first, then "VARIATION STRENGTH" ("-" for none). Each is a scene
# file on top of the shipped scene, so every episode of an evaluation is the same condition.
conditions=("nominal 0")
for v in $VARIATIONS; do
  if has_strength "$v"; then
    for s in $STRENGTHS; do conditions+=("$v $s"); done
  else
    conditions+=("$v -")
  fi
done

scene_for() {  # VARIATION[+FIELD] STRENGTH -> scene file
  local v="$1" s="$2" file fields=()
  if [ "$v" = nominal ]; then echo shape_sorting; return; fi
  file="$out/scenes/$v-$s.json"
  [ "$s" = - ] || fields+=("\"strength\": $s")
  [ "$v" = "${v%%+*}" ] || fields+=("\"${v#*+}\": true")
  local IFS=,
  printf '{"base": "shape_sorting", "variations": {"%s": {%s}}}\n' "${v%%+*}" "${fields[*]}" > "$file"
  echo "$file"
}

# Every evaluation as "VARIATION STRENGTH TREE FLOW", in the table's order, and its folder.
each_run() {
  local condition v s tree flow
  for condition in "${conditions[@]}"; do
    read -r v s <<< "$condition"
    for tree in $TREES; do
      for flow in $FLOWS; do echo "$v $s $tree $flow"; done
    done
  done
}
run_dir() { echo "$out/runs/${1}_${2}_${3%%=*}_${4}"; }

if [ "${TABLE_ONLY:-0}" != 1 ]; then
  while read -r v s tree flow; do
    run=$(run_dir "$v" "$s" "$tree" "$flow")
    balance=()
    [ "$flow" = "${flow%+balance}" ] || balance=(--colour-balance grey_world)
    timed robustness "$SERVOTREE" eval --tree "$ROOT/trees/${tree#*=}" --scene "$(scene_for "$v" "$s")" \
      --seeds "$SEEDS" --demos "$demos" --out "$run" --flow "${flow%+balance}" "${balance[@]}" -j "$JOBS" \
      < /dev/null > "$run.out"
  done < <(each_run)
fi

# The table: one row per condition, tree and flow, from each evaluation's summary.json.
pct() { jq -r "$1 | \"\\(.successes)/\\(.episodes) (\\(.rate * 100 | round) %, \\(.wilson95_low * 100 | round)-\\(.wilson95_high * 100 | round))\"" "$2"; }
causes() { jq -r '.variants[0].causes | to_entries | map(select(.value > 0)) | sort_by(-.value) | map("\(.key) \(.value)") | join(", ")' "$1"; }
{
  echo "# Robustness: success under each variation"
  echo
  echo "Seeds $SEEDS, demos $(basename "$demos") (nominal scenes 0-9), written by scripts/experiments/robustness.sh"
  echo "at $(git -C "$ROOT" rev-parse --short HEAD) on $(date -u +%F). First block and all blocks: successes/episodes (rate, 95 % Wilson interval)."
  echo
  echo "| variation | strength | tree | flow | first block | all blocks | blocks inserted | first block vs nominal | failure causes (steps) |"
  echo "|---|---|---|---|---|---|---|---|---|"
  while read -r v s tree flow; do
    summary="$(run_dir "$v" "$s" "$tree" "$flow")/summary.json"
    nominal="$(run_dir nominal 0 "$tree" "$flow")/summary.json"
    [ -f "$summary" ] || continue
    delta=-
    [ -f "$nominal" ] && delta=$(jq -rn --slurpfile a "$summary" --slurpfile b "$nominal" \
      '(($a[0].variants[0].first_block.rate - $b[0].variants[0].first_block.rate) * 100 | round) as $d | if $d > 0 then "+\($d) pt" else "\($d) pt" end')
    echo "| $v | $s | ${tree%%=*} | $flow | $(pct .variants[0].first_block "$summary") | $(pct .variants[0].all_blocks "$summary") | $(jq -r '.variants[0].blocks_inserted | "\(.successes)/\(.blocks)"' "$summary") | $delta | $(causes "$summary") |"
  done < <(each_run)
} > "$out/table.md"

# The same evaluations side by side: one row per condition, "first / all blocks" out of the
# episodes per tree and flow, and per tree the flow that inserted the most first blocks (all
# blocks break a tie), so a reader sees which flow does best under each variation.
counts() { jq -r '.variants[0] | "\(.first_block.successes) / \(.all_blocks.successes)"' "$1"; }
best_flow() {  # CONDITION_V CONDITION_S TREE -> the best flow, "tie", or "-" if fewer than two ran
  local flow summary ran=0 best=- best_key=-1 key tie=0
  for flow in $FLOWS; do
    summary="$(run_dir "$1" "$2" "$3" "$flow")/summary.json"
    [ -f "$summary" ] || continue
    ran=$((ran + 1))
    key=$(jq -r '.variants[0] | .first_block.successes * 1000 + .all_blocks.successes' "$summary")
    if [ "$key" -gt "$best_key" ]; then best=$flow best_key=$key tie=0
    elif [ "$key" -eq "$best_key" ]; then tie=1; fi
  done
  if [ "$ran" -lt 2 ]; then echo -; elif [ "$tie" = 1 ]; then echo tie; else echo "$best"; fi
}
{
  header="| variation | strength |" rule="|---|---|"
  for tree in $TREES; do
    for flow in $FLOWS; do header+=" ${tree%%=*} $flow |"; rule+="---|"; done
  done
  for tree in $TREES; do header+=" best flow, ${tree%%=*} |"; rule+="---|"; done
  echo
  echo "## Side by side"
  echo
  echo "First block / all blocks, successes out of the episodes of $SEEDS; \"-\" not run. The best flow"
  echo "inserted the most first blocks (all blocks break a tie)."
  echo
  echo "$header"
  echo "$rule"
  for condition in "${conditions[@]}"; do
    read -r v s <<< "$condition"
    row="| $v | $s |" any=0
    for tree in $TREES; do
      for flow in $FLOWS; do
        summary="$(run_dir "$v" "$s" "$tree" "$flow")/summary.json"
        if [ -f "$summary" ]; then row+=" $(counts "$summary") |"; any=1; else row+=" - |"; fi
      done
    done
    for tree in $TREES; do row+=" $(best_flow "$v" "$s" "$tree") |"; done
    [ "$any" = 1 ] && echo "$row"
  done
} >> "$out/table.md"

# Why steps failed: each failed step's reason in a few groups, and how often a step selected a
# demo of a block already in the box (a new object in view taken for it), from steps.jsonl.
reasons() {
  jq -rs '
    def group: if test("mean colour error") then "colour check refused the fit"
      elif test("inlier ratio") then "too few inliers" elif test("no fit") then "no fit"
      elif test("step limit") then "step limit" elif test("unreachable") then "goal unreachable"
      elif test("come to rest") then "arm not at rest" elif test("dropped") then "dropped while carrying"
      elif test("blocked") then "blocked by contact" elif . == "" then "no reason (judged after)" else "other" end;
    (group_by(.seed) | map(. as $e | [range(length)] | map(. as $i | $e[$i] |
       select(.selected_block as $b | [$e[:$i][] | select(.verdict == "inserted") | .selected_block] | index($b))) | length) | add) as $again
    | (map(select(.cause != "")) | map(.reason | group) | group_by(.) | map({k: .[0], n: length}) | sort_by(-.n)
       | map("\(.k) \(.n)") | join(", ")) + (if $again > 0 then "; selected an inserted block \($again)" else "" end)' "$1"
}
{
  echo "# Why steps failed under each variation"
  echo
  echo "Each failed step's reason (from steps.jsonl), grouped; and the steps that selected a demo of a block already in the box."
  echo
  echo "| variation | strength | tree | flow | reasons of the failed steps |"
  echo "|---|---|---|---|---|"
  while read -r v s tree flow; do
    run=$(run_dir "$v" "$s" "$tree" "$flow")
    [ -f "$run/summary.json" ] || continue
    echo "| $v | $s | ${tree%%=*} | $flow | $(reasons "$run/steps.jsonl") |"
  done < <(each_run)
} > "$out/reasons.md"

# Success against strength: one panel per variation with a strength, one line per tree and flow,
# strength 0 being the nominal scene.
plotted=()
for v in $VARIATIONS; do
  has_strength "$v" || continue
  plotted+=("$v")
  for tree in $TREES; do
    for flow in $FLOWS; do
      dat="$out/plots/${v}_${tree%%=*}_${flow}.dat"
      : > "$dat"
      for s in 0 $STRENGTHS; do
        if [ "$s" = 0 ]; then summary="$out/runs/nominal_0_${tree%%=*}_${flow}/summary.json"
        else summary="$out/runs/${v}_${s}_${tree%%=*}_${flow}/summary.json"; fi
        [ -f "$summary" ] || continue
        jq -r --arg s "$s" '.variants[0] | "\($s) \(.first_block.rate) \(.first_block.wilson95_low) \(.first_block.wilson95_high) \(.all_blocks.rate)"' "$summary" >> "$dat"
      done
    done
  done
done
if [ ${#plotted[@]} -gt 0 ]; then
  cols=$(( ${#plotted[@]} < 4 ? ${#plotted[@]} : 4 ))
  rows=$(( (${#plotted[@]} + cols - 1) / cols ))
  {
    echo "set terminal pngcairo noenhanced size $((cols * 360 + 120)),$((rows * 300 + 40)) font ',9'"
    echo "set output '$out/success.png'"
    echo "set multiplot layout $rows,$cols title 'first-block success (95 % Wilson) against strength, 0 = nominal'"
    echo "set xrange [-0.05:1.05]; set yrange [0:1.05]; set key bottom left; set grid"
    for v in "${plotted[@]}"; do
      echo "set title '$v'"
      line="plot"
      sep=""
      for tree in $TREES; do
        for flow in $FLOWS; do
          [ -s "$out/plots/${v}_${tree%%=*}_${flow}.dat" ] || continue  # not run (yet)
          line+="$sep '$out/plots/${v}_${tree%%=*}_${flow}.dat' using 1:2:3:4 with yerrorlines title '${tree%%=*} ${flow}'"
          sep=","
        done
      done
      [ -n "$sep" ] || line="plot NaN notitle"  # an empty panel keeps the others in place
      echo "$line"
    done
    echo "unset multiplot"
  } > "$out/plots/success.gp"
  gnuplot "$out/plots/success.gp"
fi
echo "wrote $out/table.md, $out/reasons.md and $out/success.png" >&2
