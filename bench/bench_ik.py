"""Benchmark of asmkin's inverse kinematics (Mechanism.orientation_ik, Mechanism.position_ik) against asmkin's
forward in the same run, and against the numeric solvers a user would pick instead (issue 12).

Usage:
    python bench/bench_ik.py                          # forward on 10^5 configurations, 2000 IK targets, peers
    python bench/bench_ik.py --ik-n 100000 --repeat 3 # the IK on as many targets as forward (a fast IK)
    python bench/bench_ik.py --n 20000 --ik-n 200 --peer-n 50 --repeat 1 --json ik.json
    pip install -r bench/requirements.txt             # the peers (not dependencies of asmkin)

Targets come from random configurations q inside the joint ranges and roll limits of Mechanism.reference(),
so every target is reachable: the orientation targets are the rotations ¹R₅ of forward(q), the position
targets the points O5 = front_center(q). Prints, per target:
  * asmkin forward on --n configurations (the baseline of the same run), threads=1 and the default;
  * asmkin orientation_ik (policy 'max_margin', the default) and position_ik on --ik-n targets, in µs and as
    a multiple of forward (issue 12: orientation at most 30x, position at most 300x), with the largest
    residual recomputed from the solution's joints through forward / front_center (must be <= 1e-9: rad,
    the angle of ¹R₅(q)ᵀ R; m, the distance |O5(q) - p|) and the share of targets reported reachable;
  * where orientation_ik / position_ik take threads=, threads=1 against the default thread count, and
    whether the two give the same bits;
  * peers on the first --peer-n targets, one target at a time from Python (their API), each asked for the
    same accuracy as asmkin (1e-9) and checked the same way (joints inside the limits, residual <= 1e-9):
    Robotics Toolbox for Python's ETS.ik_LM (its C++ Levenberg-Marquardt with random restarts) on the
    chain as an ETS with the joint limits, and Pinocchio's CLIK loop (damped least squares, from
    Pinocchio's examples) on the URDF of m.to_urdf(); their time per target, success rate, and the ratio
    peer / asmkin (issue 12: asmkin at least 100x faster than ik_LM for the orientation, 50x for the
    position).
Timings are the best of --repeat runs (the median in brackets); the machine and the load average are
printed first, since other processes on a small machine distort the numbers. This script is not a test:
nothing here is run by the test command.
"""

from __future__ import annotations

import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import asmkin
from _common import (
    best_and_median,
    load_average,
    machine_lines,
    parser,
    print_header,
    random_configurations,
    target_text,
)

TOLERANCE = 1e-9  # rad (orientation), m (position): asmkin's default, and what each solution must reach
TARGET_ORIENTATION_FORWARD = 30.0  # orientation_ik at most 30x forward per target (issue 12)
TARGET_POSITION_FORWARD = 300.0  # position_ik at most 300x forward
TARGET_ORIENTATION_RTB = 100.0  # asmkin at least 100x faster than RTB ik_LM, orientation
TARGET_POSITION_RTB = 50.0  # and 50x, position


# ---- residuals, recomputed from the joints ------------------------------------------------------------


def rotation_angle(A, B):
    """The angle [rad] of the rotation AᵀB, (...,) for A, B of shape (..., 3, 3): atan2(|vee(D - Dᵀ)|,
    tr D - 1) with D = AᵀB (2 sin and 2 cos of the angle), accurate near 0 where acos is not."""
    D = np.einsum("...ji,...jk->...ik", A, B)
    vee = np.stack([D[..., 2, 1] - D[..., 1, 2], D[..., 0, 2] - D[..., 2, 0], D[..., 1, 0] - D[..., 0, 1]], axis=-1)
    return np.arctan2(np.linalg.norm(vee, axis=-1), np.trace(D, axis1=-2, axis2=-1) - 1.0)


def inside_limits(m, joints):
    """(n,) bool: the joints (n, 4) inside the joint ranges and roll limits (to the 1e-12 rad asmkin
    snaps to a range end)."""
    r, roll = m.joint_ranges(), m.roll_limits
    lo = np.array([r.rear_pitch.lo, r.steer.lo, roll.lo, r.front_pitch.lo]) - 1e-12
    hi = np.array([r.rear_pitch.hi, r.steer.hi, roll.hi, r.front_pitch.hi]) + 1e-12
    return np.all((joints >= lo) & (joints <= hi), axis=1)


