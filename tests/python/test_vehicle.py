"""vehicle.hpp through Python: turning radii against the instantaneous centre found by intersecting the
units' lateral lines; paths against circles about it, the no-slip conditions (finite differences on the
output) and a second integration (scipy solve_ivp of a hinge-based formulation solved by linear algebra);
the nose rise against the printed chain and the front pitch pin geometry; plotting; errors."""

import math
import pickle

import asmkin
import numpy as np
import oracles
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from oracles import front_length, paper_frames

M = oracles.local_mechanism()
L1, L2, L3, L4 = oracles.LOCAL_CHAIN
A, B = L1 + L2, L3 + L4
STEER = M.joint_ranges().steer


def centre_of_rotation(phi):
    """Rear frame: O1's lateral line x = 0 meets the front's lateral line through O5."""
    o5 = np.array([A + B * math.cos(phi), B * math.sin(phi)])
    n = np.array([-math.sin(phi), math.cos(phi)])
    y, _s = np.linalg.solve(np.array([[0.0, -n[0]], [1.0, -n[1]]]), o5)
    return np.array([0.0, y]), o5


# ---- turning radius ---------------------------------------------------------------------------------


def test_turning_radius_is_the_distance_from_the_instantaneous_centre():
    phis = np.linspace(STEER.lo, STEER.hi, 41)
    phis = phis[phis != 0.0]
    r = M.turning_radius(phis)
    assert isinstance(r, asmkin.TurningRadius) and r.rear.shape == phis.shape
    for k, phi in enumerate(phis):
        c, o5 = centre_of_rotation(phi)
        sign = math.copysign(1.0, phi)
        assert r.rear[k] == pytest.approx(sign * np.linalg.norm(c), rel=1e-12)
        assert r.front[k] == pytest.approx(sign * np.linalg.norm(c - o5), rel=1e-12)
        assert (c[1] > 0) == (phi > 0)  # phi > 0: a left turn, the centre on the left
    np.testing.assert_allclose(r.rear - r.front, (B - A) * np.tan(phis / 2), atol=1e-12)


@given(st.floats(0.0, 1.0))
def test_turning_radius_property_instantaneous_centre(u):
    """At any steer angle of the range: |R_rear| is the distance from O1 to the instantaneous centre and
    |R_front| from O5, both signed like phi; the hinge is equidistant from both: R_rear² + a² = R_front² + b²
    (the centre sees O1 and O5 at right angles to the units, the hinge a from O1 and b from O5)."""
    phi = STEER.lo + u * (STEER.hi - STEER.lo)
    assume(abs(phi) > 1e-6)  # straight ahead: infinite radii (test_turning_radius_straight_scalar_and_shapes)
    r = M.turning_radius(phi)
    c, o5 = centre_of_rotation(phi)
    sign = math.copysign(1.0, phi)
    assert float(r.rear) == pytest.approx(sign * np.linalg.norm(c), rel=1e-11)
    assert float(r.front) == pytest.approx(sign * np.linalg.norm(c - o5), rel=1e-11)
    assert float(r.rear) ** 2 + A**2 == pytest.approx(float(r.front) ** 2 + B**2, rel=1e-11)


def test_turning_radius_straight_scalar_and_shapes():
    r = M.turning_radius(0.0)
    assert r.rear == math.inf and r.front == math.inf
    assert np.ndim(r.rear) == 0
    assert M.turning_radius([[0.1, 0.2]]).front.shape == (1, 2)
    assert M.turning_radius(-0.2).rear == pytest.approx(-M.turning_radius(0.2).rear, rel=1e-15)


def test_turning_radius_errors():
    with pytest.raises(ValueError, match=r"phi = 0.9: outside the steer range"):
        M.turning_radius(0.9)
    with pytest.raises(ValueError, match=r"phi\[1\] = 0.9: outside the steer range"):
        M.turning_radius([0.1, 0.9])
    assert math.isfinite(M.turning_radius(0.9, check_limits=False).rear)
    with pytest.raises(ValueError, match=r"\|phi\| < pi/2"):
        M.turning_radius(2.0, check_limits=False)
    with pytest.raises(ValueError, match="phi = nan"):
        M.turning_radius(np.nan)
    with pytest.raises(TypeError, match="phi: expected real numbers"):
        M.turning_radius(True)


