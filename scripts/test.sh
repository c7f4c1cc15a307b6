#!/usr/bin/env bash
# Quick start, second command: sets up, builds, and runs the whole test suite
# (GoogleTest under CTest). CTest prints its summary; the exit code is CTest's.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
export OPENBLAS_NUM_THREADS=1
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 600
