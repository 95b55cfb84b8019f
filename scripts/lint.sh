#!/usr/bin/env bash
# Formatting and lint checks that need no build (scripts/test.sh --full runs them first): clang-format for the
# C++ (.clang-format), ruff for the Python and the notebooks (pyproject.toml [tool.ruff]) and mypy for the
# package, its stubs and the examples (pyproject.toml [tool.mypy]). Changes nothing; exits nonzero on any
# finding. To apply the formatting: clang-format-14 -i <files>; ruff format .; ruff check --fix .
# clang-tidy needs a compile database: scripts/tidy.sh. Needs clang-format-14 and the dev group (ruff, mypy:
# pip install --group dev). .pre-commit-config.yaml runs the same formatters on every commit.
set -euo pipefail
cd "$(dirname "$0")/.."

mapfile -t cxx < <(find cpp python/src tests/cpp fuzz examples -name '*.cpp' -o -name '*.hpp' | sort)
echo "clang-format: ${#cxx[@]} files"
clang-format-14 --dry-run --Werror "${cxx[@]}"
echo "ruff check, ruff format --check"
python -m ruff check .
python -m ruff format --check .
echo "mypy"
python -m mypy
