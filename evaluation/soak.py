#!/usr/bin/env python3
"""Soak benchmark: runs one long job of ours and watches its resident memory and its rate over time.

The job's progress line ("<what> done/total  <rate> ...", stderr, io/progress.h) gives the count done at each
moment; the process tree's resident memory (VmRSS of the job and every descendant, from /proc) is sampled every
--interval seconds. The job runs to its end; then:
  - memory: the largest tree RSS in the second tenth of the count (after warm-up) against the largest in the
    last tenth; growth = last / warm-up - 1 (target: at most 5 %);
  - rate: count per second within the first tenth (from the first progress line, so start-up is left out),
    the second tenth and the last tenth; drift = last / first - 1 (target: within +-10 %).

  python3 evaluation/soak.py --out docs/benchmarks/soak_sumo.json -- \
      build/xpmarl-sumo --scenario cpm_full --background 20 --steps 200000

A benchmark, not a test: run it on an idle machine. Exit 2 with one line on bad input or when the job fails.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import threading
import time

PROGRESS = re.compile(rb"(\S+) (\d+)/(\d+)  ")

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_cli import failer, one_line_parser  # noqa: E402

fail = failer("soak: error")
OneLineParser = one_line_parser(fail, hint="")


def tree_rss_kib(root):
    """Sum of VmRSS over root and all its descendants (KiB); 0 once root has gone."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", "rb") as f:
                stat = f.read()
        except OSError:
            continue
        ppid = int(stat[stat.rindex(b")") + 2:].split()[1])
        children.setdefault(ppid, []).append(int(entry))
    total, todo = 0, [root]
    while todo:
        pid = todo.pop()
        todo.extend(children.get(pid, []))
        try:
            with open(f"/proc/{pid}/status") as f:
                for line in f:
                    if line.startswith("VmRSS:"):
                        total += int(line.split()[1])
                        break
        except OSError:
            pass
    return total


def time_at(progress, count):
    """Interpolated time at which the progress count reached `count` (None if it never did)."""
    prev = None
    for t, done in progress:
        if done >= count:
            if prev is None or done == prev[1]:
                return t
            return prev[0] + (t - prev[0]) * (count - prev[1]) / (done - prev[1])
        prev = (t, done)
    return None


def summarise(progress, rss, total):
    if total <= 0 or len(progress) < 3:
        fail("the job printed fewer than 3 progress lines: too short to measure (make it longer)")
    tenth = total / 10.0
    t1, t2, t9, tend = (time_at(progress, c) for c in (tenth, 2 * tenth, 9 * tenth, total))
    t0, c0 = progress[0]
    if None in (t1, t2, t9, tend) or c0 >= tenth:
        fail(f"the progress lines do not cover the first and last tenths (first line at {c0}/{total})")

    def peak(a, b):
        values = [kib for t, kib in rss if a <= t <= b and kib > 0]
        return max(values) if values else None

    warm, last = peak(t1, t2), peak(t9, tend)
    if warm is None or last is None:
        fail("too few memory samples in the second or the last tenth (lower --interval)")
    first_rate = (tenth - c0) / (t1 - t0)
    second_rate = tenth / (t2 - t1)
    last_rate = tenth / (tend - t9)
    return {
        "total": total,
        "wall_s": round(tend, 2),
        "rss_warm_mib": round(warm / 1024, 1),
        "rss_last_mib": round(last / 1024, 1),
        "rss_peak_mib": round(max(k for _, k in rss) / 1024, 1),
        "rss_growth": round(last / warm - 1, 4),
        "rate_first_tenth": round(first_rate, 2),
        "rate_second_tenth": round(second_rate, 2),
        "rate_last_tenth": round(last_rate, 2),
        "rate_drift": round(last_rate / first_rate - 1, 4),
    }


def main():
    ap = OneLineParser(prog="soak", description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="JSON with the summary and every sample")
    ap.add_argument("--interval", type=float, default=0.5, help="seconds between memory samples (0.05-10)")
    ap.add_argument("command", nargs=argparse.REMAINDER, help="-- the job and its arguments")
    a = ap.parse_args()
    cmd = a.command[1:] if a.command[:1] == ["--"] else a.command
    if not cmd:
        fail("no job given: soak.py --out FILE -- PROGRAM ARGS...")
    if not (0.05 <= a.interval <= 10):
        fail(f"--interval {a.interval}: must lie in [0.05, 10] s")
    out_dir = os.path.dirname(os.path.abspath(a.out))
    if not os.path.isdir(out_dir) or not os.access(out_dir, os.W_OK):
        fail(f"--out {a.out}: folder {out_dir} missing or not writable")

    try:
        job = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    except OSError as e:
        fail(f"cannot start {cmd[0]}: {e.strerror}")
    start, load_before = time.monotonic(), os.getloadavg()[0]
    progress, rss, tail, total = [], [], b"", 0

    def sample():
        while job.poll() is None:
            rss.append((time.monotonic() - start, tree_rss_kib(job.pid)))
            time.sleep(a.interval)

    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    last_err = b""
    while True:
        chunk = job.stderr.read1(4096)
        if not chunk:
            break
        tail += chunk
        parts = re.split(rb"[\r\n]", tail)
        tail = parts.pop()
        now = time.monotonic() - start
        for part in parts:
            m = PROGRESS.match(part.strip())
            if m:
                total = int(m.group(3))
                progress.append((now, int(m.group(2))))
            elif part.strip():
                last_err = part.strip()
    rc = job.wait()
    sampler.join()
    if rc != 0:
        said = last_err.decode(errors="replace")
        fail(f"{cmd[0]} exited {rc}" + (f": {said}" if said else "") + "; nothing written")
    summary = summarise(progress, rss, total)
    doc = {"command": cmd, "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
           "load_before": load_before, **summary,
           "progress": [[round(t, 3), c] for t, c in progress], "rss_kib": [[round(t, 3), k] for t, k in rss]}
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=1)
    os.replace(tmp, a.out)
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
