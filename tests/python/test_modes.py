"""Operating modes and the Articulation (docs/modes.md): what each mode allows, that mode changes keep the
state, ModeError for every forbidden action, command by angle and by length, float clamping at the range
ends (the stops found independently by walking the pin geometry) and the oil volumes of a motion against
pi/4 D^2 dl. Expected lengths come from the pin coordinates of oracles.py."""

import math
import pickle

import asmkin
import numpy as np
import oracles
import pytest
from asmkin import Articulation, Cylinder, Joint, JointAngles, LimitKind, Mode, ModeError, RangeEnd, RangeLimit
from hypothesis import given
from hypothesis import strategies as st

M = oracles.local_mechanism()
GEOM = oracles.geometry_tuples(M)
RANGES = M.joint_ranges()
ROLL = M.roll_limits
BORE, ROD = 0.040, 0.022
HYDRAULIC = M.replace(cylinder=asmkin.CylinderSpec(0.150, 0.053, BORE, ROD))
A_CAP = math.pi / 4 * BORE**2
A_ROD = math.pi / 4 * (BORE**2 - ROD**2)

# Each joint angle's symbol (the keyword arguments, as in JointAngles) -> its Joint.
JOINT_OF_ANGLE = {"theta_r": Joint.rear_pitch, "phi": Joint.steer, "psi": Joint.roll, "theta_f": Joint.front_pitch}
ANGLE_OF_JOINT = {joint: angle for angle, joint in JOINT_OF_ANGLE.items()}
COMMAND_ARGS = {  # argument -> the joint it drives
    "theta_r": Joint.rear_pitch,
    "phi": Joint.steer,
    "theta_f": Joint.front_pitch,
    "rear_pitch": Joint.rear_pitch,
    "steer_right": Joint.steer,
    "steer_left": Joint.steer,
    "front_pitch": Joint.front_pitch,
}
HYDRAULIC_JOINTS = ["theta_r", "phi", "theta_f"]
JOINT_RANGE = {"theta_r": RANGES.rear_pitch, "phi": RANGES.steer, "theta_f": RANGES.front_pitch}
WALK_NAME = {"theta_r": "rear_pitch", "phi": "steer", "theta_f": "front_pitch"}


def pin_lengths(theta_r, phi, theta_f):
    """(steer_right, steer_left, rear_pitch, front_pitch) from the pin coordinates."""
    steer, rear, front = GEOM
    bc, ad = oracles.steer_lengths(steer, phi)
    return bc, ad, oracles.rear_length(rear, theta_r), oracles.front_length(front, theta_f)


def neutral_lengths():
    return M.cylinder_lengths(0.0, 0.0, 0.0)


def target_value(arg):
    """A valid target for one command argument, away from the neutral position."""
    if arg in JOINT_RANGE:
        return 0.5 * JOINT_RANGE[arg].hi
    lengths = M.cylinder_lengths(0.5 * RANGES.rear_pitch.hi, 0.5 * RANGES.steer.hi, 0.5 * RANGES.front_pitch.hi)
    return float(getattr(lengths, arg))


def assert_state(a, q):
    assert a.joints == JointAngles(*q)
    expected = pin_lengths(q[0], q[1], q[3])
    np.testing.assert_allclose(tuple(a.cylinder_lengths), expected, rtol=0, atol=1e-12)


# ---- modes, state ------------------------------------------------------------------------------------


def test_modes_and_the_default():
    assert {m.name for m in Mode.__members__.values()} == {"float", "lock", "active"}
    a = Articulation(M)
    assert a.mode == Mode.lock  # the safe default: oil stopped
    assert_state(a, (0.0, 0.0, 0.0, 0.0))  # the neutral position
    assert a.mechanism == M
    assert Articulation(M, mode=Mode.float).mode == Mode.float
    assert Articulation(mechanism=M, mode=Mode.active).mode == Mode.active
    assert "Mode.lock" in repr(a)


def test_mode_must_be_a_mode_or_its_name():
    a = Articulation(M)
    a.mode = "active"  # a name is taken (docs/errors.md P-352)
    assert a.mode == Mode.active
    with pytest.raises(
        ValueError, match=r"^Mode 'lok': not a Mode; the names are float, lock, active \(did you mean 'lock'\?\)$"
    ):
        a.mode = "lok"
    with pytest.raises(TypeError):
        Articulation(M, 2)
    assert a.mode == Mode.active


