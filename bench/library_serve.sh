#!/usr/bin/env bash
# SimRip bench — `simrip serve` over a folder of N small episodes (default 1000), as a user runs
# it: the time from start to the listening line, the resident memory then, /v1/episodes over
# all of them, and the memory after queries have opened 100 different episodes (at most
# --max-open stay open). Each episode is a real recording (`bounce`, 0.2 s, its own seed), made
# once and kept. Usage: bench/library_serve.sh [N]
set -euo pipefail
cd "$(dirname "$0")/.."
simrip=build/server/simrip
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

listing=$(curl -s -w '\n%{time_total}' "$url/v1/episodes")
echo "/v1/episodes: $(echo "$listing" | head -1 | grep -o '"id"' | wc -l) listed in $(echo "$listing" | tail -1) s"
ids=$(echo "$listing" | head -1 | grep -o '"id":"[^"]*"' | cut -d'"' -f4 | head -100)
first=$(date +%s.%N)
for id in $ids; do curl -s -o /dev/null "$url/v1/world?t=latest&episode=$id"; done
done_at=$(date +%s.%N)
echo "first query of 100 episodes (each opened lazily): $(awk "BEGIN {printf \"%.2f\", ($done_at - $first) * 10}") ms each"
grep -E 'VmRSS|VmHWM' "/proc/$server/status" | tr -s ' \t' ' ' | sed 's/^/  after 100 episodes: /'
