#!/usr/bin/env bash
# Issue 16's figure, docs/faults.md "One AGV broken down for 100 periods": ten (start step, AGV)
# breakdowns of 300 steps each, 20 AGVs, 500 periods, seed 1; per plant and solver the worst
# `faults.max_stall_periods_not_fault_bound` over the ten, how many exceed 10 periods, and the
# completed tasks summed over the ten.
#   scripts/bench-one-down.sh [SOLVERS] [PLANTS] [EXTRA SIMULATE FLAGS...]
#   (defaults "exact greedy pibt" and "default plants/warehouse-two-way.json"; e.g. --fault-traps false)
set -euo pipefail
cd "$(dirname "$0")/.."
agvroute=${AGVROUTE:-build/agvroute}
solvers=${1:-exact greedy pibt}
plants=${2:-default plants/warehouse-two-way.json}
shift $(( $# > 2 ? 2 : $# ))
work=$(mktemp -d /tmp/agvroute-one-down.XXXXXX)
trap 'rm -rf "$work"' EXIT
cases="30,0 100,5 200,11 333,19 450,3 600,7 720,14 800,1 900,9 1050,16"
echo "plant  solver  worst_stall_not_fault_bound  cases_over_10  tasks_summed"
for plant in $plants; do
  plant_flag=()
  [[ $plant != default ]] && plant_flag=(--plant "$plant")
  for solver in $solvers; do
    worst=0 over=0 tasks=0
    for c in $cases; do
      "$agvroute" simulate "${plant_flag[@]}" --solver "$solver" --agvs 20 --iterations 500 --seed 1 \
        --break-down "$c,300" "$@" --out "$work/run" >/dev/null 2>&1
      read -r stall done_tasks < <(python3 -c "import json,sys; s=json.load(open('$work/run/summary.json')); \
print(s['faults']['max_stall_periods_not_fault_bound'], s['completed_tasks'])")
      (( stall > worst )) && worst=$stall
      (( stall > 10 )) && over=$((over + 1))
      tasks=$((tasks + done_tasks))
    done
    echo "$(basename "$plant" .json)  $solver  $worst  $over/10  $tasks"
  done
done
