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
SLACK = 1e-12  # rounding of the objective [m or rad²]; the old search converged to about 1e-15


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
