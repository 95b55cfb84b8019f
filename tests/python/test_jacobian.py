"""Mechanism.jacobian against three independent references: central differences of ``m.forward`` (the
matrix products of eq. (6)), Pinocchio's ``computeFrameJacobian`` on ``m.to_urdf()`` (its own kinematics
of the URDF; LOCAL_WORLD_ALIGNED with the root link fixed is the rear frame 1), and, for wrt='lengths', the
transmission layer (``joint_rate``: dθ/dt per unit cylinder speed is dθ/dl). Threads, limits and errors."""

import asmkin
import numpy as np
import oracles
import pinocchio
import pytest
from asmkin import Cylinder

M = asmkin.Mechanism.reference()
MECHANISMS = {"reference": M, "local": oracles.local_mechanism()}
N = 2000
# The actuated columns (joint order θr, φ, ψ, θf) and the cylinder that drives each with wrt='lengths'.
ACTUATED = {0: Cylinder.rear_pitch, 1: Cylinder.steer_right, 3: Cylinder.front_pitch}


def twists(m, q_plus, q_minus, q, h):
    """(N, 6) [dp; ω] from forward at q ± a step: dp/dx and the axial vector of (dR/dx) Rᵀ, over 2h."""
    tp, tm, t = m.forward(q=q_plus, limits="ignore"), m.forward(q=q_minus, limits="ignore"), m.forward(q=q)
    w = (tp[:, :3, :3] - tm[:, :3, :3]) / (2 * h) @ np.swapaxes(t[:, :3, :3], 1, 2)
    omega = 0.5 * np.stack([w[:, 2, 1] - w[:, 1, 2], w[:, 0, 2] - w[:, 2, 0], w[:, 1, 0] - w[:, 0, 1]], axis=1)
    return np.concatenate([(tp[:, :3, 3] - tm[:, :3, 3]) / (2 * h), omega], axis=1)


@pytest.mark.parametrize("name", sorted(MECHANISMS))
def test_columns_are_central_differences_of_forward(name):
    m = MECHANISMS[name]
    q = oracles.random_q(m, N, seed=3)
    J = m.jacobian(q=q)
    assert J.shape == (N, 6, 4) and J.dtype == np.float64
    h = 1e-6
    for k in range(4):
        step = np.zeros(4)
        step[k] = h
        np.testing.assert_allclose(J[:, :, k], twists(m, q + step, q - step, q, h), rtol=0, atol=1e-8)


def test_hand_values_at_neutral():
    # Every axis a frame axis at q = 0: d O5/dθr = ŷ × (l2+l3+l4, 0, 0), d O5/dφ = ẑ × (l3+l4, 0, 0),
    # ψ about the x axis through O5, d O5/dθf = ŷ × (l4, 0, 0).
    c = M.chain
    want = np.zeros((6, 4))
    want[2, 0], want[4, 0] = -(c.l2 + c.l3 + c.l4), 1
    want[1, 1], want[5, 1] = c.l3 + c.l4, 1
    want[3, 2] = 1
    want[2, 3], want[4, 3] = -c.l4, 1
    np.testing.assert_allclose(M.jacobian(0, 0, 0, 0), want, rtol=0, atol=1e-15)


@pytest.mark.parametrize("name", sorted(MECHANISMS))
def test_pinocchio_frame_jacobian(name):
    m = MECHANISMS[name]
    model = pinocchio.buildModelFromXML(m.to_urdf())
    data = model.createData()
    frame = model.getFrameId("front_unit", pinocchio.BODY)
    q = oracles.random_q(m, 500, seed=5)
    J = m.jacobian(q=q)
    worst = 0.0
    for k, qk in enumerate(q):
        direct = pinocchio.computeFrameJacobian(model, data, qk, frame, pinocchio.LOCAL_WORLD_ALIGNED)
        worst = max(worst, float(np.max(np.abs(J[k] - direct))))
    print(f"Pinocchio computeFrameJacobian ({name}): max |error| over {len(q)} configurations {worst:.1e}")
    assert worst < 1e-12


def test_lengths_columns_are_the_angle_columns_times_the_joint_rate_per_cylinder_speed():
    q = oracles.random_q(M, N, seed=7)
    J, JL = M.jacobian(q=q), M.jacobian(q=q, wrt="lengths")
    for k, cylinder in ACTUATED.items():
        dtheta_dl = asmkin.joint_rate(M, cylinder, q[:, k], 1.0)  # rad/s per m/s of the cylinder
        np.testing.assert_allclose(JL[:, :, k], J[:, :, k] * dtheta_dl[:, None], rtol=1e-14, atol=0)
        arm = M.linkage(cylinder).moment_arm(q[:, k])
        np.testing.assert_allclose(JL[:, :, k] * arm[:, None], J[:, :, k], rtol=1e-14, atol=1e-17)
    np.testing.assert_array_equal(JL[:, :, 2], J[:, :, 2])  # ψ, passive: per radian


