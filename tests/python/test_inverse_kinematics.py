"""inverse_kinematics.hpp through Python: orientation and position IK checked against the printed chain
(oracles.paper_frames), scipy rotations and scipy optimisers as independent formulations; the policies by
name and by enum, fixed_rear by keyword; result types, batches, errors. Reaching in-range targets, the
pure-pitch splits against a brute-force search over the pin geometry and the position hand cases are
tested in tests/cpp/test_inverse_kinematics.cpp."""

import math
import pickle

import asmkin
import numpy as np
import oracles
import pytest
from hypothesis import given
from hypothesis import strategies as st
from oracles import paper_frames

M = oracles.local_mechanism()
RANGES = M.joint_ranges()
CHAIN = oracles.LOCAL_CHAIN
BOX = [
    (RANGES.rear_pitch.lo, RANGES.rear_pitch.hi),
    (RANGES.steer.lo, RANGES.steer.hi),
    (M.roll_limits.lo, M.roll_limits.hi),
    (RANGES.front_pitch.lo, RANGES.front_pitch.hi),
]

u = st.floats(0.0, 1.0)


@st.composite
def joints_in_range(draw):
    return tuple(lo + draw(u) * (hi - lo) for lo, hi in BOX)


def R15(q):
    return paper_frames(CHAIN, q)[4][:3, :3]


def O5(q):
    return paper_frames(CHAIN, q)[4][:3, 3]


def in_box(q):
    return all(lo <= x <= hi for x, (lo, hi) in zip(q, BOX))


def angle_between(A, B):
    from scipy.spatial.transform import Rotation

    return Rotation.from_matrix(A.T @ B).magnitude()


def joints_of(sol):
    return tuple(float(x) for x in sol.joints)


# ---- orientation_from_ypr --------------------------------------------------------------------------


def test_orientation_from_ypr_matches_scipy_and_broadcasts():
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(1)
    ypr = rng.uniform(-1, 1, (20, 3))
    R = asmkin.orientation_from_ypr(ypr[:, 0], ypr[:, 1], ypr[:, 2])
    assert R.shape == (20, 3, 3)
    np.testing.assert_allclose(R, Rotation.from_euler("ZYX", ypr).as_matrix(), atol=1e-15)
    assert asmkin.orientation_from_ypr(0.1, [[0.0], [0.2]], 0.0).shape == (2, 1, 3, 3)
    with pytest.raises(ValueError, match=r"pitch\[1\] = nan"):
        asmkin.orientation_from_ypr(0.0, [0.0, np.nan], 0.0)


# ---- orientation IK: reaching, verified by the printed chain ---------------------------------------


def test_orientation_ik_result_types_and_forward_round_trip(reference):
    sol = reference.orientation_ik(pitch=0.3, yaw=0.2)
    assert isinstance(sol, asmkin.IKSolution)
    assert isinstance(sol.joints, asmkin.IKJoints)
    assert isinstance(sol.lengths, asmkin.CylinderLengths)
    assert isinstance(sol.reachable, (bool, np.bool_))
    T = reference.forward(*sol.joints)
    np.testing.assert_allclose(T[:3, :3], asmkin.orientation_from_ypr(0.2, 0.3, 0.0), atol=1e-12)
    pickle.loads(pickle.dumps(sol))


def test_orientation_ik_batches_broadcast():
    rng = np.random.default_rng(3)
    qs = [tuple(lo + rng.uniform() * (hi - lo) for lo, hi in BOX) for _ in range(6)]
    R = np.stack([R15(q) for q in qs]).reshape(2, 3, 3, 3)
    sol = M.orientation_ik(R)
    assert sol.joints.theta_r.shape == (2, 3)
    assert sol.lengths.front_pitch.shape == (2, 3)
    assert sol.reachable.shape == (2, 3) and sol.reachable.dtype == bool and sol.reachable.all()
    for i in range(2):
        for j in range(3):
            q = tuple(float(x[i, j]) for x in sol.joints)
            np.testing.assert_allclose(R15(q), R[i, j], atol=1e-10)
    # One call per element gives the same.
    single = M.orientation_ik(R[1, 2])
    assert float(single.joints.theta_f) == sol.joints.theta_f[1, 2]
    # yaw / pitch / roll broadcast, equal to the matrices they make.
    a = M.orientation_ik(yaw=[0.1, -0.1], pitch=[[0.2], [0.05]])
    b = M.orientation_ik(asmkin.orientation_from_ypr([0.1, -0.1], [[0.2], [0.05]], 0.0))
    assert a.joints.phi.shape == (2, 2)
    np.testing.assert_array_equal(a.joints.phi, b.joints.phi)


# ---- orientation IK: the policies ------------------------------------------------------------------