def test_min_turning_radius(reference):
    for m in (M, reference):
        s = m.joint_ranges().steer
        t = m.min_turning_radius()
        assert isinstance(t, asmkin.MinTurningRadius)
        assert t.phi_left == s.hi and t.phi_right == s.lo
        assert t.left == tuple(float(x) for x in m.turning_radius(s.hi))
        assert t.right == tuple(float(x) for x in m.turning_radius(s.lo))
        inner = m.turning_radius(np.linspace(0.01, 0.99, 50) * s.hi)
        assert (inner.rear > t.left.rear).all() and (inner.front > t.left.front).all()
    # The reference design: a = 0.95 m, b = 1.0 m, phi_max = 0.4198 rad (README).
    t = reference.min_turning_radius()
    c, s = math.cos(t.phi_left), math.sin(t.phi_left)
    assert t.left.rear == pytest.approx((0.95 * c + 1.0) / s, rel=1e-14)
    assert t.left.front == pytest.approx((0.95 + 1.0 * c) / s, rel=1e-14)


# ---- paths ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("phi", [0.3, -0.25])
def test_constant_steer_gives_circles_and_the_steady_offtracking(phi):
    t = np.linspace(0.0, 40.0, 4001)
    start = asmkin.PlanarPose(x=0.5, y=1.0, heading=-0.4)
    path = M.articulated_path(t, np.full_like(t, phi), speed=1.2, start=start)
    assert isinstance(path, asmkin.VehiclePath)
    assert path.rear.shape == (4001, 3) and path.front.shape == (4001, 3) and path.offtracking.shape == (4001,)
    r = M.turning_radius(phi)
    c_rear, _ = centre_of_rotation(phi)
    ch, sh = math.cos(start.heading), math.sin(start.heading)
    c = np.array([start.x, start.y]) + np.array([[ch, -sh], [sh, ch]]) @ c_rear
    np.testing.assert_allclose(np.linalg.norm(path.rear[:, :2] - c, axis=1), abs(r.rear), atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(path.front[:, :2] - c, axis=1), abs(r.front), atol=1e-9)
    np.testing.assert_allclose(path.front[:, 2], path.rear[:, 2] + phi, atol=1e-12)
    defined = ~np.isnan(path.offtracking)
    assert defined[-1] and not defined[0]
    np.testing.assert_allclose(path.offtracking[defined], r.rear - r.front, atol=1e-9)


def test_arrays_and_callable_give_the_same_path():
    t = np.linspace(0, 5, 501)
    f = lambda tt: 0.3 * np.sin(tt)  # noqa: E731
    a = M.articulated_path(t, f(t), speed=np.linspace(1, 2, 501))
    b = M.articulated_path(t, f, speed=np.linspace(1, 2, 501))
    np.testing.assert_array_equal(a.rear, b.rear)
    np.testing.assert_array_equal(a.phi, b.phi)
    c = M.articulated_path(t, lambda tt: 0.2)  # a scalar is held constant
    np.testing.assert_array_equal(c.phi, 0.2)
    d = M.articulated_path(t, f(t), start=(0.0, 0.0, 0.0))
    e = M.articulated_path(t, f(t), start=asmkin.PlanarPose())
    np.testing.assert_array_equal(d.front, e.front)


def _hinge_model(t_end, phi, dphi, speed):
    """A second formulation (independent of the library's): the state is the hinge H and both headings;
    at each instant the unknowns (H', chi_r', chi_f') solve the linear system
        O1' = H' - a chi_r' n(chi_r) = v e(chi_r)        (rear: no slip, speed v)
        n(chi_f) . (H' + b chi_f' n(chi_f)) = 0           (front: no slip)
        chi_f' - chi_r' = phi'                            (the steer angle profile)."""
    from scipy.integrate import solve_ivp

    def rhs(t, s):
        chr_, chf = s[2], s[3]
        er, nr, nf = (
            np.array([math.cos(chr_), math.sin(chr_)]),
            np.array([-math.sin(chr_), math.cos(chr_)]),
            np.array([-math.sin(chf), math.cos(chf)]),
        )
        # unknowns x = (Hx', Hy', chi_r', chi_f')
        Amat = np.zeros((4, 4))
        rhs_ = np.zeros(4)
        Amat[0:2, 0:2] = np.eye(2)
        Amat[0:2, 2] = -A * nr
        rhs_[0:2] = speed(t) * er
        Amat[2, 0:2] = nf
        Amat[2, 3] = B  # n . n = 1
        Amat[3, 2], Amat[3, 3], rhs_[3] = -1.0, 1.0, dphi(t)
        return np.linalg.solve(Amat, rhs_)

    h0 = np.array([A, 0.0])  # O1 at the origin, heading 0
    sol = solve_ivp(rhs, (0, t_end), [h0[0], h0[1], 0.0, phi(0.0)], rtol=1e-12, atol=1e-12, dense_output=True)
    return sol


