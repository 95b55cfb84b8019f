"""vehicle.hpp through Python: turning radii against the instantaneous centre found by intersecting the
units' lateral lines, at random steer angles; paths against a second integration (scipy solve_ivp of a
hinge-based formulation solved by linear algebra); the result types, shapes and keywords; plotting. The
circles of a constant steer angle, the no-slip conditions and the nose rise against the printed chain are
tested in tests/cpp/test_vehicle.cpp, the errors in test_errors_table.py."""

import math
import pickle

import asmkin
import numpy as np
import oracles
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from oracles import paper_frames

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


@given(st.floats(0.0, 1.0))
def test_turning_radius_property_instantaneous_centre(u):
    """At any steer angle of the range: |R_rear| is the distance from O1 to the instantaneous centre and
    |R_front| from O5, both signed like phi; the hinge is equidistant from both: R_rear² + a² = R_front² + b²
    (the centre sees O1 and O5 at right angles to the units, the hinge a from O1 and b from O5)."""
    phi = STEER.lo + u * (STEER.hi - STEER.lo)
    assume(abs(phi) > 1e-6)  # straight ahead: infinite radii (test_turning_radius_straight_scalar_and_shapes)
    r = M.turning_radius(phi)
    assert isinstance(r, asmkin.TurningRadius)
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


def test_min_turning_radius(reference):
    for m in (M, reference):
        s = m.joint_ranges().steer
        t = m.min_turning_radius()
        assert isinstance(t, asmkin.MinTurningRadius)
        assert t.phi_left == s.hi and t.phi_right == s.lo
        assert t.left == tuple(float(x) for x in m.turning_radius(s.hi))
        assert t.right == tuple(float(x) for x in m.turning_radius(s.lo))
    # The reference design: a = 0.95 m, b = 1.0 m, phi_max = 0.4198 rad (README).
    t = reference.min_turning_radius()
    c, s = math.cos(t.phi_left), math.sin(t.phi_left)
    assert t.left.rear == pytest.approx((0.95 * c + 1.0) / s, rel=1e-14)
    assert t.left.front == pytest.approx((0.95 + 1.0 * c) / s, rel=1e-14)


# ---- paths ------------------------------------------------------------------------------------------


def test_arrays_and_callable_give_the_same_path():
    t = np.linspace(0, 5, 501)
    f = lambda tt: 0.3 * np.sin(tt)  # noqa: E731
    a = M.articulated_path(t, f(t), speed=np.linspace(1, 2, 501))
    assert isinstance(a, asmkin.VehiclePath)
    assert a.rear.shape == (501, 3) and a.front.shape == (501, 3) and a.offtracking.shape == (501,)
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


def test_path_errors():
    # test_errors_table.py runs the articulated_path rows of docs/errors.md; these name an element of
    # speed and a bool dtype of phi.
    t = np.linspace(0, 1, 5)
    with pytest.raises(ValueError, match=r"speed\[0\] = nan"):
        M.articulated_path(t, np.zeros(5), speed=[np.nan, 1, 1, 1, 1])
    with pytest.raises(TypeError, match="phi: expected real numbers"):
        M.articulated_path(t, np.zeros(5, dtype=bool))


def test_planar_pose_value_type():
    p = asmkin.PlanarPose(x=1.5, y=-2.0, heading=0.25)
    assert eval(repr(p), {"PlanarPose": asmkin.PlanarPose}) == p
    assert pickle.loads(pickle.dumps(p)) == p
    assert p != asmkin.PlanarPose()
    assert (p == 3) is False


# ---- the nose of the front unit -----------------------------------------------------------------------


def test_reference_nose_rise_spans_the_front_pitch_range(reference):
    # The reference design: the nose (l4 = 0.75 m ahead of O5) spans 2 l4 (sin(theta_f_hi) - sin(theta_f_lo)).
    f = reference.joint_ranges().front_pitch
    r = reference.nose_rise(3)
    assert r.nose[-1, 2] - r.nose[0, 2] == pytest.approx(1.5 * (math.sin(f.hi) - math.sin(f.lo)), rel=1e-12)


def test_nose_rise_options():
    r = M.nose_rise(4, nose=[0.2, 0.1, -0.3], theta_r=0.1, phi=-0.2, psi=0.05)
    assert isinstance(r, asmkin.NoseRise)
    for k in range(4):
        p = paper_frames(oracles.LOCAL_CHAIN, (0.1, -0.2, 0.05, r.theta_f[k]))[4] @ [0.2, 0.1, -0.3, 1.0]
        np.testing.assert_allclose(r.nose[k], p[:3], atol=1e-12)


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


def test_plot_turning_radius_draws_both_radii_and_their_difference():
    """The curves against R_rear = (a cos φ + b)/sin φ, R_front = (a + b cos φ)/sin φ from the chain by hand."""
    pytest.importorskip("matplotlib")
    fig = asmkin.plot_turning_radius(M, samples=50)
    radii, gap = fig.axes
    a, b = M.chain.l1 + M.chain.l2, M.chain.l3 + M.chain.l4
    rear, front = radii.lines[0], radii.lines[1]
    phi = rear.get_xdata()
    assert len(phi) == 50 and phi[-1] == M.joint_ranges().steer.hi
    np.testing.assert_allclose(rear.get_ydata(), (a * np.cos(phi) + b) / np.sin(phi), rtol=1e-12)
    np.testing.assert_allclose(front.get_ydata(), (a + b * np.cos(phi)) / np.sin(phi), rtol=1e-12)
    np.testing.assert_allclose(gap.lines[0].get_ydata(), 1e3 * (b - a) * np.tan(phi / 2), rtol=1e-9)
    end = M.joint_ranges().steer.hi
    assert radii.lines[2].get_xdata()[0] == end
    assert radii.lines[2].get_ydata()[0] == pytest.approx((a * math.cos(end) + b) / math.sin(end), rel=1e-12)
    assert radii.get_ylabel() == "turning radius [m]" and gap.get_ylabel() == "R_rear − R_front [mm]"
