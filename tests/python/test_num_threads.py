"""The thread count of threads=None (docs/threads.md): set_num_threads / get_num_threads in the process,
ASMKIN_NUM_THREADS through a subprocess (the variable is read once a process), and that the count changes
no result. The refused non-integers are row P-170 of the errors table."""

import os
import subprocess
import sys

import asmkin
import asmkin.design
import numpy as np
import pytest


@pytest.fixture
def automatic():
    """Restores the automatic count after the test, whatever it set."""
    asmkin.set_num_threads(0)
    yield asmkin.get_num_threads()
    asmkin.set_num_threads(0)


def run(code, value):
    env = dict(os.environ)
    env.pop("ASMKIN_NUM_THREADS", None)
    if value is not None:
        env["ASMKIN_NUM_THREADS"] = value
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stdout.split()


def test_set_num_threads_comes_first_and_zero_returns_to_automatic(automatic):
    assert 1 <= automatic <= (len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count())
    asmkin.set_num_threads(3)
    assert asmkin.get_num_threads() == 3
    asmkin.set_num_threads(np.int64(5))
    assert asmkin.get_num_threads() == 5
    asmkin.set_num_threads(0)
    assert asmkin.get_num_threads() == automatic


@pytest.mark.parametrize("bad", [-1, 1025, 10**30])
def test_set_num_threads_refuses_counts_out_of_range(automatic, bad):
    with pytest.raises(ValueError, match=f"n = {bad}: must be 0 \\(automatic\\) to 1024"):
        asmkin.set_num_threads(bad)
    assert asmkin.get_num_threads() == automatic


def test_the_count_changes_no_result(automatic):
    m = asmkin.Mechanism.reference()
    r = m.joint_ranges()
    rng = np.random.default_rng(5)
    n = 3 * (1 << 15) + 17
    q = [x.lo + rng.uniform(0, 1, n) * (x.hi - x.lo) for x in (r.rear_pitch, r.steer, r.front_pitch)]
    results = []
    for count in (1, 3, 0):
        asmkin.set_num_threads(count)
        bounds = m.workspace_bounds(n_steer=9, n_rear=7, n_front=11, n_roll=3)
        mc = asmkin.design.monte_carlo_ranges(m, 2e-4, samples=3000, seed=1)
        results.append(
            (
                m.forward(q[0], q[1], 0.0, q[2]).tobytes(),
                bounds.min.tobytes() + bounds.max.tobytes(),
                mc.dimensions.tobytes(),
            )
        )
    assert results[0] == results[1] == results[2]


CODE = """
import asmkin
print(asmkin.get_num_threads())
asmkin.set_num_threads(5)
print(asmkin.get_num_threads())
asmkin.set_num_threads(0)
print(asmkin.get_num_threads())
"""


def test_environment_variable_sets_the_count():
    assert run(CODE, "3") == ["3", "5", "3"]
    assert run(CODE, "1024") == ["1024", "5", "1024"]


@pytest.mark.parametrize("value", ["", "0"])
def test_environment_variable_empty_or_zero_is_automatic(value):
    automatic = run(CODE, None)
    assert run(CODE, value) == automatic


@pytest.mark.parametrize("value", ["three", "-2", "2.5", "1025"])
def test_malformed_environment_variable_is_an_error_naming_it(value):
    code = f"""
import asmkin
m = asmkin.Mechanism.reference()
for call in (asmkin.get_num_threads, lambda: m.workspace_bounds(n_steer=3, n_rear=3, n_front=3, n_roll=1)):
    try:
        call()
    except ValueError as e:
        assert str(e) == "ASMKIN_NUM_THREADS = '{value}': must be an integer 0 (automatic) to 1024", str(e)
    else:
        raise AssertionError("no error")
m.workspace_bounds(n_steer=3, n_rear=3, n_front=3, n_roll=1, threads=2)  # an explicit count needs no variable
asmkin.set_num_threads(2)
print(asmkin.get_num_threads())
"""
    assert run(code, value) == ["2"]
