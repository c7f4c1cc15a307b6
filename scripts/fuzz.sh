#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ for a given time each, from seed corpora
# made of the bundled files (commands, scenarios, their OctoMaps, the shipped
# model). Builds the sanitized clang build first (scripts/sanitize.sh --build).
#   bash scripts/fuzz.sh [--seconds N] [--jobs J] [TARGET...]
#     N: seconds per target (default 60); J: targets run at once (default 1)
#     TARGET: standardizer scenario octomap model_file batch (default: all)
# Corpora grow in build-sanitize/fuzz/corpus/<target>; what crashes, hangs or
# runs out of memory lands in build-sanitize/fuzz/findings/<target>/ and the
# script exits 1. A finding that is fixed goes into fuzz/regressions/<target>/,
# which CTest replays in the sanitized build.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=60
jobs=1
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -eq 0 ] && targets=(standardizer scenario octomap model_file batch)
bash scripts/sanitize.sh --build

root=$PWD
work=$root/build-sanitize/fuzz
bin=$root/build-sanitize/fuzz
tools=$root/build-sanitize/examples
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/sanitizers/ubsan.supp"
export OPENBLAS_NUM_THREADS=1

# seed <target>: fills the target's corpus from the bundled files (once).
seed() {
  local dir=$work/corpus/$1
  [ -d "$dir" ] && return 0
  mkdir -p "$dir"
  case "$1" in
    standardizer|batch)
      local i=0
      while IFS= read -r line; do printf '%s' "$line" > "$dir/command_$i"; i=$((i + 1)); done < fuzz/seeds/commands.txt
      if [ "$1" = batch ]; then cp fuzz/seeds/commands.txt "$dir/all_commands"; fi ;;
    scenario) cp scenarios/*.json "$dir/" ;;
    octomap)
      for s in scenarios/*.json; do
        local name
        name=$(basename "$s" .json)
        "$tools/dlm-map" --scenario "$s" --out "$dir/$name.bt" >/dev/null
        "$tools/dlm-map" --scenario "$s" --out "$dir/$name.ot" >/dev/null
      done ;;
    model_file)
      # The target appends the checksum to inputs whose first byte is odd (fuzz_model_file.cpp):
      # one seed is the file as shipped behind an even byte, one its body behind an odd one.
      { printf '\0'; cat models/dlm.model; } > "$dir/shipped"
      { printf '\1'; head -c -8 models/dlm.model; } > "$dir/shipped_body" ;;
  esac
}

# run <target>: fuzzes one target for $seconds; prints its executions and findings.
run() {
  local t=$1 exe=$bin/fuzz_$1 log=$work/logs/$1.log findings=$work/findings/$1
  [ -x "$exe" ] || { echo "fuzz: no target $exe (see fuzz/CMakeLists.txt)"; return 1; }
  mkdir -p "$findings" "$work/logs"
  seed "$t"
  # Fork mode goes on after a finding, so one crash does not end a long run.
  (cd "$work" && "$exe" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -max_total_time="$seconds" -timeout=20 -rss_limit_mb=3072 -max_len=1048576 \
    -artifact_prefix="$findings/" "$work/corpus/$t" >"$log" 2>&1) || true
  local execs found
  execs=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#')
  found=$(find "$findings" -type f | wc -l)
  echo "fuzz: $t: ${seconds} s, ${execs:-0} executions, $(find "$work/corpus/$t" -type f | wc -l) corpus files, $found findings (log $log)"
  [ "$found" -eq 0 ]
}

status=0
pids=()
for t in "${targets[@]}"; do
  run "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
exit $status