@given(joints_in_range())
def test_fixed_rear_keeps_the_given_theta_r(q):
    sol = M.orientation_ik(R15(q), theta_r=q[0])
    assert float(sol.joints.theta_r) == q[0]
    np.testing.assert_allclose(joints_of(sol), q, atol=1e-10)
    same = M.orientation_ik(R15(q), policy="fixed_rear", theta_r=q[0])
    assert joints_of(same) == joints_of(sol)


def test_fixed_rear_theta_r_broadcasts_with_the_targets():
    R = np.stack([oracles.Rot("y", 0.3)[:3, :3]] * 3)
    sol = M.orientation_ik(R, theta_r=[0.0, 0.1, 0.2])
    np.testing.assert_allclose(sol.joints.theta_r, [0.0, 0.1, 0.2], atol=0)
    np.testing.assert_allclose(sol.joints.theta_f, [0.3, 0.2, 0.1], atol=1e-12)


# ---- orientation IK: unreachable targets -------------------------------------------------------------


def _scipy_nearest_orientation(R, fixed=None, starts=40, seed=0):
    """min over the box of the rotation angle to R, by L-BFGS-B from random starts (independent)."""
    from scipy.optimize import minimize

    rng = np.random.default_rng(seed)
    box = list(BOX)
    if fixed:
        for i, v in fixed.items():
            box[i] = (v, v)

    def cost(q):
        return np.sum((R15(q) - R) ** 2)

    best = None
    for _ in range(starts):
        x0 = [rng.uniform(lo, hi) for lo, hi in box]
        r = minimize(cost, x0, bounds=box, method="L-BFGS-B", options={"ftol": 1e-15, "gtol": 1e-12})
        if best is None or r.fun < best.fun:
            best = r
    return angle_between(R15(best.x), R)


@pytest.mark.parametrize(
    "ypr",
    [(0.0, 1.2, 0.0), (0.0, -1.8, 0.0), (0.8, 0.0, 0.0), (0.5, 0.5, 0.6), (0.3, 0.6, 0.7), (-0.6, -0.5, 0.9)],
)
def test_unreachable_orientation_raises_with_the_nearest(ypr):
    R = asmkin.orientation_from_ypr(*ypr)
    with pytest.raises(asmkin.UnreachableError) as info:
        M.orientation_ik(R)
    err = info.value
    assert isinstance(err, ValueError)
    assert "R (yaw" in str(err) and "unreachable" in str(err) and "rad away" in str(err)
    near = err.nearest
    assert isinstance(near, asmkin.IKSolution) and not bool(near.reachable)
    q = joints_of(near)
    assert in_box(q)
    assert float(near.residual) == pytest.approx(angle_between(R15(q), R), abs=1e-7)
    # The nearest is as near as an independent multi-start search finds.
    assert float(near.residual) <= _scipy_nearest_orientation(R) + 1e-6
    # unreachable="nearest" returns the same solution.
    same = M.orientation_ik(R, unreachable="nearest")
    assert joints_of(same) == q and not bool(same.reachable)


def test_unreachable_pure_pitch_nearest_is_both_joints_at_their_ends():
    alpha = BOX[0][1] + BOX[3][1] + 0.25
    near = M.orientation_ik(pitch=alpha, unreachable="nearest")
    q = joints_of(near)
    assert q[0] == pytest.approx(BOX[0][1], abs=1e-9) and q[3] == pytest.approx(BOX[3][1], abs=1e-9)
    assert float(near.residual) == pytest.approx(0.25, abs=1e-9)
    # rear_only keeps theta_f = 0: the rear joint at its end, 0.25 + theta_f_hi away.
    ro = M.orientation_ik(pitch=alpha, policy="rear_only", unreachable="nearest")
    assert float(ro.joints.theta_f) == 0.0
    assert float(ro.residual) == pytest.approx(0.25 + BOX[3][1], abs=1e-9)


def test_batch_unreachable_names_the_element_and_nearest_masks():
    R = asmkin.orientation_from_ypr(0.0, [0.1, 2.0, 0.2], 0.0)
    with pytest.raises(asmkin.UnreachableError, match=r"^R\[1\] \(yaw") as info:
        M.orientation_ik(R)
    assert not bool(info.value.nearest.reachable)
    sol = M.orientation_ik(R, unreachable="nearest")
    np.testing.assert_array_equal(sol.reachable, [True, False, True])
    assert sol.residual[1] > 0.5 and sol.residual[0] <= 1e-9
    with pytest.raises(asmkin.UnreachableError, match=r"^yaw/pitch/roll\[1\]"):
        M.orientation_ik(pitch=[0.1, 2.0])


# ---- orientation IK: validation ----------------------------------------------------------------------


