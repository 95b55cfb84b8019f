"""The hydraulic transmission (docs/modes.md) through Python: CylinderSpec's optional diameters (repr,
pickling, field writes), oil volumes, velocity and torque as properties over the ranges (a round trip, the
torque against a difference quotient of the virtual work, the power balance), broadcasting and errors, and
the data of asmkin.transmission_plot. Lengths and moment arms are taken from the pin coordinates of
oracles.py, never from CylinderLinkage. The formulas at fixed angles (speed, joint rate against the
inverse, torque, steer push-pull, the areas by driving direction) and the diameters' validation are
tested in tests/cpp/test_transmission.cpp and test_errors_table.py."""

import math
import pickle

import asmkin
import numpy as np
import oracles
import pytest
from asmkin import Cylinder, CylinderSpec, Joint
from hypothesis import given
from hypothesis import strategies as st

M = oracles.local_mechanism()
GEOM = oracles.geometry_tuples(M)
RANGES = M.joint_ranges()
BORE, ROD = 0.040, 0.022
SPEC = CylinderSpec(0.150, 0.053, BORE, ROD)
HYDRAULIC = M.replace(cylinder=SPEC)
A_CAP = math.pi / 4 * BORE**2  # 1.2566e-3 m^2
A_ROD = math.pi / 4 * (BORE**2 - ROD**2)  # 8.7650e-4 m^2

CYLINDERS = [Cylinder.steer_right, Cylinder.steer_left, Cylinder.rear_pitch, Cylinder.front_pitch]
RANGE_OF = {
    Cylinder.steer_right: RANGES.steer,
    Cylinder.steer_left: RANGES.steer,
    Cylinder.rear_pitch: RANGES.rear_pitch,
    Cylinder.front_pitch: RANGES.front_pitch,
}
COUNT = {Cylinder.steer_right: 1, Cylinder.steer_left: 1, Cylinder.rear_pitch: 2, Cylinder.front_pitch: 1}


def pin_length(cylinder, t):
    return oracles.lengths_of(GEOM, oracles.JOINT_OF[cylinder.name], t)[cylinder.name]


def fd_arm(cylinder, t):
    """dl/dθ by a central difference of the pin distance."""
    return oracles.central_difference(lambda x: pin_length(cylinder, x), t)


# ---- CylinderSpec: the optional diameters ------------------------------------------------------------------


def test_cylinder_spec_keeps_its_positional_order_and_old_behaviour():
    s = CylinderSpec(0.150, 0.053)
    assert s.bore_diameter is None and s.rod_diameter is None and not s.has_areas()
    assert repr(s) == "CylinderSpec(retracted_length=0.15, stroke=0.053)"
    assert CylinderSpec.paper() == s
    d = CylinderSpec(0.150, 0.053, 0.04, 0.022)
    assert d == CylinderSpec(retracted_length=0.150, stroke=0.053, bore_diameter=0.04, rod_diameter=0.022)
    assert (d.bore_diameter, d.rod_diameter) == (0.04, 0.022)
    assert d != s and d != s
    assert d != CylinderSpec(0.150, 0.053, 0.04, 0.02)


def test_cylinder_spec_areas():
    assert SPEC.has_areas()
    assert SPEC.piston_area == pytest.approx(math.pi / 4 * 0.04**2, rel=1e-15)
    assert SPEC.annulus_area == pytest.approx(math.pi / 4 * (0.04**2 - 0.022**2), rel=1e-14)
    with pytest.raises(ValueError, match="bore_diameter and rod_diameter are not given: piston_area"):
        _ = CylinderSpec.paper().piston_area
    with pytest.raises(ValueError, match="annulus_area"):
        _ = CylinderSpec.paper().annulus_area


@pytest.mark.parametrize("spec", [SPEC, CylinderSpec(0.15, 0.053), CylinderSpec(0.15, 1 / 30, 1 / 7, 0.1)])
def test_cylinder_spec_repr_and_pickle_round_trip(spec):
    ns = {}
    exec("from asmkin import *", ns)
    assert eval(repr(spec), ns) == spec
    back = pickle.loads(pickle.dumps(spec))
    assert back == spec and back is not spec


def test_cylinder_spec_repr_with_diameters():
    assert repr(SPEC) == "CylinderSpec(retracted_length=0.15, stroke=0.053, bore_diameter=0.04, rod_diameter=0.022)"


def test_cylinder_spec_unpickles_the_old_two_field_state():
    s = CylinderSpec.__new__(CylinderSpec)
    s.__setstate__((0.15, 0.053))
    assert s == CylinderSpec(0.15, 0.053)
    with pytest.raises(ValueError, match="expected 2 or 4 values"):
        CylinderSpec.__new__(CylinderSpec).__setstate__((0.15, 0.053, 0.04))


