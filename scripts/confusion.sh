#!/usr/bin/env bash
# Truth × verdict of the discrepancy workflow: hidden-effect campaigns made by
# windbob-synth (every diagnosable effect alone at two magnitudes, pairs of
# effects, and the null case), each through `windbob run --diagnose`, then one
# line per campaign: what was hidden, what the diagnosis named, how it ended,
# and whether that is right. A summary gives the rates the workflow is judged by.
#
#   scripts/confusion.sh [--quick] [--scales "0.5 1"] [--seeds "7 8"]
#                        [--duration-s 30] [--pairs all|some|none] [--jobs N]
#                        [--keep DIR] [--build DIR]
#
# --quick is the CI-sized subset: quarter scale, one seed, two single effects
# made by the reference simulator's own formulas (the sphere drag curve, a
# Gaussian jet) and one pair. The full grid (the default) is long: about
# 3–6 min of a 2-core machine per half-scale campaign.
#
# Classes: 'right' (the truth named alone, or in an ambiguous set of at most two
# that contains it; for a pair, both named), 'wrong' (something else named
# first), 'missed' (nothing named), 'honest' (the hidden effect has no term of
# its own in the library and the diagnosis either explains the data to the
# floor or ends 'unexplained'). The exit status is 1 when the null case names
# anything, when a right answer rate is below 90 % of single effects, or when a
# pair is not fully named.
set -uo pipefail
cd "$(dirname "$0")/.."

usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; }
build=${WINDBOB_BUILD_DIR:-build}
scales="0.5 1"
seeds="7 8"
duration=30
pairs=all
jobs=1
keep=""
quick=0
while (($#)); do
  case $1 in
    --quick) quick=1 ;;
    --scales) scales=$2; shift ;;
    --seeds) seeds=$2; shift ;;
    --duration-s) duration=$2; shift ;;
    --pairs) pairs=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --keep) keep=$2; shift ;;
    --build) build=$2; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "confusion.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
for exe in windbob windbob-synth; do
  [[ -x $build/bin/$exe ]] || { echo "confusion.sh: $build/bin/$exe not built (cmake --build $build)" >&2; exit 2; }
done
command -v sqlite3 >/dev/null || { echo "confusion.sh: sqlite3 not found (scripts/setup.sh installs it)" >&2; exit 2; }

# Effects the workflow can name, with two magnitudes each (the generator's
# default and half of it). drag_curve, jet_profile and string_drag are made by
# the reference simulator's own physics, not by a candidate's formula.
declare -A magnitudes=(
  [added_mass]="0.5 0.25" [linear_damping]="5e-5 2.5e-5" [coulomb_friction]="3e-5 1.5e-5"
  [pivot_stiffness]="3e-4 1.5e-4" [length_offset]="0.01 0.005" [reynolds_cd]="0.1 0.05"
  [wind_shear]="0.5 0.25" [wake_asymmetry]="0.1 0.05" [frame_rate]="-0.01 -0.005"
  [out_of_plane]="5 2.5" [drag_curve]="1" [jet_profile]="0.15 0.3" [string_drag]="5e-4 2.5e-4"
)
# What the diagnosis should call each hidden effect (its candidate's name).
declare -A expected=([drag_curve]=reynolds_cd)
effects=(added_mass linear_damping coulomb_friction pivot_stiffness length_offset reynolds_cd
  wind_shear wake_asymmetry frame_rate out_of_plane drag_curve jet_profile string_drag)
name_of() { if [[ -v expected[$1] ]]; then echo "${expected[$1]}"; else echo "$1"; fi; }

cases=("none")
if ((quick)); then
  scales=0.25
  seeds=7
  cases=("drag_curve=1" "jet_profile=0.15" "pivot_stiffness=3e-4+frame_rate=-0.01")
