#!/usr/bin/env python3
"""Where and how episodes end: summaries of collision/spawn event logs, ours and the reference's side by side.

Ours: the CSV of `xpmarl-sumo --events-output FILE` (one file per run; give several to pool seeds), with the
run's env-steps taken from its end row (or --steps). Reference: SigmaRL's dump
(../shared/reference-data/cpm_intersection_m2_training/events_ref_M2.csv, 65,536 env-steps per seed).

Per source it prints: episode endings with an agent-lane (A-L) and an agent-agent (A-A) flag per 4,096
env-steps (training rules: a step with a flag ends the episode), A-L events by path, by side of the
corridor hit, by steps since spawn, and the 0.1 m cells with the most A-L events; --json writes the same
numbers. Paths are compared by their index: our route `intersection_<k>` is the reference's path id k.

  python3 evaluation/compare_events.py --ours runs/ev_s0.csv runs/ev_s1.csv \
      --reference ../shared/reference-data/cpm_intersection_m2_training/events_ref_M2.csv --reference-steps 65536
"""
import collections
import csv
import math
import os
import sys

FRAMES = 4096

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_cli import failer, one_line_parser, write_json_atomically  # noqa: E402

fail = failer("compare_events")
OneLineParser = one_line_parser(fail)


def read_rows(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        fail(f"'{path}': {e.strerror}")


def path_id(name):
    # intersection_<k> -> k; the reference's integer ids pass through.
    tail = name.rsplit("_", 1)[-1]
    return int(tail) if tail.lstrip("-").isdigit() else name


def summarize_ours(files, steps_override):
    al_steps, aa_steps, al = set(), set(), []
    steps = 0
    for n, path in enumerate(files):
        rows = read_rows(path)
        if rows and "event" not in rows[0]:
            fail(f"'{path}': not an xpmarl-sumo --events-output file (no 'event' column)")
        last = -1
        for r in rows:
            last = max(last, int(r["step"]))
            if r["event"] == "end":
                break
            if r["event"] != "collision":
                continue
            key = (n, int(r["step"]))
            if r["aa"] == "1":
                aa_steps.add(key)
            if r["al"] == "1":
                al_steps.add(key)
                dl, dr = float(r["dist_left_min"]), float(r["dist_right_min"])
                al.append({"path": path_id(r["path"]), "side": "L" if dl < dr else "R",
                           "since_spawn": int(r["steps_since_spawn"]), "x": float(r["x"]), "y": float(r["y"])})
        if rows and rows[-1]["event"] == "failed":
            fail(f"'{path}': the run failed at step {rows[-1]['step']} (its metrics JSON says why)")
        if not rows or rows[-1]["event"] != "end":
            fail(f"'{path}': no end row (an unfinished run?)")
        steps += last + 1
    return al_steps, aa_steps, al, steps_override or steps


def summarize_reference(path):
    rows = read_rows(path)
    if rows and "type" not in rows[0]:
        fail(f"'{path}': not a reference events file (no 'type' column)")
    al_steps, aa_steps, al = set(), set(), []
    for r in rows:
        key = (int(r["batch"]), int(r["step"]), int(r["env"]))
        if r["type"] == "AA":
            aa_steps.add(key)
        elif r["type"] == "AL":
            al_steps.add(key)
            al.append({"path": int(r["path_id"]), "side": r["al_side"], "since_spawn": int(r["steps_since_spawn"]),
                       "x": float(r["x"]), "y": float(r["y"])})
    return al_steps, aa_steps, al


def bucket(n):
    return "1" if n <= 1 else "2-5" if n <= 5 else "6-20" if n <= 20 else ">20"


def report(name, al_steps, aa_steps, al, steps):
    if steps <= 0:
        fail(f"{name}: no env-steps")
    out = {"env_steps": steps,
           "al_endings_per_4096": len(al_steps) * FRAMES / steps,
           "aa_endings_per_4096": len(aa_steps) * FRAMES / steps,
           "al_events": len(al),
           "al_by_path": dict(collections.Counter(e["path"] for e in al).most_common()),
           "al_by_side": dict(collections.Counter(e["side"] for e in al)),
           "al_by_steps_since_spawn": dict(collections.Counter(bucket(e["since_spawn"]) for e in al)),
           "al_top_cells": [[f"{x / 10:.1f}..{(x + 1) / 10:.1f}", f"{y / 10:.1f}..{(y + 1) / 10:.1f}", c]
                            for (x, y), c in collections.Counter(
                                (math.floor(e["x"] * 10), math.floor(e["y"] * 10)) for e in al).most_common(8)]}
    print(f"== {name}: {steps} env-steps")
    print(f"  A-L endings {out['al_endings_per_4096']:.2f} per 4096 env-steps, A-A endings "
          f"{out['aa_endings_per_4096']:.2f}; {len(al)} A-L agent events")
    print(f"  A-L by path: {out['al_by_path']}")
    print(f"  A-L by side: {out['al_by_side']}; by steps since spawn: {out['al_by_steps_since_spawn']}")
    print("  A-L top 0.1 m cells: " + "; ".join(f"x {a} y {b}: {c}" for a, b, c in out["al_top_cells"]))
    return out


def main():
    ap = OneLineParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ours", nargs="*", default=[], help="xpmarl-sumo --events-output CSV files (pooled)")
    ap.add_argument("--steps", type=int, default=0, help="env-steps of --ours (default: from the files)")
    ap.add_argument("--reference", help="the reference's events_ref_*.csv")
    ap.add_argument("--reference-steps", type=int, default=65536, help="env-steps of --reference")
    ap.add_argument("--json", help="write the summaries as JSON")
    a = ap.parse_args()
    if not a.ours and not a.reference:
        fail("nothing to summarize: give --ours and/or --reference")
    result = {}
    if a.ours:
        al_steps, aa_steps, al, steps = summarize_ours(a.ours, a.steps)
        result["ours"] = report("ours", al_steps, aa_steps, al, steps)
    if a.reference:
        al_steps, aa_steps, al = summarize_reference(a.reference)
        result["reference"] = report("reference", al_steps, aa_steps, al, a.reference_steps)
    if a.json:
        write_json_atomically(a.json, result, fail)


if __name__ == "__main__":
    main()
