"""cylinder_motion and cylinder_flows (docs/modes.md): lengths, speeds and accelerations of the cylinders
along a motion of the joints, and the oil flows. The second formulation is the pin coordinates of
oracles.py (never CylinderLinkage) along the same analytic joint motion, differentiated in time by central
differences of the lengths; the flows by the areas written out by hand."""

import math
import pickle

import asmkin
import numpy as np
import oracles
import pytest
from asmkin import CylinderSpec

M = oracles.local_mechanism()
GEOM = oracles.geometry_tuples(M)
BORE, ROD = 0.040, 0.022
HYDRAULIC = M.replace(cylinder=CylinderSpec(0.150, 0.053, BORE, ROD))
A_CAP, A_ROD = math.pi / 4 * BORE**2, math.pi / 4 * (BORE**2 - ROD**2)
NAMES = ("steer_right", "steer_left", "rear_pitch", "front_pitch")
JOINT = {"steer_right": "phi", "steer_left": "phi", "rear_pitch": "theta_r", "front_pitch": "theta_f"}


def _joint_motion():
    """Smooth motions inside the local design's ranges: θ(t) = centre + amplitude·sin(ω t + phase)."""
    r = M.joint_ranges()
    out = {}
    for key, rng, w, phase in (
        ("theta_r", r.rear_pitch, 1.3, 0.2),
        ("phi", r.steer, 0.9, 1.0),
        ("theta_f", r.front_pitch, 2.1, -0.4),
    ):
        centre, amplitude = (rng.lo + rng.hi) / 2, 0.4 * (rng.hi - rng.lo)
        out[key] = lambda t, c=centre, a=amplitude, w=w, p=phase: c + a * np.sin(w * t + p)
    return out


MOTION = _joint_motion()


def _pin_lengths(t):
    """The four lengths [m] at times t from the pin coordinates (oracles), at the analytic angles."""
    angle = {k: f(np.asarray(t, dtype=float)) for k, f in MOTION.items()}
    out = {}
    for name in NAMES:
        joint = {"phi": "steer", "theta_r": "rear_pitch", "theta_f": "front_pitch"}[JOINT[name]]
        out[name] = np.array([oracles.lengths_of(GEOM, joint, a)[name] for a in np.atleast_1d(angle[JOINT[name]])])
    return out


def test_motion_from_callables_matches_differences_of_the_pin_lengths():
    t = np.linspace(0.0, 3.0, 31)
    m = asmkin.cylinder_motion(M, t, **MOTION)
    assert m._fields == ("t", "lengths", "speeds", "accelerations")
    assert m.speeds._fields == NAMES
    h = 1e-3
    lo, mid, hi = _pin_lengths(t - h), _pin_lengths(t), _pin_lengths(t + h)
    for name in NAMES:
        np.testing.assert_allclose(getattr(m.lengths, name), mid[name], rtol=0, atol=1e-14)
        speed = (hi[name] - lo[name]) / (2 * h)  # error h²/6·l''' ≈ 1e-8 m/s
        accel = (hi[name] - 2 * mid[name] + lo[name]) / h**2  # error h²/12·l'''' + rounding 4e-16 m / h²
        np.testing.assert_allclose(getattr(m.speeds, name), speed, rtol=0, atol=2e-7)
        np.testing.assert_allclose(getattr(m.accelerations, name), accel, rtol=0, atol=2e-6)
        assert np.abs(speed).max() > 1e-3 and np.abs(accel).max() > 1e-3  # the joints do move
        assert getattr(m.lengths, name).dtype == np.float64 and getattr(m.speeds, name).shape == t.shape


def test_motion_from_samples_converges_at_second_order():
    errors = []
    for n in (201, 401):
        t = np.linspace(0.0, 3.0, n)
        samples = {k: f(t) for k, f in MOTION.items()}
        exact = asmkin.cylinder_motion(M, t, **MOTION)
        m = asmkin.cylinder_motion(M, t, **samples)
        np.testing.assert_array_equal(m.lengths.front_pitch, exact.lengths.front_pitch)
        errors.append(max(np.abs(m.speeds.rear_pitch - exact.speeds.rear_pitch).max(), 1e-300))
    assert errors[0] < 1e-5 and 3.0 < errors[0] / errors[1] < 5.0  # np.gradient, edge_order=2: O(dt²)


