"""The inverse kinematics against the regression set data/ik_regression.npz (scripts/ik_regression.py):
targets with the solutions of the grid-and-golden-section search that preceded the analytic one (commit
8e0aed0). For every target the solution must reach it, lie in the ranges, and be no worse by the policy's
own objective: the smaller pitch-cylinder stroke margin for max_margin, -|theta_r - theta_f| for
equal_split, theta_r² + phi² + psi² + theta_f² for position_ik (issue 12)."""

import os

import asmkin
import numpy as np
import oracles
import pytest

DATA = np.load(os.path.join(os.path.dirname(__file__), "data", "ik_regression.npz"))
DESIGNS = {"reference": asmkin.Mechanism.reference(), "local": oracles.local_mechanism()}
# Rounding of the objective [m, rad or rad²]: a solution on a range end lies within 1e-12 rad of it (both
# searches), which moves |q|² by up to |grad| 1e-12, about 1e-11 rad² where the roll turns fast (theta_f near 0).
SLACK = 1e-10


def in_box(m, q):
    r = m.joint_ranges()
    lo = np.array([r.rear_pitch.lo, r.steer.lo, m.roll_limits.lo, r.front_pitch.lo])
    hi = np.array([r.rear_pitch.hi, r.steer.hi, m.roll_limits.hi, r.front_pitch.hi])
    return np.all((q >= lo) & (q <= hi), axis=-1)


@pytest.mark.parametrize("design", DESIGNS)
@pytest.mark.parametrize("policy", ["max_margin", "equal_split"])
def test_orientation_no_worse(design, policy):
    m = DESIGNS[design]
    R = DATA[f"{design}/{policy}/R"]
    s = m.orientation_ik(R, policy=policy)
    q = np.stack(s.joints, axis=-1)
    assert np.all(s.reachable) and np.all(in_box(m, q))
    reached = np.einsum("nji,njk->nik", m.forward(q=q)[:, :3, :3], R)
    assert np.abs(reached - np.eye(3)).max() < 1e-9
    if policy == "max_margin":
        objective = np.minimum(s.stroke_margin.rear_pitch, s.stroke_margin.front_pitch)
    else:
        objective = -np.abs(s.joints.theta_r - s.joints.theta_f)
    worse = objective < DATA[f"{design}/{policy}/objective"] - SLACK
    assert not worse.any(), np.flatnonzero(worse)


@pytest.mark.parametrize("design", DESIGNS)
def test_position_no_worse(design):
    m = DESIGNS[design]
    p = DATA[f"{design}/position/target"]
    s = m.position_ik(p)
    q = np.stack(s.joints, axis=-1)
    assert np.all(s.reachable) and np.all(in_box(m, q))
    assert np.abs(m.front_center(q=q) - p).max() < 1e-9
    worse = np.sum(q**2, axis=-1) > DATA[f"{design}/position/objective"] + SLACK
    assert not worse.any(), np.flatnonzero(worse)


# ---- optimality against a dense scan of the family (NumPy, the decompositions of docs/inverse-kinematics.md)

SCAN = 20001  # theta_r values over the rear pitch range


def box_of(m):
    r = m.joint_ranges()
    return np.array(
        [
            (r.rear_pitch.lo, r.rear_pitch.hi),
            (r.steer.lo, r.steer.hi),
            (m.roll_limits.lo, m.roll_limits.hi),
            (r.front_pitch.lo, r.front_pitch.hi),
        ]
    )


