#!/usr/bin/python3
"""A metric (default CR total) against the number of agents (or of background vehicles, --xlabel): one line
per model, the 95 % interval as a band, from xpmarl-seed-stats JSON files (--metrics-output), one per count
and family.

  plot_density.py --out density.png [--metric collision_rate_total] [--models m1,m2] FAMILY:AGENTS=STATS.json ...
e.g.  ours:15=s15.json ours:30=s30.json authors:15=a15.json authors:30=a30.json
Each model of a file becomes the line "FAMILY NAME". Writes the PNG and prints the table as Markdown.
Needs Debian's python3-matplotlib.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_cli import failer, one_line_parser  # noqa: E402

fail = failer("plot_density.py: error")
OneLineParser = one_line_parser(fail)


def main():
    p = OneLineParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True)
    p.add_argument("--metric", default="collision_rate_total")
    p.add_argument("--models", help="only these model names (comma-separated)")
    p.add_argument("--xlabel", default="agents on cpm_full", help="what the number after FAMILY: counts")
    p.add_argument("points", nargs="+", help="FAMILY:AGENTS=STATS.json")
    a = p.parse_args()
    lines = {}  # "family model" -> {agents: (median, low, high, seeds)}
    for spec in a.points:
        key, _, path = spec.partition("=")
        family, _, agents = key.partition(":")
        if not path or not family or not agents.isdigit() or int(agents) < 1:
            fail(f"'{spec}': expected FAMILY:AGENTS=STATS.json with AGENTS a positive integer")
        agents = int(agents)
        try:
            with open(path) as f:
                stats = json.load(f)
        except OSError as e:
            fail(f"'{spec}': {e.strerror}: '{path}'")
        except ValueError as e:
            fail(f"'{spec}': '{path}' is not JSON ({e})")
        try:
            for m in stats["models"]:
                if a.models and m["model"] not in a.models.split(","):
                    continue
                v = m[a.metric]
                lines.setdefault(f"{family} {m['model']}", {})[agents] = (v["median"], v["ci95"][0], v["ci95"][1],
                                                                         len(m["seeds"]))
        except (KeyError, TypeError, IndexError) as e:
            fail(f"'{spec}': '{path}' is not an xpmarl-seed-stats --json report with '{a.metric}' (at {e!r})")
    if not lines:
        fail("no model to draw (check --models and the stats files)")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for label, pts in lines.items():
        xs = sorted(pts)
        line, = ax.plot(xs, [pts[x][0] for x in xs], marker="o",
                        label=f"{label} ({pts[xs[0]][3]} seed{'s' if pts[xs[0]][3] > 1 else ''})")
        ax.fill_between(xs, [pts[x][1] for x in xs], [pts[x][2] for x in xs], color=line.get_color(), alpha=0.18)
    ax.set_xlabel(a.xlabel)
    ax.set_ylabel(f"{a.metric} (%), median over seeds")
    ax.set_title("bands: 95 % bootstrap interval (seeds, then runs)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    try:  # written whole or not at all
        fig.savefig(a.out + ".tmp.png", dpi=120)
        os.replace(a.out + ".tmp.png", a.out)
    except OSError as e:
        fail(f"--out '{a.out}': cannot write it ({e.strerror})")
    counts = sorted({x for pts in lines.values() for x in pts})
    print(f"| model ({a.metric} %, median [95 % CI]) \\ {a.xlabel} | " + " | ".join(f"{n}" for n in counts) + " |")
    print("|---" * (len(counts) + 1) + "|")
    for label, pts in lines.items():
        cells = [f"{pts[n][0]:.3f} [{pts[n][1]:.3f}, {pts[n][2]:.3f}]" if n in pts else "-" for n in counts]
        print(f"| {label} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
