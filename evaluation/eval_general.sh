#!/usr/bin/env bash
# Where the policies are used (issue 16, docs/RESULTS.md "General policies"): the given models on
#  - generated grid, spider and random networks (xpmarl-generate --seed GEN_SEED, default 1: no training pool uses
#    it, their seeds are 910000+), 30 agents, 20 SUMO vehicles per km of lane, RUNS_GENERATED runs (default 8);
#  - cpm_full with 20 SUMO-driven vehicles, RUNS_TRAFFIC runs (default 16);
#  - the paper protocol (cpm_full, no traffic), RUNS_PAPER runs (default 32).
# Each: the xpmarl-eval report (JSON, per-run CSV, Markdown) and xpmarl-seed-stats over the models' seeds.
#   evaluation/eval_general.sh OUT_DIR --controller NAME[:POLICY] ...
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: evaluation/eval_general.sh OUT_DIR --controller NAME[:POLICY] ...}
shift
[[ $# -gt 0 ]] || { echo "eval_general.sh: error: give at least one --controller" >&2; exit 2; }
mkdir -p "$out"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
gen_seed=${GEN_SEED:-1}

evaluate() {  # NAME, then xpmarl-eval options
  local name=$1
  shift
  build/xpmarl-eval "$@" --metrics-output "$out/$name.json" --runs-output "$out/$name.csv" --markdown "$out/$name.md" \
    --quiet > /dev/null
  build/xpmarl-seed-stats "$out/$name.json" --baseline "${BASELINE:-rule}" --metrics-output "$out/stats_$name.json" \
    --markdown "$out/stats_$name.md" > /dev/null
  echo "eval_general: $name"
}

for type in grid spider random; do
  net="$out/networks/${type}_s$gen_seed"
  [[ -f "$net/$type.json" ]] || build/xpmarl-generate --type "$type" --seed "$gen_seed" --vehicles-per-km 20 --out "$net" > /dev/null
  evaluate "${type}_s$gen_seed" "$@" --scenario "$net/$type.json" --runs "${RUNS_GENERATED:-8}"
done
evaluate cpm_full_bg20 "$@" --background 20 --runs "${RUNS_TRAFFIC:-16}"
evaluate cpm_full "$@" --runs "${RUNS_PAPER:-32}"
echo "eval_general: wrote $out"