def test_path_matches_a_hinge_based_integration():
    amp, w = 0.8 * STEER.hi, 0.7
    phi = lambda t: amp * np.sin(w * t)  # noqa: E731
    dphi = lambda t: amp * w * np.cos(w * t)  # noqa: E731
    speed = lambda t: 1.0 + 0.3 * np.cos(0.4 * t)  # noqa: E731
    t = np.linspace(0, 15, 15001)
    path = M.articulated_path(t, phi, speed=speed(t), substeps=2)
    ref = _hinge_model(15.0, phi, dphi, speed).sol(t)
    h, chr_ = ref[0:2], ref[2]
    o1 = h - A * np.array([np.cos(chr_), np.sin(chr_)])
    np.testing.assert_allclose(path.rear[:, 0], o1[0], atol=2e-6)
    np.testing.assert_allclose(path.rear[:, 1], o1[1], atol=2e-6)
    np.testing.assert_allclose(path.rear[:, 2], chr_, atol=2e-6)
    np.testing.assert_allclose(path.front[:, 2], ref[3], atol=2e-6)


def test_path_satisfies_the_no_slip_conditions():
    t = np.linspace(0, 20, 20001)
    phi = 0.9 * STEER.hi * np.sin(0.5 * t)
    v = 1.0 + 0.5 * np.sin(0.3 * t)
    p = M.articulated_path(t, phi, speed=v, substeps=4)
    dt = t[2:] - t[:-2]
    vr = (p.rear[2:, :2] - p.rear[:-2, :2]) / dt[:, None]
    vf = (p.front[2:, :2] - p.front[:-2, :2]) / dt[:, None]
    chr_, chf = p.rear[1:-1, 2], p.front[1:-1, 2]
    lateral_rear = -np.sin(chr_) * vr[:, 0] + np.cos(chr_) * vr[:, 1]
    lateral_front = -np.sin(chf) * vf[:, 0] + np.cos(chf) * vf[:, 1]
    assert np.abs(lateral_rear).max() < 1e-5
    assert np.abs(lateral_front).max() < 1e-5
    np.testing.assert_allclose(np.linalg.norm(vr, axis=1), v[1:-1], atol=1e-5)


def test_offtracking_sign_left_and_right():
    t = np.linspace(0, 30, 3001)
    left = M.articulated_path(t, np.full_like(t, 0.3))
    right = M.articulated_path(t, np.full_like(t, -0.3))
    r = M.turning_radius(0.3)
    # b > a here: the rear centre runs outside the front's path, i.e. to its right in a left turn.
    assert B > A and r.rear > r.front
    assert np.nanmin(left.offtracking) > 0 and np.nanmax(right.offtracking) < 0
    np.testing.assert_allclose(np.nanmax(left.offtracking), -np.nanmin(right.offtracking), atol=1e-12)


def test_path_errors():
    t = np.linspace(0, 1, 5)
    with pytest.raises(ValueError, match=r"t\[2\] = 0.25: must be greater than t\[1\]"):
        M.articulated_path([0, 0.25, 0.25, 1], np.zeros(4))
    with pytest.raises(ValueError, match="t: expected a 1-D array"):
        M.articulated_path(np.zeros((2, 2)), np.zeros(4))
    with pytest.raises(ValueError, match="phi: 3 samples"):
        M.articulated_path(t, np.zeros(3))
    with pytest.raises(ValueError, match=r"phi\(t\): the callable returned shape \(2,\)"):
        M.articulated_path(t, lambda tt: np.zeros(2))
    with pytest.raises(ValueError, match=r"phi\[4\] = 1: outside the steer range"):
        M.articulated_path(t, [0, 0, 0, 0, 1.0])
    with pytest.raises(ValueError, match=r"speed\[0\] = nan"):
        M.articulated_path(t, np.zeros(5), speed=[np.nan, 1, 1, 1, 1])
    with pytest.raises(ValueError, match="substeps = 0"):
        M.articulated_path(t, np.zeros(5), substeps=0)
    with pytest.raises(ValueError, match=r"start: expected a PlanarPose or \(x, y, heading\)"):
        M.articulated_path(t, np.zeros(5), start=(0, 0))
    with pytest.raises(ValueError, match=r"start\.y = inf"):
        M.articulated_path(t, np.zeros(5), start=(0, np.inf, 0))
    with pytest.raises(TypeError, match="phi: expected real numbers"):
        M.articulated_path(t, np.zeros(5, dtype=bool))
    with pytest.raises(ValueError, match=r"PlanarPose\.heading = nan"):
        asmkin.PlanarPose(heading=np.nan)


def test_planar_pose_value_type():
    p = asmkin.PlanarPose(x=1.5, y=-2.0, heading=0.25)
    assert eval(repr(p), {"PlanarPose": asmkin.PlanarPose}) == p
    assert pickle.loads(pickle.dumps(p)) == p
    assert p != asmkin.PlanarPose()
    assert (p == 3) is False


# ---- the nose of the front unit -----------------------------------------------------------------------


