#!/usr/bin/env bash
# Mixed traffic: the paper protocol with 0, 10, 20 and 40 SUMO-driven background vehicles on cpm_full, for
# the given models; CR total and agent-vehicle CR per model and count (xpmarl-seed-stats over seeds), as
# Markdown and figures.
#   evaluation/background_sweep.sh OUT_DIR [--runs N] --controller NAME:POLICY ...   (FAMILY=ours by default)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: evaluation/background_sweep.sh OUT_DIR [xpmarl-eval options]}
shift
mkdir -p "$out"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
family=${FAMILY:-ours}
points=()
for n in ${COUNTS:-0 10 20 40}; do
  build/xpmarl-eval "$@" --background "$n" --metrics-output "$out/${family}_bg$n.json" \
    --runs-output "$out/${family}_bg$n.csv" --markdown "$out/${family}_bg$n.md" --quiet
  build/xpmarl-seed-stats "$out/${family}_bg$n.json" --baseline "${BASELINE:-m2}" \
    --metrics-output "$out/stats_${family}_bg$n.json" --markdown "$out/stats_${family}_bg$n.md" > /dev/null
  points+=("$family:$n=$out/stats_${family}_bg$n.json")
done
for metric in collision_rate_total collision_rate_agent_vehicle; do
  /usr/bin/python3 evaluation/plot_density.py --metric $metric --xlabel "background vehicles on cpm_full" \
    --out "$out/${family}_background_$metric.png" "${points[@]}" > "$out/${family}_background_$metric.md"
done
echo "background_sweep: wrote $out"
