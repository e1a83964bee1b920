#!/usr/bin/env bash
# Demo of agvroute as a VDA 5050 master control: starts Mosquitto on a free loopback port,
# `agvroute fleet-sim` (20 virtual AGVs on the default plant) and `agvroute serve`, runs for
# SECONDS (default 60), then stops everything it started and prints serve's summary.
#   scripts/demo-fleet.sh [SECONDS] [TIME_SCALE]      (TIME_SCALE default 10)
# Files (broker config and log, serve's message log, fleet-sim's trace) go to a temporary
# folder that is printed at the end. Needs a build: build/agvroute (or AGVROUTE=path).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
scale=${2:-10}
agvroute=${AGVROUTE:-build/agvroute}
source scripts/broker.sh
[[ -x $agvroute ]] || { echo "demo-fleet: $agvroute not found (build first: cmake --build build)" >&2; exit 2; }
[[ -x $mosquitto ]] || { echo "demo-fleet: $mosquitto not found (bash scripts/setup.sh installs it)" >&2; exit 2; }
work=$(mktemp -d /tmp/agvroute-demo.XXXXXX)
start_broker "$work" "$work/mosquitto.log"
step_ms=$(python3 -c "print(2000 / $scale)")
period_ms=$(python3 -c "print(max(1, round(3 * 2000 / $scale)))")
"$agvroute" fleet-sim --broker "$broker" --agvs 20 --time-scale "$scale" --seconds $((seconds + 5)) \
  --trace "$work/fleet-trace.jsonl" >"$work/fleet.out" 2>"$work/fleet.err" &
pids+=($!)
sleep 1
echo "demo-fleet: broker $broker, 20 AGVs at time scale $scale (a step is $step_ms ms), period $period_ms ms, for $seconds s"
"$agvroute" serve --broker "$broker" --period-ms "$period_ms" --seconds "$seconds" \
  --stale-ms $((60000 / scale + 1000)) --resync-ms $((20000 / scale + 500)) \
  --log "$work/serve.log" 2>"$work/serve.err" | tee "$work/serve.out"
echo "demo-fleet: files in $work"
