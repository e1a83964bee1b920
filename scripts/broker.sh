# Sourced by the VDA 5050 scripts (demo-fleet.sh, bench-vda5050.sh): a Mosquitto broker on a free
# loopback port and the processes a script started, stopped when it exits.
#   start_broker WORK LOG [EXTRA_CONFIG_LINE]   sets $broker (mqtt://127.0.0.1:PORT)
#   pids+=($!)                                  after starting anything else to stop at exit
mosquitto=${MOSQUITTO:-/usr/sbin/mosquitto}
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  pids=()
}
trap cleanup EXIT
start_broker() {
  local work=$1 log=$2 extra=${3:-} port
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  printf 'listener %s 127.0.0.1\nallow_anonymous true\n%s\n' "$port" "$extra" >"$work/mosquitto.conf"
  "$mosquitto" -c "$work/mosquitto.conf" >"$log" 2>&1 &
  pids+=($!)
  sleep 0.5
  broker="mqtt://127.0.0.1:$port"
}