def test_constant_and_missing_joints_do_not_move():
    t = np.linspace(0.0, 1.0, 5)
    m = asmkin.cylinder_motion(M, t, theta_f=MOTION["theta_f"], phi=0.1)
    for name in ("steer_right", "steer_left", "rear_pitch"):
        assert not getattr(m.speeds, name).any() and not getattr(m.accelerations, name).any()
    np.testing.assert_allclose(m.lengths.steer_right, oracles.lengths_of(GEOM, "steer", 0.1)["steer_right"], atol=1e-15)
    np.testing.assert_allclose(
        m.lengths.rear_pitch, oracles.lengths_of(GEOM, "rear_pitch", 0.0)["rear_pitch"], atol=1e-15
    )


def test_flows_follow_the_areas_and_the_sign_rule():
    t = np.linspace(0.0, 3.0, 31)
    motion = asmkin.cylinder_motion(HYDRAULIC, t, **MOTION)
    f = asmkin.cylinder_flows(HYDRAULIC, motion)
    assert f._fields == ("cap", "rod", "pump_supply", "tank_return")
    supply = np.zeros_like(t)
    back = np.zeros_like(t)
    for name in NAMES:
        v = getattr(motion.speeds, name)
        cap, rod = A_CAP * v, -A_ROD * v  # > 0 into the chamber: extending fills the cap side
        np.testing.assert_allclose(getattr(f.cap, name), cap, rtol=1e-15, atol=0)
        np.testing.assert_allclose(getattr(f.rod, name), rod, rtol=1e-15, atol=0)
        n = 2 if name == "rear_pitch" else 1
        supply += n * np.where(v > 0, cap, rod)  # the filling chamber is on the pump
        back += n * np.where(v > 0, -rod, -cap)
    np.testing.assert_allclose(f.pump_supply, supply, rtol=1e-14, atol=1e-20)
    np.testing.assert_allclose(f.tank_return, back, rtol=1e-14, atol=1e-20)
    assert (f.pump_supply >= 0).all() and (f.tank_return >= 0).all()
    # The difference is the rod volume swept: Σ n·π/4·d²·dl/dt.
    rods = sum((2 if n == "rear_pitch" else 1) * math.pi / 4 * ROD**2 * getattr(motion.speeds, n) for n in NAMES)
    np.testing.assert_allclose(f.pump_supply - f.tank_return, rods, rtol=0, atol=1e-18)


def test_results_pickle_field_by_field():
    t = np.linspace(0.0, 1.0, 4)
    motion = asmkin.cylinder_motion(HYDRAULIC, t, **MOTION)
    flows = asmkin.cylinder_flows(HYDRAULIC, motion)
    for value in (motion, flows):
        back = pickle.loads(pickle.dumps(value))
        assert type(back) is type(value)
        np.testing.assert_equal(tuple(back), tuple(value))


def test_limits_nan_masks_the_times_outside_a_range():
    t = np.linspace(0.0, 1.0, 5)
    out = np.array([0.0, 0.1, 5.0, 0.1, 0.0])
    with pytest.raises(ValueError, match=r"phi\[2\] = 5: outside the steer range"):
        asmkin.cylinder_motion(M, t, phi=out)
    m = asmkin.cylinder_motion(M, t, phi=out, limits="nan")
    assert np.isnan(m.lengths.steer_left[2]) and np.isnan(m.speeds.steer_right[2])
    assert np.isfinite(m.lengths.rear_pitch).all()


def test_plot_cylinder_motion_draws_lengths_speeds_and_flows():
    pytest.importorskip("matplotlib")
    from asmkin import transmission_plot

    t = np.linspace(0.0, 3.0, 61)
    motion = asmkin.cylinder_motion(HYDRAULIC, t, **MOTION)
    flows = asmkin.cylinder_flows(HYDRAULIC, motion)
    fig = transmission_plot.plot_cylinder_motion(motion, flows)
    axes = fig.axes
    assert len(axes) == 4
    line = axes[1].get_lines()[2]  # speeds, rear_pitch, in mm/s
    np.testing.assert_allclose(line.get_ydata(), 1e3 * motion.speeds.rear_pitch)
    assert [ln.get_label() for ln in axes[3].get_lines()[:2]] == ["pump supply", "tank return"]
    np.testing.assert_allclose(axes[3].get_lines()[0].get_ydata(), 6e4 * flows.pump_supply)  # L/min
    assert len(transmission_plot.plot_cylinder_motion(motion).axes) == 3
