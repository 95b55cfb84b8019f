"""Shared helpers of the bench/ scripts: timing, the machine description, random configurations.

Not a test and not part of the test command; see bench/bench_batch.py and bench/bench_workspace.py.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import time

import numpy as np


def best_and_median(fn, repeat, warmup=1):
    """Wall time [s] of fn(): (best, median) over `repeat` runs after `warmup` untimed ones."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times)


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def cpu_flags():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    return set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return set()


def load_average():
    try:
        return "{:.2f} {:.2f} {:.2f}".format(*os.getloadavg())
    except OSError:
        return "n/a"


def machine_lines():
    import asmkin

    flags = cpu_flags()
    simd = [f for f in ("avx2", "fma", "avx512f") if f in flags]
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:
        usable = os.cpu_count()
    return [
        f"CPU: {cpu_model()}; {os.cpu_count()} logical CPUs ({usable} usable); flags: {', '.join(simd) or 'no AVX2'}",
        f"Python {platform.python_version()}, NumPy {np.__version__}, asmkin {asmkin.__version__}, "
        f"{platform.system()} {platform.release()}",
        f"asmkin batch sin/cos backend: {asmkin._core._simd_backend()} "
        f"(ASMKIN_SIMD={os.environ.get('ASMKIN_SIMD', 'unset')})",
        f"load average at start: {load_average()} (other processes on the machine distort the timings)",
    ]


def random_configurations(m, n, seed=0):
    """n configurations (theta_r, phi, psi, theta_f) uniform inside the joint ranges and roll limits."""
    rng = np.random.default_rng(seed)
    r = m.joint_ranges()
    roll = m.roll_limits
    return (
        rng.uniform(r.rear_pitch.lo, r.rear_pitch.hi, n),
        rng.uniform(r.steer.lo, r.steer.hi, n),
        rng.uniform(roll.lo, roll.hi, n),
        rng.uniform(r.front_pitch.lo, r.front_pitch.hi, n),
    )


def numpy_front_center(chain, theta_r, phi, psi, theta_f):
    """O5 in the rear frame, (n, 3): the closed form of eqs. (2)-(5) (chain.cpp, point_in_rear at p = 0)
    in vectorised NumPy."""
    l1, l2, l3, l4 = chain.l1, chain.l2, chain.l3, chain.l4
    cr, sr = np.cos(theta_r), np.sin(theta_r)
    cf, sf = np.cos(phi), np.sin(phi)
    cp, sp = np.cos(psi), np.sin(psi)
    ct, st = np.cos(theta_f), np.sin(theta_f)
    x3 = l3 + ct * l4
    z4 = -st * l4
    y3 = -sp * z4
    z3 = cp * z4
    x2 = l2 + cf * x3 - sf * y3
    y2 = sf * x3 + cf * y3
    out = np.empty((*np.shape(theta_r), 3))
    out[..., 0] = l1 + cr * x2 + sr * z3
    out[..., 1] = y2
    out[..., 2] = -sr * x2 + cr * z3
    return out


def ns(seconds, count):
    return seconds / count * 1e9


def parser(doc, repeat, repeat_help="timed runs per measurement; the best is reported"):
    """The command line of a bench: the first paragraph of its docstring `doc` as the description (line
    breaks kept), and --repeat (default `repeat`)."""
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=repeat, help=repeat_help)
    return ap


def print_header(title):
    """The title line of a bench's report, then the machine it runs on (machine_lines)."""
    print(f"# {title}")
    for line in machine_lines():
        print(line)


def target_text(ratio, target, *, at_most=False, what=""):
    """'  (target >= 30x: met)' for a ratio against a target it must reach (or, with at_most, stay under);
    `what` names the ratio ("asmkin ", "... faster")."""
    met = ratio <= target if at_most else ratio >= target
    return f"  (target {what}{'<=' if at_most else '>='} {target:.0f}x: {'met' if met else 'MISSED'})"


def timing_row(label, t, base=None, target=None, *, count, unit, width=58, ms=False):
    """Prints one timing row and returns the best time: t = (best, median) [s] of a call over `count` items
    as ns per `unit` (the median in brackets), the best in ms if `ms`, and, given the baseline's best time
    `base`, the ratio base / best (> 1: faster than the baseline), against `target` if one is given."""
    best, med = t
    line = f"  {label:{width}s} {ns(best, count):9.2f} ns/{unit}  [{ns(med, count):8.2f}]"
    if ms:
        line += f"  {best * 1e3:9.1f} ms"
    if base is not None:
        ratio = base / best
        line += f"   {ratio:7.1f}x"
        if target is not None:
            line += target_text(ratio, target)
    print(line)
    return best


def run_json(command, stdin=None):
    """Runs `command` (a Python in a subprocess, fresh memory and imports) and returns the JSON it prints;
    RuntimeError with the last line of its stderr if it fails."""
    out = subprocess.run(command, input=stdin, capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(out.stderr.strip().splitlines()[-1] if out.stderr.strip() else "failed")
    return json.loads(out.stdout)
