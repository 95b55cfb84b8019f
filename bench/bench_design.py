"""Benchmark of asmkin.design.batch_ranges: designs per second against the Python loop of
``Mechanism(...).joint_ranges()`` over the same designs, measured in the same run.

Usage:
    python bench/bench_design.py                  # 10^5 designs (10^3 for the loop), best of 3
    python bench/bench_design.py --designs 20000 --repeat 5
    python bench/bench_design.py --dask 1000000   # and 10^6 designs on a local Dask cluster (docs/sweeps.md)

The designs are the reference design's twelve pin dimensions perturbed by up to ±1 mm (the rows of a
design sweep, every one valid). The loop builds each design with Mechanism(...), as a user without the batch
call would, and reads its joint_ranges(); batch_ranges runs the same evaluation in C++ on one thread and on
two. The results are checked equal bit for bit before anything is
timed. This script is not a test: nothing here is run by the test command.
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import asmkin
from _common import best_and_median, parser, print_header, timing_row
from asmkin import design


def sweep(m, n, seed=0):
    """n designs: the pins of `m` each moved uniformly by up to ±1 mm."""
    rng = np.random.default_rng(seed)
    return design.pin_dimensions(m) + rng.uniform(-1e-3, 1e-3, (n, 12))


def loop(m, dims):
    """The joint ranges of each row, one Mechanism(...) at a time, as (n, 2, 3) lo and hi."""
    out = np.empty((len(dims), 2, 3))
    for i, row in enumerate(dims):
        steer, rear, front = (
            asmkin.SteerGeometry(*row[:4]),
            asmkin.RearPitchGeometry(*row[4:9]),
            asmkin.FrontPitchGeometry(*row[9:]),
        )
        r = asmkin.Mechanism(m.chain, steer, rear, front, m.cylinder, m.roll_limits).joint_ranges()
        out[i] = [[r.steer.lo, r.rear_pitch.lo, r.front_pitch.lo], [r.steer.hi, r.rear_pitch.hi, r.front_pitch.hi]]
    return out


def chunk_ranges(chunk, base):
    """One Dask task: the ranges of a chunk of designs, on one thread (the worker process is the unit)."""
    return design.batch_ranges(chunk, base, invalid="nan", threads=1)


def dask_sweep(m, dims, chunks):
    """Wall time [s] of the docs/sweeps.md sweep on a LocalCluster of two worker processes (the designs sent
    from here in `chunks` chunks, the results gathered and joined), after checking it equals one process."""
    from dask.distributed import Client, LocalCluster

    with (
        LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as cluster,
        Client(cluster) as client,
    ):
        t0 = time.perf_counter()
        base = client.scatter(m, broadcast=True)
        futures = client.map(chunk_ranges, np.array_split(dims, chunks), base=base)
        swept = design.BatchRanges.concatenate(client.gather(futures))
        elapsed = time.perf_counter() - t0
    assert swept == design.batch_ranges(dims, m, invalid="nan"), "the Dask sweep differs from one process"
    return elapsed


def main():
    ap = parser(__doc__, 3)
    ap.add_argument("--designs", type=int, default=100_000, help="designs per batch_ranges call")
    ap.add_argument("--loop-designs", type=int, default=1000, help="designs of the Python loop")
    ap.add_argument(
        "--dask",
        type=int,
        default=0,
        metavar="N",
        help="also sweep N designs on a local Dask cluster of two worker processes, in 40 chunks",
    )
    args = ap.parse_args()
    print_header("asmkin.design.batch_ranges: designs per second")
    m = asmkin.Mechanism.reference()
    dims = sweep(m, args.designs)
    few = dims[: args.loop_designs]
    ref = loop(m, few)
    got = design.batch_ranges(few, m)
    assert np.array_equal(ref[:, 0], got.lo) and np.array_equal(ref[:, 1], got.hi), "not bit for bit"
    print(f"designs: {args.designs} (loop: {len(few)}); threads by default: {asmkin.get_num_threads()}")
    base = timing_row(
        "Python loop of Mechanism(...).joint_ranges()",
        best_and_median(lambda: loop(m, few), args.repeat),
        count=len(few),
        unit="design",
    )
    for threads in (1, 2):
        label = f"batch_ranges, threads={threads}"
        t = best_and_median(lambda threads=threads: design.batch_ranges(dims, m, threads=threads), args.repeat)
        # The loop's time scaled to as many designs, so that the ratio compares designs per second.
        timing_row(label, t, base * args.designs / len(few), count=args.designs, unit="design")
        print(f"  {'':58s} {args.designs / t[0]:12.0f} designs/s (loop: {len(few) / base:.0f} designs/s)")
    if args.dask:
        big = sweep(m, args.dask, seed=1)
        for threads in (1, 2):
            t0 = time.perf_counter()
            design.batch_ranges(big, m, invalid="nan", threads=threads)
            print(f"  {args.dask} designs, one process, threads={threads}: {time.perf_counter() - t0:.3f} s")
        print(f"  {args.dask} designs, Dask, two worker processes, 40 chunks: {dask_sweep(m, big, 40):.3f} s")


if __name__ == "__main__":
    main()
