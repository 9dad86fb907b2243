#!/usr/bin/env python3
"""The Pareto front of a sweep's records, computed here independently of stereo-vp,
against the designs `stereo-vp explore` marked pareto=1 in its explore.csv.

    front.py GRID/sweep.jsonl EXPLORE/explore.csv COLUMN:max|min ...

Prints "grid_front=N explore_front=M found=K extra=E" (found: grid-front designs
explore marked; extra: designs explore marked that are not on the grid's front).
The front: feasible designs of status ok that no other feasible design dominates
(no worse in every objective, better in one), on the records' full-precision values.
"""
import csv
import json
import sys


def main():
    grid_path, explore_path, objectives = sys.argv[1], sys.argv[2], sys.argv[3:]
    cols = [o.split(":")[0] for o in objectives]
    sign = [-1.0 if o.split(":")[1] == "max" else 1.0 for o in objectives]
    with open(grid_path) as f:
        header = json.loads(next(f))
        keys = [g["key"] for g in header["sweep"]["grid"]]
        records = {}
        for line in f:
            r = json.loads(line)
            records[tuple(r["point"][k] for k in keys)] = r  # the last record of a design wins
    pts = []
    for k, r in records.items():
        if r["status"] == "ok" and r["feasible"]:
            pts.append((k, [s * r["values"][c] for s, c in zip(sign, cols)]))

    def dominates(a, b):
        return all(x <= y for x, y in zip(a, b)) and any(x < y for x, y in zip(a, b))

    front = {k for k, v in pts if not any(dominates(w, v) for _, w in pts)}
    with open(explore_path) as f:
        rows = list(csv.DictReader(f))
    marked = {tuple(r[k] for k in keys) for r in rows if r["pareto"] == "1"}
    print(f"grid_front={len(front)} explore_front={len(marked)} found={len(front & marked)} extra={len(marked - front)}")


if __name__ == "__main__":
    main()
