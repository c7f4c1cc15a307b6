#!/usr/bin/env bash
# Measures every table of docs/RESULTS.md for the DLM (issue: the Directive
# Language Model): held-out test metrics, the ATLD ablation, the robustness
# table, the trained ablations (short budget), the consistency figure and the
# inference benchmark, and the blind set. Writes JSON and text under out/results/.
# Long: about 40 minutes on a 2-core CPU, most of it training the five ablation variants.
#   bash scripts/dlm_results.sh [--skip-ablations]
set -euo pipefail
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1
bash scripts/build.sh
bin=build/examples
out=out/results
mkdir -p "$out" data
[ -f data/test.s2td ] && [ -f data/train.s2td ] && [ -f data/blind.s2td ] || "$bin/dlm-dataset" generate --seed 1 --out data

echo "== held-out test set, shipped model"
"$bin/dlm-eval" --model models/dlm.model --test data/test.s2td --json "$out/test.json" --failures "$out/test_failures.tsv" \
  --scores "$out/test_scores.tsv"
echo "== blind set (the test directives in phrasings no standardizer rule was written for)"
"$bin/dlm-eval" --model models/dlm.model --test data/blind.s2td --json "$out/blind.json"
echo "== fresh blind set (320 commands written from COMMANDS.md alone; measured, never read)"
"$bin/dlm-eval" --model models/dlm.model --commands tests/dlm/blind/fresh_commands.tsv --json "$out/fresh_blind.json"
echo "== old blind set (the blind leaders' 6,720 commands as generated before issue 12)"
"$bin/dlm-eval" --model models/dlm.model --commands tests/dlm/blind/old_blind_commands.tsv --json "$out/old_blind.json"
echo "== 1,000 training-set utterances, shipped model"
"$bin/dlm-eval" --model models/dlm.model --test data/train.s2td --limit 1000 --stride 590 --json "$out/train_slice.json"
echo "== driver floor (no model: the training drivers' own consensus of each true directive)"
"$bin/dlm-eval" --driver-floor 3 --test data/test.s2td --json "$out/floor_test.json"
"$bin/dlm-eval" --driver-floor 3 --test data/train.s2td --limit 1000 --stride 590 --json "$out/floor_train.json"
echo "== the shipped-model test's gate slice (300 commands)"
"$bin/dlm-eval" --model models/dlm.model --test data/test.s2td --limit 300 --stride 22 --json "$out/gate_slice.json"
echo "== without ATLD (the same model, samples not cut)"
"$bin/dlm-eval" --model models/dlm.model --test data/test.s2td --no-atld --json "$out/test_no_atld.json"
for c in dropout truncation mixed paper-dropout paper-truncation paper-mixed; do
  echo "== robustness: $c, 925 commands"
  "$bin/dlm-eval" --model models/dlm.model --test data/test.s2td --corrupt "$c" --limit 925 --stride 7 \
    --json "$out/corrupt_$c.json"
done
echo "== consistency figure"
"$bin/dlm-consistency" --model models/dlm.model --out docs | tee "$out/consistency.md"
echo "== inference latency"
build/benchmarks/bench_dlm --benchmark_repetitions=3 --benchmark_report_aggregates_only=true | tee "$out/bench_dlm.txt"

if [ "${1:-}" != "--skip-ablations" ]; then
  for v in full no_standardization no_augmentation bag_of_words full_mlm; do
    echo "== ablation $v (1,500 steps; full_mlm: 1,500 masked-LM steps first)"
    rm -f "models/ablations/$v.model.ckpt"  # a stale checkpoint of the same config would end the run at once
    "$bin/dlm-train" --config "models/ablations/$v.json" --out "models/ablations/$v.model" --dataset data/train.s2td
    "$bin/dlm-eval" --model "models/ablations/$v.model" --test data/test.s2td --limit 500 --stride 13 \
      --json "$out/ablation_$v.json"
    "$bin/dlm-eval" --model "models/ablations/$v.model" --test data/test.s2td --limit 500 --stride 13 --no-atld \
      --json "$out/ablation_${v}_no_atld.json"
  done
fi
echo "results in $out"
