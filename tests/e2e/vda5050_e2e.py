#!/usr/bin/env python3
"""VDA 5050 end to end: starts Mosquitto on a free loopback port (a temporary config:
`listener PORT 127.0.0.1`, `allow_anonymous true`), `agvroute fleet-sim` with 20 AGVs on the
default plant at time scale 25 and `agvroute serve` for the equivalent of 500 periods, then
checks the message log with vda5050_log_check (every message valid, no collision in the
reported positions) and compares the tasks completed with `agvroute simulate`.

Modes:
  plain   completed tasks >= 90 % of simulate's (same solver, tasks and seed)
  faults  fleet-sim with 5 % delays and one breakdown, the broker restarted once mid-run:
          0 collisions, tasks completed after the restart, no task lost
  fuzz    >= 1,000 malformed messages sent to serve while it runs (a minimal MQTT 3.1.1
          publisher below, standard library only): serve keeps going and completes tasks
Only the Python standard library is used.
"""
import argparse
import json
import os
import random
import shutil
import signal
import socket
import struct
import subprocess
import sys
import time

AGVS = 20
PERIODS = 500
TIME_SCALE = 25
STEP_MS = 2000 / TIME_SCALE      # 0.5 m/s, 1 m arcs
PERIOD_MS = int(3 * STEP_MS)     # horizon 3 steps


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_broker(mosquitto, work, port):
    conf = os.path.join(work, "mosquitto.conf")
    with open(conf, "w") as f:
        f.write(f"listener {port} 127.0.0.1\nallow_anonymous true\n")
    proc = subprocess.Popen([mosquitto, "-c", conf], stdout=subprocess.DEVNULL,
                            stderr=open(os.path.join(work, "mosquitto.log"), "a"))
    for _ in range(100):
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
            return proc
        except OSError:
            time.sleep(0.05)
    raise SystemExit("mosquitto did not start")


def mqtt_string(s):
    b = s.encode() if isinstance(s, str) else s
    return struct.pack("!H", len(b)) + b


def remaining_length(n):
    out = b""
    while True:
        byte, n = n % 128, n // 128
        out += bytes([byte | (0x80 if n else 0)])
        if not n:
            return out


class Publisher:
    """MQTT 3.1.1: CONNECT, then PUBLISH at QoS 0."""

    def __init__(self, port, client_id):
        self.sock = socket.create_connection(("127.0.0.1", port))
        body = mqtt_string("MQTT") + bytes([4, 2]) + struct.pack("!H", 30) + mqtt_string(client_id)
        self.sock.sendall(bytes([0x10]) + remaining_length(len(body)) + body)
        self.sock.recv(4)  # CONNACK

    def publish(self, topic, payload):
        if isinstance(payload, str):
            payload = payload.encode("utf-8", "surrogatepass")
        body = mqtt_string(topic) + payload
        self.sock.sendall(bytes([0x30]) + remaining_length(len(body)) + body)

    def close(self):
        self.sock.sendall(bytes([0xE0, 0]))
        self.sock.close()


def malformed(rng, good_state):
    """One hostile message (topic, payload)."""
    serial = f"agv{rng.randrange(AGVS):03d}"
    topic = rng.choice([f"uagv/v2/agvroute-sim/{serial}/state", f"uagv/v2/agvroute-sim/{serial}/connection",
                        f"uagv/v2/agvroute-sim/ghost{rng.randrange(99)}/state", "uagv/v2/agvroute-sim/x/state"])
    kind = rng.randrange(9)
    if kind == 0:
        return topic, bytes(rng.randrange(256) for _ in range(rng.randrange(1, 200)))
    if kind == 1:
        return topic, "{" * rng.randrange(1, 5000)
    if kind == 2:
        return topic, "x" * (300 * 1024)  # oversize
    m = json.loads(good_state)
    m["serialNumber"] = serial
    if kind == 3:
        m["headerId"] = rng.choice([-1, "7", 1.5, None, 2 ** 40])
    elif kind == 4:
        m.pop(rng.choice(list(m.keys())))
    elif kind == 5:
        m["lastNodeId"] = rng.choice(["nowhere", 17, "", None])
    elif kind == 6:
        m["nodeStates"] = [{"nodeId": "1", "sequenceId": 3, "released": "yes"}]
    elif kind == 7:
        m["headerId"] = 0  # a replayed headerId
    else:
        m["operatingMode"] = "FLYING"
    return topic, json.dumps(m)


