#!/usr/bin/env bash
# Sets up, builds the agvroute program only (not the tests or benchmarks) and runs the default
# job: 20 AGVs for 500 periods on the default plant.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target agvroute
./build/agvroute simulate --out out/default "$@"
