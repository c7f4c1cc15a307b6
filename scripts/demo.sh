#!/usr/bin/env bash
# Quick start, first command: sets up, builds, and runs the main job on the
# bundled default scenario, then prints where the picture went.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
scenario=${1:-scenarios/single_target_three_obstacles.json}
mkdir -p out
name=$(basename "$scenario" .json)
./build/examples/dlm-map --scenario "$scenario" --out "out/$name.bt"
./build/examples/dlm-render --scenario "$scenario" --out "out/$name.png"
echo "demo: the scenario's picture is $(pwd)/out/$name.png (its OctoMap: out/$name.bt, open it with octovis)"
