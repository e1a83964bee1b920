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
mosquitto=${MOSQUITTO:-/usr/sbin/mosquitto}
work=$(mktemp -d /tmp/agvroute-bench-vda5050.XXXXXX)
"$agvroute" plant generate --family grid --width 24 --height 24 --seed 1 --out "$work/grid.json"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  pids=()
}
trap cleanup EXIT
period_ms=$(python3 -c "print(round(3 * 2000 / $scale))")
echo "agvs  plant_nodes  messages_per_s  plan_ms_p50  plan_ms_p99  periods  completed_tasks"
for agvs in 20 100 500; do
  plant=()
  [[ $agvs -gt 20 ]] && plant=(--plant "$work/grid.json")
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  printf 'listener %s 127.0.0.1\nallow_anonymous true\nmax_queued_messages 100000\n' "$port" >"$work/mosquitto.conf"
  "$mosquitto" -c "$work/mosquitto.conf" >"$work/mosquitto-$agvs.log" 2>&1 &
  pids+=($!)
  sleep 0.5
  broker="mqtt://127.0.0.1:$port"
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
