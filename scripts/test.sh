#!/usr/bin/env bash
# The test command (README): installs what a fresh Debian machine lacks, then runs every test: the
# format and lint checks (clang-format, ruff, mypy, clang-tidy), the Catch2 suite through ctest, a C++
# program built against the installed CMake package, the Catch2 suite again under ASan + UBSan, the
# libFuzzer targets for 60 s, pytest (hypothesis's "ci" profile) and the notebooks executed.
# Environment: ASMKIN_VENV (default .venv), ASMKIN_BUILD (default build/test; the sanitizer, fuzz and
# tidy builds go next to it: build/sanitize, build/fuzz, build/tidy).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
venv=${ASMKIN_VENV:-.venv}
build=${ASMKIN_BUILD:-build/test}

# Debian packages: the compiler, Catch2 v2 and Eigen 3.4 (the pip build can do without a system Eigen;
# the C++ package and its tests use this one); Clang 14 for libFuzzer (libclang-rt-14-dev), clang-format
# and clang-tidy.
missing=()
for pkg in g++ catch2 libeigen3-dev clang-14 libclang-rt-14-dev clang-format-14 clang-tidy-14; do
  dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Python: a virtual environment with CMake, Ninja and the package with its test extras.
python3 -m venv "$venv"
# shellcheck disable=SC1091
. "$venv/bin/activate"
# pybind11 too: scripts/tidy.sh configures the bindings outside pip's isolated build.
python -m pip install -q --disable-pip-version-check cmake ninja "pybind11>=2.12"
python -m pip install -q --disable-pip-version-check ".[test]"

# Formatting and lint first: they need no build and fail fast.
scripts/lint.sh

# C++: the Catch2 suite, then install the package and build examples/cpp against the installed copy.
cmake -S . -B "$build" -G Ninja -DASMKIN_BUILD_TESTS=ON -DASMKIN_WARNINGS_AS_ERRORS=ON
cmake --build "$build" --parallel 2
ctest --test-dir "$build" --output-on-failure
rm -rf "$build/prefix" "$build/example"
cmake --install "$build" --prefix "$build/prefix"
cmake -S examples/cpp -B "$build/example" -G Ninja -DCMAKE_PREFIX_PATH="$root/$build/prefix"
cmake --build "$build/example"
"$build/example/asmkin_example"

# The Catch2 suite under ASan + UBSan, the fuzz targets for 60 s, clang-tidy (docs/reliability.md).
parent=$(dirname "$build")
scripts/sanitize.sh "$parent/sanitize"
ASMKIN_FUZZ_BUILD="$parent/fuzz" scripts/fuzz.sh 60
scripts/tidy.sh "$parent/tidy"

# Python tests with hypothesis's "ci" profile (1000 examples a property; fails below 10^4 in all), then every
# notebook executed (nbmake runs each as a test).
ASMKIN_HYPOTHESIS_PROFILE=ci ASMKIN_HYPOTHESIS_MIN_EXAMPLES=10000 python -m pytest tests/python -q
python -m pytest --nbmake notebooks -q
