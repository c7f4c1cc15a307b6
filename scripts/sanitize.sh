#!/usr/bin/env bash
# The sanitizer set: builds the project with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer in build-sanitize/ (the libFuzzer targets of fuzz/
# share that build), then runs the tests of the modules named in
# tests/CMakeLists.txt (S2T_SANITIZE_LABELS: every module but guidance,
# dlm/synthetic, dlm/training and speech, whose minute-long trials and training
# runs the Release suite of scripts/test.sh covers), the package test and the
# replayed fuzz findings under them. A report in project code fails its test;
# reports inside libraries we do not build are suppressed in
# tests/sanitizers/*.supp, each with its reason.
#   bash scripts/sanitize.sh            build and run the sanitizer set
#   bash scripts/sanitize.sh --build    build only (scripts/fuzz.sh uses it)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
root=$PWD
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [ ! -f build-sanitize/CMakeCache.txt ]; then
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DCMAKE_CXX_COMPILER=clang++ \
    -DS2T_SANITIZE=address,undefined -DS2T_BUILD_FUZZERS=ON -DS2T_BUILD_BENCHMARKS=OFF -DS2T_BUILD_PYTHON=OFF "${launcher[@]}"
fi
cmake --build build-sanitize -j "$(nproc)" --target sanitize_set
[ "${1:-}" = "--build" ] && exit 0

export OPENBLAS_NUM_THREADS=1
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/sanitizers/ubsan.supp"
cd build-sanitize
ctest --output-on-failure -j "$(nproc)" --timeout 900 -L "$(cat sanitize_labels.txt)"
