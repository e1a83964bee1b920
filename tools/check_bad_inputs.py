#!/usr/bin/env python3
"""Runs a corpus of bad inputs through the command line and checks that each is refused cleanly.

    check_bad_inputs.py AGVROUTE AREA_DIR [AREA_DIR ...] [--timeout 5] [--only NAME]

Every AREA_DIR holds the files of its cases and a cases.tsv, one case a line (# comments and
blank lines are skipped), tab-separated:

    name <TAB> expect <TAB> args [<TAB> setup]

- args: the arguments to agvroute, split as a POSIX shell would (no shell runs them).
  {dir} is replaced by AREA_DIR (absolute) and {tmp} by a fresh empty folder that is also the
  working directory of the run.
- expect: text the error line must contain, normally the file or the flag at fault.
- setup (optional): space-separated things to put into {tmp} before the run:
  fifo:NAME, dir:NAME, file:NAME (a small regular file), symlink:NAME=TARGET, readonly:NAME (a
  folder without write permission; only meaningful when not root), copy:NAME=FILE (FILE relative
  to AREA_DIR).

A case passes when agvroute exits with code 2 within the timeout, writes nothing to stdout,
writes exactly one line to stderr that starts with "agvroute: error: " and contains `expect`,
and leaves {tmp} exactly as the setup made it (same names, kinds, sizes and contents).
Prints one line per failing case and a closing "N passed, N failed" line; exits 1 on any failure.
"""
import argparse
import os
import shlex
import shutil
import stat
import subprocess
import sys
import tempfile


def snapshot(root):
    """Names, kinds, sizes and contents of everything under root (links not followed)."""
    state = {}
    for folder, dirs, files in os.walk(root):
        for name in dirs + files:
            path = os.path.join(folder, name)
            rel = os.path.relpath(path, root)
            st = os.lstat(path)
            kind = stat.S_IFMT(st.st_mode)
            content = None
            if stat.S_ISREG(st.st_mode):
                with open(path, "rb") as f:
                    content = f.read()
            elif stat.S_ISLNK(st.st_mode):
                content = os.readlink(path).encode()
            state[rel] = (kind, content)
    return state


def apply_setup(tmp, area, setup):
    for item in setup.split():
        kind, _, rest = item.partition(":")
        if kind == "fifo":
            os.mkfifo(os.path.join(tmp, rest))
        elif kind == "dir":
            os.makedirs(os.path.join(tmp, rest))
        elif kind == "file":
            with open(os.path.join(tmp, rest), "w") as f:
                f.write("keep me\n")
        elif kind == "symlink":
            name, _, target = rest.partition("=")
            os.symlink(target, os.path.join(tmp, name))
        elif kind == "readonly":
            path = os.path.join(tmp, rest)
            os.makedirs(path)
            os.chmod(path, 0o555)
        elif kind == "copy":
            name, _, source = rest.partition("=")
            shutil.copy(os.path.join(area, source), os.path.join(tmp, name))
        else:
            raise SystemExit(f"check_bad_inputs: unknown setup item {item!r}")


def read_cases(area):
    path = os.path.join(area, "cases.tsv")
    cases = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            fields = line.split("\t")
            if len(fields) not in (3, 4):
                raise SystemExit(f"{path}:{number}: expected 3 or 4 tab-separated fields, got {len(fields)}")
            cases.append((f"{os.path.basename(area)}/{fields[0]}", fields[1], fields[2],
                           fields[3] if len(fields) == 4 else ""))
    return cases


def run_case(binary, area, case, timeout):
    name, expect, args, setup = case
    tmp = tempfile.mkdtemp(prefix="agvroute-bad-")
    try:
        apply_setup(tmp, area, setup)
        before = snapshot(tmp)
        argv = [binary] + [a.replace("{dir}", area).replace("{tmp}", tmp) for a in shlex.split(args)]
        try:
            proc = subprocess.run(argv, cwd=tmp, stdin=subprocess.DEVNULL, capture_output=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return f"{name}: no answer within {timeout} s"
        out = proc.stdout.decode(errors="replace")
        err = proc.stderr.decode(errors="replace")
        lines = [line for line in err.splitlines() if line.strip()]
        problems = []
        if proc.returncode != 2:
            problems.append(f"exit code {proc.returncode}, not 2")
        if out:
            problems.append(f"wrote to stdout: {out[:120]!r}")
        if len(lines) != 1:
            problems.append(f"{len(lines)} lines on stderr: {err[:300]!r}")
        elif not lines[0].startswith("agvroute: error: ") or expect not in lines[0]:
            problems.append(f"error line {lines[0][:300]!r} does not name {expect!r}")
        if snapshot(tmp) != before:
            problems.append("left files behind or changed what was there: " + ", ".join(sorted(set(snapshot(tmp)) ^ set(before))))
        return f"{name}: " + "; ".join(problems) if problems else None
    finally:
        for folder, dirs, _ in os.walk(tmp):
            for d in dirs:
                try:
                    os.chmod(os.path.join(folder, d), 0o755)
                except OSError:
                    pass
        shutil.rmtree(tmp, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("areas", nargs="+")
    parser.add_argument("--timeout", type=float, default=5)
    parser.add_argument("--only", default=None, help="run only the case of this name (area/name)")
    options = parser.parse_args()
    binary = os.path.abspath(options.binary)
    passed = failed = 0
    for area in options.areas:
        area = os.path.abspath(area)
        for case in read_cases(area):
            if options.only and case[0] != options.only:
                continue
            problem = run_case(binary, area, case, options.timeout)
            if problem:
                failed += 1
                print(problem)
            else:
                passed += 1
    print(f"{passed} passed, {failed} failed")
    return 1 if failed or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