def test_cylinder_spec_diameter_replace_is_validated():
    s = CylinderSpec(0.15, 0.053, 0.04, 0.022)
    t = s.replace(rod_diameter=0.03)
    assert t.rod_diameter == 0.03 and t != SPEC
    assert t.replace(bore_diameter=0.05) == CylinderSpec(0.15, 0.053, 0.05, 0.03)
    with pytest.raises(ValueError, match=r"rod_diameter = 0\.06: must be less than bore_diameter = 0\.05"):
        CylinderSpec(0.15, 0.053, 0.05, 0.03).replace(rod_diameter=0.06)
    with pytest.raises(ValueError, match=r"rod_diameter = 0\.03: must be less than bore_diameter = 0\.02"):
        t.replace(bore_diameter=0.02)  # not above the rod
    with pytest.raises(ValueError, match=r"bore_diameter is not given"):
        t.replace(bore_diameter=None)
    assert t.replace(bore_diameter=None, rod_diameter=None) == CylinderSpec(0.15, 0.053)
    with pytest.raises(TypeError, match=r"^CylinderSpec\.replace: bore_diameter: expected float, got str"):
        t.replace(bore_diameter="wide")
    with pytest.raises(
        AttributeError, match=r"s = s\.replace\(bore_diameter=0\.05\), or on a Mechanism m = m\.replace"
    ):
        t.bore_diameter = 0.05
    assert s == CylinderSpec(0.15, 0.053, 0.04, 0.022)


def test_a_mechanism_carries_the_diameters_and_keeps_its_kinematics():
    assert HYDRAULIC.cylinder == SPEC
    assert HYDRAULIC != M
    assert repr(HYDRAULIC).count("bore_diameter=0.04") == 1
    assert pickle.loads(pickle.dumps(HYDRAULIC)) == HYDRAULIC
    assert HYDRAULIC.joint_ranges().steer == RANGES.steer
    assert HYDRAULIC.joint_ranges().front_pitch == RANGES.front_pitch


# ---- oil volumes ------------------------------------------------------------------------------------------


def test_displaced_volume_against_hand_formulas():
    v = asmkin.displaced_volume(SPEC, 0.010)
    assert v.net == pytest.approx(math.pi / 4 * ROD**2 * 0.010, rel=1e-12)
    assert isinstance(v, asmkin.OilVolume)
    dl = np.array([[-0.02], [0.0], [0.03]])
    w = asmkin.displaced_volume(SPEC, dl)
    assert w.cap.shape == (3, 1) and w.rod.shape == (3, 1)
    np.testing.assert_allclose(w.cap, A_CAP * dl, rtol=1e-14)
    np.testing.assert_allclose(w.rod, -A_ROD * dl, rtol=1e-14)
    assert w.rod[1, 0] == 0.0 and not np.signbit(w.rod[1, 0])


# ---- joints and cylinders ---------------------------------------------------------------------------------


def test_joint_helpers():
    assert asmkin.joint_of(Cylinder.steer_left) == Joint.steer
    assert asmkin.joint_of(Cylinder.rear_pitch) == Joint.rear_pitch
    assert asmkin.cylinders_of(Joint.steer) == [Cylinder.steer_right, Cylinder.steer_left]
    assert asmkin.cylinders_of(Joint.roll) == []
    assert [asmkin.cylinder_count(c) for c in CYLINDERS] == [1, 1, 2, 1]  # section 2: two rear pitch cylinders
    assert asmkin.joint_limits(M, Joint.roll) == tuple(M.roll_limits)
    assert asmkin.joint_limits(M, Joint.front_pitch) == tuple(RANGES.front_pitch)


# ---- velocity ---------------------------------------------------------------------------------------------


@given(st.floats(0.05, 0.95), st.floats(-1.0, 1.0, allow_nan=False))
def test_velocity_round_trip(x, rate):
    for cylinder in CYLINDERS:
        r = RANGE_OF[cylinder]
        t = r.lo + x * (r.hi - r.lo)
        speed = asmkin.cylinder_speed(M, cylinder, t, rate)
        assert asmkin.joint_rate(M, cylinder, t, speed) == pytest.approx(rate, rel=1e-12, abs=1e-15)


