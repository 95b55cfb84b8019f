#!/usr/bin/env bash
# The libFuzzer targets of fuzz/ for a bounded time (docs/reliability.md): configures with clang++-14
# (-DASMKIN_BUILD_FUZZERS=ON: ASan + UBSan + libFuzzer), builds, and runs each target on a copy of its
# seed corpus fuzz/corpus/<target>/. Exits nonzero on any finding; the input that caused it is kept in
# <build>/artifacts/. Needs cmake, ninja, clang++-14 and libclang-rt-14-dev.
#   scripts/fuzz.sh [seconds]   total fuzzing time, default 60: 3/4 to fuzz_mechanism, 1/4 to fuzz_vector_trig
# Environment: ASMKIN_FUZZ_BUILD (default build/fuzz), CXX (default clang++-14).
set -euo pipefail
cd "$(dirname "$0")/.."
total=${1:-60}
build=$(realpath -m "${ASMKIN_FUZZ_BUILD:-build/fuzz}")

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="${CXX:-clang++-14}" \
  -DASMKIN_BUILD_FUZZERS=ON
cmake --build "$build" --parallel 2 --target fuzz_mechanism fuzz_vector_trig

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
mkdir -p "$build/artifacts"
status=0
for target in fuzz_mechanism fuzz_vector_trig; do
  if [ "$target" = fuzz_mechanism ]; then seconds=$((total * 3 / 4)); else seconds=$((total - total * 3 / 4)); fi
  [ "$seconds" -ge 1 ] || seconds=1
  # New inputs go to the working copy; the committed seeds stay as they are.
  work=$build/corpus/$target
  mkdir -p "$work"
  log=$build/$target.log
  echo "== $target: ${seconds} s"
  # -timeout: an input running 5 s is a hang; -rss_limit_mb: a run above 2 GB is a finding too.
  if "$build/fuzz/$target" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$target-" "$work" "fuzz/corpus/$target" >"$log" 2>&1; then
    result=clean
  else
    result="FINDING (see $log and $build/artifacts/)"
    status=1
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -n 1)
  echo "   ${execs:-?} executions, ${rate:-?} exec/s, ${cov:-cov: ?} edges, ${ft:-ft: ?} features, corpus $(ls "$work" | wc -l) inputs: $result"
  [ "$result" = clean ] || tail -n 40 "$log"
done
exit $status
