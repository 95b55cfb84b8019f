"""Shared fixtures and the hypothesis profiles of the asmkin Python tests.

Profiles:
  "ci"       1000 examples per property test, well over 10^4 in total, derandomized: the examples are a
             function of the test and the hypothesis version (pinned in pyproject.toml), so a CI run
             passes or fails on the code alone. CI (scripts/test.sh --full) selects it with
             ASMKIN_HYPOTHESIS_PROFILE=ci; the environment variable CI selects it too.
  "explore"  the same count with fresh random examples each run (pytest --hypothesis-seed=N repeats one),
             for looking for new counterexamples: docs/reliability.md records the runs and what they found.
  "quick"    20 examples per property test, derandomized like "ci": the everyday scripts/test.sh (without
             --full) selects it.
  "default"  60 random examples per property test, for a quick local run.

The examples each property test ran are counted and reported at the end of the run; with
ASMKIN_HYPOTHESIS_MIN_EXAMPLES=<n> (scripts/test.sh --full sets 10000) the run fails if it ran fewer in total.
"""

from __future__ import annotations

import functools
import os
import sys
from collections import Counter
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

sys.path.insert(0, str(Path(__file__).resolve().parent))

import oracles

_THOROUGH = dict(max_examples=1000, deadline=None, print_blob=True, suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("ci", derandomize=True, database=None, **_THOROUGH)
settings.register_profile("explore", **_THOROUGH)
settings.register_profile("quick", max_examples=20, derandomize=True, database=None, deadline=None, print_blob=True)
settings.register_profile("default", max_examples=60, deadline=None)
PROFILE = os.environ.get("ASMKIN_HYPOTHESIS_PROFILE") or ("ci" if os.environ.get("CI") else "default")
settings.load_profile(PROFILE)


# Examples run by each property test, counted by wrapping the function hypothesis calls once per example
# (`test.hypothesis.inner_test`, which hypothesis exposes for wrapping); shrinking runs count too.
_examples: Counter = Counter()


def pytest_collection_modifyitems(items):
    for item in items:
        handle = getattr(getattr(item, "obj", None), "hypothesis", None)
        if handle is None or hasattr(handle.inner_test, "_asmkin_name"):
            continue  # not a property test, or one of its parametrisations already wrapped
        inner, name = handle.inner_test, item.nodeid.split("[")[0]

        @functools.wraps(inner)
        def counted(*args, _inner=inner, _name=name, **kwargs):
            _examples[_name] += 1
            return _inner(*args, **kwargs)

        counted._asmkin_name = name  # type: ignore[attr-defined]
        handle.inner_test = counted


def pytest_terminal_summary(terminalreporter):
    if _examples:
        total = sum(_examples.values())
        terminalreporter.write_line(
            f"hypothesis: {total} examples in {len(_examples)} property tests "
            f"(profile {PROFILE}, fewest {min(_examples.values())})"
        )


def pytest_sessionfinish(session):
    workeroutput = getattr(session.config, "workeroutput", None)
    if workeroutput is not None:  # a pytest-xdist worker: its counts go to the controller (below)
        workeroutput["asmkin_examples"] = dict(_examples)
        return
    minimum = int(os.environ.get("ASMKIN_HYPOTHESIS_MIN_EXAMPLES", "0"))
    total = sum(_examples.values())
    if total < minimum and session.exitstatus == 0:
        session.exitstatus = pytest.ExitCode.TESTS_FAILED
        print(f"\nhypothesis: {total} examples in total, fewer than ASMKIN_HYPOTHESIS_MIN_EXAMPLES = {minimum}")


@pytest.hookimpl(optionalhook=True)  # a hook of pytest-xdist: unknown when it is not loaded
def pytest_testnodedown(node, error):
    """pytest-xdist's controller: the examples of each worker, added up for the summary and the minimum."""
    _examples.update(getattr(node, "workeroutput", {}).get("asmkin_examples", {}))


@pytest.fixture(scope="session")
def mech():
    """A valid locally built Mechanism (see oracles.py), independent of the reference design."""
    return oracles.local_mechanism()


@pytest.fixture(scope="session")
def reference():
    """Mechanism.reference(); the tests using it fail (not skip) if the reference design is invalid."""
    import asmkin

    return asmkin.Mechanism.reference()
