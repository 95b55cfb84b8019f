# `pre-commit install` (pre-commit is in the dev group: pip install --group dev) runs these on every commit:
# ruff (check with fixes, then format) and clang-format, the same tools and settings as scripts/lint.sh.
# Local hooks with the installed tools: nothing is downloaded.
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: ruff check --fix --force-exclude
        language: system
        types_or: [python, pyi, jupyter]
        require_serial: true
      - id: ruff-format
        name: ruff format
        entry: ruff format --force-exclude
        language: system
        types_or: [python, pyi, jupyter]
        require_serial: true
      - id: clang-format
        name: clang-format
        entry: clang-format-14 -i
        language: system
        types_or: [c++]
        files: ^(cpp|python/src|tests/cpp|fuzz|examples)/
