#!/usr/bin/env bash
# SimRip bench — `simrip serve` over a folder of N small episodes (default 1000), as a user runs
# it: the time from start to the listening line, the resident memory then, /v1/episodes over
# all of them, and the memory after queries have opened 100 different episodes (at most
# --max-open stay open). Each episode is a real recording (`bounce`, 0.2 s, its own seed), made
# once and kept. Usage: bench/library_serve.sh [N]
set -euo pipefail
cd "$(dirname "$0")/.."
simrip=build/app/simrip
count=${1:-1000}
folder=${TMPDIR:-/tmp}/simrip-bench-library-$count
if [ ! -f "$folder/complete" ]; then
  rm -rf "$folder" && mkdir -p "$folder"
  echo "recording $count episodes into $folder"
  seq "$count" | xargs -P "$(nproc)" -I{} "$simrip" record --scenario bounce --seconds 0.2 --seed {} \
    --out "$folder/bounce-{}.db" >/dev/null
  touch "$folder/complete"
fi
echo "folder: $count episodes, $(du -sm "$folder" | cut -f1) MB on disk"

log=$(mktemp)
start=$(date +%s.%N)
"$simrip" serve "$folder" --port 0 >"$log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null; rm -f "$log"' EXIT
until grep -q "listening on" "$log"; do
  kill -0 $server 2>/dev/null || { cat "$log"; exit 1; }
  sleep 0.005
done
ready=$(date +%s.%N)
url=$(grep -o 'http://[0-9.:]*' "$log")
echo "start to listening: $(awk "BEGIN {printf \"%.3f\", $ready - $start}") s"
grep -E 'VmRSS|VmHWM' "/proc/$server/status" | tr -s ' \t' ' ' | sed 's/^/  at listening: /'

body=$(curl -s "$url/v1/episodes")
listed_in=$(curl -s -o /dev/null -w '%{time_total}' "$url/v1/episodes")
echo "/v1/episodes: $(grep -o '"id"' <<<"$body" | wc -l) listed in $listed_in s"
# One curl for 100 episodes, so the times are the server's, not a process start each.
urls=()
for id in $(grep -o '"id":"[^"]*"' <<<"$body" | cut -d'"' -f4 | awk 'NR <= 100'); do
  urls+=("$url/v1/world?t=latest&episode=$id" -o /dev/null)
done
times=$(curl -s -w '%{time_total}\n' "${urls[@]}")
echo "first query of each of 100 episodes (opened lazily): $(awk '{sum += $1} END {printf "%.2f", 1000 * sum / NR}' <<<"$times") ms mean, $(sort -n <<<"$times" | awk '{a[NR] = $1} END {printf "%.2f", 1000 * a[int(NR / 2) + 1]}') ms median"
grep -E 'VmRSS|VmHWM' "/proc/$server/status" | tr -s ' \t' ' ' | sed 's/^/  after 100 episodes: /'
