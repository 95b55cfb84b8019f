#!/usr/bin/env bash
# The test command (README). Installs what a fresh Debian machine lacks for the steps it runs, then runs them:
#   scripts/test.sh          quick, the everyday loop
#   scripts/test.sh --full   CI (.ci/run)
# docs/reliability.md tables the steps of each.
# Prints the wall time of each step at the end. Environment: ASMKIN_VENV (default .venv), ASMKIN_BUILD
# (default build/test; --full builds into build/coverage, build/sanitize, build/fuzz and build/tidy beside it).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
case ${1:-} in
  "") full=0 ;;
  --full) full=1 ;;
  *) echo "usage: scripts/test.sh [--full]" >&2; exit 2 ;;
esac
venv=${ASMKIN_VENV:-.venv}
build=${ASMKIN_BUILD:-build/test}
parent=$(dirname "$build")
# Two compile jobs, as the 2-core machines this runs on allow (ninja would start three); the environment's wins.
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2}

# Each step's wall time and CPU time (user + system of its processes): on a shared machine the first
# depends on the load, the second hardly.
report=("== step times: wall, CPU")
cpu_file=$(mktemp)
trap 'printf "%s\n" "${report[@]}"; rm -f "$cpu_file"' EXIT
cpu_seconds() {  # the CPU seconds of the finished child processes, from `times` written to $cpu_file
  awk 'NR == 2 { for (i = 1; i <= 2; i++) { split($i, t, /[ms]/); n += t[1] * 60 + t[2] } printf "%d", n }' "$cpu_file"
}
step() {  # step <name> <command...>: runs the command (any failure ends the script) and records its times
  local name=$1 start=$SECONDS cpu0
  shift
  echo "== $name"
  times >"$cpu_file"  # in this shell: a subshell's `times` would not count this shell's children
  cpu0=$(cpu_seconds)
  "$@"
  times >"$cpu_file"
  report+=("$(printf '%5d s %5d s  %s' $((SECONDS - start)) $(($(cpu_seconds) - cpu0)) "$name")")
}

# Debian packages: the compiler, Catch2 v2 and Eigen 3.4 (the C++ package and its tests use the system
# Eigen); --full adds Clang 14 for libFuzzer (libclang-rt-14-dev), clang-format and clang-tidy, and Doxygen
# and Chromium for the docs site.
apt_install() {
  local pkg missing=()
  for pkg in "$@"; do dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg"); done
  [ ${#missing[@]} -gt 0 ] || return 0
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}
debs=(g++ catch2 libeigen3-dev)
[ $full = 0 ] || debs+=(clang-14 libclang-rt-14-dev clang-format-14 clang-tidy-14 doxygen chromium)
step "apt packages" apt_install "${debs[@]}"

# Python: a virtual environment with the build requirements of pyproject.toml and CMake and Ninja, so that
# pip builds in our build dir (--no-build-isolation) instead of a throwaway one; the stub group for
# test_stubs.py, --full the dev group (lint, coverage; pip >= 25.1 reads dependency groups) and the docs extra.
pip=(python -m pip install -q --disable-pip-version-check)
python_env() {
  python3 -m venv "$venv"
  # shellcheck disable=SC1091
  . "$venv/bin/activate"
  local reqs
  mapfile -t reqs < <(python -c 'import tomllib; print("\n".join(tomllib.load(open("pyproject.toml", "rb"))["build-system"]["requires"]))')
  local group=stub
  [ $full = 0 ] || group=dev
  "${pip[@]}" "pip>=25.1"
  "${pip[@]}" --group $group "${reqs[@]}" cmake ninja
}
step "python env" python_env
# The activation of the step's function does not outlive it for the steps below.
# shellcheck disable=SC1091
. "$venv/bin/activate"

[ $full = 0 ] || step "lint" scripts/lint.sh

# One CMake build of the library, the Catch2 suite and the Python module: scikit-build-core configures and
# builds $build (its default target includes asmkin_tests) and installs the module into the venv with the
# extras. --full instruments that build for gcov instead of building twice; it goes to its own dir so that
# the quick build's objects stay valid.
extras=test
skbuild=(-Ccmake.define.ASMKIN_BUILD_TESTS=ON -Ccmake.define.ASMKIN_WARNINGS_AS_ERRORS=ON)
cxxflags=()
if [ $full = 1 ]; then
  build=$parent/coverage
  extras=test,docs
  # atomic: the batch kernels count lines from several threads.
  cxxflags=("-DCMAKE_CXX_FLAGS=--coverage -fprofile-update=atomic")
  skbuild+=("-Ccmake.define.CMAKE_CXX_FLAGS=--coverage -fprofile-update=atomic")
  # Counts from an earlier run would add to this one's.
  [ ! -d "$build" ] || find "$build" -name '*.gcda' -delete
fi
step "build" "${pip[@]}" --no-build-isolation -Cbuild-dir="$build" "${skbuild[@]}" ".[$extras]"
step "ctest" ctest --test-dir "$build" --output-on-failure --parallel 2 --no-tests=error

# The C++ package as a consumer gets it. scikit-build-core's configure leaves out the package's install
# rules (SKBUILD); configuring the same dir without SKBUILD adds them back and compiles nothing.
example() {
  cmake -S . -B "$build" -USKBUILD >/dev/null
  rm -rf "$build/prefix" "$build/example"
  cmake --install "$build" --prefix "$build/prefix" >/dev/null
  cmake -S examples/cpp -B "$build/example" -G Ninja -DCMAKE_PREFIX_PATH="$root/$build/prefix" "${cxxflags[@]}" >/dev/null
  cmake --build "$build/example"
  "$build/example/asmkin_example"
}
step "examples/cpp" example

if [ $full = 0 ]; then
  # One pytest-xdist worker per core (both profiles): the suite is single-threaded Python, and halves on 2
  # cores; coverage.py measures the workers as the subprocesses they are.
  step "pytest (quick profile)" env ASMKIN_HYPOTHESIS_PROFILE=quick python -m pytest tests/python -q -n auto
else
  # coverage.py's data beside the build; its settings (subprocesses measured too) are in pyproject.toml.
  export COVERAGE_FILE=$root/$build/.coverage
  rm -f "$COVERAGE_FILE"*
  step "pytest (ci profile, coverage)" env ASMKIN_HYPOTHESIS_PROFILE=ci ASMKIN_HYPOTHESIS_MIN_EXAMPLES=10000 \
    python -m coverage run -m pytest tests/python -q -n auto
fi
step "notebooks" python -m pytest --nbmake notebooks -q -n auto
[ $full = 1 ] || exit 0

step "coverage" scripts/coverage.sh "$build"
# The Catch2 suite under ASan + UBSan, the fuzz targets for 60 s, clang-tidy (docs/reliability.md).
step "sanitizers" scripts/sanitize.sh "$parent/sanitize"
step "fuzz 60 s" env ASMKIN_FUZZ_BUILD="$parent/fuzz" scripts/fuzz.sh 60
step "clang-tidy" scripts/tidy.sh "$parent/tidy"
step "docs" scripts/docs.sh