def test_lengths_columns_are_central_differences_over_the_length():
    q = oracles.random_q(M, 300, seed=9)
    JL = M.jacobian(q=q, wrt="lengths")
    h = 1e-7
    for k, cylinder in ACTUATED.items():
        length = M.linkage(cylinder).length(q[:, k])
        plus, minus = q.copy(), q.copy()
        plus[:, k] = M.linkage(cylinder).angle(length + h)
        minus[:, k] = M.linkage(cylinder).angle(length - h)
        np.testing.assert_allclose(JL[:, :, k], twists(M, plus, minus, q, h), rtol=0, atol=2e-5)


def test_push_pull_steer_the_left_cylinder_moves_the_other_way():
    # One φ, two lengths: per metre of BC the left cylinder AD shortens by dl_AD/dφ / dl_BC/dφ < 0.
    phi = np.linspace(M.joint_ranges().steer.lo, M.joint_ranges().steer.hi, 11)[1:-1]
    ratio = M.linkage(Cylinder.steer_left).moment_arm(phi) / M.linkage(Cylinder.steer_right).moment_arm(phi)
    assert np.all(ratio < 0)


@pytest.mark.parametrize("wrt", ["angles", "lengths"])
def test_same_bits_for_any_thread_count_and_the_scalar_call(wrt):
    q = oracles.random_q(M, 70000, seed=13)
    one = M.jacobian(q=q, wrt=wrt, threads=1)
    for t in (2, 3, 7):
        assert np.array_equal(M.jacobian(q=q, wrt=wrt, threads=t), one)
    for i in (0, 63, 64, 69999):
        assert np.array_equal(M.jacobian(*q[i], wrt=wrt), one[i])
    out = np.zeros_like(one)  # 13 MB in mapped pages: the non-temporal stores (docs/performance.md)
    for t in (1, 2):
        assert M.jacobian(q=q, wrt=wrt, out=out, threads=t) is out and np.array_equal(out, one)


def test_broadcasting_and_scalar_shape():
    assert M.jacobian(0.0, 0.0, 0.0, 0.0).shape == (6, 4)
    J = M.jacobian(np.zeros((2, 1)), np.linspace(-0.2, 0.2, 3), 0.0, 0.0)
    assert J.shape == (2, 3, 6, 4)
    np.testing.assert_array_equal(J[1, 2], M.jacobian(0.0, 0.2, 0.0, 0.0))


def test_limits():
    hi = M.joint_ranges().steer.hi
    with pytest.raises(ValueError, match=r"^phi\[1\] = .*outside the steer range"):
        M.jacobian(0.0, [0.0, hi + 0.1], 0.0, 0.0)
    J = M.jacobian(0.0, [0.1, hi + 0.1, np.nan], 0.0, 0.0, limits="nan")
    assert np.isnan(J[1:]).all()
    np.testing.assert_array_equal(J[0], M.jacobian(0.0, 0.1, 0.0, 0.0))
    assert np.isfinite(M.jacobian(0.0, hi + 0.1, 0.0, 0.0, limits="ignore")).all()
    with pytest.raises(ValueError, match=r"^theta_f = nan: must be finite"):
        M.jacobian(0.0, 0.0, 0.0, np.nan, limits="ignore")


def test_bad_arguments_name_themselves():
    with pytest.raises(ValueError, match=r"^wrt = 'angle': must be 'angles' or 'lengths'"):
        M.jacobian(q=[0, 0, 0, 0], wrt="angle")
    with pytest.raises(TypeError, match=r"^wrt: expected a str"):
        M.jacobian(q=[0, 0, 0, 0], wrt=1)
    dead = M.linkage(Cylinder.steer_right).branch()[1]
    with pytest.raises(ValueError, match=r"^phi = .*: a dead centre of steer_right"):
        M.jacobian(0.0, dead, 0.0, 0.0, wrt="lengths", limits="ignore")
    with pytest.raises(ValueError, match="wrong shape"):
        M.jacobian(q=np.zeros((3, 4)), out=np.empty((3, 4, 6)))
    with pytest.raises(TypeError, match="give either q or the angles, not both"):
        M.jacobian(0.0, q=[0, 0, 0, 0])