def test_mode_changes_keep_the_state():
    a = Articulation(M, Mode.active)
    a.command(theta_r=0.1, phi=-0.2, theta_f=0.15)
    a.impose(psi=0.3)
    q = (0.1, -0.2, 0.3, 0.15)
    assert_state(a, q)
    for mode in (Mode.active, Mode.lock, Mode.float, Mode.active, Mode.float, Mode.lock, Mode.lock):
        a.mode = mode
        assert a.mode == mode
        assert_state(a, q)


def test_joints_and_lengths_are_copies():
    a = Articulation(M, Mode.active)
    with pytest.raises(AttributeError, match=r"JointAngles is immutable: use q = q\.replace\(phi=0\.3\)"):
        a.joints.phi = 0.3
    assert a.joints.phi == 0.0


# ---- forbidden actions ---------------------------------------------------------------------------------


@pytest.mark.parametrize("mode", [Mode.lock, Mode.float], ids=["lock", "float"])
@pytest.mark.parametrize("arg", list(COMMAND_ARGS))
def test_command_outside_active_raises_mode_error(mode, arg):
    a = Articulation(M, mode)
    with pytest.raises(ModeError) as info:
        a.command(**{arg: target_value(arg)})
    e = info.value
    assert isinstance(e, RuntimeError)
    assert e.mode == mode
    assert e.joint == COMMAND_ARGS[arg]
    text = str(e)
    assert f"{mode.name} mode" in text
    assert f"joint {ANGLE_OF_JOINT[COMMAND_ARGS[arg]]}" in text
    assert text.startswith(f"command({arg}=")
    assert_state(a, (0.0, 0.0, 0.0, 0.0))


@pytest.mark.parametrize("mode", [Mode.lock, Mode.active], ids=["lock", "active"])
@pytest.mark.parametrize("joint", HYDRAULIC_JOINTS)
def test_impose_on_a_hydraulic_joint_outside_float_raises_mode_error(mode, joint):
    a = Articulation(M, mode)
    with pytest.raises(ModeError, match=rf"^impose\({joint}=0\.05\): not allowed in {mode.name} mode") as info:
        a.impose(**{joint: 0.05})
    assert info.value.mode == mode
    assert info.value.joint == JOINT_OF_ANGLE[joint]
    assert f"joint {joint}" in str(info.value)
    # Together with the roll, nothing moves either.
    with pytest.raises(ModeError):
        a.impose(psi=0.1, **{joint: 0.05})
    assert_state(a, (0.0, 0.0, 0.0, 0.0))


def test_mode_error_is_a_runtime_error_not_a_value_error():
    assert issubclass(ModeError, RuntimeError)
    assert not issubclass(ModeError, ValueError)
    assert asmkin.ModeError is asmkin._core.ModeError
    assert "ModeError" in asmkin.__all__


# ---- the roll ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("mode", [Mode.float, Mode.lock, Mode.active], ids=["float", "lock", "active"])
def test_roll_is_passive_in_every_mode(mode):
    a = Articulation(M, mode)
    r = a.impose(psi=-0.2)
    assert r.joints == JointAngles(psi=-0.2)
    assert r.stops == []
    # Past the roll stop: stops there, reported without a cylinder.
    r = a.impose(psi=ROLL.hi + 1.0)
    assert a.joints.psi == ROLL.hi
    (stop,) = r.stops
    assert (stop.joint, stop.end, stop.requested, stop.reached, stop.limit) == (
        Joint.roll,
        RangeEnd.hi,
        ROLL.hi + 1.0,
        ROLL.hi,
        None,
    )
    r = a.impose(psi=-10.0)
    assert a.joints.psi == ROLL.lo
    assert [(s.joint, s.end, s.limit) for s in r.stops] == [(Joint.roll, RangeEnd.lo, None)]
    # The roll changes no cylinder length.
    assert tuple(r.cylinder_lengths) == tuple(neutral_lengths())


# ---- float ---------------------------------------------------------------------------------------------------


def expected_limit(joint, side):
    """The RangeLimit at one end, found by walking the pin geometry (no asmkin numerics)."""
    _, cylinder, kind = oracles.walk_range(GEOM, WALK_NAME[joint], side)
    return RangeLimit(getattr(Cylinder, cylinder), getattr(LimitKind, kind))