def run(args):
    work = args.work
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    port = free_port()
    broker = start_broker(args.mosquitto, work, port)
    url = f"mqtt://127.0.0.1:{port}"
    fleet_cmd = [args.agvroute, "fleet-sim", "--broker", url, "--agvs", str(AGVS), "--time-scale", str(TIME_SCALE),
                 "--seconds", "400", "--trace", os.path.join(work, "fleet-trace.jsonl")]
    if args.mode == "faults":
        fleet_cmd += ["--delay-prob", "0.05", "--break-down", "300,4,100"]
    fleet = subprocess.Popen(fleet_cmd, stdout=open(os.path.join(work, "fleet.out"), "w"),
                             stderr=open(os.path.join(work, "fleet.err"), "w"))
    time.sleep(1.5)
    log = os.path.join(work, "serve.log")
    serve = subprocess.Popen([args.agvroute, "serve", "--broker", url, "--period-ms", str(PERIOD_MS),
                              "--periods", str(PERIODS), "--stale-ms", "3000", "--resync-ms", "1000", "--log", log],
                             stdout=subprocess.PIPE, stderr=open(os.path.join(work, "serve.err"), "w"), text=True)
    started = time.time()
    restart_ms = None
    sent = 0
    try:
        if args.mode == "faults":
            time.sleep(PERIODS * PERIOD_MS / 2000)
            broker.terminate()
            broker.wait()
            restart_ms = (time.time() - started) * 1000
            time.sleep(1.0)
            broker = start_broker(args.mosquitto, work, port)
        elif args.mode == "fuzz":
            time.sleep(5)
            good = None
            for line in open(log):
                m = json.loads(line)
                if m["dir"] == "in" and m["topic"].endswith("/state"):
                    good = m["payload"]
                    break
            rng = random.Random(1)
            pub = Publisher(port, "fuzzer")
            while sent < 1200:
                topic, payload = malformed(rng, good)
                pub.publish(topic, payload)
                sent += 1
                if sent % 50 == 0:
                    time.sleep(0.05)
            pub.close()
        out, _ = serve.communicate(timeout=PERIODS * PERIOD_MS / 1000 + 60)
    finally:
        for p in (serve, fleet):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    p.kill()
        broker.terminate()
        broker.wait()
    fail = []
    if serve.returncode != 0:
        fail.append(f"serve exited with {serve.returncode}")
    summary = json.loads(out.strip().splitlines()[-1])
    check = json.loads(subprocess.run([args.checker, log, os.path.join(work, "fleet-trace.jsonl")],
                                      capture_output=True, text=True, check=True).stdout)
    # The master control hands out tasks first come and never swaps them (a swap would cancel two
    # vehicles' orders), so simulate is run with the same dispatch.
    sim = subprocess.run([args.agvroute, "simulate", "--agvs", str(AGVS), "--iterations", str(PERIODS),
                          "--solver", "greedy", "--seed", "1", "--task-swaps", "false",
                          "--dispatch", "first-come"],
                         capture_output=True, text=True, check=True).stdout
    simulated = int([l for l in sim.splitlines() if "completed tasks" in l][0].split()[-1])
    report = {"mode": args.mode, "serve": summary, "check": {k: v for k, v in check.items() if k != "drop_ms"},
              "simulate_completed": simulated, "fuzz_sent": sent}
    print(json.dumps(report, indent=1))
    if check["invalid"]:
        fail.append(f"{check['invalid']} invalid messages, first: {check.get('first_invalid')}")
    if check["trace_collisions"] or check["trace_steps"] < PERIODS * 3 * 0.9:
        fail.append(f"{check['trace_collisions']} collisions in {check['trace_steps']} steps of the fleet's positions")
    # The reports replayed: exact unless the broker restart lost some (then only the trace counts).
    if check["collisions"] and args.mode != "faults":
        fail.append(f"{check['collisions']} collisions in the reports, first: {check.get('first_collision')}")
    if summary["periods"] != PERIODS:
        fail.append(f"serve ran {summary['periods']} periods, not {PERIODS}")
    if summary["agvs"] != AGVS:
        fail.append(f"serve drove {summary['agvs']} AGVs, not {AGVS}")
    if args.mode == "plain":
        if check["ignored"]:
            fail.append(f"{check['ignored']} messages ignored in a clean run")
        if summary["completed_tasks"] < 0.9 * simulated:
            fail.append(f"{summary['completed_tasks']} tasks completed, less than 90 % of simulate's {simulated}")
    if args.mode == "faults":
        after = [ms for ms in check["drop_ms"] if ms > restart_ms + 2000]
        if len(after) < 10:
            fail.append(f"only {len(after)} tasks completed after the broker restart: the fleet did not resume")
        # No task lost: every task handed out is completed or still held by an AGV.
        if summary["assigned_tasks"] - summary["completed_tasks"] > AGVS:
            fail.append("tasks lost: {} assigned, {} completed".format(summary["assigned_tasks"], summary["completed_tasks"]))
        if summary["completed_tasks"] < 0.5 * simulated:
            fail.append(f"{summary['completed_tasks']} tasks completed, less than half of simulate's {simulated}")
    if args.mode == "fuzz":
        if sent < 1000 or summary["ignored"] < 1000:
            fail.append(f"{sent} malformed messages sent, {summary['ignored']} ignored (want >= 1000)")
        if summary["completed_tasks"] < 0.8 * simulated:
            fail.append(f"{summary['completed_tasks']} tasks completed under fuzzing, simulate {simulated}")
    if check["drops_finished"] < summary["completed_tasks"]:
        fail.append(f"the log shows {check['drops_finished']} finished drops, serve counts {summary['completed_tasks']}")
    for f in fail:
        print("FAIL:", f)
    return 1 if fail else 0


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--mode", choices=["plain", "faults", "fuzz"], default="plain")
    p.add_argument("--agvroute", required=True)
    p.add_argument("--checker", required=True)
    p.add_argument("--mosquitto", default="/usr/sbin/mosquitto")
    p.add_argument("--work", required=True)
    sys.exit(run(p.parse_args()))


if __name__ == "__main__":
    main()
