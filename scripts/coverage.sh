#!/usr/bin/env bash
# Line coverage, after the tests of a --coverage build have run (scripts/test.sh --full): gcovr over cpp/src
# from the gcov data of the build dir (the Catch2 suite and the Python module under pytest both count),
# coverage.py over python/asmkin from the pytest run ($COVERAGE_FILE, default <build-dir>/.coverage;
# settings in pyproject.toml [tool.coverage]). Prints both per file and exits nonzero if either is below its
# floor, set a couple of points under the measurement of docs/reliability.md. Needs the dev group.
#   scripts/coverage.sh [build-dir]        default build/coverage
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/coverage}
cpp_floor=95
python_floor=97

echo "cpp/src, gcovr (floor ${cpp_floor} %)"
# cpp/src is compiled into the library's objects alone: their gcov data is all there is to read.
python -m gcovr --root . --filter 'cpp/src/' -j 2 --print-summary --fail-under-line "$cpp_floor" "$build/CMakeFiles/asmkin.dir"

echo "python/asmkin, coverage.py (floor ${python_floor} %)"
export COVERAGE_FILE=${COVERAGE_FILE:-$PWD/$build/.coverage}
# One data file per process (pytest and the subprocesses it starts) until combined.
if compgen -G "$COVERAGE_FILE.*" >/dev/null; then python -m coverage combine -q; fi
python -m coverage report --fail-under="$python_floor"