@pytest.mark.parametrize("joint", HYDRAULIC_JOINTS)
@pytest.mark.parametrize("side", [-1, 1], ids=["lo", "hi"])
def test_float_stops_at_the_range_end_and_reports_it(joint, side):
    a = Articulation(M, Mode.float)
    r_ = JOINT_RANGE[joint]
    end = r_.hi if side > 0 else r_.lo
    requested = end + side * 0.25
    result = a.impose(**{joint: requested})
    assert getattr(a.joints, joint) == end
    (stop,) = result.stops
    assert stop.joint == JOINT_OF_ANGLE[joint]
    assert stop.end == (RangeEnd.hi if side > 0 else RangeEnd.lo)
    assert stop.requested == requested
    assert stop.reached == end
    assert stop.limit == expected_limit(joint, side)
    assert stop.limit == (r_.hi_limit if side > 0 else r_.lo_limit)
    # At a stroke end the cylinder is at its stroke length.
    if stop.limit.kind != LimitKind.dead_centre:
        length = getattr(result.cylinder_lengths, stop.limit.cylinder.name)
        stroke_end = oracles.L_MIN if stop.limit.kind == LimitKind.min_length else oracles.L_MAX
        assert length == pytest.approx(stroke_end, abs=1e-9)
    assert f"joint=Joint.{JOINT_OF_ANGLE[joint].name}" in repr(stop)


wide = st.floats(-2.0, 2.0, allow_nan=False)


@given(wide, wide, wide, wide)
def test_float_follows_every_joint_clamped_to_its_interval(theta_r, phi, psi, theta_f):
    a = Articulation(M, Mode.float)
    requested = {"theta_r": theta_r, "phi": phi, "psi": psi, "theta_f": theta_f}
    limits = {
        "theta_r": (RANGES.rear_pitch.lo, RANGES.rear_pitch.hi),
        "phi": (RANGES.steer.lo, RANGES.steer.hi),
        "psi": (ROLL.lo, ROLL.hi),
        "theta_f": (RANGES.front_pitch.lo, RANGES.front_pitch.hi),
    }
    result = a.impose(**requested)
    expected_stops = []
    for name in ("theta_r", "phi", "psi", "theta_f"):
        lo, hi = limits[name]
        v = requested[name]
        assert getattr(result.joints, name) == min(max(v, lo), hi)
        if v < lo or v > hi:
            expected_stops.append((JOINT_OF_ANGLE[name], RangeEnd.lo if v < lo else RangeEnd.hi, v))
    assert [(s.joint, s.end, s.requested) for s in result.stops] == expected_stops
    assert a.joints == result.joints
    q = result.joints
    np.testing.assert_allclose(tuple(result.cylinder_lengths), pin_lengths(q.theta_r, q.phi, q.theta_f), atol=1e-12)


def test_float_exactly_at_an_end_is_not_a_stop():
    a = Articulation(M, Mode.float)
    r = a.impose(theta_f=RANGES.front_pitch.lo, psi=ROLL.hi)
    assert r.stops == []
    assert r.joints == JointAngles(theta_f=RANGES.front_pitch.lo, psi=ROLL.hi)


# ---- active: command -------------------------------------------------------------------------------------------

u = st.floats(0.0, 1.0)


def inside(r, x):
    return r.lo + x * (r.hi - r.lo)


def angle_tolerance(cylinder, angle):
    """How well a length fixes the angle: 1e-9 rad where |dl/dθ| ≥ 1 mm/rad; near a dead centre (a range of
    the local design may end at one) l is flat in θ and the inverse ill-conditioned, so 1e-6 rad."""
    steer, rear, front = GEOM
    lengths = {
        "steer_right": lambda t: oracles.steer_lengths(steer, t)[0],
        "steer_left": lambda t: oracles.steer_lengths(steer, t)[1],
        "rear_pitch": lambda t: oracles.rear_length(rear, t),
        "front_pitch": lambda t: oracles.front_length(front, t),
    }[cylinder]
    return 1e-9 if abs(oracles.central_difference(lengths, angle)) >= 1e-3 else 1e-6