def test_velocity_broadcasts_and_names_elements():
    t = np.array([-0.1, 0.0, 0.2])
    out = asmkin.cylinder_speed(M, Cylinder.front_pitch, t[:, None], np.array([1.0, -2.0]))
    assert out.shape == (3, 2)
    np.testing.assert_allclose(out[:, 1], -2 * out[:, 0])
    assert np.ndim(asmkin.joint_rate(M, Cylinder.front_pitch, 0.1, 0.01)) == 0
    with pytest.raises(ValueError, match=r"^angle\[2\] = 5: outside the front pitch \(theta_f\) range"):
        asmkin.cylinder_speed(M, Cylinder.front_pitch, [0.0, 0.1, 5.0], 1.0)
    assert np.isfinite(asmkin.cylinder_speed(M, Cylinder.front_pitch, [0.0, 0.1, 5.0], 1.0, limits="ignore")).all()
    with pytest.raises(ValueError, match=r"^cylinder_speed = inf"):
        asmkin.joint_rate(M, Cylinder.front_pitch, 0.0, math.inf)
    with pytest.raises(ValueError, match="do not broadcast"):
        asmkin.cylinder_speed(M, Cylinder.front_pitch, [0.0, 0.1], [1.0, 2.0, 3.0])
    with pytest.raises(TypeError, match="angle"):
        asmkin.cylinder_speed(M, Cylinder.front_pitch, [True], 1.0)


def test_joint_rate_at_a_dead_centre_raises():
    # The local design's rear pitch range ends at a dead centre (lo): there dl/dθ = 0.
    assert RANGES.rear_pitch.lo_limit.kind == asmkin.LimitKind.dead_centre
    assert abs(fd_arm(Cylinder.rear_pitch, RANGES.rear_pitch.lo)) < 1e-8
    with pytest.raises(ValueError, match="dead centre"):
        asmkin.joint_rate(M, Cylinder.rear_pitch, RANGES.rear_pitch.lo, 0.01)
    assert asmkin.cylinder_speed(M, Cylinder.rear_pitch, RANGES.rear_pitch.lo, 1.0) == pytest.approx(0.0, abs=1e-12)


# ---- force ------------------------------------------------------------------------------------------------


@given(st.floats(0.02, 0.98), st.floats(-1.0, 1.0), st.floats(-5e4, 5e4), st.floats(-5e4, 5e4))
def test_torque_is_virtual_work_and_balances_the_power(x, rate, force, other):
    """For every cylinder: τ = n·F·dl/dθ (dl/dθ a difference quotient of the pin distance), and the power
    at the joint equals the power of the n cylinders, τ·θ' = n·F·l'. For the steer pair the same with
    both forces: τ·φ' = F_right·l'_BC + F_left·l'_AD."""
    for cylinder in CYLINDERS:
        r = RANGE_OF[cylinder]
        t = r.lo + x * (r.hi - r.lo)
        n = COUNT[cylinder]
        tau = asmkin.joint_torque(M, cylinder, t, force)
        assert tau == pytest.approx(n * force * fd_arm(cylinder, t), rel=1e-6, abs=1e-6 * abs(force))
        speed = asmkin.cylinder_speed(M, cylinder, t, rate)
        # (1e-290: products of subnormal inputs carry no relative precision)
        assert tau * rate == pytest.approx(n * force * speed, rel=1e-12, abs=1e-290)
    phi = RANGES.steer.lo + x * (RANGES.steer.hi - RANGES.steer.lo)
    tau = asmkin.steer_torque(M, phi, force, other)
    v_right = asmkin.cylinder_speed(M, Cylinder.steer_right, phi, rate)
    v_left = asmkin.cylinder_speed(M, Cylinder.steer_left, phi, rate)
    assert tau * rate == pytest.approx(
        force * v_right + other * v_left, rel=1e-9, abs=1e-12 * (abs(force) + abs(other)) * abs(rate) + 1e-290
    )


def test_cylinder_force_from_pressures():
    p = 16e6  # 160 bar
    assert asmkin.cylinder_force(SPEC, p, 0.0) == pytest.approx(p * A_CAP, rel=1e-14)  # 20.1 kN push
    assert asmkin.cylinder_force(SPEC, 0.0, p) == pytest.approx(-p * A_ROD, rel=1e-14)  # 14.0 kN pull
    out = asmkin.cylinder_force(SPEC, [[1e6], [2e6]], [0.0, 1e6])
    assert out.shape == (2, 2)
    np.testing.assert_allclose(
        out, [[1e6 * A_CAP, 1e6 * A_CAP - 1e6 * A_ROD], [2e6 * A_CAP, 2e6 * A_CAP - 1e6 * A_ROD]]
    )


def test_pressure_torque_steer_is_the_same_driven_left_and_right():
    p, t = 12e6, 0.1
    left_turn = asmkin.pressure_torque(HYDRAULIC, Joint.steer, t, p, 1)
    # The asymmetry of the areas: driven right at −t, the left cylinder pushes and the right one pulls, and by
    # mirror symmetry the torque is the same magnitude.
    assert asmkin.pressure_torque(HYDRAULIC, Joint.steer, -t, p, -1) == pytest.approx(-left_turn, rel=1e-9)


