#!/usr/bin/env bash
# SimRip bench — queries under load while `simrip demo` records at real time: p50/p99 per
# endpoint at 1 and 16 connections (the health ceiling measured in the same run), then 64
# connections of mixed queries, checking that no request fails, that the recording keeps up
# with the wall clock and that the server's memory stays bounded.
# Usage: bench/demo_load.sh [SECONDS_PER_ENDPOINT_RUN] [SECONDS_OF_MIXED_LOAD]
set -euo pipefail
cd "$(dirname "$0")/.."
command -v wrk >/dev/null || { echo "installing wrk"; ${SUDO:-} apt-get install -y -qq wrk; }

simrip=build/app/simrip
per_endpoint=${1:-5}
mixed=${2:-60}
db=$(mktemp -u "${TMPDIR:-/tmp}/simrip-demo-load-XXXXXX.db")
log=$(mktemp)
# glance_and_drag: the model tracks the user and five tokens, so every question has an answer.
"$simrip" demo --port 0 --db "$db" --scenario glance_and_drag >"$log" 2>&1 &
demo=$!
trap 'kill -INT $demo 2>/dev/null; wait $demo 2>/dev/null; rm -f "$log" "$db" "$db"-*' EXIT
for _ in $(seq 200); do grep -q "listening on" "$log" && break; sleep 0.05; done
url=$(grep -o 'http://[0-9.:]*' "$log" | head -1)
sleep 5  # history to ask about: the user is seen at once, the tokens within 3 s

health() { curl -s "$url/v1/health"; }
t_latest() { health | sed 's/.*"t_latest":\([0-9.]*\).*/\1/'; }
rss_kb() { awk '/VmRSS/ {print $2}' "/proc/$demo/status"; }
ids=$(curl -s "$url/v1/objects?t=latest" | grep -o '"id":"o[0-9]*"' | cut -d'"' -f4 | paste -sd, -)
# Questions are asked after the last token appeared, so none is refused as not yet seen.
t_first=$(curl -s "$url/v1/events?type=appeared" | grep -o '"t":[0-9.]*' | cut -d: -f2 | sort -n | tail -1)
echo "demo pid $demo at $url, objects $ids, all seen from t=$t_first"

run() {  # kind connections seconds
  local kind=$1 connections=$2 seconds=$3 out
  out=$(SIMRIP_T_FIRST=$t_first SIMRIP_T_LATEST=$(awk -v t="$(t_latest)" 'BEGIN {print t - 0.5}') \
        SIMRIP_IDS=$ids SIMRIP_ONLY=$kind \
        wrk -t "$([ "$connections" -gt 1 ] && echo 2 || echo 1)" -c "$connections" -d "${seconds}s" --latency \
            -s bench/mixed_queries.lua "$url")
  printf '%-10s conns=%-3s req/s=%-10s p50=%-9s p99=%-9s %s\n' "${kind:-mixed}" "$connections" \
    "$(echo "$out" | awk '/Requests\/sec/ {print $2}')" "$(echo "$out" | awk '$1=="50%" {print $2}')" \
    "$(echo "$out" | awk '$1=="99%" {print $2}')" \
    "$(echo "$out" | awk '/failed responses|Socket errors|Non-2xx/ {print}' | tr '\n' ' ')"
}

for connections in 1 16; do
  for kind in health object world relations render events simulate; do run "$kind" "$connections" "$per_endpoint"; done
done

# The recording's lag behind the wall clock, before and after the mixed load: it must not grow.
start_wall=$(date +%s.%N); start_t=$(t_latest); rss_before=$(rss_kb)
rss_max=$rss_before
( while kill -0 $demo 2>/dev/null; do rss_kb; sleep 1; done ) >"$log.rss" &
sampler=$!
run "" 64 "$mixed"
kill $sampler 2>/dev/null || true
end_wall=$(date +%s.%N); end_t=$(t_latest)
rss_max=$(sort -n "$log.rss" | tail -1); rm -f "$log.rss"
awk -v w0="$start_wall" -v w1="$end_wall" -v t0="$start_t" -v t1="$end_t" \
  'BEGIN {printf "recording advanced %.2f s of episode time in %.2f s of wall time (%.3f of real time)\n", t1 - t0, w1 - w0, (t1 - t0) / (w1 - w0)}'
echo "server RSS: before mixed load ${rss_before} kB, max during it ${rss_max} kB, after $(rss_kb) kB"