@given(u, u, u)
def test_command_by_angle_and_by_length_agree(x, y, z):
    theta_r, phi, theta_f = inside(RANGES.rear_pitch, x), inside(RANGES.steer, y), inside(RANGES.front_pitch, z)
    by_angle = Articulation(M, Mode.active)
    ra = by_angle.command(theta_r=theta_r, phi=phi, theta_f=theta_f)
    assert ra.joints == JointAngles(theta_r, phi, 0.0, theta_f)
    assert ra.stops == [] and ra.oil_volumes is None
    lengths = M.cylinder_lengths(theta_r, phi, theta_f)
    np.testing.assert_allclose(tuple(lengths), pin_lengths(theta_r, phi, theta_f), atol=1e-12)
    for steer in (
        {"steer_right": lengths.steer_right},
        {"steer_left": lengths.steer_left},
        {"steer_right": lengths.steer_right, "steer_left": lengths.steer_left},
    ):
        by_length = Articulation(M, Mode.active)
        rl = by_length.command(rear_pitch=lengths.rear_pitch, front_pitch=lengths.front_pitch, **steer)
        q = rl.joints
        assert q.theta_r == pytest.approx(theta_r, abs=angle_tolerance("rear_pitch", theta_r))
        assert q.phi == pytest.approx(phi, abs=min(angle_tolerance(c, phi) for c in steer))
        assert q.theta_f == pytest.approx(theta_f, abs=angle_tolerance("front_pitch", theta_f))
        np.testing.assert_allclose(tuple(rl.cylinder_lengths), tuple(lengths), atol=1e-11)


def test_command_angle_and_lengths_together_must_agree():
    a = Articulation(M, Mode.active)
    l1 = M.cylinder_lengths(0.0, 0.1, 0.0)
    l2 = M.cylinder_lengths(0.0, 0.2, 0.0)
    assert a.command(phi=0.1, steer_right=l1.steer_right, steer_left=l1.steer_left).joints.phi == 0.1
    with pytest.raises(ValueError, match=r"^steer_right = .* and steer_left = .* describe different steer angles"):
        a.command(steer_right=l1.steer_right, steer_left=l2.steer_left)
    with pytest.raises(ValueError, match=r"^phi = 0\.2 and steer_left = "):
        a.command(phi=0.2, steer_left=l1.steer_left)
    with pytest.raises(ValueError, match=r"^theta_f = 0\.1 and front_pitch = "):
        a.command(theta_f=0.1, front_pitch=float(M.cylinder_lengths(0, 0, 0.2).front_pitch))
    assert_state(a, (0.0, 0.1, 0.0, 0.0))


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"theta_r": 1.0}, r"^theta_r = 1: outside the rear pitch \(theta_r\) range"),
        ({"phi": -1.0}, r"^phi = -1: outside the steer \(phi\) range"),
        ({"theta_f": 2.0}, r"^theta_f = 2: outside the front pitch \(theta_f\) range"),
        ({"rear_pitch": 0.149}, r"^rear_pitch = 0\.149: outside the stroke \[0\.15, 0\.203\] m"),
        ({"steer_right": 0.21}, r"^steer_right = 0\.21: outside the stroke"),
        ({"front_pitch": 0.3}, r"^front_pitch = 0\.3: outside the stroke"),
        ({"phi": math.nan}, r"^phi = nan: must be finite"),
        ({"steer_left": math.inf}, r"^steer_left = inf: must be finite"),
        ({}, r"no target given"),
        ({"theta_r": 0.1, "theta_f": 5.0}, r"^theta_f = 5"),  # all or nothing
    ],
)
def test_command_errors_are_value_errors_and_move_nothing(kwargs, message):
    a = Articulation(M, Mode.active)
    a.command(phi=0.05)
    with pytest.raises(ValueError, match=message):
        a.command(**kwargs)
    assert_state(a, (0.0, 0.05, 0.0, 0.0))


def test_command_and_impose_take_keywords_only():
    a = Articulation(M, Mode.active)
    with pytest.raises(TypeError):
        a.command(0.1)
    with pytest.raises(TypeError):
        a.impose(0.1)
    with pytest.raises(TypeError):
        a.command(theta_f="0.1")
    with pytest.raises(TypeError):
        a.command(psi=0.1)  # the roll is passive: no command


# ---- oil volumes -------------------------------------------------------------------------------------------------


