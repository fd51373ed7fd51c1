#!/usr/bin/python3
"""Learning curves of xpmarl-train runs beside the reference's: mean episode reward per iteration (SPEC 7.2's
selection metric) and the share of episodes that end in a collision.

usage: training/plot_learning_curves.py [--out models/learning_curves.png] [--smooth 5]
           LABEL=CSV[,CSV...] ... [--reference LABEL=DATA_JSON ...]
A model given several CSVs (one per training seed) is drawn as the mean over seeds with the min-max band.
--reference reads a SigmaRL run's reward*_data.json ("episode_reward_mean_list", one value per iteration),
drawn dashed. Curves are moving averages over --smooth iterations (1: raw). Needs Debian's python3-matplotlib.
--table FILE also writes the raw rewards' windows as Markdown (means over iterations 0-59, 15-29, 100-149,
100-249; median of the last 50), one column per seed, per model with several seeds the mean over its seeds, and
one per reference: the numbers of docs/TRAINING-PARITY.md.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "evaluation"))
from tool_cli import failer, one_line_parser  # noqa: E402

fail = failer("plot_learning_curves: error")
OneLineParser = one_line_parser(fail)


def read_rows(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        fail(f"'{path}': {e.strerror}")


def read_csv(path):
    rows = read_rows(path)
    try:
        return ([float(r["mean_episode_reward"]) for r in rows], [100.0 * float(r["collision_rate"]) for r in rows])
    except (KeyError, ValueError):
        fail(f"'{path}': not an xpmarl-train train.csv")


def read_port(path):
    """The per-iteration rewards of a run of the reference's training port (../shared/reftrain train.csv)."""
    try:
        return [float(r["episode_reward_mean_raw"]) for r in read_rows(path)]
    except (KeyError, ValueError):
        fail(f"'{path}': not a train.csv of the reference's training port (no episode_reward_mean_raw)")


def read_reference(path):
    try:
        with open(path) as f:
            return [float(v) for v in json.load(f)["episode_reward_mean_list"]]
    except (OSError, ValueError, KeyError, TypeError) as e:
        fail(f"'{path}': not a SigmaRL reward*_data.json ({e})")


def smooth(v, n):
    out = []
    for i in range(len(v)):
        w = v[max(0, i - n + 1):i + 1]
        out.append(sum(w) / len(w))
    return out


def split(spec):
    if "=" not in spec:
        fail(f"expected LABEL=FILE, got '{spec}'")
    return spec.split("=", 1)


