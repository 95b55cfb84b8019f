"""A design sweep on dask.distributed (docs/sweeps.md): a LocalCluster of two worker processes, started once
for the module (it takes seconds), the designs split into chunks, each chunk's batch_ranges run on a worker
and gathered. The result must be identical to the single-process call; a Mechanism and the result types
must survive the trip to another process and back."""

import time

import numpy as np
import oracles
import pytest
from asmkin import design

distributed = pytest.importorskip("distributed")

M = oracles.local_mechanism()


@pytest.fixture(scope="module")
def client():
    with (
        distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as cluster,
        distributed.Client(cluster) as c,
    ):
        yield c


def test_a_sweep_on_two_worker_processes_is_identical_to_one_process(client):
    rng = np.random.default_rng(7)
    dims = design.pin_dimensions(M) + rng.uniform(-2e-2, 2e-2, (20_000, 12))  # a third invalid: NaN rows travel too
    t0 = time.perf_counter()
    one = design.batch_ranges(dims, M, invalid="nan", threads=1)
    t1 = time.perf_counter()
    # The docs' code (docs/sweeps.md): scatter the base once, map the chunks, gather, join. A local function
    # travels to the workers by value (cloudpickle), as a function of a script's __main__ does.

    def sweep(chunk, base):
        return design.batch_ranges(chunk, base, invalid="nan", threads=1)

    futures = client.map(sweep, np.array_split(dims, 8), base=client.scatter(M, broadcast=True))
    parts = client.gather(futures)
    t2 = time.perf_counter()
    swept = design.BatchRanges.concatenate(parts)
    assert swept == one
    assert np.array_equal(swept.lo, one.lo, equal_nan=True) and np.array_equal(swept.status, one.status)
    # For the report (pytest -s): one process against two workers, scatter and transfers included.
    print(f"\n20000 designs: one process {t1 - t0:.3f} s, two Dask workers {t2 - t1:.3f} s")


def test_values_and_results_survive_the_trip_to_a_worker(client):
    ranges = design.batch_ranges(design.pin_dimensions(M)[None], M)

    def round_trip(m, r):
        # On the worker: the unpickled values work, and go back pickled once more.
        return m, m.joint_ranges(), r, r.joint("steer"), m.workspace_bounds(3, 3, 3, n_roll=2)

    m, jr, r, steer, bounds = client.submit(round_trip, M, ranges).result()
    assert m == M and jr == M.joint_ranges() and r == ranges and steer == ranges.steer
    assert bounds == M.workspace_bounds(3, 3, 3, n_roll=2)
