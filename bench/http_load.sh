#!/usr/bin/env bash
# SimRip bench — scripted HTTP load with wrk against `simrip serve` over a one-hour
# `reference` episode: /v1/health (the ceiling) and point queries, at 1 and 16 connections,
# then the server's resident memory. Usage: bench/http_load.sh [EPISODE] [SECONDS_PER_RUN]
set -euo pipefail
cd "$(dirname "$0")/.."
command -v wrk >/dev/null || { echo "installing wrk"; ${SUDO:-} apt-get install -y -qq wrk; }

simrip=build/app/simrip
episode=${1:-${TMPDIR:-/tmp}/simrip-bench-reference-3600s.db}
duration=${2:-10}
if [ ! -f "$episode" ]; then
  "$simrip" record --scenario reference --seconds 3600 --out "$episode.partial"
  mv "$episode.partial" "$episode"
fi

log=$(mktemp)
"$simrip" serve --db "$episode" --port 0 >"$log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null; rm -f "$log"' EXIT
for _ in $(seq 100); do grep -q "listening on" "$log" && break; sleep 0.05; done
url=$(grep -o 'http://[0-9.:]*' "$log")
t_latest=$(curl -s "$url/v1/health" | sed 's/.*"t_latest":\([0-9.]*\).*/\1/')
echo "episode $episode, t_latest $t_latest s, server pid $server"

run() {  # name connections [lua script] [grid]
  local name=$1 connections=$2 script=${3:-} grid=${4:-0}
  local args=(-t "$([ "$connections" -gt 1 ] && echo 2 || echo 1)" -c "$connections" -d "${duration}s" --latency)
  [ -n "$script" ] && args+=(-s "$script")
  local out
  out=$(SIMRIP_T_LATEST=$t_latest SIMRIP_GRID=$grid wrk "${args[@]}" "$url/v1/health")
  local rps p50 p99 errors
  rps=$(echo "$out" | awk '/Requests\/sec/ {print $2}')
  p50=$(echo "$out" | awk '$1=="50%" {print $2}')
  p99=$(echo "$out" | awk '$1=="99%" {print $2}')
  errors=$(echo "$out" | awk '/Non-2xx|Socket errors/ {print}' | tr '\n' ' ')
  printf '%-28s conns=%-3s req/s=%-10s p50=%-9s p99=%-9s %s\n' "$name" "$connections" "$rps" "$p50" "$p99" "$errors"
}

for connections in 1 16; do
  run health "$connections"
  run "object at grid t" "$connections" bench/point_queries.lua 1
  run "object at arbitrary t" "$connections" bench/point_queries.lua 0
done
grep -E 'VmRSS|VmHWM' "/proc/$server/status"
