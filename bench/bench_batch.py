"""Benchmark of asmkin's batch kernels (Mechanism.front_center, Mechanism.forward, Mechanism.jacobian) against NumPy baselines
measured in the same run, and against peer libraries where they install.

Usage:
    python bench/bench_batch.py                  # 10^6 random configurations, peers included
    python bench/bench_batch.py --n 200000 --repeat 5 --no-peers
    python bench/bench_batch.py --peer-n 5000    # configurations per peer (they are called one at a time)

Prints ns per configuration and ratios (baseline time / asmkin time, so > 1 means asmkin is faster):
  * NumPy closed form of front_center (the same expressions as chain.cpp in vectorised NumPy) against
    asmkin's front_center into a new array and into out=, on 1 and 2 threads;
  * a NumPy 4x4 chain (Rot/Trans stacks of eqs. (2)-(5) and np.matmul) against asmkin's forward;
  * asmkin's jacobian (wrt='angles' and 'lengths') against asmkin's forward in the same run (issue 12:
    at most 3x forward);
  * NumPy allocate-and-fill (np.empty + fill of the result's size), the floor for any call that returns a
    new array: what memory costs here, not arithmetic;
  * the first call in a fresh process (first touch of freshly mapped pages);
  * peers, each modelling the same chain (rear pose identity; joints Ry(theta_r) after Trans(l1),
    Rz(phi) after Trans(l2), Rx(psi) after Trans(l3), Ry(theta_f) then Trans(l4), eqs. (2)-(5)):
    Pinocchio (pip install pin), Robotics Toolbox for Python (pip install roboticstoolbox-python) and
    PyKDL (apt-get install python3-pykdl; run with /usr/bin/python3 in a subprocess). A peer that does
    not import is reported as such.
Timings are the best of --repeat runs (the median is printed too); the machine, the SIMD path of asmkin
(asmkin._core._simd_backend(), see docs/performance.md) and the load average are printed first, since
other processes on a small machine distort the numbers. This script is not a test: nothing here is run
by the test command.
"""

from __future__ import annotations

import functools
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import asmkin
from _common import (
    best_and_median,
    load_average,
    ns,
    numpy_front_center,
    parser,
    print_header,
    random_configurations,
    run_json,
    timing_row,
)

TARGET_FRONT_CENTER = 20.0  # × the NumPy closed form (the requirement)
TARGET_FORWARD = 30.0  # × the NumPy 4×4 chain
TARGET_JACOBIAN = 3.0  # jacobian at most 3× forward, measured in the same run (issue 12)


# ---- the NumPy 4x4 chain ------------------------------------------------------------------------------


def _rot_stack(axis, angle):
    n = angle.shape[0]
    c, s = np.cos(angle), np.sin(angle)
    T = np.zeros((n, 4, 4))
    T[:, 3, 3] = 1.0
    i, j = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}[axis]
    k = 3 - i - j
    T[:, k, k] = 1.0
    T[:, i, i] = c
    T[:, j, j] = c
    T[:, i, j] = -s
    T[:, j, i] = s
    return T


def _trans_stack(x, n):
    T = np.zeros((n, 4, 4))
    T[:, 0, 0] = T[:, 1, 1] = T[:, 2, 2] = T[:, 3, 3] = 1.0
    T[:, 0, 3] = x
    return T


def numpy_forward(chain, theta_r, phi, psi, theta_f):
    """¹T₅ (n, 4, 4) as the product of eqs. (2)-(5), each factor a stack of Rot/Trans, with np.matmul."""
    n = theta_r.shape[0]
    T12 = _trans_stack(chain.l1, n) @ _rot_stack("y", theta_r)
    T23 = _trans_stack(chain.l2, n) @ _rot_stack("z", phi)
    T34 = _trans_stack(chain.l3, n) @ _rot_stack("x", psi)
    T45 = _rot_stack("y", theta_f) @ _trans_stack(chain.l4, n)
    return T12 @ T23 @ T34 @ T45


# ---- first touch in a fresh process -------------------------------------------------------------------

