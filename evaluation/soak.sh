#!/usr/bin/env bash
# Soak benchmarks of issue 19 part 5 (evaluation/soak.py watches memory and rate):
#   1. xpmarl-sumo for 200,000 steps: 15 CAVs under M1 and 20 SUMO vehicles on the CPM map;
#   2. xpmarl-eval over 1,000 runs of M1 in one process (SUMO loaded and closed 1,000 times), cpm_full with
#      120-step episodes (evaluation/soak_cpm_full_120.json).
# Targets: resident memory after warm-up grows by at most 5 %, the rate of the last tenth within 10 % of the
# first. Run on an idle machine; writes OUT_DIR/soak_sumo.json and OUT_DIR/soak_eval.json.
#   evaluation/soak.sh [OUT_DIR=docs/benchmarks]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/docs/benchmarks}
[[ -d $out && -w $out ]] || { echo "soak.sh: output folder '$out' missing or not writable" >&2; exit 2; }
for p in xpmarl-sumo xpmarl-eval; do
  [[ -x $here/build/$p ]] || { echo "soak.sh: build/$p missing: build first" >&2; exit 2; }
done
/usr/bin/python3 "$here/evaluation/soak.py" --out "$out/soak_sumo.json" -- \
  "$here/build/xpmarl-sumo" --scenario cpm_full --controller m1 --background 20 --steps 200000 --seed 0
/usr/bin/python3 "$here/evaluation/soak.py" --out "$out/soak_eval.json" -- \
  "$here/build/xpmarl-eval" --scenario "$here/evaluation/soak_cpm_full_120.json" --controller m1 --runs 1000 --jobs 1
