#!/usr/bin/env bash
# Measures the speech tables of docs/RESULTS.md (issue: speech in, trajectory out): makes the
# spoken test set (150 commands of the held-out test set and 150 of the old blind set, each said
# by a flite and an espeak-ng test voice, clean and with pink noise at 20 and 10 dB SNR) and
# scores it with the shipped DLM and the domain language model, the generic language model on
# the clean flite recordings as the baseline. About 30 minutes on a 2-core CPU. The audio is made
# under out/, never committed.
#   bash scripts/speech_results.sh [--tuning]   (--tuning: the tuning voices, on training commands)
set -euo pipefail
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1
bash scripts/build.sh
bin=build/examples
out=out/results
mkdir -p "$out" data
[ -f data/test.s2td ] && [ -f data/train.s2td ] || "$bin/dlm-dataset" generate --seed 1 --out data
if [ "${1:-}" = "--tuning" ]; then
  "$bin/dlm-dataset" commands data/train.s2td --out "$out/train_commands.tsv"
  "$bin/dlm-speech-set" --commands "$out/train_commands.tsv" --count 200 --voices tuning --seed 7 --out out/spoken_tuning
  "$bin/dlm-speech-eval" --set out/spoken_tuning/spoken_set.tsv --json "$out/speech_tuning.json" \
    --scores "$out/speech_tuning_scores.tsv"
  exit 0
fi
"$bin/dlm-dataset" commands data/test.s2td --out "$out/test_commands.tsv"
echo "== the spoken test set"
"$bin/dlm-speech-set" --commands "$out/test_commands.tsv" tests/dlm/blind/old_blind_commands.tsv --count 150 150 \
  --voices test --seed 1 --out out/spoken_test
echo "== scored: flite voices, domain LM (and the generic LM on the clean recordings)"
"$bin/dlm-speech-eval" --set out/spoken_test/spoken_set.tsv --generic --only flite:clean --only flite:20 \
  --only flite:10 --json "$out/speech_test_flite.json" --scores "$out/speech_test_flite_scores.tsv"
echo "== scored: espeak-ng voices, domain LM"
"$bin/dlm-speech-eval" --set out/spoken_test/spoken_set.tsv --only espeak-ng:clean --only espeak-ng:20 \
  --only espeak-ng:10 --json "$out/speech_test_espeak.json" --scores "$out/speech_test_espeak_scores.tsv"
