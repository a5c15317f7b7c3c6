#!/usr/bin/env bash
# SimRip bench — `simrip analyze` over a folder of N recorded episodes (default 50 of
# `reference`, 20 s each, their own seeds; made once and kept) with a realistic query mix of
# 12: objects at several times, a track, events, the world, a relation and a what-if. Times
# --jobs 1 and --jobs 2 (best of RUNS, default 3), reports wall time, episodes/s and queries/s
# for each and the 2 : 1 ratio, and checks both wrote the same bytes.
# Usage: bench/analyze_scaling.sh [N]
set -euo pipefail
cd "$(dirname "$0")/.."
simrip=build/app/simrip
count=${1:-50}
runs=${RUNS:-3}
folder=${TMPDIR:-/tmp}/simrip-bench-analyze-$count
if [ ! -f "$folder/complete" ]; then
  rm -rf "$folder" && mkdir -p "$folder"
  echo "recording $count episodes into $folder"
  seq "$count" | xargs -P "$(nproc)" -I{} "$simrip" record --scenario reference --seconds 20 --seed {} \
    --out "$folder/reference-{}.db" >/dev/null
  touch "$folder/complete"
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/queries.jsonl" <<'QUERIES'
# where objects were at several times (between stored samples: rebuilt from a keyframe)
{"query":"object","object":"o1","t":2.03}
{"query":"object","object":"o1","t":9.57}
{"query":"object","object":"o1","t":19.99}
{"query":"object","object":"o3","t":5.41}
{"query":"object","object":"o3","t":15.25}
# a track, the collisions and every event
{"query":"track","object":"o2","from":0,"to":20,"step":0.25}
{"query":"events","type":"collided"}
{"query":"events"}
# the whole table twice, and what is near o1 seen from above
{"query":"world","t":3.33}
{"query":"world","t":10.47}
{"query":"relations","t":10.47,"viewer":"top","relation":"near","ref":"o1"}
# what if o1 had been pushed at t=10
{"query":"simulate","t":10,"horizon":2,"changes":[{"action":"push","object":"o1","velocity":[0.3,0,0]}]}
QUERIES
queries=$(grep -c '^{' "$work/queries.jsonl")
echo "folder: $count episodes, $(du -sm "$folder" | cut -f1) MB; $queries queries each; $(nproc) cores"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"

best_of() {  # jobs → best wall seconds over $runs runs, the output kept in $work/out-JOBS
  local jobs=$1 best=""
  for _ in $(seq "$runs"); do
    local start end seconds
    start=$(date +%s.%N)
    "$simrip" analyze --queries "$work/queries.jsonl" --jobs "$jobs" --out "$work/out-$jobs" "$folder" 2>/dev/null
    end=$(date +%s.%N)
    seconds=$(awk "BEGIN {print $end - $start}")
    best=$(awk -v a="$seconds" -v b="$best" 'BEGIN {print (b == "" || a < b) ? a : b}')
  done
  echo "$best"
}

one=$(best_of 1)
two=$(best_of 2)
for jobs in 1 2; do
  seconds=$([ "$jobs" = 1 ] && echo "$one" || echo "$two")
  awk -v j="$jobs" -v s="$seconds" -v e="$count" -v q="$queries" \
    'BEGIN {printf "--jobs %d: %.2f s wall, %.1f episodes/s, %.0f queries/s\n", j, s, e / s, e * q / s}'
done
awk -v a="$one" -v b="$two" 'BEGIN {printf "2 workers : 1 = %.2fx\n", a / b}'
cmp -s "$work/out-1" "$work/out-2" && echo "outputs identical ($(wc -l <"$work/out-1") lines)" || echo "OUTPUTS DIFFER"
echo "(each run includes the process start, about 0.2 s here)"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
