#!/usr/bin/python3
"""Our trainer's per-iteration statistics beside the reference's training port's, window by window.

usage: training/compare_trainer_stats.py --out FILE.md [--windows 0-9,10-19,...] [--entropy-coef 1e-4]
           [--ours LABEL=CSV[,CSV...] ...] [--port LABEL=CSV[,CSV...] ...]
--ours: xpmarl-train train.csv files, --port: train.csv files of ../shared/reftrain's run_train.py; one file per
training seed, columns named LABEL s<k> (our seeds from 0, the port's from 1, as their runs are numbered). Per
statistic a Markdown table: one row per window of iterations (the mean over the window; "-" where a run has not
reached its end), one column per run. The statistics both logs hold:
  - mean episode reward (the selection metric) and episode endings per iteration (4,096 env-steps);
  - decision actor: entropy estimate, critic loss, gradient norm before clipping;
  - priority actor (XP-MARL runs): the same three.
Our CSV logs the entropy term of the loss (-coef x entropy); it is divided by -coef (--entropy-coef, the
configs' 1e-4) to give the estimate that the port logs. Exit 2 with one line on bad input; the table is written
whole or not at all.
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "evaluation"))
from tool_cli import failer, one_line_parser  # noqa: E402

fail = failer("compare_trainer_stats: error")
OneLineParser = one_line_parser(fail)


# statistic: (title, our column and factor (None: the entropy term), the port's column)
STATS = [
    ("reward", "mean episode reward", "mean_episode_reward", "episode_reward_mean_raw"),
    ("ends", "episode endings per iteration", "episodes", "n_episode_ends"),
    ("entropy", "decision actor: entropy estimate", "decision_entropy", "entropy"),
    ("critic", "decision actor: critic loss", "decision_critic", "loss_critic"),
    ("grad", "decision actor: gradient norm (before clipping)", "decision_grad_norm", "grad_norm"),
    ("p_entropy", "priority actor: entropy estimate", "priority_entropy", "p_entropy"),
    ("p_critic", "priority actor: critic loss", "priority_critic", "p_loss_critic"),
    ("p_grad", "priority actor: gradient norm (before clipping)", "priority_grad_norm", "p_grad_norm"),
]
ENTROPY_TERMS = {"decision_entropy", "priority_entropy"}


def read_run(path, port, entropy_coef):
    """{statistic key: [value per iteration]}; a stage the run lacks (M2's priority) is left out."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"'{path}': {e.strerror}")
    except (csv.Error, UnicodeDecodeError) as e:
        fail(f"'{path}': not a CSV ({e})")
    if not rows:
        fail(f"'{path}': no iterations")
    needed = [s[3] if port else s[2] for s in STATS[:5]]
    missing = [c for c in needed if c not in rows[0]]
    if missing:
        kind = "a train.csv of the reference's training port" if port else "an xpmarl-train train.csv"
        fail(f"'{path}': not {kind} (no column {missing[0]})")
    out = {}
    for key, _, ours, theirs in STATS:
        column = theirs if port else ours
        if column not in rows[0] or rows[0][column] in ("", None):
            continue
        try:
            values = [float(r[column]) for r in rows]
        except (TypeError, ValueError):
            fail(f"'{path}': column {column} holds a value that is not a number")
        if not port and key.startswith("p_") and not any(values):
            continue  # our log has zeros for a stage the model lacks (M2-M4's priority actor)
        if not port and column in ENTROPY_TERMS:
            values = [-v / entropy_coef for v in values]
        out[key] = values
    return out


def parse_windows(text):
    windows = []
    for part in text.split(","):
        try:
            lo, hi = (int(x) for x in part.split("-"))
        except ValueError:
            fail(f"--windows: '{part}' is not FIRST-LAST (e.g. 0-9)")
        if lo < 0 or hi < lo:
            fail(f"--windows: '{part}' must have 0 <= FIRST <= LAST")
        windows.append((lo, hi))
    return windows


def table(title, runs, key, windows):
    lines = [f"### {title}", "", "| iterations | " + " | ".join(n for n, _ in runs) + " |",
             "|---" * (len(runs) + 1) + "|"]
    for lo, hi in windows:
        cells = []
        for _, stats in runs:
            v = stats.get(key)
            cells.append("-" if v is None or len(v) <= hi else f"{sum(v[lo:hi + 1]) / (hi - lo + 1):.4g}")
        lines.append(f"| {lo}-{hi} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main():
    p = OneLineParser(prog="compare_trainer_stats", description=__doc__,
                      formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True, help="the Markdown file")
    p.add_argument("--windows", default="0-9,10-19,20-29,30-39,40-49,100-149")
    p.add_argument("--entropy-coef", type=float, default=1e-4)
    p.add_argument("--ours", action="append", default=[], help="LABEL=CSV[,CSV...] of xpmarl-train runs")
    p.add_argument("--port", action="append", default=[], help="LABEL=CSV[,CSV...] of the port's runs")
    a = p.parse_args()
    if not a.ours and not a.port:
        fail("no runs given (--ours, --port)")
    if not a.entropy_coef > 0:
        fail(f"--entropy-coef {a.entropy_coef}: must be > 0")
    windows = parse_windows(a.windows)
    runs = []
    for specs, port in ((a.ours, False), (a.port, True)):
        for spec in specs:
            if "=" not in spec:
                fail(f"expected LABEL=CSV[,CSV...], got '{spec}'")
            label, files = spec.split("=", 1)
            for k, path in enumerate(files.split(",")):
                runs.append((f"{label} s{k + (1 if port else 0)}", read_run(path, port, a.entropy_coef)))
    keys = [s for s in STATS if any(s[0] in stats for _, stats in runs)]
    text = "\n".join(table(title, runs, key, windows) for key, title, _, _ in keys)
    tmp = a.out + ".tmp"
    try:
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, a.out)
    except OSError as e:
        if os.path.exists(tmp):
            os.remove(tmp)
        fail(f"--out '{a.out}': cannot write it ({e.strerror})")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
