#!/usr/bin/env python3
"""Checks that the committed experiment results still come out of the current code.

    check_reproducible.py AGVROUTE RESULTS_DIR [--rows N | --rows table=6,tts=4,...]
                          [--experiments table,tts,...]

For each experiment it copies RESULTS_DIR/<experiment>.csv without its last N rows (default:
one job of every solver, i.e. the last run of `table`, the last problem of `tts`/`residual`,
all reversal distances of the last `calibrate` problem)
into a scratch folder, lets `AGVROUTE experiment <experiment> --out SCRATCH --seed 1` finish it
with the scale and size flags (--quick, --reads, --runs) of the last invocation RESULTS_DIR/runs.csv
records for that experiment
(the CSVs are resumable, so only the dropped jobs run) and compares the recomputed rows with the
committed ones. Columns that hold measured times (wall-clock, ms, µs per read) are skipped;
everything else (tasks, energies, p_s, shares, QPU-equivalent TTS) must be identical.
Exit 0 when all match, 1 with one line per difference otherwise.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile

MEASURED = ("wall", "solve_", "time_to_optimum", "per_read")


def is_measured(column):
    return any(part in column for part in MEASURED)


def read_rows(path):
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    return rows[0], rows[1:]


# CSV stem -> experiment command, where they differ.
COMMAND = {"freeze_out": "calibrate-freeze-out", "initial_states": "initial-states"}


def recorded_flags(results, experiment):
    """The --quick/--smoke/--reads/--runs flags of the last recorded run of `experiment`."""
    path = os.path.join(results, "runs.csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as handle:
        runs = [r for r in csv.DictReader(handle) if r["experiment"] == experiment]
    if not runs:
        return []
    words = runs[-1]["command"].split()
    flags = []
    for k, word in enumerate(words):
        if word in ("--quick", "--smoke"):
            flags.append(word)
        elif word in ("--reads", "--runs") and k + 1 < len(words):
            flags += [word, words[k + 1]]
    return flags


def check(agvroute, results, experiment, drop, scratch):
    committed = os.path.join(results, experiment + ".csv")
    header, rows = read_rows(committed)
    if len(rows) < drop:
        return [f"{experiment}: fewer than {drop} rows committed"]
    with open(committed, newline="") as handle:
        lines = handle.read().splitlines(keepends=True)
    with open(os.path.join(scratch, experiment + ".csv"), "w", newline="") as out:
        out.writelines(lines[: len(lines) - drop])
    run = subprocess.run([agvroute, "experiment", COMMAND.get(experiment, experiment), "--out", scratch, "--seed", "1",
                          "--threads", "2"] + recorded_flags(results, experiment),
                         capture_output=True, text=True)
    if run.returncode != 0:
        return [f"{experiment}: agvroute exited {run.returncode}: {run.stderr.strip().splitlines()[-1:]}"]
    new_header, new_rows = read_rows(os.path.join(scratch, experiment + ".csv"))
    if new_header != header or len(new_rows) != len(rows):
        return [f"{experiment}: the recomputed file has another shape ({len(new_rows)} rows, expected {len(rows)})"]
    problems = []
    for index in range(len(rows) - drop, len(rows)):
        for column, old, new in zip(header, rows[index], new_rows[index]):
            if not is_measured(column) and old != new:
                problems.append(f"{experiment}: row {index + 1}, {column}: committed {old}, now {new}")
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("agvroute")
    parser.add_argument("results")
    parser.add_argument("--rows", default="table=12,tts=5,residual=5,calibrate=19,freeze_out=10,initial_states=6")
    parser.add_argument("--experiments", default="table,tts,residual,calibrate,freeze_out,initial_states")
    args = parser.parse_args()
    rows = {}
    for item in args.rows.split(","):
        name, _, count = item.rpartition("=")
        rows[name or "*"] = int(count)
    problems = []
    for experiment in args.experiments.split(","):
        scratch = tempfile.mkdtemp(prefix="agvroute-reproducible-")
        try:
            drop = rows.get(experiment, rows.get("*", 1))
            problems += check(args.agvroute, args.results, experiment, drop, scratch)
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
    for line in problems:
        print(line)
    if problems:
        return 1
    print(f"the last rows ({args.rows}) of {args.experiments} reproduce the committed results")
    return 0


if __name__ == "__main__":
    sys.exit(main())
