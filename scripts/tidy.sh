#!/usr/bin/env bash
# clang-tidy over the library, the Python bindings and the Catch2 suite with the checks of .clang-tidy
# (every finding is an error there): configures with clang++-14 into the build dir given (default
# build/tidy) for its compile database, no build needed, then runs run-clang-tidy-14 on every translation
# unit of cpp/src, python/src and tests/cpp (headers via HeaderFilterRegex). Exits nonzero on any finding.
# Needs cmake, ninja, clang++-14, clang-tidy-14, Catch2, and a Python with pybind11 (`python` on PATH,
# e.g. the test command's venv).
#   scripts/tidy.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/tidy}
python=$(command -v python || command -v python3)

# C++17, the standard the library is built with; the bindings need pybind11's CMake package found through
# the same interpreter that will import the module.
cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_STANDARD=17 \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DASMKIN_BUILD_TESTS=ON -DASMKIN_BUILD_PYTHON=ON \
  -DPython_EXECUTABLE="$python" -Dpybind11_DIR="$("$python" -m pybind11 --cmakedir)" >/dev/null

# run-clang-tidy exits 1 when any clang-tidy run fails, which WarningsAsErrors '*' makes every finding do.
# fuzz/ is left out: it is in the compile database only with ASMKIN_BUILD_FUZZERS.
run-clang-tidy-14 -p "$build" -j 2 -quiet 'cpp/src/.*' 'python/src/.*' 'tests/cpp/.*'
