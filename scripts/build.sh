#!/usr/bin/env bash
# Configures and builds the project in build/ (Release). Idempotent and
# incremental: a second run rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
# ccache, where installed, makes a rebuild of a fresh clone cheap (scripts/sanitize.sh does the same).
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
fi
cmake --build build -j "$(nproc)"
