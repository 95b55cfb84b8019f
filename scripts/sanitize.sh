#!/usr/bin/env bash
# The Catch2 suite under AddressSanitizer + UndefinedBehaviorSanitizer (docs/reliability.md): configures
# and builds with -DASMKIN_SANITIZE=ON in the build dir given (default build/sanitize), then runs ctest with
# options that turn any report, leaks included, into a failing test. Needs cmake, ninja and g++ (or CXX).
#   scripts/sanitize.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/sanitize}

# RelWithDebInfo: -O2 keeps the suite's run time close to a release build's, -g gives the reports
# file:line stacks.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DASMKIN_BUILD_TESTS=ON -DASMKIN_SANITIZE=ON
cmake --build "$build" --parallel 2

# Every report is fatal; options already in the environment come last and win.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:strict_string_checks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
ctest --test-dir "$build" --output-on-failure --parallel 2
