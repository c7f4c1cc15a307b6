#!/usr/bin/env bash
# Quick start, first command: sets up, builds, and runs the main job on the
# bundled default: the shipped DLM plans a spoken command on a bundled
# obstacle scenario; the path goes to out/plan.json and its picture to
# out/plan.png.
#   bash scripts/demo.sh ["COMMAND" [SCENARIO.json]]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
export OPENBLAS_NUM_THREADS=1
command=${1:-move forward five meters}
scenario=${2:-scenarios/single_target_one_obstacle.json}
mkdir -p out
status=0
./build/examples/dlm-plan --scenario "$scenario" --command "$command" --json out/plan.json --png out/plan.png || status=$?
echo "demo: planned \"$command\" on $scenario (dlm-plan exit code $status)"
echo "demo: the picture is $(pwd)/out/plan.png, the path $(pwd)/out/plan.json"
exit $status
