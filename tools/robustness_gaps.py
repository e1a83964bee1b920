#!/usr/bin/env python3
"""Why a run of `agvroute bench robustness` fell short of PIBT: its routing, or its tasks.

    robustness_gaps.py RUNS.csv [--solver exact]

RUNS.csv is the file `bench robustness --runs-csv` writes. A run's tasks are about its AGV-steps
over (steps per shortest step x shortest steps per task), so its tasks over PIBT's split into

    routing factor  = PIBT's steps per shortest step / the run's   (< 1: it routed worse)
    task-mix factor = tasks ratio / routing factor                 (< 1: its tasks were longer)

For every run below PIBT's tasks this prints both, and then how many of those runs the routing
alone would have put at or above PIBT (task-mix factor < 1 <= routing factor).
"""
import argparse
import csv
import sys


HEADER = ("plant,family,agvs,solver,completed_tasks,max_stall_periods,deadlocks_detected,deadlocks_resolved,"
          "oldest_open_deadlock,collisions,fallbacks,pibt_tasks,pibt_max_stall,steps_per_shortest,"
          "pibt_steps_per_shortest")


def self_test() -> int:
    """Three runs below PIBT with known factors, one above; and a file of the wrong format."""
    import contextlib
    import io
    import os
    import tempfile
    rows = [
        "a,grid,3,exact,90,0,0,0,0,0,0,100,0,1.1000,1.0000",   # routing 0.909, task mix 0.990
        "b,grid,3,exact,95,0,0,0,0,0,0,100,0,1.0000,1.0500",   # routing 1.050, task mix 0.905
        "c,grid,3,exact,120,0,0,0,0,0,0,100,0,1.0000,1.0000",  # above PIBT: not listed
        "c,grid,3,pibt,100,0,0,0,0,0,0,100,0,1.0000,1.0000",
    ]
    with tempfile.TemporaryDirectory() as d:
        good, bad = os.path.join(d, "runs.csv"), os.path.join(d, "old.csv")
        with open(good, "w") as f:
            f.write(HEADER + "\n" + "\n".join(rows) + "\n")
        with open(bad, "w") as f:
            f.write("plant,solver\nx,exact\n")
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            ok = run(good, "exact") == 0 and run(bad, "exact") == 2
        text = out.getvalue()
        expected = ["| a | 3 | 0.900 | 0.909 | 0.990 |", "| b | 3 | 0.950 | 1.050 | 0.905 |",
                    "exact: 3 runs, 2 below PIBT's tasks", "only by their tasks (routing factor >= 1): 1 of 2"]
        missing = [e for e in expected if e not in text]
        if not ok or missing or "| c |" in text or "no column 'agvs'" not in err.getvalue():
            print(f"robustness_gaps.py self-test failed: missing {missing}\n{text}{err.getvalue()}", file=sys.stderr)
            return 1
    print("robustness_gaps.py self-test: ok")
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs_csv", nargs="?")
    parser.add_argument("--solver", default="exact")
    parser.add_argument("--self-test", action="store_true", help="check the arithmetic on a made-up file")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    if not args.runs_csv:
        parser.error("a runs file is needed")
    return run(args.runs_csv, args.solver)


def run(path: str, solver: str) -> int:
    needed = ["plant", "agvs", "solver", "completed_tasks", "pibt_tasks", "steps_per_shortest",
              "pibt_steps_per_shortest"]
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            missing = [c for c in needed if c not in (reader.fieldnames or [])]
            if missing:
                print(f"robustness_gaps.py: {path}: no column {missing[0]!r} (not a runs file of this "
                      "version's bench robustness --runs-csv)", file=sys.stderr)
                return 2
            rows = [r for r in reader if r["solver"] == solver]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        print(f"robustness_gaps.py: {path}: {e}", file=sys.stderr)
        return 2
    below = []
    for line, r in enumerate(rows, start=2):
        try:
            tasks, pibt = int(r["completed_tasks"]), int(r["pibt_tasks"])
            own, ref = float(r["steps_per_shortest"]), float(r["pibt_steps_per_shortest"])
        except (TypeError, ValueError) as e:
            print(f"robustness_gaps.py: {path}: a {solver} row (row {line} of them): {e}", file=sys.stderr)
            return 2
        if tasks >= pibt or pibt == 0 or own == 0:
            continue
        routing = ref / own
        below.append((r["plant"], int(r["agvs"]), tasks / pibt, routing, tasks / pibt / routing))
    print(f"{solver}: {len(rows)} runs, {len(below)} below PIBT's tasks\n")
    print("| plant | AGVs | tasks / PIBT | routing factor | task-mix factor |")
    print("|---|---:|---:|---:|---:|")
    for plant, agvs, ratio, routing, mix in sorted(below, key=lambda b: b[2]):
        print(f"| {plant} | {agvs} | {ratio:.3f} | {routing:.3f} | {mix:.3f} |")
    by_mix = sum(1 for b in below if b[4] < 1 <= b[3])
    print(f"\nbelow PIBT only by their tasks (routing factor >= 1): {by_mix} of {len(below)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