def test_oil_volumes_of_a_command_against_hand_formulas():
    a = Articulation(HYDRAULIC, Mode.active)
    q = (0.12, 0.2, -0.25)
    r = a.command(theta_r=q[0], phi=q[1], theta_f=q[2])
    before = np.array(pin_lengths(0.0, 0.0, 0.0))
    after = np.array(pin_lengths(*q))
    d_right, d_left, d_rear, d_front = after - before
    o = r.oil_volumes
    for volume, dl in (
        (o.steer_right, d_right),
        (o.steer_left, d_left),
        (o.rear_pitch, d_rear),
        (o.front_pitch, d_front),
    ):
        assert volume.cap == pytest.approx(A_CAP * dl, rel=1e-9)  # pi/4 D^2 dl into the cap side
        assert volume.rod == pytest.approx(-A_ROD * dl, rel=1e-9)  # pi/4 (D^2 - d^2) dl out of the rod side
        assert volume.net == pytest.approx(math.pi / 4 * ROD**2 * dl, rel=1e-9)
    # Two identical rear pitch cylinders: per cylinder and the pair.
    assert o.rear_pitch_total.cap == pytest.approx(2 * A_CAP * d_rear, rel=1e-9)
    assert o.rear_pitch_total.rod == pytest.approx(-2 * A_ROD * d_rear, rel=1e-9)
    dsum = d_right + d_left + 2 * d_rear + d_front
    assert o.total.cap == pytest.approx(A_CAP * dsum, rel=1e-9)
    assert o.total.rod == pytest.approx(-A_ROD * dsum, rel=1e-9)
    # A left turn: BC extends (oil into its cap side), AD retracts (oil into its rod side).
    assert o.steer_right.cap > 0 and o.steer_left.rod > 0
    assert isinstance(o, asmkin.OilVolumes) and isinstance(o.total, asmkin.OilVolume)


def test_oil_volumes_of_an_imposed_motion_and_the_way_back():
    a = Articulation(HYDRAULIC, Mode.float)
    out = a.impose(theta_f=0.3)
    back = a.impose(theta_f=0.0)
    assert out.oil_volumes.front_pitch.cap == pytest.approx(-back.oil_volumes.front_pitch.cap, rel=1e-12)
    assert out.oil_volumes.steer_right == (0.0, 0.0)
    d = oracles.front_length(GEOM[2], 0.3) - oracles.front_length(GEOM[2], 0.0)
    assert out.oil_volumes.front_pitch.cap == pytest.approx(A_CAP * d, rel=1e-9)


def test_no_oil_volumes_without_diameters():
    a = Articulation(M, Mode.active)
    assert a.command(theta_f=0.2).oil_volumes is None
    assert "oil_volumes=None" in repr(a.command(theta_f=0.1))


def test_motion_result_fields():
    a = Articulation(HYDRAULIC, Mode.float)
    r = a.impose(theta_f=5.0)
    assert isinstance(r.joints, JointAngles)
    assert isinstance(r.cylinder_lengths, asmkin.CylinderLengths)
    assert isinstance(r.stops[0], asmkin.JointStop)
    assert r.stops[0] == r.stops[0]
    text = repr(r)
    assert text.startswith("MotionResult(joints=JointAngles(") and "stops=[JointStop(" in text
    assert pickle.loads(pickle.dumps(r.joints)) == r.joints


def test_plot_mode_stops_draws_each_joint_clipped_at_its_range_ends_and_names_the_limit():
    """Float follows the imposed angle up to the joint range (section 5) or the roll stops, and stops there."""
    pytest.importorskip("matplotlib")
    m = asmkin.Mechanism.reference()
    fig = asmkin.modes.plot_mode_stops(m, samples=41)
    ranges = m.joint_ranges()
    ends = [ranges.rear_pitch, ranges.steer, tuple(m.roll_limits), ranges.front_pitch]
    for ax, (lo, hi), joint in zip(fig.axes, ends, ["rear_pitch", "steer", "roll", "front_pitch"]):
        imposed, reached = ax.lines[1].get_xdata(), ax.lines[1].get_ydata()
        assert len(imposed) == 41 and imposed[0] == pytest.approx(lo - 0.3) and imposed[-1] == pytest.approx(hi + 0.3)
        np.testing.assert_allclose(reached, np.clip(imposed, lo, hi), atol=1e-12)
        stops = sorted(line.get_ydata()[0] for line in ax.lines[2:])
        np.testing.assert_allclose(stops, [lo, hi], atol=1e-12)
        texts = " ".join(t.get_text() for t in ax.texts)
        if joint == "roll":
            assert texts.count("roll stop") == 2
        else:
            r = getattr(ranges, joint)
            for limit in (r.lo_limit, r.hi_limit):
                name = f"{limit.cylinder.name} cylinder\nat {limit.kind.name}".replace("_", " ")
                assert name in texts, (joint, name, texts)
