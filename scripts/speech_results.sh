#!/usr/bin/env bash
# Measures the speech tables of docs/RESULTS.md (issue: speech in, trajectory out): makes the
# spoken test set (150 commands of the held-out test set and 150 of the old blind set, each said
# by a flite and an espeak-ng test voice, clean and with pink noise at 20 and 10 dB SNR) and
# scores it with the shipped DLM and the domain language model, the generic language model on
# every third clean flite recording as the baseline. About 20 minutes on a 2-core CPU (the two
# scoring jobs run side by side, so the real-time factors are those of a busy machine). The audio
# is made under out/, never committed.
#   bash scripts/speech_results.sh [--tuning]   (--tuning: the tuning voices, on training commands
#                                                 and on the development set's commands)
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
  "$bin/dlm-speech-eval" --set out/spoken_tuning/spoken_set.tsv --stride 2 --json "$out/speech_tuning.json" \
    --scores "$out/speech_tuning_scores.tsv"
  # The development set's commands (people's phrasings, tests/dlm/dev), said by the tuning voices.
  "$bin/dlm-speech-set" --commands tests/dlm/dev/dev_commands.tsv --voices tuning --snr 20 --seed 7 \
    --out out/spoken_tuning_dev
  "$bin/dlm-speech-eval" --set out/spoken_tuning_dev/spoken_set.tsv --stride 2 --only flite:clean \
    --only espeak-ng:clean --json "$out/speech_tuning_dev.json" --scores "$out/speech_tuning_dev_scores.tsv"
  exit 0
fi
"$bin/dlm-dataset" commands data/test.s2td --out "$out/test_commands.tsv"
echo "== the spoken test set"
"$bin/dlm-speech-set" --commands "$out/test_commands.tsv" tests/dlm/blind/old_blind_commands.tsv --count 150 150 \
  --voices test --seed 1 --out out/spoken_test
echo "== scored: flite and espeak-ng voices, domain LM (two jobs side by side, one a core)"
"$bin/dlm-speech-eval" --set out/spoken_test/spoken_set.tsv --only flite:clean --only flite:20 --only flite:10 \
  --json "$out/speech_test_flite.json" --scores "$out/speech_test_flite_scores.tsv" > "$out/speech_test_flite.txt" \
  2> /dev/null &
flite=$!
"$bin/dlm-speech-eval" --set out/spoken_test/spoken_set.tsv --only espeak-ng:clean --only espeak-ng:20 \
  --only espeak-ng:10 --json "$out/speech_test_espeak.json" --scores "$out/speech_test_espeak_scores.tsv" \
  > "$out/speech_test_espeak.txt" 2> /dev/null &
espeak=$!
wait "$flite"
wait "$espeak"
cat "$out/speech_test_flite.txt" "$out/speech_test_espeak.txt"
echo "== the baseline: Debian's generic language model beside the domain one, every 3rd clean flite recording"
# Every 3rd only: the generic model decodes at a real-time factor above 1 with the recognizer's beams.
"$bin/dlm-speech-eval" --set out/spoken_test/spoken_set.tsv --generic --only flite:clean --stride 3 \
  --json "$out/speech_test_generic.json" --scores "$out/speech_test_generic_scores.tsv" 2>&1 | tr '\r' '\n' | grep -v '^decoding'
