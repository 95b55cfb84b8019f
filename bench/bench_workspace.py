"""Benchmark of asmkin's workspace grid (Mechanism.workspace) and voxel streaming (Mechanism.workspace_voxels)
against NumPy baselines measured in the same run.

Usage:
    python bench/bench_workspace.py                        # grid of 10^7 points, voxels over 10^9 samples
    python bench/bench_workspace.py --grid 250 200 200 --voxel-n 1000 1000 1000 --resolution 0.01
    python bench/bench_workspace.py --repeat 3 --no-voxels

Prints ns per grid point and ratios (baseline time / asmkin time, > 1 means asmkin is faster) for:
  * the NumPy closed form of O5 over an np.meshgrid of the same four axes (asmkin's own axes, so the
    same points), the NumPy allocate-and-fill floor (np.empty((N, 3)) + fill), and asmkin's workspace into
    a new array (with and without the joints columns) and into out=, on 1 and 2 threads;
  * voxel occupancy streamed over 10^9 samples: wall time and peak resident memory (each run in a fresh
    subprocess, so that the peak is that run's: VmHWM from /proc/self/status, else
    resource.getrusage's ru_maxrss, which on Linux survives exec and so would also count the parent's
    peak), on 1 and 2 threads, against a subprocess that only imports asmkin and NumPy.
The machine and the load average are printed first; other processes distort the timings. Not a test:
nothing here is run by the test command.
"""

from __future__ import annotations

import functools
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import asmkin
from _common import best_and_median, load_average, ns, numpy_front_center, parser, print_header, run_json, timing_row


def numpy_grid(chain, axes):
    """O5 over the full grid (n_rear, n_steer, n_roll, n_front) in chain order, (N, 3), in NumPy."""
    grids = np.meshgrid(axes["theta_r"], axes["phi"], axes["psi"], axes["theta_f"], indexing="ij")
    return numpy_front_center(chain, *grids).reshape(-1, 3)


VOXELS = r"""
import json, resource, sys, time
import numpy as np
import asmkin
res, ns_, nr, nf, nroll, threads = json.loads(sys.argv[1])
m = asmkin.Mechanism.reference()
r = {}
if res > 0:
    t0 = time.perf_counter()
    v = m.workspace_voxels(res, n_steer=ns_, n_rear=nr, n_front=nf, n_roll=nroll, threads=threads, progress=False)
    r["seconds"] = time.perf_counter() - t0
    r["samples"] = int(v.bounds.count)
    r["occupied"] = int(v.occupied_count)
    r["volume"] = float(v.occupied_volume)
    r["shape"] = [int(x) for x in v.shape]
# VmHWM: the peak of this process's own memory (ru_maxrss survives exec, so it would report the
# parent's peak if that was larger).
try:
    with open("/proc/self/status") as f:
        r["maxrss_kib"] = next(int(l.split()[1]) for l in f if l.startswith("VmHWM:"))
    r["rss_source"] = "VmHWM"
except (OSError, StopIteration):
    r["maxrss_kib"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    r["rss_source"] = "ru_maxrss"
print(json.dumps(r))
"""


def voxels_subprocess(resolution, n, threads):
    return run_json([sys.executable, "-c", VOXELS, json.dumps([resolution, *n, threads])])


def main(argv=None):
    ap = parser(__doc__, 5, "timed runs per grid measurement; the best is reported")
    ap.add_argument(
        "--grid",
        type=int,
        nargs=3,
        default=(250, 200, 200),
        metavar=("N_STEER", "N_REAR", "N_FRONT"),
        help="grid samples (default 250 200 200: 10^7 points, n_roll=1)",
    )
    ap.add_argument(
        "--voxel-n",
        type=int,
        nargs=4,
        default=(178, 178, 178, 178),
        metavar=("N_STEER", "N_REAR", "N_FRONT", "N_ROLL"),
        help="voxel samples (default 178^4 = 1.0e9)",
    )
    ap.add_argument("--resolution", type=float, default=0.01, help="voxel edge [m] (default 0.01)")
    ap.add_argument("--no-voxels", action="store_true", help="skip the voxel streaming part")
    args = ap.parse_args(argv)

    m = asmkin.Mechanism.reference()
    if not hasattr(m, "workspace"):
        print("asmkin has no Mechanism.workspace in this build; nothing to measure")
        return
    n_steer, n_rear, n_front = args.grid
    N = n_steer * n_rear * n_front
    repeat = args.repeat
    print_header("asmkin workspace benchmark")
    show = functools.partial(timing_row, count=N, unit="point", width=60, ms=True)

    print(
        f"\n## Grid: n_steer={n_steer}, n_rear={n_rear}, n_front={n_front}, n_roll=1, by='angle': N = {N:.3g} points,"
        f" best of {repeat} [median]"
    )
    w = m.workspace(n_steer, n_rear, n_front, by="angle", joints=False, progress=False)
    ref = numpy_grid(m.chain, w.axes)
    print(f"  max |asmkin - NumPy| = {np.abs(w.points - ref).max():.1e} m")
    del ref, w
    axes = m.workspace(n_steer, n_rear, n_front, by="angle", joints=False, progress=False).axes
    base = show(
        "NumPy closed form over np.meshgrid of the axes",
        best_and_median(lambda: numpy_grid(m.chain, axes), max(2, repeat // 2)),
    )
    show(
        "NumPy np.empty((N, 3)) + fill (allocate-and-fill floor)",
        best_and_median(lambda: np.empty((N, 3)).fill(1.0), repeat),
    )
    out = np.empty((N, 3))
    show("NumPy fill of an existing (N, 3) array (write floor)", best_and_median(lambda: out.fill(1.0), repeat))
    for t in (1, 2, None):
        label = f"threads={t}" if t else "threads=None"
        kw = dict(by="angle", threads=t, progress=False)
        show(
            f"asmkin workspace, new arrays (points + joints), {label}",
            best_and_median(lambda: m.workspace(n_steer, n_rear, n_front, **kw), repeat),
            base,
        )
        show(
            f"asmkin workspace, new array (points, joints=False), {label}",
            best_and_median(lambda: m.workspace(n_steer, n_rear, n_front, joints=False, **kw), repeat),
            base,
        )
        show(
            f"asmkin workspace, out= (points, joints=False), {label}",
            best_and_median(lambda: m.workspace(n_steer, n_rear, n_front, joints=False, out=out, **kw), repeat),
            base,
        )

    if not args.no_voxels:
        nv = args.voxel_n
        total = int(np.prod(nv))
        print(
            f"\n## Voxels: resolution {args.resolution} m over n_steer, n_rear, n_front, n_roll = {tuple(nv)}: "
            f"{total:.3g} samples, streamed; each run in a fresh process"
        )
        idle = voxels_subprocess(0, nv, 1)
        print(
            f"  {'import asmkin + numpy only':40s} peak RSS {idle['maxrss_kib'] / 1024:8.1f} MiB ({idle['rss_source']})"
        )
        for t in (1, 2):
            try:
                r = voxels_subprocess(args.resolution, nv, t)
            except RuntimeError as e:
                print(f"  threads={t}: failed: {e}")
                continue
            print(
                f"  {f'workspace_voxels, threads={t}':40s} peak RSS {r['maxrss_kib'] / 1024:8.1f} MiB   wall "
                f"{r['seconds']:7.2f} s   {ns(r['seconds'], r['samples']):6.2f} ns/sample   voxels {r['shape']}, "
                f"{r['occupied']} occupied, {r['volume']:.4f} m^3"
            )
    print(f"\nload average at end: {load_average()}")


if __name__ == "__main__":
    main()
