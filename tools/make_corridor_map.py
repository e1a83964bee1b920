#!/usr/bin/env python3
"""Writes a seeded warehouse grid map in the MovingAI format, shaped like the League of Robot
Runners map warehouse_long_corridor_large (140 x 500 cells, ~42,000 free cells, thousands of
stations), for timing `agvroute plant convert` without that file.

    make_corridor_map.py OUT.map [--height 140] [--width 500] [--seed 1]

Layout: a blocked border; a two-lane corridor along the top and the bottom and every 23 rows;
between them, shelves three cells wide ('@') every 7 columns, with a station column ('S') on
each side of a shelf and two travel columns ('.') between; 'E' stations on the corridors every
10 columns. The seed places pillars ('@') in the travel columns (2 %), which never cut an
aisle because the station columns beside them stay free. Only random.random() is used, whose
sequence for a seed is the same on every Python 3.
"""
import argparse
import random


def make_map(height, width, seed):
    rng = random.Random(seed)
    rows = []
    for r in range(height):
        if r in (0, height - 1):
            rows.append("@" * width)
            continue
        corridor = r <= 2 or r >= height - 3 or r % 23 in (0, 1)
        row = ["@"]
        for c in range(1, width - 1):
            if corridor:
                row.append("E" if c % 10 == 5 and r % 23 == 1 else ".")
                continue
            m = c % 7
            if m in (0, 1, 2):
                row.append("@")
            elif m in (3, 6):
                row.append("S")
            else:
                row.append("@" if rng.random() < 0.02 else ".")
        row.append("@")
        rows.append("".join(row))
    return f"type octile\nheight {height}\nwidth {width}\nmap\n" + "\n".join(rows) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out")
    parser.add_argument("--height", type=int, default=140)
    parser.add_argument("--width", type=int, default=500)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    with open(args.out, "w") as f:
        f.write(make_map(args.height, args.width, args.seed))


if __name__ == "__main__":
    main()
