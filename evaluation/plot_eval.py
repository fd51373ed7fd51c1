#!/usr/bin/python3
"""The paper's evaluation figures from xpmarl-eval's per-run CSV (--runs-output): one violin per model for every
metric the medians file marks "plotted" (collision rate total, relative average speed and both centre-line
deviations), with the protocol's median (drop the max and min run, median of the rest) marked as the C++ side
computed it, and optionally reference medians as markers.

  plot_eval.py --runs runs.csv --medians report.json --out DIR [--reference-medians medians.json]
  plot_eval.py --runs ours=ours.csv --medians ours=stats.json --group-seeds --out DIR [--reference-medians ...]
  plot_eval.py --check --medians FILE [--reference-medians medians.json]    (exit 0 if the figures can be drawn)

xpmarl-eval --figures DIR calls it. --medians is the file with the medians and the metric table ("metrics",
controllers/run_values.h): xpmarl-eval's report (--metrics-output; its models by --controller text) or, with
--group-seeds, xpmarl-seed-stats's JSON (its models by NAME; the marker is the median over seeds of each seed's
protocol median). The reference medians file maps a model, by its --controller text (e.g. "m2:models/m2.pt") or
its NAME ("m2"), to metric values in %, for example
  {"source": "XP-MARL paper, Fig. 4", "m2": {"collision_rate_total": 1.09}, "m1": {"collision_rate_total": 0.17}}
("source" is an optional note). Writes DIR/<metric>.png for each plotted metric.

--runs and --medians may be repeated, in pairs with the same PREFIX=: PREFIX puts "PREFIX " before that file's
model labels. --group-seeds pools the entries NAME:POLICY of one NAME (the training seeds of a model) into one
violin over all their runs.
"""
import argparse
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_cli import failer, one_line_parser  # noqa: E402

fail = failer("plot_eval.py: error")
OneLineParser = one_line_parser(fail)


def split_prefix(spec):
    return spec.split("=", 1) if "=" in spec else ("", spec)


def read_medians(spec):
    """One --medians [PREFIX=]FILE: (prefix, plotted [(key, title)], {model: {key: median}})."""
    prefix, path = split_prefix(spec)
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"--medians '{path}': {e}")
    if not isinstance(data, dict) or not isinstance(data.get("metrics"), list) or not isinstance(data.get("models"), list):
        fail(f"--medians '{path}': not an xpmarl-eval report or xpmarl-seed-stats JSON with a 'metrics' table")
    try:
        plotted = [(m["key"], m["title"]) for m in data["metrics"] if m["plotted"]]
        medians = {e["model"]: {key: e[key]["median"] for key, _ in plotted} for e in data["models"]}
    except (KeyError, TypeError) as e:
        fail(f"--medians '{path}': malformed metric table or model entry ({e!r} missing)")
    if not plotted:
        fail(f"--medians '{path}': its metric table marks nothing as plotted")
    return prefix, plotted, medians


def read_reference(path, plotted):
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"--reference-medians '{path}': {e}")
    if not isinstance(data, dict):
        fail(f"--reference-medians '{path}': expected a JSON object of models")
    known = {key for key, _ in plotted}
    for model, values in data.items():
        if model == "source":
            continue
        if not isinstance(values, dict):
            fail(f"--reference-medians '{path}': '{model}' is not an object of metric values")
        for key, value in values.items():
            if key not in known:
                fail(f"--reference-medians '{path}': '{model}': unknown metric '{key}' (known: {', '.join(sorted(known))})")
            if not isinstance(value, (int, float)) or isinstance(value, bool):
                fail(f"--reference-medians '{path}': '{model}': '{key}' is not a number")
    return {k: v for k, v in data.items() if k != "source"}


def read_runs(spec, group_seeds, plotted, models):
    """Adds the runs of one --runs [PREFIX=]FILE to models: label -> {seed label -> rows}."""
    prefix, path = split_prefix(spec)
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"--runs '{path}': {e}")
    if not rows:
        fail(f"--runs '{path}': no runs")
    for line, row in enumerate(rows, start=2):
        if "model" not in row:
            fail(f"--runs '{path}': no 'model' column (not an xpmarl-eval --runs-output CSV)")
        for key, _ in plotted:
            try:
                row[key] = float(row[key])
            except KeyError:
                fail(f"--runs '{path}': no '{key}' column (not an xpmarl-eval --runs-output CSV)")
            except (TypeError, ValueError):
                fail(f"--runs '{path}': line {line}: '{key}' is not a number ({row[key]!r})")
            if not math.isfinite(row[key]):
                fail(f"--runs '{path}': line {line}: '{key}' is not finite")
        label = row["model"].split(":", 1)[0] if group_seeds else row["model"]
        if prefix:
            label = f"{prefix} {label}"
        models.setdefault(label, {}).setdefault(row["model"], []).append(row)


