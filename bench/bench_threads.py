"""Benchmark of the GIL release in asmkin's batch calls: one Python thread against two Python threads doing
the same work, measured in the same run.

Usage:
    python bench/bench_threads.py                 # default sizes, best of 5
    python bench/bench_threads.py --scale 0.2 --repeat 3

Each entry point is called with threads=1 where it takes threads=, so that asmkin starts no threads of its
own: any parallelism comes from the two Python threads. The serial run makes 2k calls on one thread; the
parallel run makes k calls on each of two threads, started together. The speedup is serial time / parallel
time: about 2 on two idle cores when the call releases the GIL for its C++ work, about 1 when it holds it
(the binding then serialises the threads). The part of a call that runs with the GIL (argument conversion,
broadcasting, building the result) caps the speedup below 2. On a loaded machine the speedup says little,
so each entry point also gets its GIL-free fraction (see gil_free_fraction), next to two references from
the standard library: hashlib.sha256, which releases the GIL, and sorted(), which holds it. The machine,
the load average before and after, and the best and median of --repeat runs are printed, since other
processes on a small machine distort the numbers. This script is not a test: nothing here is run by the
test command.
"""

from __future__ import annotations

import hashlib
import os
import statistics
import sys
import threading
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import asmkin
import asmkin.design
from _common import best_and_median, load_average, parser, print_header, random_configurations

TARGET = 2.0  # two threads on two cores


def run_threads(fn, calls, threads):
    """Wall time [s] of `threads` Python threads each calling fn() `calls` times, started together."""
    start = threading.Barrier(threads + 1)
    errors = []

    def body():
        start.wait()
        try:
            for _ in range(calls):
                fn()
        except BaseException as e:  # reported below: a failing call must not pass for a fast one
            errors.append(e)

    pool = [threading.Thread(target=body) for _ in range(threads)]
    for t in pool:
        t.start()
    start.wait()
    t0 = time.perf_counter()
    for t in pool:
        t.join()
    elapsed = time.perf_counter() - t0
    if errors:
        raise errors[0]
    return elapsed


def gil_free_fraction(fn, seconds=0.3):
    """How far a pure-Python thread gets while fn() is called over and over for `seconds`, relative to how
    far it gets alone in the same time: about 1 when fn releases the GIL, near 0 when it holds it (the
    thread then runs only between calls, when the interpreter hands it the GIL every 5 ms switch
    interval). Unlike the speedup, this needs no idle cores: both runs share whatever the machine gives."""
    count, running = 0, True

    def spin():
        nonlocal count
        while running:
            count += 1

    spinner = threading.Thread(target=spin)
    spinner.start()
    try:
        time.sleep(0.02)
        c0, t0 = count, time.perf_counter()
        time.sleep(seconds)  # the spinner alone: this thread sleeps without the GIL
        alone = (count - c0) / (time.perf_counter() - t0)
        c0, t0 = count, time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            fn()
        during = (count - c0) / (time.perf_counter() - t0)
    finally:
        running = False
        spinner.join()
    return during / alone


def entry_points(m, scale):
    """(label, fn): one batch call each, sized to take some tens of milliseconds on one core."""
    n = max(1000, int(400_000 * scale))
    q = random_configurations(m, n, seed=1)
    lengths = m.cylinder_lengths(q[0], q[1], q[3])
    hydraulic = m.replace(cylinder=asmkin.CylinderSpec(m.cylinder.retracted_length, m.cylinder.stroke, 0.040, 0.022))
    r = m.joint_ranges()
    phi = np.clip(q[1], 0.9 * r.steer.lo, 0.9 * r.steer.hi)
    n_ik = max(20, int(2_000 * scale))
    targets = m.front_center(*(x[:n_ik] for x in q))
    ypr = np.random.default_rng(2).uniform(-0.2, 0.2, (3, n_ik))
    grid = max(8, int(60 * scale ** (1 / 3)))
    mc = max(100, int(20_000 * scale))
    blob = os.urandom(int(32e6 * scale) + 4096)
    values = np.random.default_rng(3).uniform(0, 1, int(1e6 * scale) + 1000).tolist()
    return [
        ("reference: hashlib.sha256 (releases the GIL)", lambda: hashlib.sha256(blob).digest()),
        ("reference: sorted(list) (holds the GIL)", lambda: sorted(values)),
        (f"forward, {n} configurations", lambda: m.forward(*q, threads=1)),
        (f"front_center, {n} configurations", lambda: m.front_center(*q, threads=1)),
        (f"cylinder_lengths, {n} configurations", lambda: m.cylinder_lengths(q[0], q[1], q[3])),
        (f"joint_angles, {n} x 4 lengths", lambda: m.joint_angles(*lengths)),
        (
            f"cylinder_speed (rear pitch), {n}",
            lambda: asmkin.cylinder_speed(hydraulic, asmkin.Cylinder.rear_pitch, q[0], 0.1),
        ),
        (f"turning_radius, {n}", lambda: m.turning_radius(phi)),
        (f"orientation_ik, {n_ik} targets", lambda: m.orientation_ik(yaw=ypr[0], pitch=ypr[1], roll=ypr[2])),
        (f"position_ik, {n_ik // 10} targets", lambda: m.position_ik(targets[: n_ik // 10], unreachable="nearest")),
        (
            f"workspace_bounds, {grid}^3 x 3 roll",
            lambda: m.workspace_bounds(grid, grid, grid, n_roll=3, threads=1, progress=False),
        ),
        (f"monte_carlo_ranges, {mc} samples", lambda: asmkin.design.monte_carlo_ranges(m, 1e-4, samples=mc, threads=1)),
    ]


def main(argv=None):
    ap = parser(__doc__, 5)
    ap.add_argument("--scale", type=float, default=1.0, help="size of each call relative to the default (default 1)")
    ap.add_argument("--calls", type=int, default=4, help="calls per thread in the parallel run (default 4)")
    args = ap.parse_args(argv)

    m = asmkin.Mechanism.reference()
    print_header("asmkin GIL benchmark: one Python thread vs two")
    print(
        f"{args.calls} calls per thread in parallel, {2 * args.calls} on one thread serially; threads=1 inside "
        f"each call; best of {args.repeat} (median in brackets)\n"
    )
    print(
        "speedup: serial / parallel wall time (needs two idle cores to reach ~2x); GIL-free: progress of a "
        "pure-Python thread during one call relative to alone (~1 released, ~0 held; median of --repeat)\n"
    )
    print(f"{'entry point':46s} {'1 thread [s]':>18s} {'2 threads [s]':>18s} {'speedup':>8s} {'GIL-free':>9s}")
    for label, fn in entry_points(m, args.scale):
        serial = best_and_median(lambda: run_threads(fn, 2 * args.calls, 1), args.repeat)
        parallel = best_and_median(lambda: run_threads(fn, args.calls, 2), args.repeat)
        free = statistics.median(gil_free_fraction(fn) for _ in range(args.repeat))
        ratio = serial[0] / parallel[0]
        print(
            f"{label:46s} {serial[0]:8.4f} [{serial[1]:7.4f}] {parallel[0]:8.4f} [{parallel[1]:7.4f}] "
            f"{ratio:7.2f}x {free:9.2f}"
        )
    print(
        f"\ntarget: ~{TARGET:.0f}x on two idle cores for every entry point whose GIL-free fraction is that of "
        "the releasing reference (1 on idle cores; 0.5 when the process has one core's worth of CPU)"
    )
    print(f"\nload average at end: {load_average()}")


if __name__ == "__main__":
    main()