FRESH = r"""
import json, sys, time
import numpy as np
import asmkin
n = int(sys.argv[1])
m = asmkin.Mechanism.reference()
rng = np.random.default_rng(0)
q = [rng.uniform(-0.2, 0.2, n) for _ in range(4)]
m.front_center(*(x[:100] for x in q)); m.forward(*(x[:100] for x in q))  # warm up, small
keep = []
def once(f):
    t0 = time.perf_counter(); keep.append(f()); return time.perf_counter() - t0
r = {}
r["fill_fresh"] = once(lambda: np.full((n, 3), 1.0))
r["asmkin_fresh"] = once(lambda: m.front_center(*q))
keep.clear()
r["asmkin_second"] = min(once(lambda: m.front_center(*q)) for _ in range(3))
keep.clear()
r["fill44_fresh"] = once(lambda: np.full((n, 4, 4), 1.0))
r["forward_fresh"] = once(lambda: m.forward(*q))
print(json.dumps(r))
"""


# ---- peers --------------------------------------------------------------------------------------------


def peer_pinocchio(chain, Q):
    import pinocchio as pin

    l1, l2, l3, l4 = chain.l1, chain.l2, chain.l3, chain.l4
    model = pin.Model()
    I3 = np.eye(3)
    j1 = model.addJoint(0, pin.JointModelRY(), pin.SE3(I3, np.array([l1, 0.0, 0.0])), "theta_r")
    j2 = model.addJoint(j1, pin.JointModelRZ(), pin.SE3(I3, np.array([l2, 0.0, 0.0])), "phi")
    j3 = model.addJoint(j2, pin.JointModelRX(), pin.SE3(I3, np.array([l3, 0.0, 0.0])), "psi")
    j4 = model.addJoint(j3, pin.JointModelRY(), pin.SE3.Identity(), "theta_f")
    o5 = pin.SE3(I3, np.array([l4, 0.0, 0.0]))
    data = model.createData()

    def front_center():
        out = np.empty((Q.shape[0], 3))
        for i, q in enumerate(Q):
            pin.forwardKinematics(model, data, q)
            out[i] = data.oMi[j4].act(o5).translation
        return out

    def forward():
        out = np.empty((Q.shape[0], 4, 4))
        for i, q in enumerate(Q):
            pin.forwardKinematics(model, data, q)
            out[i] = (data.oMi[j4] * o5).homogeneous
        return out

    return f"pinocchio {pin.__version__}", front_center, forward


def peer_rtb(chain, Q):
    import roboticstoolbox as rtb

    ET = rtb.ET
    ets = ET.tx(chain.l1) * ET.Ry() * ET.tx(chain.l2) * ET.Rz() * ET.tx(chain.l3) * ET.Rx() * ET.Ry() * ET.tx(chain.l4)

    def forward():
        out = np.empty((Q.shape[0], 4, 4))
        for i, q in enumerate(Q):
            out[i] = ets.eval(q)
        return out

    def front_center():
        out = np.empty((Q.shape[0], 3))
        for i, q in enumerate(Q):
            out[i] = ets.eval(q)[:3, 3]
        return out

    return f"roboticstoolbox-python {rtb.__version__} (ETS.eval)", front_center, forward


PYKDL = r"""
import json, sys, time
import PyKDL as kdl
l1, l2, l3, l4, repeat = json.loads(sys.argv[1])
Q = json.loads(sys.stdin.read())
J = kdl.Joint
chain = kdl.Chain()
chain.addSegment(kdl.Segment(J(J.Fixed) if hasattr(J, "Fixed") else J(getattr(J, "None")), kdl.Frame(kdl.Vector(l1, 0, 0))))
chain.addSegment(kdl.Segment(J(J.RotY), kdl.Frame(kdl.Vector(l2, 0, 0))))
chain.addSegment(kdl.Segment(J(J.RotZ), kdl.Frame(kdl.Vector(l3, 0, 0))))
chain.addSegment(kdl.Segment(J(J.RotX), kdl.Frame()))
chain.addSegment(kdl.Segment(J(J.RotY), kdl.Frame(kdl.Vector(l4, 0, 0))))
fk = kdl.ChainFkSolverPos_recursive(chain)
qs = []
for q in Q:
    a = kdl.JntArray(4)
    for k in range(4):
        a[k] = q[k]
    qs.append(a)
f = kdl.Frame()
def front_center():
    out = []
    for a in qs:
        fk.JntToCart(a, f)
        p = f.p
        out.append((p[0], p[1], p[2]))
    return out
def forward():
    out = []
    for a in qs:
        fk.JntToCart(a, f)
        M, p = f.M, f.p
        out.append([[M[r, 0], M[r, 1], M[r, 2], p[r]] for r in range(3)] + [[0.0, 0.0, 0.0, 1.0]])
    return out
res = {}
for name, fn in (("front_center", front_center), ("forward", forward)):
    best = 1e9
    for _ in range(repeat):
        t0 = time.perf_counter(); r = fn(); best = min(best, time.perf_counter() - t0)
    res[name] = best
    res[name + "_first"] = r[:50]
print(json.dumps(res))
"""


