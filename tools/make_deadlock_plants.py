#!/usr/bin/env python3
"""Writes the two plants used to study deadlocks:

plants/warehouse-two-way.json -- a warehouse whose aisles are single-lane two-way roads.
  The main road along the top is two one-way lanes (y = 0 eastbound, y = -1 westbound,
  x = 0..21, joined at both ends and by one-way cross-overs every 3 m). Eight aisles, 3 m
  apart, run down from the eastbound lane (x = 0, 3, ..., 21; y = 1..6), every one a single
  two-way lane. The aisles at x = 0, 6, 12, 18 reach a back road at y = 7, a one-way loop
  (eastbound along y = 7, back west along y = 8); the other four aisles are dead ends. Every
  aisle has two stations *inside* it (y = 2 and y = 5), so an AGV serving a station blocks
  the aisle: 16 stations, 136 nodes, 52 two-way road segments (one lane each). (A first version whose back
  road was a single two-way lane too jammed every controller, PIBT included.)

plants/mixed.json -- one-way main roads with two-way spurs.
  A one-way counter-clockwise ring around a 12 x 6 m rectangle plus a one-way east->west
  road across its middle (y = 3). Eight dead-end spurs of 3 m, each a two-way single lane,
  leave the ring: four upwards from the top road (x = 2, 5, 8, 11), four downwards from the
  bottom road (x = 1, 4, 7, 10). Each spur has a station inside it and one at its end: 16
  stations, 71 nodes.

Every edge is 1 m; the plants are strongly connected. Run:
  python3 tools/make_deadlock_plants.py            # writes both files under plants/
"""
import json
import os


class PlantWriter:
    def __init__(self, name):
        self.name = name
        self.nodes = []
        self.edges = []
        self.at = {}

    def node(self, x, y, station=False):
        if (x, y) in self.at:
            if station:
                self.nodes[self.at[(x, y)]]["station"] = True
            return self.at[(x, y)]
        entry = {"id": len(self.nodes), "x": x, "y": y}
        if station:
            entry["station"] = True
        self.at[(x, y)] = entry["id"]
        self.nodes.append(entry)
        return entry["id"]

    def road(self, points, two_way):
        ids = [self.node(x, y) for x, y in points]
        for u, v in zip(ids, ids[1:]):
            edge = {"from": u, "to": v}
            if two_way:
                edge["bidirectional"] = True
            self.edges.append(edge)

    def write(self, path):
        with open(path, "w") as out:
            json.dump({"name": self.name, "nodes": self.nodes, "edges": self.edges}, out, indent=1)
            out.write("\n")


def warehouse():
    p = PlantWriter("warehouse-two-way")
    p.road([(x, 0) for x in range(0, 22)], two_way=False)
    p.road([(x, -1) for x in range(21, -1, -1)], two_way=False)
    p.road([(0, -1), (0, 0)], two_way=False)
    p.road([(21, 0), (21, -1)], two_way=False)
    for x in range(2, 20, 3):  # cross-overs, alternately up and down
        p.road([(x, 0), (x, -1)] if x % 2 == 0 else [(x, -1), (x, 0)], two_way=False)
    for k, x in enumerate(range(0, 22, 3)):
        depth = 7 if k % 2 == 0 else 6
        for y in range(1, 7):
            p.node(x, y, station=y in (2, 5))
        p.road([(x, y) for y in range(0, depth + 1)], two_way=True)
    p.road([(x, 7) for x in range(0, 19)], two_way=False)  # back road: one-way, eastbound
    p.road([(18, 7), (19, 7), (20, 7), (21, 7), (21, 8), (20, 8), (19, 8), (18, 8), (17, 8), (16, 8), (15, 8), (14, 8), (13, 8), (12, 8), (11, 8), (10, 8), (9, 8), (8, 8), (7, 8), (6, 8), (5, 8), (4, 8), (3, 8), (2, 8), (1, 8), (0, 8), (0, 7)], two_way=False)
    return p


def mixed():
    p = PlantWriter("mixed-one-way-ring-two-way-spurs")
    width, height = 12, 6
    ring = ([(x, 0) for x in range(width, -1, -1)] + [(0, y) for y in range(1, height + 1)] +
            [(x, height) for x in range(1, width + 1)] + [(width, y) for y in range(height - 1, -1, -1)])
    p.road(ring, two_way=False)  # top road runs west, left road south, bottom east, right north
    p.road([(x, 3) for x in range(width, -1, -1)], two_way=False)
    for x in (2, 5, 8, 11):
        for y in (-1, -2, -3):
            p.node(x, y, station=y in (-2, -3))
        p.road([(x, 0), (x, -1), (x, -2), (x, -3)], two_way=True)
    for x in (1, 4, 7, 10):
        for y in (7, 8, 9):
            p.node(x, y, station=y in (8, 9))
        p.road([(x, height), (x, 7), (x, 8), (x, 9)], two_way=True)
    return p


if __name__ == "__main__":
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "plants")
    warehouse().write(os.path.join(root, "warehouse-two-way.json"))
    mixed().write(os.path.join(root, "mixed.json"))