else
  for e in "${effects[@]}"; do
    for v in ${magnitudes[$e]}; do cases+=("$e=$v"); done
  done
  if [[ $pairs != none ]]; then
    n=${#effects[@]}
    for ((i = 0; i < n; ++i)); do
      for ((j = i + 1; j < n; ++j)); do
        [[ $pairs == some && $(((i + j) % 3)) -ne 0 ]] && continue
        a=${effects[i]} b=${effects[j]}
        cases+=("$a=${magnitudes[$a]%% *}+$b=${magnitudes[$b]%% *}")
      done
    done
  fi
fi

work=${keep:-$(mktemp -d)}
mkdir -p "$work"
[[ -z $keep ]] && trap 'rm -rf "$work"' EXIT

# One campaign: writes its result line to $dir.result.
one() {
  local spec=$1 scale=$2 seed=$3
  local dir="$work/$(echo "$spec" | tr '=+' '__')_s${scale}_seed${seed}"
  local args=(--out "$dir" --scale "$scale" --duration-s "$duration" --seed "$seed" --effect turbulence=0)
  local e
  if [[ $spec != none ]]; then
    IFS=+ read -ra parts <<<"$spec"
    for e in "${parts[@]}"; do args+=(--effect "$e"); done
  fi
  rm -rf "$dir"
  if ! "$build/bin/windbob-synth" "${args[@]}" >"$dir.synth.log" 2>&1; then
    echo "$spec|$scale|$seed|synth failed (see $dir.synth.log)||||error" >"$dir.result"; return
  fi
  if ! "$build/bin/windbob" run "$dir/manifest.json" --store "$dir/s.sqlite" --plain --diagnose --until reestimate \
    >"$dir.run.log" 2>&1; then
    echo "$spec|$scale|$seed|windbob run failed (see $dir.run.log)||||error" >"$dir.result"; return
  fi
  local db="$dir/s.sqlite"
  local first named final ratio added
  first=$(sqlite3 "$db" "SELECT min(step) FROM discrepancy WHERE verdict IN ('added','ambiguous')")
  named=$(sqlite3 "$db" "SELECT group_concat(step || ':' || effect || ' ' || verdict || ' ' || printf('%.4g', value), ', ')
                         FROM (SELECT * FROM discrepancy WHERE verdict IN ('added','ambiguous') ORDER BY step, verdict, effect)")
  added=$(sqlite3 "$db" "SELECT group_concat(effect, ' ') FROM discrepancy WHERE verdict IN ('added','ambiguous')")
  final=$(sqlite3 "$db" "SELECT verdict FROM discrepancy WHERE step = (SELECT max(step) FROM discrepancy) LIMIT 1")
  ratio=$(sqlite3 "$db" "SELECT printf('%.2f', r.value / n.value) FROM discrepancy_metric r JOIN discrepancy_metric n
                         ON r.step = n.step AND r.run_id = n.run_id
                         WHERE r.run_id = '' AND r.metric = 'rms_rad' AND n.metric = 'noise_rad'
                         ORDER BY r.step DESC LIMIT 1")
  local first_set
  first_set=$(sqlite3 "$db" "SELECT group_concat(effect, ' ') FROM discrepancy WHERE step = '${first:-0}' AND verdict IN ('added','ambiguous')")
  local cls
  if [[ $spec == none ]]; then
    [[ -z $added ]] && cls=right || cls=wrong
  else
    IFS=+ read -ra parts <<<"$spec"
    local want all_named=1 no_term=0 name
    for e in "${parts[@]}"; do
      name=$(name_of "${e%%=*}")
      if [[ -z $name ]]; then no_term=1; continue; fi
      [[ " $added " == *" $name "* ]] || all_named=0
    done
    if ((${#parts[@]} == 1)); then
      name=$(name_of "${spec%%=*}")
      if [[ -z $name ]]; then
        cls=$(awk -v r="${ratio:-99}" -v f="$final" 'BEGIN { print (r <= 1.5 || f == "unexplained") ? "honest" : "dishonest" }')
      elif [[ -z $added ]]; then
        cls=missed
      elif [[ " $first_set " == *" $name "* ]] && (($(wc -w <<<"$first_set") <= 2)); then
        cls=right
      else
        cls=wrong
      fi
    else
      if ((all_named)); then cls=right; elif [[ -z $added ]]; then cls=missed; else cls=wrong; fi
      ((no_term)) && cls="$cls (one without a term)"
    fi
  fi
  echo "$spec|$scale|$seed|${named:-—}|${final:-?}|${ratio:-?}|$cls" >"$dir.result"
  printf '  %-44s scale %-4s seed %-3s %-10s %s\n' "$spec" "$scale" "$seed" "$cls" "${named:-nothing named}" >&2
}

list=()
for c in "${cases[@]}"; do for s in $scales; do for seed in $seeds; do list+=("$c $s $seed"); done; done; done
echo "confusion: ${#list[@]} campaigns (${#cases[@]} cases × scales [$scales] × seeds [$seeds], ${duration} s runs), $jobs at a time, in $work" >&2
running=0
for item in "${list[@]}"; do
  read -r c s seed <<<"$item"
  one "$c" "$s" "$seed" &
  if ((++running >= jobs)); then wait -n; ((running--)); fi
done
wait

printf '\n%-44s %-5s %-4s %-9s %-7s %-24s %s\n' "hidden" "scale" "seed" "final" "res/fl" "class" "named (step:effect verdict value)"
total_single=0 right_single=0 pairs_total=0 pairs_right=0 null_bad=0 errors=0
for f in "$work"/*.result; do
  IFS='|' read -r spec scale seed named final ratio cls <"$f"
  printf '%-44s %-5s %-4s %-9s %-7s %-24s %s\n' "$spec" "$scale" "$seed" "$final" "$ratio" "$cls" "$named"
  case $cls in error) ((errors++)); continue ;; esac
  if [[ $spec == none ]]; then
    [[ $cls == right ]] || ((null_bad++))
  elif [[ $spec == *+* ]]; then
    ((pairs_total++)); [[ $cls == right* ]] && ((pairs_right++))
  else
    ((total_single++)); [[ $cls == right || $cls == honest ]] && ((right_single++))
  fi
done
echo
echo "null case: $null_bad campaign(s) named something"
((total_single)) && echo "single effects: $right_single of $total_single right or honest ($((100 * right_single / total_single)) %, target >= 90 %)"
((pairs_total)) && echo "pairs: $pairs_right of $pairs_total with both effects named (target: all)"
((errors)) && echo "errors: $errors campaign(s) did not run"
fail=0
((null_bad || errors)) && fail=1
((total_single && 10 * right_single < 9 * total_single)) && fail=1
((pairs_total && pairs_right < pairs_total)) && fail=1
exit $fail