def residuals(m, Q, kind, targets):
    """(n,) residual of joints Q (n, 4) for targets of `kind`: 'orientation' (R, (n, 3, 3)), the angle
    between ¹R₅(Q) and R [rad]; 'position' (p, (n, 3)), |O5(Q) - p| [m]; inf where Q leaves the limits."""
    ok = inside_limits(m, Q)
    out = np.full(len(Q), np.inf)
    q = Q[ok].T
    if kind == "orientation":
        out[ok] = rotation_angle(m.forward(*q)[:, :3, :3], targets[ok])
    else:
        out[ok] = np.linalg.norm(m.front_center(*q) - targets[ok], axis=1)
    return out


# ---- asmkin -------------------------------------------------------------------------------------------


def solve(m, kind, targets, **kw):
    if kind == "orientation":
        return m.orientation_ik(targets, policy="max_margin", unreachable="nearest", **kw)
    return m.position_ik(targets, unreachable="nearest", **kw)


def takes_threads(m, kind, targets):
    """Whether this build's IK takes threads= (the bindings give no signature to inspect: one call)."""
    try:
        solve(m, kind, targets[:1], threads=1)
    except TypeError:
        return False
    return True


def same_bits(a, b):
    """Whether two IKSolutions (named tuples of arrays and named tuples) hold the same bits."""
    if isinstance(a, tuple):
        return all(same_bits(x, y) for x, y in zip(a, b))
    return np.asarray(a).tobytes() == np.asarray(b).tobytes()


def us_row(label, t, count, base=None, target=None, width=52):
    """Prints µs per target of t = (best, median) [s] over `count` targets, with best / base (the baseline's
    best per item, s) as a multiple, checked against an upper bound `target`; returns the best per target."""
    best, med = t[0] / count, t[1] / count
    line = f"  {label:{width}s} {best * 1e6:10.3f} µs/target  [{med * 1e6:10.3f}]"
    if base is not None:
        ratio = best / base
        line += f"  {ratio:9.0f}x forward"
        if target is not None:
            line += target_text(ratio, target, at_most=True)
    print(line)
    return best


# ---- peers --------------------------------------------------------------------------------------------


def peer_rtb(m):
    """Robotics Toolbox's ETS.ik_LM on the chain of eqs. (2)-(5) as an ETS (as bench_batch.py's peer_rtb
    builds it), with the joint ranges and roll limits as qlim; the solver rejects a solution outside them
    (joint_limits=True) and restarts from random joints. Its tol bounds E = ½ eᵀWe e, so ½·TOLERANCE² asks
    for |e| <= TOLERANCE on the masked rows (e: translation error [m], then rotation error as an angle-axis
    vector [rad])."""
    import roboticstoolbox as rtb

    c, r, roll = m.chain, m.joint_ranges(), m.roll_limits
    ET = rtb.ET
    ets = (
        ET.tx(c.l1)
        * ET.Ry(qlim=[r.rear_pitch.lo, r.rear_pitch.hi])
        * ET.tx(c.l2)
        * ET.Rz(qlim=[r.steer.lo, r.steer.hi])
        * ET.tx(c.l3)
        * ET.Rx(qlim=[roll.lo, roll.hi])
        * ET.Ry(qlim=[r.front_pitch.lo, r.front_pitch.hi])
        * ET.tx(c.l4)
    )
    tol = 0.5 * TOLERANCE**2
    masks = {"orientation": np.array([0.0, 0, 0, 1, 1, 1]), "position": np.array([1.0, 1, 1, 0, 0, 0])}

    def pose(kind, target):
        T = np.eye(4)
        if kind == "orientation":
            T[:3, :3] = target  # the translation is masked out
        else:
            T[:3, 3] = target
        return T

    def run(kind, targets):
        poses = [pose(kind, t) for t in targets]
        sols = [ets.ik_LM(T, mask=masks[kind], tol=tol) for T in poses]
        return np.array([s.q for s in sols]), np.array([s.success for s in sols])

    return f"roboticstoolbox-python {rtb.__version__} ETS.ik_LM (tol {tol:.0e}, joint_limits)", run


