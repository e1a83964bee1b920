#!/usr/bin/env bash
# Measures agvroute as a VDA 5050 master control over a real broker: for 20, 100 and 500 virtual
# AGVs, starts Mosquitto on a free loopback port, `fleet-sim` and `serve` (greedy solver, seed 1,
# time scale SCALE), runs SECONDS, and prints one line per fleet size: the messages per second
# through serve (in + out) and its planning latency per period (snapshot + controller + orders,
# p50 and p99). 20 AGVs run on the default plant, 100 and 500 on a generated grid
# (`plant generate --family grid --width 24 --height 24 --seed 1`, 2,784 nodes, 12 stations).
#   scripts/bench-vda5050.sh [SECONDS] [SCALE]     (defaults 30 and 10)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
scale=${2:-10}
agvroute=${AGVROUTE:-build/agvroute}
source scripts/broker.sh
work=$(mktemp -d /tmp/agvroute-bench-vda5050.XXXXXX)
"$agvroute" plant generate --family grid --width 24 --height 24 --seed 1 --out "$work/grid.json"
period_ms=$(python3 -c "print(round(3 * 2000 / $scale))")
echo "agvs  plant_nodes  messages_per_s  plan_ms_p50  plan_ms_p99  periods  completed_tasks"
for agvs in 20 100 500; do
  plant=()
  [[ $agvs -gt 20 ]] && plant=(--plant "$work/grid.json")
  start_broker "$work" "$work/mosquitto-$agvs.log" "max_queued_messages 100000"
  "$agvroute" fleet-sim "${plant[@]}" --broker "$broker" --agvs "$agvs" --time-scale "$scale" --seconds $((seconds + 20)) \
    >"$work/fleet-$agvs.out" 2>"$work/fleet-$agvs.err" &
  pids+=($!)
  sleep 3
  "$agvroute" serve "${plant[@]}" --broker "$broker" --period-ms "$period_ms" --seconds "$seconds" \
    --stale-ms $((60000 / scale + 2000)) --resync-ms $((20000 / scale + 1000)) >"$work/serve-$agvs.out" 2>"$work/serve-$agvs.err"
  info=$([[ $agvs -gt 20 ]] && "$agvroute" plant info "$work/grid.json" || "$agvroute" plant info)
  nodes=$(grep -oE '[0-9]+ nodes' <<<"$info" | head -1 | grep -oE '[0-9]+')
  python3 - "$agvs" "$nodes" "$work/serve-$agvs.out" <<'PY'
import json, sys
s = json.loads(open(sys.argv[3]).read().strip().splitlines()[-1])
print(f"{sys.argv[1]:>4}  {sys.argv[2]:>11}  {s['messages_per_s']:>14.0f}  {s['plan_ms']['p50']:>11.2f}  "
      f"{s['plan_ms']['p99']:>11.2f}  {s['periods']:>7}  {s['completed_tasks']:>15}")
PY
  cleanup
done
echo "files in $work"