def scan_orientation(m, R):
    """The largest smaller pitch-cylinder margin over the scan: M = Ry(-theta_r) R = Rz(phi) Rx(psi) Ry(theta_f)."""
    box = box_of(m)
    t = np.linspace(*box[0], SCAN)
    s, c = np.sin(t), np.cos(t)
    M0 = c[:, None] * R[0] - s[:, None] * R[2]
    M2 = s[:, None] * R[0] + c[:, None] * R[2]
    lo_l, hi_l = m.cylinder.min_length, m.cylinder.max_length
    best = -np.inf
    for sigma in (1.0, -1.0):
        psi = np.arctan2(M2[:, 1], sigma * np.hypot(M2[:, 0], M2[:, 2]))
        phi = np.arctan2(-sigma * M0[:, 1], sigma * R[1, 1])
        tf = np.arctan2(-sigma * M2[:, 0], sigma * M2[:, 2])
        ok = (phi >= box[1, 0]) & (phi <= box[1, 1]) & (psi >= box[2, 0]) & (psi <= box[2, 1])
        ok &= (tf >= box[3, 0]) & (tf <= box[3, 1])
        if ok.any():
            lr = m.linkage(asmkin.Cylinder.rear_pitch).length(t[ok])
            lf = m.linkage(asmkin.Cylinder.front_pitch).length(tf[ok])
            margin = np.minimum.reduce([lr - lo_l, hi_l - lr, lf - lo_l, hi_l - lf])
            best = max(best, margin.max())
    return best


def scan_position(m, p):
    """The smallest theta_r² + phi² + psi² + theta_f² over the scan and the four sign branches."""
    box = box_of(m)
    l1, l2, l3, l4 = m.chain.l1, m.chain.l2, m.chain.l3, m.chain.l4
    t = np.linspace(*box[0], SCAN)
    s, c = np.sin(t), np.cos(t)
    v = p - np.array([l1, 0.0, 0.0])
    px, py, pz = c * v[0] - s * v[2] - l2, np.full_like(t, v[1]), s * v[0] + c * v[2]
    C = (px**2 + py**2 + pz**2 - l3**2 - l4**2) / (2 * l3 * l4)
    best = np.inf
    with np.errstate(invalid="ignore", divide="ignore"):
        for f_sign in (1.0, -1.0):
            tf = f_sign * np.arccos(C)
            cp = -pz / (l4 * np.sin(tf))
            for p_sign in (1.0, -1.0):
                psi = p_sign * np.arccos(cp)
                phi = np.arctan2(py, px) - np.arctan2(l4 * np.sin(psi) * np.sin(tf), l3 + l4 * np.cos(tf))
                phi = np.remainder(phi + np.pi, 2 * np.pi) - np.pi
                q = np.stack([t, phi, psi, tf], axis=-1)
                ok = np.all((q >= box[:, 0]) & (q <= box[:, 1]), axis=-1)
                if ok.any():
                    best = min(best, np.sum(q[ok] ** 2, axis=-1).min())
    return best


@pytest.mark.parametrize("design", DESIGNS)
def test_no_worse_than_a_dense_scan(design):
    m = DESIGNS[design]
    box = box_of(m)
    rng = np.random.default_rng(7)
    q = box[:, 0] + rng.random((40, 4)) * (box[:, 1] - box[:, 0])
    R = m.forward(q=q)[:, :3, :3]
    p = m.front_center(q=q)
    o = m.orientation_ik(R)
    margin = np.minimum(o.stroke_margin.rear_pitch, o.stroke_margin.front_pitch)
    s = m.position_ik(p)
    norm = np.sum(np.stack(s.joints, axis=-1) ** 2, axis=-1)
    for i in range(len(q)):
        assert margin[i] >= scan_orientation(m, R[i]) - 1e-12, i
        assert norm[i] <= scan_position(m, p[i]) + 1e-12, i


@pytest.mark.parametrize("design", DESIGNS)
def test_position_two_joints_at_range_ends(design):
    # A target made with two joints at range ends can be reachable only there, at isolated points of the
    # family; the grid search could miss the one nearest neutral (issue 12). The generating configuration is
    # one solution, so the one returned is at most as far from neutral.
    m = DESIGNS[design]
    box = box_of(m)
    rng = np.random.default_rng(11)
    q = box[:, 0] + rng.random((2000, 4)) * (box[:, 1] - box[:, 0])
    for row in q:
        for j in rng.choice(4, size=2, replace=False):
            row[j] = box[j, rng.integers(2)]
    s = m.position_ik(m.front_center(q=q))
    assert np.all(s.reachable)
    norm = np.sum(np.stack(s.joints, axis=-1) ** 2, axis=-1)
    worse = norm > np.sum(q**2, axis=-1) + SLACK
    assert not worse.any(), np.flatnonzero(worse)
