#!/usr/bin/env bash
# SimRip bench — utterance to plan over HTTP: records the grounding scene (seed 0), serves it
# with `simrip serve` on a free port, and runs build/bench/language_bench against it.
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'kill "$server" 2>/dev/null || true; rm -rf "$work"' EXIT
build/app/simrip record --scenario grounding --seed 0 --out "$work/grounding.db" >/dev/null
build/app/simrip serve --db "$work/grounding.db" --port 0 >"$work/serve.log" 2>&1 &
server=$!
for _ in $(seq 100); do
  url=$(grep -o 'http://127.0.0.1:[0-9]*' "$work/serve.log" || true)
  [ -n "$url" ] && break
  sleep 0.1
done
[ -n "$url" ] || { echo "simrip serve did not start" >&2; exit 1; }
SIMRIP_SERVER=$url build/bench/language_bench --benchmark_counters_tabular=true "$@"
