#!/usr/bin/env bash
# The measurements behind docs/samplers.md, "Quality with the tight penalties and the fitted
# freeze-out": `agvroute bench quality` (the 60 periods of a 20-AGV default-plant run, each
# checked against CBC's optimum) for sqa-reverse without post-processing, at the default
# freeze-out model (kappa 1, 5 sweeps/us), at the fitted one (kappa 100, 12 sweeps/us, from
# `agvroute experiment calibrate-freeze-out`) and with local moves only (kappa 0), over
# reversal distances; then the best settings on recorded runs of seeds 2..5.
# Prints the bench tables one after the other (a header line per run).
#   scripts/bench-quality-kappa.sh [SEED]            (default 1)
set -euo pipefail
cd "$(dirname "$0")/.."
agvroute=${AGVROUTE:-build/agvroute}
seed=${1:-1}
run() {
  echo "## bench quality --seed $seed $*"
  "$agvroute" bench quality --seed "$seed" "$@" 2>/dev/null | grep '^|' | sed -n '3,$p'
}
run --solvers greedy,sa-onehot,sqa-reverse
for r in 0.4 0.5; do run --solvers sqa-reverse --reversal-distance $r; done
run --solvers sqa-reverse --worldline-kappa 0
for r in 0.2 0.25 0.3 0.35 0.4 0.45; do
  run --solvers sqa-reverse --worldline-kappa 100 --sweeps-per-us 12 --reversal-distance $r
done
run --solvers sqa-reverse --worldline-kappa 100 --sweeps-per-us 12 --reversal-distance 0.3 --reads 100
run --solvers sqa-reverse --worldline-kappa 100 --sweeps-per-us 12 --reversal-distance 0.3 --temperature-mk 1
run --solvers sqa-reverse --worldline-kappa 100 --sweeps-per-us 12 --reversal-distance 0.3 --trotter 64
# Around the fitted model's best reversal distance, more reads, and other recorded runs.
for r in 0.375 0.425; do
  run --solvers sqa-reverse --worldline-kappa 100 --sweeps-per-us 12 --reversal-distance $r
done
run --solvers sqa-reverse --worldline-kappa 100 --sweeps-per-us 12 --reversal-distance 0.4 --reads 100
if [[ $seed == 1 ]]; then
  for s in 2 3; do
    seed=$s run --solvers greedy,sa-onehot
    seed=$s run --solvers sqa-reverse --worldline-kappa 100 --sweeps-per-us 12 --reversal-distance 0.4
  done
fi
# The fit's other near-minima (its least squares are flat for kappa >= 100): kappa 1000 at
# 12 sweeps/us (the grid's least) and kappa 100 at 5 sweeps/us.
for model in "1000 12" "100 5"; do
  set -- $model
  for r in 0.35 0.4 0.45; do
    run --solvers sqa-reverse --worldline-kappa "$1" --sweeps-per-us "$2" --reversal-distance $r
  done
done