def main():
    p = OneLineParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="models/learning_curves.png")
    p.add_argument("--smooth", type=int, default=5, help="moving-average window in iterations (default 5)")
    p.add_argument("--reference", action="append", default=[], help="LABEL=DATA_JSON of a SigmaRL run")
    p.add_argument("--port", action="append", default=[],
                   help="LABEL=CSV[,CSV...]: runs of the reference's training port (../shared/reftrain), one per seed")
    p.add_argument("--table", help="write the reward windows of every seed and reference as Markdown")
    p.add_argument("runs", nargs="+", help="LABEL=CSV[,CSV...]")
    a = p.parse_args()
    columns = []  # (name, raw rewards)
    if a.smooth < 1:
        fail("--smooth must be >= 1")
    fig, (ax_r, ax_c) = plt.subplots(2, 1, figsize=(9, 8), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    for spec in a.runs:
        label, files = split(spec)
        seeds = [read_csv(f) for f in files.split(",")]
        columns += [(f"{label} s{k}" if len(seeds) > 1 else label, r) for k, (r, _) in enumerate(seeds)]
        n = min(len(r) for r, _ in seeds)
        if n == 0:
            fail(f"'{files}': no iterations")
        if len(seeds) > 1:  # the seeds' mean curve (its window means are the means of the seeds' window means)
            columns.append((f"{label} mean", [sum(r[i] for r, _ in seeds) / len(seeds) for i in range(n)]))
        rewards = [smooth(r[:n], a.smooth) for r, _ in seeds]
        colls = [smooth(c[:n], a.smooth) for _, c in seeds]
        it = list(range(n))
        mean = [sum(r[i] for r in rewards) / len(rewards) for i in it]
        text = f"{label} ({len(seeds)} seed{'s' if len(seeds) > 1 else ''}, {n} iterations)"
        line, = ax_r.plot(it, mean, label=text)
        if len(seeds) > 1:
            ax_r.fill_between(it, [min(r[i] for r in rewards) for i in it], [max(r[i] for r in rewards) for i in it],
                              color=line.get_color(), alpha=0.2)
            ax_c.fill_between(it, [min(c[i] for c in colls) for i in it], [max(c[i] for c in colls) for i in it],
                              color=line.get_color(), alpha=0.2)
        ax_c.plot(it, [sum(c[i] for c in colls) / len(colls) for i in it], color=line.get_color(), label=label)
    for spec in a.port:
        label, files = split(spec)
        for k, path in enumerate(files.split(",")):
            r = read_port(path)
            if not r:
                fail(f"'{path}': no iterations")
            name = f"{label} s{k + 1}" if "," in files else label
            columns.append((name, r))
            ax_r.plot(range(len(r)), smooth(r, a.smooth), ":", label=f"{name} (reference's training, {len(r)} iterations)")
    for spec in a.reference:
        label, path = split(spec)
        r = read_reference(path)
        columns.append((f"{label} (reference)", r))
        ax_r.plot(range(len(r)), smooth(r, a.smooth), "--", label=f"{label} (reference, 1 seed)")
    ax_r.set_ylabel(f"mean episode reward per agent ({a.smooth}-iteration mean)")
    ax_r.set_title("training on cpm_intersection (4 agents, 4,096 env-steps per iteration)")
    ax_r.set_ylim(-1, 6)
    ax_r.grid(alpha=0.3)
    ax_r.legend(fontsize=8)
    ax_c.set_ylabel("episodes ending in a collision (%)")
    ax_c.set_xlabel("iteration")
    ax_c.grid(alpha=0.3)
    fig.tight_layout()
    # Each output whole or not at all, and neither when one of them cannot be written.
    if a.table:
        try:
            with open(a.table + ".tmp", "w") as out:
                out.write(table_text(columns))
        except OSError as e:
            fail(f"--table '{a.table}': cannot write it ({e.strerror})")
    try:
        fig.savefig(a.out + ".tmp.png", dpi=110)
        os.replace(a.out + ".tmp.png", a.out)
    except OSError as e:
        if a.table:
            os.remove(a.table + ".tmp")
        fail(f"--out '{a.out}': cannot write it ({e.strerror})")
    print(f"wrote {a.out}")
    if a.table:
        os.replace(a.table + ".tmp", a.table)
        print(f"wrote {a.table}")


def table_text(columns):
    def mean(v, lo, hi):
        w = v[lo:hi + 1]
        return f"{sum(w) / len(w):.2f}" if len(w) == hi - lo + 1 else "-"

    def median(v):
        w = sorted(v[-50:])
        return f"{(w[(len(w) - 1) // 2] + w[len(w) // 2]) / 2:.2f}" if len(v) >= 50 else "-"

    rows = [("iterations 0-59", lambda v: mean(v, 0, 59)), ("iterations 15-29", lambda v: mean(v, 15, 29)),
            ("iterations 100-149", lambda v: mean(v, 100, 149)), ("iterations 100-249", lambda v: mean(v, 100, 249)),
            ("last 50, median", median)]
    lines = ["| mean episode reward | " + " | ".join(n for n, _ in columns) + " |",
             "|---" * (len(columns) + 1) + "|"]
    lines += [f"| {name} | " + " | ".join(f(v) for _, v in columns) + " |" for name, f in rows]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
