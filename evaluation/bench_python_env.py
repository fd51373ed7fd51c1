#!/usr/bin/python3
"""Python stepping speed against C++ (docs/BENCHMARKS.md): xpmarl_sumo.parallel_env stepped from Python with
uniformly random actions, as xpmarl-bench-env steps XpEnv in C++ (same scenarios, same action ranges, episodes
reset when they end, one process). The C++ and Python measurements alternate, `--repeats` times each, so a
machine shared with other jobs loads both alike; the medians are compared.

usage: PYTHONPATH=build/python /usr/bin/python3 evaluation/bench_python_env.py [--build-dir build]
       [--seconds 10] [--repeats 3] [--scenario cpm_intersection,cpm_full] [--metrics-output FILE]
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np


def python_rate(xs, scenario, seconds, seed):
    env = xs.parallel_env(scenario=scenario, model="m2", seed=seed)
    agents = env.possible_agents
    rng = np.random.default_rng(seed)
    block = 4096
    env.reset()
    steps = 0
    start = time.perf_counter()
    while True:
        speeds = rng.uniform(-1.0, 1.0, size=(block, len(agents)))
        steers = rng.uniform(-0.6109, 0.6109, size=(block, len(agents)))
        actions = np.stack([speeds, steers], axis=2)
        for k in range(block):
            row = actions[k]
            _, _, terminations, truncations, _ = env.step({a: row[i] for i, a in enumerate(agents)})
            if terminations["agent_0"] or truncations["agent_0"]:
                env.reset()
            steps += 1
            if steps % 64 == 0 and time.perf_counter() - start >= seconds:
                elapsed = time.perf_counter() - start
                env.close()
                return steps / elapsed, len(agents)


def cpp_rate(build_dir, scenario, seconds):
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "env.json"
        subprocess.run([str(build_dir / "xpmarl-bench-env"), "--seconds", str(seconds), "--processes", "1",
                        "--scenario", scenario, "--metrics-output", str(out)], check=True, capture_output=True)
        row = json.loads(out.read_text())[0]
        return row["env_steps_per_s"], row["agents"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build-dir", default="build", type=pathlib.Path)
    parser.add_argument("--seconds", default=10.0, type=float)
    parser.add_argument("--repeats", default=3, type=int)
    parser.add_argument("--scenario", default="cpm_intersection,cpm_full")
    parser.add_argument("--metrics-output")
    args = parser.parse_args()
    import xpmarl_sumo as xs

    rows = []
    print(f"{'scenario':<18} {'agents':>6} {'C++ agent-steps/s':>18} {'Python agent-steps/s':>21} {'Python/C++':>10}")
    for scenario in args.scenario.split(","):
        cpp, py = [], []
        for r in range(args.repeats):
            rate, agents = cpp_rate(args.build_dir, scenario, args.seconds)
            cpp.append(rate * agents)
            rate, agents = python_rate(xs, scenario, args.seconds, 1000 + r)
            py.append(rate * agents)
        row = {"scenario": scenario, "agents": agents, "cpp_agent_steps_per_s": cpp, "python_agent_steps_per_s": py,
               "cpp_median": statistics.median(cpp), "python_median": statistics.median(py)}
        row["ratio"] = row["python_median"] / row["cpp_median"]
        rows.append(row)
        print(f"{scenario:<18} {agents:>6} {row['cpp_median']:>18,.0f} {row['python_median']:>21,.0f} "
              f"{row['ratio']:>9.1%}", flush=True)
    if args.metrics_output:
        pathlib.Path(args.metrics_output).write_text(json.dumps(rows, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