def peer_pykdl(chain, Q, repeat):
    python = "/usr/bin/python3"
    if not os.path.exists(python):
        raise RuntimeError("no /usr/bin/python3 (PyKDL comes from Debian's python3-pykdl)")
    args = json.dumps([chain.l1, chain.l2, chain.l3, chain.l4, repeat])
    return run_json([python, "-c", PYKDL, args], stdin=json.dumps(Q.tolist()))


def run_peers(m, n, repeat, asmkin_fc_ns, asmkin_fwd_ns):
    chain = m.chain
    q = random_configurations(m, n, seed=3)
    Q = np.stack(q, axis=1)
    ref_fc = m.front_center(*q)
    ref_T = m.forward(*q)
    print(f"\n## Peers ({n} configurations each, called one configuration at a time from Python: their API)")
    print(
        f"asmkin batch (threads=None, new array) for comparison: front_center {asmkin_fc_ns:.2f} ns, "
        f"forward {asmkin_fwd_ns:.2f} ns per configuration"
    )
    print(
        f"{'peer':52s} {'front_center ns':>16s} {'x asmkin':>9s} {'forward ns':>11s} {'x asmkin':>9s}  max |diff| vs asmkin"
    )

    def in_process(make):  # (name, front_center time, forward time, their results)
        name, fc, fwd = make(chain, Q)
        return name, best_and_median(fc, repeat)[0], best_and_median(fwd, repeat)[0], fc(), fwd()

    def pykdl():  # the same, from the subprocess: its results for the first configurations only
        r = peer_pykdl(chain, Q, repeat)
        name = "PyKDL (Debian python3-pykdl, /usr/bin/python3)"
        return name, r["front_center"], r["forward"], r["front_center_first"], r["forward_first"]

    peers = (
        ("Pinocchio", lambda: in_process(peer_pinocchio)),
        ("Robotics Toolbox", lambda: in_process(peer_rtb)),
        ("PyKDL", pykdl),
    )
    for label, measure in peers:
        try:
            name, t_fc, t_fwd, fc, fwd = measure()
            k = len(fc)
            diff = max(np.abs(np.asarray(fc) - ref_fc[:k]).max(), np.abs(np.asarray(fwd) - ref_T[:k]).max())
            a, b = ns(t_fc, n), ns(t_fwd, n)
            print(f"{name:52s} {a:16.1f} {a / asmkin_fc_ns:9.0f} {b:11.1f} {b / asmkin_fwd_ns:9.0f}  {diff:.1e}")
        except Exception as e:  # report, never hide, a peer that does not install or import
            print(f"{label:52s} not available: {type(e).__name__}: {e}")


# ---- main ---------------------------------------------------------------------------------------------