def _theta_f_of_length(length):
    """Fig. 7 pin geometry inverted by bisection (the length falls as theta_f grows)."""
    lo, hi = -1.5, 1.5
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if front_length(oracles.LOCAL_FRONT, mid) > length:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def test_nose_rise_against_the_printed_chain():
    r = M.nose_rise(31)
    assert isinstance(r, asmkin.NoseRise)
    f = M.joint_ranges().front_pitch
    assert r.front_pitch[0] == pytest.approx(front_length(oracles.LOCAL_FRONT, f.hi), abs=1e-12)
    assert r.front_pitch[-1] == pytest.approx(front_length(oracles.LOCAL_FRONT, f.lo), abs=1e-12)
    assert np.all(np.diff(r.front_pitch) > 0)
    for k, length in enumerate(r.front_pitch):
        tf = _theta_f_of_length(length)
        assert r.theta_f[k] == pytest.approx(tf, abs=1e-10)
        nose = paper_frames(oracles.LOCAL_CHAIN, (0.0, 0.0, 0.0, tf))[4] @ np.array([L4, 0, 0, 1.0])
        np.testing.assert_allclose(r.nose[k], nose[:3], atol=1e-10)
    # d(height)/d(length) by central differences through the pin geometry.
    h = 1e-6
    for k in (1, 15, 29):
        length = r.front_pitch[k]
        z = [
            (paper_frames(oracles.LOCAL_CHAIN, (0, 0, 0, _theta_f_of_length(x)))[4] @ [L4, 0, 0, 1])[2]
            for x in (length - h, length + h)
        ]
        assert r.dz_dl[k] == pytest.approx((z[1] - z[0]) / (2 * h), rel=1e-5)


def test_retracting_the_front_pitch_cylinder_lowers_the_nose(reference):
    """docs/vehicle.md: with eqs. (5) and (25) as printed, retracting gives theta_f > 0, nose down."""
    for m in (M, reference):
        r = m.nose_rise(51)
        assert (r.dz_dl > 0).all()
        assert r.theta_f[0] > 0 and r.nose[0, 2] < 0  # fully retracted: nose below the rear x axis
        assert r.theta_f[-1] < 0 and r.nose[-1, 2] > 0  # fully extended: above
    # The reference design: the nose (l4 = 0.75 m ahead of O5) spans 2 l4 (sin(theta_f_hi) - sin(theta_f_lo)).
    f = reference.joint_ranges().front_pitch
    r = reference.nose_rise(3)
    assert r.nose[-1, 2] - r.nose[0, 2] == pytest.approx(1.5 * (math.sin(f.hi) - math.sin(f.lo)), rel=1e-12)


def test_nose_rise_options_and_errors():
    r = M.nose_rise(4, nose=[0.2, 0.1, -0.3], theta_r=0.1, phi=-0.2, psi=0.05)
    for k in range(4):
        p = paper_frames(oracles.LOCAL_CHAIN, (0.1, -0.2, 0.05, r.theta_f[k]))[4] @ [0.2, 0.1, -0.3, 1.0]
        np.testing.assert_allclose(r.nose[k], p[:3], atol=1e-12)
    with pytest.raises(ValueError, match="samples = 1"):
        M.nose_rise(1)
    with pytest.raises(ValueError, match=r"nose\[2\] = nan"):
        M.nose_rise(5, nose=[0, 0, np.nan])
    with pytest.raises(ValueError, match=r"nose: expected a point \(3,\)"):
        M.nose_rise(5, nose=[0, 0])
    with pytest.raises(ValueError, match=r"phi = 2: outside the steer range"):
        M.nose_rise(5, phi=2.0)


# ---- plotting -------------------------------------------------------------------------------------------


def test_plot_path_and_nose_rise():
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    t = np.linspace(0, 20, 201)
    fig = asmkin.plot_path(M.articulated_path(t, 0.3 * np.sin(0.5 * t)))
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    line = fig.axes[0].lines[0]
    np.testing.assert_array_equal(line.get_xdata(), M.articulated_path(t, 0.3 * np.sin(0.5 * t)).rear[:, 0])
    fig2 = asmkin.plot_nose_rise(M.nose_rise(21))
    assert isinstance(fig2, Figure) and len(fig2.axes) == 1
    np.testing.assert_allclose(fig2.axes[0].lines[0].get_ydata(), M.nose_rise(21).nose[:, 2] * 1e3)
    ax = Figure().add_subplot()
    assert asmkin.plot_nose_rise(M.nose_rise(5), ax=ax) is ax.figure
    with pytest.raises(ValueError, match="fig: must be an empty Figure"):
        asmkin.plot_path(M.articulated_path(t, np.zeros_like(t)), fig=fig)
    with pytest.raises(TypeError, match="path: expected a VehiclePath"):
        asmkin.plot_path(np.zeros(3))
    with pytest.raises(TypeError, match="rise: expected a NoseRise"):
        asmkin.plot_nose_rise(None)
