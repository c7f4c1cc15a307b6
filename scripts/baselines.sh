#!/usr/bin/env bash
# The paper's model comparison (issue 18): trains the four baselines on the DLM's training set
# and evaluates them, and the shipped DLM, on the held-out test and blind sets with the paper's
# metrics and the motion measures (docs/RESULTS.md, "Model comparison").
# Budget: 15 minutes of single-thread training per learned baseline (the shipped DLM had 60),
# one at a time; evaluation on every 19th command (354 of each set's 6,720; 19 is prime to the 28 commands of a session, so every place in a session is visited).
# Long: about 50 minutes of training and 15 of evaluation on a 2-core CPU.
#   bash scripts/baselines.sh [--skip-training]
# Blind set: measured, never read: only the aggregate JSON is written, no per-command file.
set -euo pipefail
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1
bash scripts/build.sh
bin=build/examples
out=out/baselines
models=models/baselines
mkdir -p "$out" "$models" data
[ -f data/test.s2td ] && [ -f data/train.s2td ] && [ -f data/blind.s2td ] || "$bin/dlm-dataset" generate --seed 1 --out data

# Steps chosen so that each schedule ends inside the 15 minutes at the speeds measured on this
# CPU (regression ~4.5, discrete-action ~2.7, autoregressive ~1.8 steps/s at batch 128);
# --max-minutes stops a slower run at 15 minutes whatever the step.
if [ "${1:-}" != "--skip-training" ]; then
  "$bin/dlm-baseline" train --kind rule --out "$models/rule.baseline" | tee "$out/train_rule.txt"
  "$bin/dlm-baseline" train --kind regression --steps 3600 --warmup 200 --max-minutes 15 \
    --out "$models/regression.baseline" | tee "$out/train_regression.txt"
  "$bin/dlm-baseline" train --kind discrete-action --steps 2200 --warmup 200 --max-minutes 15 \
    --out "$models/discrete-action.baseline" | tee "$out/train_discrete-action.txt"
  "$bin/dlm-baseline" train --kind autoregressive --steps 1500 --warmup 200 --max-minutes 15 \
    --out "$models/autoregressive.baseline" | tee "$out/train_autoregressive.txt"
fi

for set in test blind; do
  echo "== $set set, every 19th command"
  "$bin/dlm-baseline" eval --dlm --model models/dlm.model --test "data/$set.s2td" --stride 19 \
    --json "$out/dlm_$set.json"
  for kind in rule regression discrete-action autoregressive; do
    "$bin/dlm-baseline" eval --model "$models/$kind.baseline" --test "data/$set.s2td" --stride 19 \
      --json "$out/${kind}_$set.json"
  done
done
echo "results in $out"
