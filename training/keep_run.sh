#!/usr/bin/env bash
# Keeps what resuming a training run needs, small enough to commit: a run folder's config, run record, log,
# best policy and its last checkpoint only (the checkpoint that last_checkpoint.json names, about 5 MB for an
# 8-agent M1), plus its generated pools if it has any. Older checkpoints are left out.
#   training/keep_run.sh RUN_DIR KEPT_DIR
# To continue on another machine or in another session: copy KEPT_DIR out of the checkout and resume there,
#   cp -r KEPT_DIR /work/runs/NAME && build/xpmarl-train --resume /work/runs/NAME --threads 1 --workers 0
# (a run resumes exactly: the same rows as if it had never stopped; test TrainResume.*).
set -euo pipefail
fail() { echo "keep_run.sh: error: $*" >&2; exit 2; }
[[ $# -eq 2 ]] || fail "usage: training/keep_run.sh RUN_DIR KEPT_DIR (got $# arguments)"
run=$1
kept=$2
[[ -d "$run" ]] || fail "'$run' is not a directory"
[[ -f "$run/last_checkpoint.json" ]] || fail "'$run/last_checkpoint.json' is missing (not a run folder, or no checkpoint yet)"
ckpt=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["file"])' "$run/last_checkpoint.json" \
  2> /dev/null) || fail "'$run/last_checkpoint.json' is unreadable (not the JSON xpmarl-train writes)"
ckpt=$(basename "$ckpt")
[[ -f "$run/$ckpt" ]] || fail "'$run/$ckpt' (named by last_checkpoint.json) is missing"
tmp="$kept.tmp.$$"
rm -rf "$tmp"
mkdir -p "$tmp"
for f in config.json run.json train.csv best.json best_policy.pt last_checkpoint.json "$ckpt" "${ckpt%.pt}.json"; do
  [[ -f "$run/$f" ]] && cp "$run/$f" "$tmp/"
done
[[ -d "$run/pools" ]] && cp -r "$run/pools" "$tmp/"
rm -rf "$kept"
mv "$tmp" "$kept"
echo "keep_run.sh: $run -> $kept (checkpoint $ckpt)"
