#!/usr/bin/env bash
# A real recording of a free swing, for the bench: tracks it with `windbob run
# MANIFEST --until kinematics` (a manifest of the user's own: the apparatus,
# the video, the pivot if known) and prints per run the frames ok and
# 'occluded', and θ's period from its upward zero crossings (about its mean).
# With PERIOD_S (measured by hand), exits 1 when a run's period is more than
# 0.5 % off or when fewer than 99 % of its frames are ok.
#
#   scripts/real_swing_check.sh MANIFEST [PERIOD_S]
set -uo pipefail
manifest=${1:?usage: real_swing_check.sh MANIFEST [PERIOD_S]}
period=${2:-}
build=${WINDBOB_BUILD_DIR:-build}
store=$(mktemp -d)/real.sqlite
trap 'rm -rf "$(dirname "$store")"' EXIT
"$build/bin/windbob" run "$manifest" --store "$store" --until kinematics --plain --force all >/dev/null || exit 1
status=0
for run in $(sqlite3 "$store" "SELECT run_id FROM run ORDER BY run_id"); do
  read -r ok occluded total < <(sqlite3 -separator ' ' "$store" \
    "SELECT SUM(status = 'ok'), SUM(status = 'occluded'), COUNT(*) FROM detection WHERE run_id = '$run'")
  measured=$(sqlite3 -separator ' ' "$store" \
    "SELECT t_s, theta_rad FROM kinematics WHERE run_id = '$run' AND theta_rad IS NOT NULL ORDER BY frame" |
    awk '{ t[NR] = $1; th[NR] = $2; sum += $2 }
         END { m = sum / NR; n = 0
               for (i = 2; i <= NR; ++i) {
                 a = th[i - 1] - m; b = th[i] - m
                 if (a < 0 && b >= 0 && t[i] - t[i - 1] < 0.1) { c[++n] = t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a) }
               }
               if (n >= 2) printf "%.4f %d", (c[n] - c[1]) / (n - 1), n; else print "nan 0" }')
  read -r p n <<<"$measured"
  echo "$run: $ok of $total frames ok, $occluded occluded; period $p s over $n upward zero crossings${period:+ (by hand $period s)}"
  if [[ -n $period ]]; then
    awk -v p="$p" -v q="$period" -v ok="$ok" -v total="$total" \
      'BEGIN { exit !(p == p + 0 && (p - q) / q < 0.005 && (q - p) / q < 0.005 && ok >= 0.99 * total) }' || status=1
  fi
done
exit $status