def peer_pinocchio(m):
    """Pinocchio's closed-loop IK on the URDF of m.to_urdf(), frame 'front_unit' (frame 5, docs/formats.md):
    the loop of Pinocchio's examples/inverse-kinematics.py (stack-of-tasks/pinocchio: from the neutral
    configuration, err = log of the frame's error, J = -Jlog(error⁻¹)·J_local, v = -Jᵀ (J Jᵀ + damp I)⁻¹ err,
    q = integrate(q, v·DT), DT = 0.1, damp = 1e-12, at most 1000 iterations), with the rotation's 3 rows
    (log3, Jlog3) for an orientation and, as in examples/i-inverse-kinematics.py, the translation's 3 rows
    for a position (here in the world-aligned frame: err = O5 - p). Two changes: eps = TOLERANCE (the
    example's 1e-4 is far coarser than asmkin's) and q clipped to the URDF's joint limits after each step
    (the example has none)."""
    import pinocchio as pin

    model = pin.buildModelFromXML(m.to_urdf())
    data = model.createData()
    frame = model.getFrameId("front_unit")
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    DT, damp, it_max = 0.1, 1e-12, 1000
    I3 = np.eye(3)

    def orientation(R):
        q = pin.neutral(model)
        for _ in range(it_max):
            pin.forwardKinematics(model, data, q)
            iRd = pin.updateFramePlacement(model, data, frame).rotation.T @ R
            err = pin.log3(iRd)  # in the frame
            if np.linalg.norm(err) < TOLERANCE:
                return q, True
            J = pin.computeFrameJacobian(model, data, q, frame, pin.LOCAL)[3:]
            J = -pin.Jlog3(iRd.T) @ J
            v = -J.T @ np.linalg.solve(J @ J.T + damp * I3, err)
            q = np.clip(pin.integrate(model, q, v * DT), lo, hi)
        return q, False

    def position(p):
        q = pin.neutral(model)
        for _ in range(it_max):
            pin.forwardKinematics(model, data, q)
            err = pin.updateFramePlacement(model, data, frame).translation - p
            if np.linalg.norm(err) < TOLERANCE:
                return q, True
            J = pin.computeFrameJacobian(model, data, q, frame, pin.LOCAL_WORLD_ALIGNED)[:3]
            v = -J.T @ np.linalg.solve(J @ J.T + damp * I3, err)
            q = np.clip(pin.integrate(model, q, v * DT), lo, hi)
        return q, False

    def run(kind, targets):
        step = orientation if kind == "orientation" else position
        sols = [step(t) for t in targets]
        return np.array([s[0] for s in sols]), np.array([s[1] for s in sols])

    return f"pinocchio {pin.__version__} CLIK (examples/inverse-kinematics.py, DT 0.1, eps 1e-9)", run


def run_peers(m, targets, repeat, asmkin_s, results):
    """Each peer on the targets {kind: array}: per-target time, success rate (their flag, and verified:
    inside the limits, residual <= TOLERANCE), ratio to asmkin's per-target time asmkin_s[kind]."""
    n = len(targets["orientation"])
    print(f"\n## Peers ({n} targets each, one target at a time from Python: their API)")
    targets_rtb = {"orientation": TARGET_ORIENTATION_RTB, "position": TARGET_POSITION_RTB}
    for label, make in (("Robotics Toolbox", peer_rtb), ("Pinocchio", peer_pinocchio)):
        try:
            name, run = make(m)
        except Exception as e:  # report, never hide, a peer that does not install or import
            print(f"  {label}: not available: {type(e).__name__}: {e}")
            continue
        print(f"  {name}")
        for kind in ("orientation", "position"):
            last = {}
            t = best_and_median(lambda: last.update(sol=run(kind, targets[kind])), repeat, warmup=0)
            Q, flag = last["sol"]
            res = residuals(m, Q, kind, targets[kind])
            verified = res <= TOLERANCE
            per = t[0] / n
            ratio = per / asmkin_s[kind]
            line = (
                f"    {kind + '_ik':16s} {per * 1e6:10.1f} µs/target  [{t[1] / n * 1e6:10.1f}]  success "
                f"{verified.mean():6.1%} (own flag {flag.mean():6.1%})  {ratio:9.2f}x asmkin's time"
            )
            if label == "Robotics Toolbox":
                line += target_text(ratio, targets_rtb[kind], what="asmkin faster ")
            print(line)
            results["peers"].setdefault(label, {"name": name})[kind] = {
                "us_per_target": per * 1e6,
                "us_per_target_median": t[1] / n * 1e6,
                "success": float(verified.mean()),
                "own_success_flag": float(flag.mean()),
                "max_residual_of_successes": float(res[verified].max()) if verified.any() else None,
                "x_asmkin": ratio,
            }


# ---- main ---------------------------------------------------------------------------------------------


