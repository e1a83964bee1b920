#!/usr/bin/env python3
"""Classify every step of a simulate run (`agvroute simulate --out DIR`) by what it did for the
AGV's current goal: progress (one arc nearer), regress (one arc further: a detour or a back-off),
wait; and count the regressions taken although a nearer neighbour stood free at the step's start,
those at a period's first step (H = 3), and those that undo the move before.

    python3 tools/trace_moves.py DIR          (docs/bench/lifelong.md, "Why the detours")
"""
import collections
import json
import sys
d = sys.argv[1]
t = json.load(open(d + '/trace.json')); p = json.load(open(d + '/plant.json'))
adj = collections.defaultdict(list); radj = collections.defaultdict(list)
for e in p['edges']:
    adj[e['from']].append(e['to']); radj[e['to']].append(e['from'])
    if e.get('bidirectional'): adj[e['to']].append(e['from']); radj[e['from']].append(e['to'])
cache = {}
def dist(goal):
    if goal in cache: return cache[goal]
    D = {goal: 0}; q = [goal]
    for v in q:
        for w in radj[v]:
            if w not in D: D[w] = D[v] + 1; q.append(w)
    cache[goal] = D; return D
tasks = {x['id']: x for x in t['tasks']}
pos = t['positions']; T = len(pos) - 1; n = len(pos[0])
goal = [[None] * (T + 1) for _ in range(n)]
ev = collections.defaultdict(list)
for e in t['events']: ev[e['agv']].append(e)
for a in range(n):
    cur = None
    evs = sorted(ev[a], key=lambda e: (e['t'], ['completed', 'assigned', 'picked_up'].index(e['type'])))
    k = 0
    for s in range(T + 1):
        while k < len(evs) and evs[k]['t'] <= s:
            e = evs[k]; k += 1
            if e['type'] == 'assigned': cur = tasks[e['task']]['pickup']
            elif e['type'] == 'picked_up': cur = tasks[e['task']]['dropoff']
            else: cur = None
        goal[a][s] = cur
c = collections.Counter()
for a in range(n):
    for s in range(T):
        g = goal[a][s]
        if g is None: c['idle'] += 1; continue
        u, v = pos[s][a], pos[s + 1][a]
        D = dist(g)
        if u == v: kind = 'wait'
        elif D[v] < D[u]: kind = 'progress'
        elif D[v] == D[u]: kind = 'sideways'
        else: kind = 'regress'
        c[kind] += 1
        if kind == 'regress':
            # was any progress neighbour free of AGVs at the start of the step?
            occ = set(pos[s])
            better = [w for w in adj[u] if D.get(w, 1e9) < D[u]]
            c['regress_with_free_better'] += any(w not in occ for w in better)
            c['regress_at_period_start'] += (s % t["horizon"] == 0)
            if s >= 1 and pos[s - 1][a] == v: c['regress_undo'] += 1
            if s + 1 < T and pos[s + 2][a] == u: c['regress_then_back'] += 1
        if kind == 'wait':
            occ = set(pos[s])
            better = [w for w in adj[u] if D.get(w, 1e9) < D[u]]
            c['wait_with_free_better'] += any(w not in occ for w in better)
tot = sum(c[k] for k in ['wait', 'progress', 'sideways', 'regress'])
print({k: c[k] for k in sorted(c)}, 'busy', tot)
print('regress %.3f wait %.3f free-better regress %.3f free-better wait %.3f' % (c['regress'] / tot, c['wait'] / tot, c['regress_with_free_better'] / tot, c['wait_with_free_better'] / tot))
