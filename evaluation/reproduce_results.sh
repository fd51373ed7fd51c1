#!/usr/bin/env bash
# Recomputes every number and figure of docs/RESULTS.md from the committed policies (models/seeds/*.pt):
# the paper protocol on cpm_full at 15 agents (every model) and 30 and 45 agents (M1, M2), 32 runs each,
# deterministic actions, the statistics over seeds (xpmarl-seed-stats) and the figures. With AUTHORS=DIR (the output of
# training/import_sigmarl.py: DIR/m1.pt .. m5.pt, not committed), the authors' policies too.
#   evaluation/reproduce_results.sh OUT_DIR            (about 10 min on 2 cores; 20 min with AUTHORS)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: evaluation/reproduce_results.sh OUT_DIR}
mkdir -p "$out"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
# Every seed of every model at 15 agents; the density points (30, 45 agents) for M1 and M2, as issue 9 asks.
seeds=()
for m in m1 m2 m3 m4 m5; do
  for f in models/seeds/${m}_s*.pt; do [[ -f $f ]] && seeds+=("$m:$f"); done
done
points=()
for n in 15 30 45; do
  extra=(--agents $n); [[ $n == 15 ]] && extra=(--controller rule)  # 15: cpm_full's own count
  controllers=()
  for s in "${seeds[@]}"; do [[ $n == 15 || $s == m1:* || $s == m2:* ]] && controllers+=(--controller "$s"); done
  build/xpmarl-eval "${controllers[@]}" "${extra[@]}" --metrics-output "$out/ours_a$n.json" \
    --runs-output "$out/ours_a$n.csv" --markdown "$out/ours_a$n.md" --quiet
  build/xpmarl-seed-stats "$out/ours_a$n.json" --baseline m2 --metrics-output "$out/stats_ours_a$n.json" \
    --markdown "$out/stats_ours_a$n.md" > /dev/null
  points+=("ours:$n=$out/stats_ours_a$n.json")
  if [[ -n ${AUTHORS:-} ]]; then
    authors=()
    for m in m1 m2 m3 m4 m5; do [[ $n == 15 || $m == m1 || $m == m2 ]] && authors+=(--controller "$m:$AUTHORS/$m.pt"); done
    [[ $n == 15 ]] || authors+=(--agents $n)
    build/xpmarl-eval "${authors[@]}" --metrics-output "$out/authors_a$n.json" \
      --runs-output "$out/authors_a$n.csv" --markdown "$out/authors_a$n.md" --quiet
    build/xpmarl-seed-stats "$out/authors_a$n.json" --baseline m2 --metrics-output "$out/stats_authors_a$n.json" \
      --markdown "$out/stats_authors_a$n.md" > /dev/null
    points+=("authors:$n=$out/stats_authors_a$n.json")
  fi
done
runs=(--runs "ours=$out/ours_a15.csv" --medians "ours=$out/stats_ours_a15.json")
[[ -n ${AUTHORS:-} ]] && runs+=(--runs "authors=$out/authors_a15.csv" --medians "authors=$out/stats_authors_a15.json")
/usr/bin/python3 evaluation/plot_eval.py "${runs[@]}" --group-seeds --out "$out/figures" \
  --reference-medians evaluation/paper_medians.json
/usr/bin/python3 evaluation/plot_density.py --models m1,m2 --out "$out/figures/density_cr_total.png" "${points[@]}" \
  > "$out/density.md"
echo "reproduce_results: wrote $out (stats_*.md: the tables of docs/RESULTS.md)"