def test_pressure_torque_broadcasts_direction_and_checks_its_arguments():
    t = np.linspace(-0.2, 0.2, 5)
    out = asmkin.pressure_torque(HYDRAULIC, Joint.front_pitch, t, 1e7, np.array([[1], [-1]]))
    assert out.shape == (2, 5)
    assert np.all(out[0] > 0) and np.all(out[1] < 0)
    with pytest.raises(ValueError, match=r"^direction\[1\] = 0\.5: must be \+1"):
        asmkin.pressure_torque(HYDRAULIC, Joint.front_pitch, 0.0, 1e7, [1, 0.5])


def test_torque_errors_name_the_element():
    with pytest.raises(ValueError, match=r"^phi\[0\] = -3: outside the steer \(phi\) range"):
        asmkin.steer_torque(M, [-3.0, 0.0], 1.0, -1.0)
    assert np.isfinite(asmkin.steer_torque(M, [-0.6, 0.0], 1.0, -1.0, limits="ignore")).all()


# ---- the plotting helper (data, not pixels) ----------------------------------------------------------------


def test_transmission_data_with_pressure():
    from asmkin.transmission_plot import transmission_data

    p = 8e6
    data = transmission_data(HYDRAULIC, pressure=p, samples=41)
    assert data.pressure == p and data.force is None
    for name, joint, r in (
        ("rear_pitch", Joint.rear_pitch, RANGES.rear_pitch),
        ("steer", Joint.steer, RANGES.steer),
        ("front_pitch", Joint.front_pitch, RANGES.front_pitch),
    ):
        curve = getattr(data, name)
        assert curve.joint == joint
        assert curve.angle.shape == (41,) and curve.angle[0] == r.lo and curve.angle[-1] == r.hi
        assert list(curve.cylinders) == asmkin.cylinders_of(joint)
        assert curve.moment_arm.shape == (len(curve.cylinders), 41)
        for k, c in enumerate(curve.cylinders):
            inner = curve.angle[1:-1]  # central differences need both sides inside the geometry
            np.testing.assert_allclose(curve.moment_arm[k, 1:-1], [fd_arm(c, x) for x in inner], rtol=1e-6, atol=1e-9)
        for x, up, down in zip(curve.angle[1:-1], curve.torque_positive[1:-1], curve.torque_negative[1:-1]):
            expected_up = expected_down = 0.0
            for c in curve.cylinders:
                arm = fd_arm(c, x)
                expected_up += COUNT[c] * (p * A_CAP if arm > 0 else -p * A_ROD) * arm
                expected_down += COUNT[c] * (p * A_CAP if arm < 0 else -p * A_ROD) * arm
            assert up == pytest.approx(expected_up, rel=1e-6, abs=1e-6)
            assert down == pytest.approx(expected_down, rel=1e-6, abs=1e-6)
        assert np.all(curve.torque_positive >= 0) and np.all(curve.torque_negative <= 0)


def test_transmission_data_with_force():
    from asmkin.transmission_plot import transmission_data

    F = 5000.0
    data = transmission_data(M, force=F, samples=11)  # no diameters needed
    steer = data.steer
    for x, up in zip(steer.angle[1:-1], steer.torque_positive[1:-1]):
        # Right pushes, left pulls: F·(dl_BC/dφ − dl_AD/dφ).
        assert up == pytest.approx(F * (fd_arm(Cylinder.steer_right, x) - fd_arm(Cylinder.steer_left, x)), rel=1e-6)
    np.testing.assert_array_equal(steer.torque_negative, -steer.torque_positive)
    rear = data.rear_pitch
    np.testing.assert_allclose(rear.torque_positive, 2 * F * np.abs(rear.moment_arm[0]), rtol=1e-14)


def test_plot_transmission_draws_the_data():
    pytest.importorskip("matplotlib")
    from asmkin.transmission_plot import plot_transmission, transmission_data

    fig = plot_transmission(HYDRAULIC, pressure=8e6, samples=21)
    data = transmission_data(HYDRAULIC, pressure=8e6, samples=21)
    axes = fig.get_axes()
    assert len(axes) == 6
    for column, name in enumerate(("rear_pitch", "steer", "front_pitch")):
        curve = getattr(data, name)
        top, bottom = axes[column], axes[3 + column]
        arms = [line for line in top.get_lines() if line.get_label() in {c.name for c in curve.cylinders}]
        assert len(arms) == len(curve.cylinders)
        for line, arm in zip(arms, curve.moment_arm):
            np.testing.assert_allclose(line.get_xdata(), curve.angle)
            np.testing.assert_allclose(line.get_ydata(), 1e3 * arm)  # mm/rad
        up, down = [line for line in bottom.get_lines() if line.get_label().startswith("driven")]
        np.testing.assert_allclose(up.get_ydata(), curve.torque_positive)
        np.testing.assert_allclose(down.get_ydata(), curve.torque_negative)
        assert "bar" in bottom.get_ylabel()
