#!/usr/bin/python3
"""Learning curves of xpmarl-train runs: mean episode reward per iteration (SPEC 7.2's selection metric).

usage: training/plot_learning_curves.py [--out models/learning_curves.png] LABEL=CSV [LABEL=CSV ...]
default: M1 XP-MARL=models/m1_train.csv M2 MAPPO=models/m2_train.csv
Needs Debian's python3-matplotlib.
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    it, reward, coll = [], [], []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            it.append(int(row["iteration"]))
            reward.append(float(row["mean_episode_reward"]))
            coll.append(100.0 * float(row["collision_rate"]))
    return it, reward, coll


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="models/learning_curves.png")
    p.add_argument("runs", nargs="*", default=["M1 XP-MARL=models/m1_train.csv", "M2 MAPPO=models/m2_train.csv"])
    a = p.parse_args()
    fig, (ax_r, ax_c) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for spec in a.runs:
        if "=" not in spec:
            sys.exit(f"expected LABEL=CSV, got '{spec}'")
        label, path = spec.split("=", 1)
        it, reward, coll = read(path)
        best = max(range(len(reward)), key=reward.__getitem__)
        line, = ax_r.plot(it, reward, label=f"{label} (best {reward[best]:.2f} @ {it[best]}, {len(it)} iterations)")
        ax_r.plot([it[best]], [reward[best]], "o", color=line.get_color())
        ax_c.plot(it, coll, color=line.get_color(), label=label)
    ax_r.set_ylabel("mean episode reward (per agent)")
    ax_r.set_title("xpmarl-train on cpm_intersection (4 agents, 4096 env-steps per iteration)")
    ax_r.grid(alpha=0.3)
    ax_r.legend()
    ax_c.set_ylabel("episodes ending in a collision (%)")
    ax_c.set_xlabel("iteration")
    ax_c.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
