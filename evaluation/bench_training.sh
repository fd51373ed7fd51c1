#!/usr/bin/env bash
# Training-speed benchmark: runs the first K iterations of a real training config with the given LibTorch
# thread and rollout-worker counts, then reports the median rollout and update seconds per iteration from
# the run's train.csv, and the whole-training wall time they project (iterations of the config x median).
#   evaluation/bench_training.sh CONFIG THREADS WORKERS [K=5] [OUT_JSON]
# Example: evaluation/bench_training.sh training/configs/m2.json 2 2 5 docs/benchmarks/train_m2_t2_w2.json
# The first iteration (worker start-up, SUMO loading) is excluded from the medians. Run on an idle machine.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
config=${1:?usage: bench_training.sh CONFIG THREADS WORKERS [K] [OUT_JSON]}
threads=${2:?threads}
workers=${3:?workers}
k=${4:-5}
out_json=${5:-}
[[ -r $config ]] || { echo "bench_training.sh: cannot read config '$config'" >&2; exit 2; }
[[ $k =~ ^[0-9]+$ && $k -ge 2 ]] || { echo "bench_training.sh: K must be an integer >= 2, got '$k'" >&2; exit 2; }
run=$(mktemp -d)
trap 'rm -rf "$run"' EXIT
start=$EPOCHREALTIME
"$here/build/xpmarl-train" --config "$config" --out "$run/run" --threads "$threads" --workers "$workers" \
  --stop-after "$k" > "$run/log" 2>&1 || { cat "$run/log" >&2; exit 1; }
end=$EPOCHREALTIME
iterations=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["ppo"]["iterations"])' "$config")
/usr/bin/python3 - "$run/run/train.csv" "$config" "$threads" "$workers" "$k" "$iterations" "$start" "$end" "$out_json" <<'EOF'
import csv, json, statistics, sys
path, config, threads, workers, k, iterations, start, end, out = sys.argv[1:]
rows = list(csv.DictReader(open(path)))[1:]  # skip the start-up iteration
rollout = statistics.median(float(r["rollout_seconds"]) for r in rows)
update = statistics.median(float(r["update_seconds"]) for r in rows)
result = {
    "config": config, "torch_threads": int(threads), "rollout_workers": int(workers), "iterations_run": int(k),
    "median_rollout_seconds": round(rollout, 3), "median_update_seconds": round(update, 3),
    "median_iteration_seconds": round(rollout + update, 3),
    "projected_training_minutes": round(int(iterations) * (rollout + update) / 60, 1),
    "benchmark_wall_seconds": round(float(end) - float(start), 1),
}
print(json.dumps(result))
if out:
    with open(out, "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")
EOF