def main(argv=None):
    ap = parser(__doc__, 5)
    ap.add_argument("--n", type=int, default=10**5, help="configurations of the forward baseline (default 10^5)")
    ap.add_argument("--ik-n", type=int, default=2000, help="IK targets per asmkin measurement (default 2000)")
    ap.add_argument("--peer-n", type=int, default=200, help="IK targets per peer measurement (default 200)")
    ap.add_argument("--no-peers", action="store_true", help="skip the peer libraries")
    ap.add_argument("--json", metavar="FILE", help="also write the numbers to FILE as JSON")
    args = ap.parse_args(argv)

    n, ik_n, repeat = args.n, args.ik_n, args.repeat
    m = asmkin.Mechanism.reference()
    print_header("asmkin inverse-kinematics benchmark")
    print(
        f"forward on n = {n} random configurations, IK on {ik_n} targets from random configurations (inside "
        f"the joint ranges); best of {repeat} (median in brackets)"
    )
    results = {
        "machine": machine_lines(),
        "n": n,
        "ik_n": ik_n,
        "peer_n": args.peer_n,
        "repeat": repeat,
        "tolerance": TOLERANCE,
        "asmkin": {},
        "peers": {},
    }

    # forward, the baseline -------------------------------------------------------------------------
    print(f"\n## forward: ⁰T₅ of {n:.0e} random configurations, (n, 4, 4), new array")
    q = random_configurations(m, n)
    forward = {}
    for t in (1, None):
        label = f"threads={t}" if t else "threads=None (default)"
        # two warm-ups: the first new result maps fresh pages, the second grows the heap into more of them
        best, med = best_and_median(lambda: m.forward(*q, threads=t), repeat, warmup=2)
        forward[t] = best / n
        print(f"  asmkin forward, {label:22s} {best / n * 1e9:9.2f} ns/config  [{med / n * 1e9:8.2f}]")
    results["asmkin"]["forward_ns"] = {"threads=1": forward[1] * 1e9, "default": forward[None] * 1e9}

    # the IK ------------------------------------------------------------------------------------------
    qt = random_configurations(m, ik_n, seed=1)
    targets = {"orientation": m.forward(*qt)[:, :3, :3], "position": m.front_center(*qt)}
    bounds = {"orientation": TARGET_ORIENTATION_FORWARD, "position": TARGET_POSITION_FORWARD}
    units = {"orientation": "rad", "position": "m"}
    asmkin_s = {}
    for kind in ("orientation", "position"):
        x = targets[kind]
        threaded = takes_threads(m, kind, x)
        what = "policy 'max_margin', R = ¹R₅ of forward(q)" if kind == "orientation" else "p = front_center(q)"
        print(f"\n## {kind}_ik: {ik_n} targets ({what}); threads= {'taken' if threaded else 'not taken'}")
        runs = [(1, {"threads": 1}), (None, {})] if threaded else [(None, {})]
        sols, entry = {}, {"takes_threads": threaded}
        for t, kw in runs:
            label = f"asmkin {kind}_ik, " + (f"threads={t}" if t else "default threads")
            last = {}
            time = best_and_median(lambda: last.update(sol=solve(m, kind, x, **kw)), repeat)
            per = us_row(label, time, ik_n, forward[t], bounds[kind])
            sols[t] = last["sol"]
            entry["threads=1" if t else "default"] = {
                "us_per_target": per * 1e6,
                "us_per_target_median": time[1] / ik_n * 1e6,
                "x_forward": per / forward[t],
            }
        asmkin_s[kind] = entry["default"]["us_per_target"] * 1e-6
        sol = sols[None]
        Q = np.stack(sol.joints, axis=1)
        res = residuals(m, Q, kind, x)
        reached = np.mean(res <= TOLERANCE)
        print(
            f"  max residual from the joints: {res.max():.1e} {units[kind]} (<= {TOLERANCE:.0e}: "
            f"{'yes' if res.max() <= TOLERANCE else 'NO'}, {reached:.1%} of the targets); reported reachable: "
            f"{np.mean(sol.reachable):.1%}"
        )
        entry.update(max_residual=float(res.max()), reached=float(reached), reachable=float(np.mean(sol.reachable)))
        if threaded:
            same = same_bits(sols[1], sols[None])
            print(f"  threads=1 and the default give the same bits: {'yes' if same else 'NO'}")
            entry["same_bits_across_threads"] = same
        results["asmkin"][f"{kind}_ik"] = entry

    if not args.no_peers:
        k = min(args.peer_n, ik_n)
        run_peers(m, {kind: x[:k] for kind, x in targets.items()}, repeat, asmkin_s, results)
    print(f"\nload average at end: {load_average()}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
        print(f"numbers written to {args.json}")


if __name__ == "__main__":
    main()