def reference_for(reference, label):
    if label in reference:
        return reference[label]
    return reference.get(label.split(":", 1)[0], {})


def main():
    parser = OneLineParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", action="append", help="xpmarl-eval --runs-output CSV, [PREFIX=]FILE (repeatable)")
    parser.add_argument("--medians", action="append",
                        help="the medians and metric table for the --runs of the same PREFIX, [PREFIX=]FILE (repeatable)")
    parser.add_argument("--group-seeds", action="store_true", help="one violin per model NAME over all its seeds")
    parser.add_argument("--out", help="directory for the PNG files (created if needed)")
    parser.add_argument("--reference-medians", help="JSON file of reference medians per model")
    parser.add_argument("--check", action="store_true", help="only check that the figures can be drawn")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        fail(f"matplotlib is not available ({e}); install python3-matplotlib")
    if not args.medians:
        fail("--medians is required (xpmarl-eval's report, or xpmarl-seed-stats's JSON with --group-seeds)")
    medians_by_prefix = {}
    plotted = None
    for spec in args.medians:
        prefix, table, medians = read_medians(spec)
        if plotted is not None and table != plotted:
            fail(f"--medians '{spec}': its metric table differs from the first file's")
        if prefix in medians_by_prefix:
            fail(f"--medians '{spec}': a second file for prefix '{prefix}'")
        plotted = table
        medians_by_prefix[prefix] = medians
    reference = read_reference(args.reference_medians, plotted) if args.reference_medians else {}
    if args.check:
        return
    if not args.runs or not args.out:
        fail("--runs and --out are required")
    models, markers = {}, {}
    for spec in args.runs:
        prefix, path = split_prefix(spec)
        if prefix not in medians_by_prefix:
            fail(f"--runs '{spec}': no --medians file with prefix '{prefix}'")
        before = set(models)
        read_runs(spec, args.group_seeds, plotted, models)
        for label in models:
            if label in before:
                continue
            name = label[len(prefix) + 1:] if prefix else label
            if name not in medians_by_prefix[prefix]:
                fail(f"--runs '{spec}': no median for model '{name}' in the --medians file of prefix '{prefix}'")
            markers[label] = medians_by_prefix[prefix][name]
    labels = list(models)
    # The folder only once every input has been read, so a bad input leaves nothing behind.
    try:
        os.makedirs(args.out, exist_ok=True)
    except OSError as e:
        fail(f"--out '{args.out}': {e.strerror}")
    if not os.access(args.out, os.W_OK):
        fail(f"--out '{args.out}': not writable")
    for key, title in plotted:
        values = [[r[key] for seed in models[m].values() for r in seed] for m in labels]
        fig, ax = plt.subplots(figsize=(max(4.0, 1.6 * len(labels) + 1.5), 4.0))
        positions = list(range(1, len(labels) + 1))
        parts = ax.violinplot(values, positions=positions, showextrema=False)
        for body in parts["bodies"]:
            body.set_alpha(0.45)
        marked = [(p, markers[m][key]) for p, m in zip(positions, labels) if markers[m][key] is not None]
        ax.scatter([p for p, _ in marked], [v for _, v in marked], marker="_", s=600, color="black", zorder=3,
                   label="median over seeds of the protocol median" if args.group_seeds
                   else "median (max and min run dropped)")
        ref = [(p, reference_for(reference, m.split(" ")[-1])) for p, m in zip(positions, labels)]
        ref = [(p, r.get(key)) for p, r in ref]
        ref = [(p, v) for p, v in ref if v is not None]
        if ref:
            ax.scatter([p for p, _ in ref], [v for _, v in ref], marker="x", s=60, color="red", zorder=4,
                       label="reference median")
        ax.set_xticks(positions)
        ticks = [f"{m}\n({len(models[m])} seed{'s' if len(models[m]) > 1 else ''})" if args.group_seeds else m for m in labels]
        ax.set_xticklabels(ticks, rotation=20, ha="right", fontsize=8)
        ax.set_ylabel(title)
        per_seed = len(next(iter(models[labels[0]].values())))
        ax.set_title(f"{title}, {per_seed} runs per policy", fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        target = os.path.join(args.out, f"{key}.png")
        try:  # written whole or not at all
            fig.savefig(target + ".tmp.png", dpi=120)
            os.replace(target + ".tmp.png", target)
        except OSError as e:
            fail(f"--out '{args.out}': cannot write {key}.png ({e.strerror})")
        plt.close(fig)


if __name__ == "__main__":
    main()
