#!/usr/bin/env python3
"""Checks that an experiment gives the same CSV files with and without mpirun.

Usage: check_mpi_experiment.py AGVROUTE [EXPERIMENT ...]   (default: table calibrate schedule)

Runs `AGVROUTE experiment NAME --smoke --threads 1` once without mpirun, once under
`mpirun -n 1` and once under `mpirun -n 2` (with --oversubscribe, and --allow-run-as-root when
run as root), each into a fresh folder, and compares the CSV files byte for byte, except that
the cells of columns whose name contains "wall" (measured times) are blanked first and runs.csv
(the run log, with times and command lines) is left out. Exit 0 when all agree, 1 otherwise.
"""
import os
import shutil
import subprocess
import sys
import tempfile


def blank_wall_columns(text):
    lines = text.split("\n")
    header = lines[0].split(",")
    wall = [k for k, name in enumerate(header) if "wall" in name]
    out = [lines[0]]
    for line in lines[1:]:
        cells = line.split(",")
        if len(cells) == len(header):
            for k in wall:
                cells[k] = ""
        out.append(",".join(cells))
    return "\n".join(out)


def run(command, cwd):
    result = subprocess.run(command, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        sys.stdout.write(result.stdout)
        raise SystemExit(f"failed ({result.returncode}): {' '.join(command)}")
    return result.stdout


def main():
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    binary = os.path.abspath(sys.argv[1])
    experiments = sys.argv[2:] or ["table", "calibrate", "schedule"]
    mpirun = shutil.which("mpirun")
    if not mpirun:
        raise SystemExit("mpirun not found (Debian package openmpi-bin)")
    launch = [mpirun, "--oversubscribe"]
    if os.geteuid() == 0:
        launch.append("--allow-run-as-root")
    root = tempfile.mkdtemp(prefix="agvroute-mpi-")
    try:
        variants = {"no-mpirun": [], "mpirun-n1": launch + ["-n", "1"], "mpirun-n2": launch + ["-n", "2"]}
        for name, prefix in variants.items():
            out = os.path.join(root, name)
            for experiment in experiments:
                log = run(prefix + [binary, "experiment", experiment, "--smoke", "--threads", "1", "--out", out], root)
                if name == "mpirun-n2" and "on 2 MPI ranks" not in log:
                    raise SystemExit(f"{experiment} under mpirun -n 2 did not run on 2 ranks:\n{log}")
        reference = os.path.join(root, "no-mpirun")
        files = sorted(f for f in os.listdir(reference) if f.endswith(".csv") and f != "runs.csv")
        if len(files) < len(experiments):
            raise SystemExit(f"expected {len(experiments)} CSV files, found {files}")
        failed = False
        for name in variants:
            for f in files:
                mine = os.path.join(root, name, f)
                if not os.path.exists(mine):
                    print(f"{name}: {f} missing")
                    failed = True
                    continue
                a = blank_wall_columns(open(os.path.join(reference, f)).read())
                b = blank_wall_columns(open(mine).read())
                if a != b:
                    print(f"{name}: {f} differs from the run without mpirun")
                    failed = True
            rows = sum(open(os.path.join(root, name, f)).read().count("\n") for f in files)
            print(f"{name}: {len(files)} CSV files, {rows} lines")
        return 1 if failed else 0
    finally:
        shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
