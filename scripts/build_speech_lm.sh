#!/usr/bin/env bash
# Rebuilds the speech front end's shipped domain language model and dictionary
# (models/speech/commands.lm, commands.dic) from the training set's leader commands:
# generates the data sets when data/ lacks them (dlm-dataset generate --seed 1, seconds),
# lists the training commands, and runs dlm-speech-lm. Deterministic: the same bytes again.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
[ -f data/train.s2td ] || ./build/examples/dlm-dataset generate --seed 1 --out data
./build/examples/dlm-dataset commands data/train.s2td --out build/speech_train_commands.tsv
./build/examples/dlm-speech-lm --commands build/speech_train_commands.tsv --out models/speech
md5sum models/speech/commands.lm models/speech/commands.dic