def main(argv=None):
    ap = parser(__doc__, 7)
    ap.add_argument("--n", type=int, default=10**6, help="configurations per batch (default 10^6)")
    ap.add_argument("--peer-n", type=int, default=20000, help="configurations per peer measurement")
    ap.add_argument("--no-peers", action="store_true", help="skip the peer libraries")
    args = ap.parse_args(argv)

    n, repeat = args.n, args.repeat
    m = asmkin.Mechanism.reference()
    print_header("asmkin batch benchmark")
    print(f"n = {n} random configurations inside the joint ranges; best of {repeat} (median in brackets)")

    q = random_configurations(m, n)
    chain = m.chain
    threads_avail = os.cpu_count() or 1
    thread_counts = [1] + ([2] if threads_avail >= 2 else [])

    show = functools.partial(timing_row, count=n, unit="config")

    def batch_rows(name, method, out, baseline, target, extra, unit):
        """The NumPy baseline (label, function of (chain, *q), repeats), the floors for a result of out's
        shape, asmkin's method into a new array and into out at each thread count, one more asmkin row
        (label, function of out), and asmkin's largest difference from NumPy in `unit`; returns the best
        time at the default thread count."""
        baseline_label, numpy_method, baseline_repeat = baseline
        reference = show(baseline_label, best_and_median(lambda: numpy_method(chain, *q), baseline_repeat))
        shape = "(n, " + ", ".join(str(k) for k in out.shape[1:]) + ")"
        show(
            f"NumPy np.empty({shape}) + fill (allocate-and-fill floor)",
            best_and_median(lambda: np.empty(out.shape).fill(1.0), repeat),
        )
        show(f"NumPy fill of an existing {shape} array (write floor)", best_and_median(lambda: out.fill(1.0), repeat))
        default = None
        for t in [*thread_counts, None]:
            label = f"threads={t}" if t else "threads=None (default)"
            b = show(
                f"asmkin {name}, new array, {label}",
                best_and_median(lambda: method(*q, threads=t), repeat),
                reference,
                target,
            )
            if t is None:
                default = b
            show(
                f"asmkin {name}, out=, {label}",
                best_and_median(lambda: method(*q, out=out, threads=t), repeat),
                reference,
                target,
            )
        extra_label, extra_method = extra
        show(extra_label, best_and_median(lambda: extra_method(out), repeat), reference)
        diff = np.abs(method(*q) - numpy_method(chain, *q)).max()
        print(f"  max |asmkin - NumPy| = {diff:.1e}{unit}")
        return default

    # front_center -------------------------------------------------------------------------------------
    print(f"\n## front_center: O5 of {n:.0e} random configurations, (n, 3) float64")
    fc_default = batch_rows(
        "front_center",
        m.front_center,
        np.empty((n, 3)),
        ("NumPy closed form (vectorised, chain.cpp's expressions)", numpy_front_center, repeat),
        TARGET_FRONT_CENTER,
        ("asmkin front_center, out=, limits='ignore'", lambda out: m.front_center(*q, limits="ignore", out=out)),
        " m",
    )

    # forward ------------------------------------------------------------------------------------------
    print(f"\n## forward: ⁰T₅ of {n:.0e} random configurations, (n, 4, 4) float64")
    pose = np.random.default_rng(7).uniform(-1.0, 1.0, (n, 6))
    fwd_default = batch_rows(
        "forward",
        m.forward,
        np.empty((n, 4, 4)),
        ("NumPy 4x4 chain (Rot/Trans stacks, np.matmul)", numpy_forward, max(2, repeat // 3)),
        TARGET_FORWARD,
        ("asmkin forward with rear_pose (n, 6), out=", lambda out: m.forward(*q, rear_pose=pose, out=out)),
        "",
    )

    # jacobian -----------------------------------------------------------------------------------------
    print(f"\n## jacobian: the 6x4 Jacobian of {n:.0e} random configurations, (n, 6, 4) float64, against forward")
    jac_out, fwd_out = np.empty((n, 6, 4)), np.empty((n, 4, 4))
    for t in (1, None):
        label = f"threads={t}" if t else "threads=None (default)"
        fwd = best_and_median(lambda: m.forward(*q, out=fwd_out, threads=t), repeat)
        for wrt in ("angles", "lengths"):
            jac = best_and_median(lambda: m.jacobian(*q, wrt=wrt, out=jac_out, threads=t), repeat)
            ratio = jac[0] / fwd[0]
            verdict = "meets" if ratio <= TARGET_JACOBIAN else "MISSES"
            print(
                f"  asmkin jacobian wrt={wrt!r}, out=, {label}: {ns(jac[0], n):8.2f} ns/config, forward "
                f"{ns(fwd[0], n):8.2f} ns/config: {ratio:.2f}x forward ({verdict} the <= {TARGET_JACOBIAN:.0f}x target)"
            )

    # first touch ---------------------------------------------------------------------------------------
    print("\n## First call in a fresh process (pages mapped for the first time)")
    try:
        r = run_json([sys.executable, "-c", FRESH, str(n)])
    except RuntimeError as e:
        print(f"  failed: {e}")
    else:
        print(f"  np.full((n, 3)) fresh             {ns(r['fill_fresh'], n):8.2f} ns/config")
        print(f"  asmkin front_center, first call   {ns(r['asmkin_fresh'], n):8.2f} ns/config")
        print(f"  asmkin front_center, pages reused {ns(r['asmkin_second'], n):8.2f} ns/config")
        print(f"  np.full((n, 4, 4)) fresh          {ns(r['fill44_fresh'], n):8.2f} ns/config")
        print(f"  asmkin forward, first call        {ns(r['forward_fresh'], n):8.2f} ns/config")

    if not args.no_peers:
        run_peers(m, args.peer_n, max(2, repeat // 2), ns(fc_default, n), ns(fwd_default, n))
    print(f"\nload average at end: {load_average()}")


if __name__ == "__main__":
    main()