def test_orientation_ik_validation():
    # The orientation_ik rows of docs/errors.md (P-61 to P-71) are run by test_errors_table.py; these give
    # the distance from a rotation and name the element of a batch.
    with pytest.raises(ValueError, match=r"R: not a rotation matrix: max \|R\^T R - I\| = 0\.21"):
        M.orientation_ik(1.1 * np.eye(3))
    batch = np.stack([np.eye(3), 2 * np.eye(3)])
    with pytest.raises(ValueError, match=r"R\[1\]: not a rotation matrix"):
        M.orientation_ik(batch)
    with pytest.raises(ValueError, match=r"theta_r\[1\] = nan"):
        M.orientation_ik(np.stack([np.eye(3)] * 2), theta_r=[0.0, np.nan])


def test_pitch_policy_enum():
    assert [p.name for p in asmkin.PitchPolicy.__members__.values()] == [
        "max_margin",
        "rear_only",
        "front_only",
        "equal_split",
        "fixed_rear",
    ]
    # The enum and its name are the same policy.
    for p in asmkin.PitchPolicy.__members__.values():
        theta_r = {"theta_r": 0.1} if p == asmkin.PitchPolicy.fixed_rear else {}
        by_name = M.orientation_ik(pitch=0.2, policy=p.name, **theta_r)
        assert joints_of(M.orientation_ik(pitch=0.2, policy=p, **theta_r)) == joints_of(by_name)


# ---- position IK -------------------------------------------------------------------------------------


def _scipy_min_norm(target, n_theta=41):
    """The smallest |q|^2 over exact solutions: for theta_r on a grid, (phi, psi, theta_f) by scipy
    least_squares within the box from several starts (an independent solver)."""
    from scipy.optimize import least_squares

    best = math.inf
    lo = [BOX[1][0], BOX[2][0], BOX[3][0]]
    hi = [BOX[1][1], BOX[2][1], BOX[3][1]]
    for tr in np.linspace(BOX[0][0], BOX[0][1], n_theta):
        for x0 in ([0.0, 0.0, 0.0], [0.0, 0.3, 0.3], [0.0, -0.3, -0.3], [0.0, 0.3, -0.3]):
            r = least_squares(lambda x: O5((tr, *x)) - target, x0, bounds=(lo, hi), xtol=1e-15, ftol=1e-15, gtol=1e-15)
            if np.linalg.norm(r.fun) < 1e-10:
                best = min(best, tr * tr + float(np.dot(r.x, r.x)))
    return best


@pytest.mark.parametrize("q", [(0.1, 0.2, 0.1, -0.2), (-0.15, -0.3, -0.3, 0.3), (0.05, 0.05, 0.35, 0.25)])
def test_position_ik_is_nearest_the_neutral_position(q):
    target = O5(q)
    sol = M.position_ik(target)
    qs = joints_of(sol)
    assert np.dot(qs, qs) <= _scipy_min_norm(target) + 1e-9


def test_position_ik_batches():
    rng = np.random.default_rng(5)
    qs = [tuple(lo + rng.uniform() * (hi - lo) for lo, hi in BOX) for _ in range(4)]
    targets = np.stack([O5(q) for q in qs])
    sol = M.position_ik(targets)
    assert sol.joints.psi.shape == (4,) and sol.reachable.all()
    for k in range(4):
        q = tuple(float(x[k]) for x in sol.joints)
        np.testing.assert_allclose(O5(q), targets[k], atol=1e-9)
    far = targets.copy()
    far[2] += [1.0, 0.0, 0.0]
    with pytest.raises(asmkin.UnreachableError, match=r"^target\[2\] = \("):
        M.position_ik(far)
    sol = M.position_ik(far, unreachable="nearest")
    np.testing.assert_array_equal(sol.reachable, [True, True, False, True])


def _scipy_nearest_position(target, starts=40, seed=0):
    from scipy.optimize import minimize

    rng = np.random.default_rng(seed)
    best = math.inf
    for _ in range(starts):
        x0 = [rng.uniform(lo, hi) for lo, hi in BOX]
        r = minimize(
            lambda q: np.sum((O5(q) - target) ** 2),
            x0,
            bounds=BOX,
            method="L-BFGS-B",
            options={"ftol": 1e-15, "gtol": 1e-12},
        )
        best = min(best, math.sqrt(r.fun))
    return best


@pytest.mark.parametrize("target", [(3.0, 0.0, 1.0), (1.0, 0.5, -0.2), (1.4, 0.0, 0.0), (1.3, 0.3, -0.1)])
def test_unreachable_position_gives_the_least_squares_point(target):
    target = np.array(target)
    with pytest.raises(asmkin.UnreachableError) as info:
        M.position_ik(target)
    assert "target = (" in str(info.value) and "m away" in str(info.value)
    near = info.value.nearest
    q = joints_of(near)
    assert in_box(q)
    d = np.linalg.norm(O5(q) - target)
    assert float(near.residual) == pytest.approx(d, abs=1e-12)
    assert d <= _scipy_nearest_position(target) + 1e-7


def test_module_doctest():
    import doctest

    import asmkin.kinematics

    assert doctest.testmod(asmkin.kinematics).failed == 0
