"""mechanism.hpp through Python, on a locally built valid Mechanism: the kinematic calls against the
printed chain, the joint ranges of perturbed designs against the pin geometry, limit checks, and the
inverse joint_angles() by keyword. The cylinder lengths, linkages and ranges of fixed designs are tested
in tests/cpp/test_mechanism.cpp and test_joint_range.cpp, the chain against scipy in test_chain.py."""

import math
import re

import asmkin
import numpy as np
import oracles
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from oracles import front_length, paper_frames, rear_length, steer_lengths

M = oracles.local_mechanism()
RANGES = M.joint_ranges()
CHAIN = oracles.LOCAL_CHAIN
GEOM = (oracles.LOCAL_STEER, oracles.LOCAL_REAR, oracles.LOCAL_FRONT)

u = st.floats(0.0, 1.0)
coord = st.floats(-2, 2, allow_nan=False)
wide = st.floats(-math.pi, math.pi, allow_nan=False)


def within(r, x):
    return r.lo + x * (r.hi - r.lo)


@st.composite
def joints_in_range(draw):
    return (
        within(RANGES.rear_pitch, draw(u)),
        within(RANGES.steer, draw(u)),
        M.roll_limits.lo + draw(u) * (M.roll_limits.hi - M.roll_limits.lo),
        within(RANGES.front_pitch, draw(u)),
    )


pose_st = st.tuples(coord, coord, coord, wide, wide, wide)
point_st = st.tuples(coord, coord, coord)


# ---- kinematics ----------------------------------------------------------------------------------


@given(joints_in_range(), pose_st)
def test_forward_and_frames_match_printed_chain(q, pose):
    expected = paper_frames(CHAIN, q, pose)
    np.testing.assert_allclose(M.frames(*q, rear_pose=pose), expected, rtol=0, atol=1e-12)
    np.testing.assert_allclose(M.forward(*q, rear_pose=pose), expected[4], rtol=0, atol=1e-12)
    np.testing.assert_allclose(M.forward(*q), paper_frames(CHAIN, q)[4], rtol=0, atol=1e-12)


@given(joints_in_range(), point_st, pose_st)
def test_points_match_printed_chain(q, p, pose):
    F = paper_frames(CHAIN, q, pose)
    F0 = paper_frames(CHAIN, q)
    ph = np.array([*p, 1.0])
    np.testing.assert_allclose(M.front_center(*q), F0[4][:3, 3], rtol=0, atol=1e-12)
    np.testing.assert_allclose(M.point_in_rear(p, *q), (F0[4] @ ph)[:3], rtol=0, atol=1e-12)
    np.testing.assert_allclose(M.point_in_world(p, *q, rear_pose=pose), (F[4] @ ph)[:3], rtol=0, atol=1e-11)
    np.testing.assert_allclose(M.point_in_world(p, *q), (F0[4] @ ph)[:3], rtol=0, atol=1e-12)


# ---- joint ranges --------------------------------------------------------------------------------


@st.composite
def perturbed_designs(draw):
    """The local design with every pin dimension scaled by 0.95 ... 1.05 and the stroke moved, so that the
    limit that ends a range changes (the rear lo end is a dead centre or a max_length stop depending on
    |BE| + |BF| against l_max). The rare draw with a neutral length outside the stroke is rejected."""
    scale = st.floats(0.95, 1.05)
    geometry = tuple(tuple(d * draw(scale) for d in g) for g in GEOM)
    l_min, stroke = draw(st.floats(0.147, 0.153)), draw(st.floats(0.045, 0.058))
    try:
        m = M.replace(
            steer=asmkin.SteerGeometry(*geometry[0]),
            rear_pitch=asmkin.RearPitchGeometry(*geometry[1]),
            front_pitch=asmkin.FrontPitchGeometry(*geometry[2]),
            cylinder=asmkin.CylinderSpec(l_min, stroke),
        )
    except ValueError as e:
        assert "must lie strictly inside the stroke" in str(e)
        assume(False)
    return m, geometry, l_min, l_min + stroke


@given(perturbed_designs())
def test_every_range_end_is_a_stroke_limit_or_a_dead_centre(design):
    """Section 5, from the pin geometry: at each end the named cylinder is at l_min or l_max, or at a dead
    centre (dl/dθ = 0); every cylinder of the joint is inside the stroke at and between the ends; and just
    past the end the named cylinder leaves the stroke or turns back."""
    m, geometry, l_min, l_max = design
    ranges = m.joint_ranges()
    for joint, cylinders in oracles.JOINT_CYLINDERS.items():
        r = getattr(ranges, joint)
        assert r.lo < 0 < r.hi
        for t in np.linspace(r.lo, r.hi, 41):
            for name, length in oracles.lengths_of(geometry, joint, t).items():
                assert l_min - 1e-12 <= length <= l_max + 1e-12, (joint, name, t)
        for end, limit, side in ((r.lo, r.lo_limit, -1), (r.hi, r.hi_limit, 1)):
            name = limit.cylinder.name
            assert name in cylinders
            length = oracles.lengths_of(geometry, joint, end)[name]

            def slope(t):
                return oracles.central_difference(lambda x: oracles.lengths_of(geometry, joint, x)[name], t, 1e-6)

            def is_dead_centre(t):
                return slope(t) == pytest.approx(0.0, abs=1e-8) and math.copysign(
                    1.0, slope(t + side * 1e-5)
                ) != math.copysign(1.0, slope(0.0))

            beyond = end + side * 1e-5
            if limit.kind == asmkin.LimitKind.min_length:
                assert length == pytest.approx(l_min, abs=1e-10)
                # past the end the cylinder leaves the stroke, or, where l_min is its shortest length to
                # rounding, the end is the dead centre too and the length turns back (docs/errors.md N-7)
                assert oracles.lengths_of(geometry, joint, beyond)[name] < l_min or is_dead_centre(end)
            elif limit.kind == asmkin.LimitKind.max_length:
                assert length == pytest.approx(l_max, abs=1e-10)
                assert oracles.lengths_of(geometry, joint, beyond)[name] > l_max or is_dead_centre(end)
            else:
                assert limit.kind == asmkin.LimitKind.dead_centre
                assert is_dead_centre(end)


def test_a_stroke_end_at_the_shortest_length_ends_at_the_dead_centre():
    """docs/errors.md N-7, the design hypothesis found: the front pitch linkage scaled by 1.05 is shortest,
    0.147 - 8.3e-18 m, at its dead centre; in doubles that is l_min = 0.147. The range ends there as a
    min_length stop, within sqrt(2 dl^2 / R) = 1.5e-8 rad of the dead centre, and past it the length grows."""
    front = (0.16799999999999998, 0.12599999999999997, 0.06299999999999999)
    m = M.replace(front_pitch=asmkin.FrontPitchGeometry(*front), cylinder=asmkin.CylinderSpec(0.147, 0.046875))
    ab, bc, ad = front
    # the dead centre by hand: l^2 = k0 + kc cos + ks sin, shortest at theta = atan2(ks, kc) + pi
    k0, kc, ks = ab**2 + ad**2 + bc**2, -2 * ad * bc, -2 * ab * ad
    theta_dc = math.atan2(ks, kc) + math.pi
    r = m.joint_ranges().front_pitch
    assert r.hi_limit.kind == asmkin.LimitKind.min_length
    assert r.hi == pytest.approx(theta_dc, abs=3e-8)
    lengths = [oracles.front_length(front, r.hi + k * 1e-4) for k in (-1, 0, 1)]
    assert lengths[0] > lengths[1] < lengths[2]
    assert lengths[1] == pytest.approx(0.147, abs=1e-15)
    assert math.sqrt(k0 - math.hypot(kc, ks)) == pytest.approx(0.147, abs=1e-16)


def test_local_ranges_cover_every_limit_kind():
    # steer: both ends at min_length; rear: lo at the max-length dead centre (|BE| + |BF| = 0.1985 < 0.203)
    kinds = {
        (r.lo_limit.kind.name, r.hi_limit.kind.name) for r in (RANGES.steer, RANGES.rear_pitch, RANGES.front_pitch)
    }
    assert ("min_length", "min_length") in kinds
    assert ("dead_centre", "min_length") in kinds
    assert ("max_length", "min_length") in kinds
    # the rear dead centre by hand: F' opposite E
    gamma = math.atan(0.06 / 0.08)
    assert RANGES.rear_pitch.lo == pytest.approx(-gamma - math.atan2(0.04, 0.09), abs=1e-12)


# ---- limit checks ------------------------------------------------------------------------------


def interval_in(message):
    """The [lo, hi] interval quoted in an error message."""
    found = re.search(r"\[\s*([-+0-9.eE]+),\s*([-+0-9.eE]+)\s*\]", message)
    assert found, message
    return float(found.group(1)), float(found.group(2))


OUTSIDE = [
    ("theta_r", 0, RANGES.rear_pitch),
    ("phi", 1, RANGES.steer),
    ("psi", 2, M.roll_limits),
    ("theta_f", 3, RANGES.front_pitch),
]


@pytest.mark.parametrize("name, i, r", OUTSIDE, ids=[o[0] for o in OUTSIDE])
@pytest.mark.parametrize("side", [-1, 1])
@pytest.mark.parametrize("call", ["forward", "frames", "front_center", "point_in_rear", "point_in_world"])
def test_limits_raise_outside_the_range(name, i, r, side, call):
    q = [0.0, 0.0, 0.0, 0.0]
    q[i] = (r.hi if side > 0 else r.lo) + side * 0.01
    args = ([0.1, 0.0, 0.0],) if call.startswith("point") else ()
    with pytest.raises(ValueError) as info:
        getattr(M, call)(*args, *q)
    message = str(info.value)
    assert re.match(rf"^{name}\b", message), message
    assert interval_in(message) == pytest.approx((r[0], r[1]), rel=1e-10)  # quoted to 12 digits
    # limits="ignore" evaluates the chain there
    out = getattr(M, call)(*args, *q, limits="ignore")
    T = paper_frames(CHAIN, q)[4]
    if call == "forward":
        np.testing.assert_allclose(out, T, atol=1e-12)
    elif call == "frames":
        np.testing.assert_allclose(out, paper_frames(CHAIN, q), atol=1e-12)
    elif call == "front_center":
        np.testing.assert_allclose(out, T[:3, 3], atol=1e-12)
    else:
        np.testing.assert_allclose(out, (T @ [0.1, 0, 0, 1])[:3], atol=1e-12)


@pytest.mark.parametrize("name, i, r", [o for o in OUTSIDE if o[0] != "psi"], ids=["theta_r", "phi", "theta_f"])
def test_cylinder_lengths_limits(name, i, r):
    q = [0.0, 0.0, 0.0, 0.0]
    q[i] = r.hi + 0.05
    tr, phi, _, tf = q
    with pytest.raises(ValueError, match=rf"^{name}\b"):
        M.cylinder_lengths(tr, phi, tf)
    out = M.cylinder_lengths(tr, phi, tf, limits="ignore")
    assert isinstance(out, asmkin.CylinderLengths)
    assert out.steer_right == pytest.approx(steer_lengths(oracles.LOCAL_STEER, phi)[0], abs=1e-12)
    assert out.rear_pitch == pytest.approx(rear_length(oracles.LOCAL_REAR, tr), abs=1e-12)
    assert out.front_pitch == pytest.approx(front_length(oracles.LOCAL_FRONT, tf), abs=1e-12)


# ---- inverse: joint_angles -------------------------------------------------------------------


interior = st.floats(1e-6, 1 - 1e-6)


@given(interior, interior, interior)
def test_joint_angles_inverts_the_pin_lengths(a, b, c):
    tr, phi, tf = within(RANGES.rear_pitch, a), within(RANGES.steer, b), within(RANGES.front_pitch, c)
    bc, ad = steer_lengths(oracles.LOCAL_STEER, phi)
    lr, lf = rear_length(oracles.LOCAL_REAR, tr), front_length(oracles.LOCAL_FRONT, tf)
    out = M.joint_angles(steer_right=bc, rear_pitch=lr, front_pitch=lf)
    assert isinstance(out, asmkin.ActuatedAngles)
    assert out.theta_r == pytest.approx(tr, abs=1e-8)
    assert out.phi == pytest.approx(phi, abs=1e-8)
    assert out.theta_f == pytest.approx(tf, abs=1e-8)
    assert M.joint_angles(steer_left=ad).phi == pytest.approx(phi, abs=1e-8)
    assert M.joint_angles(steer_right=bc, steer_left=ad).phi == pytest.approx(phi, abs=1e-8)


@pytest.mark.parametrize("end", ["lo", "hi"])
def test_inverse_after_forward_at_the_range_ends(end):
    """cylinder_lengths accepts the closed range [lo, hi]; the inverse must accept what it returns.
    (At the rear dead centre the inverse is ill-conditioned: l = l_max - O(dtheta^2), hence 1e-7.)"""
    tr, phi, tf = getattr(RANGES.rear_pitch, end), getattr(RANGES.steer, end), getattr(RANGES.front_pitch, end)
    lengths = M.cylinder_lengths(tr, phi, tf)
    expected = {"steer_right": phi, "steer_left": phi, "rear_pitch": tr, "front_pitch": tf}
    failures = []
    for name in lengths._fields:
        length = float(getattr(lengths, name))
        try:
            a = M.joint_angles(**{name: length})
        except ValueError as e:
            failures.append(
                f"{name}: cylinder_lengths gives {length!r} at {expected[name]!r}; joint_angles raises: {e}"
            )
            continue
        value = a.phi if name.startswith("steer") else (a.theta_r if name == "rear_pitch" else a.theta_f)
        if abs(value - expected[name]) > 1e-7:
            failures.append(f"{name}: {length!r} maps to {value!r}, expected {expected[name]!r}")
    assert not failures, "\n".join(failures)


def test_joint_angles_none_for_absent_lengths():
    out = M.joint_angles(rear_pitch=0.17)
    assert out.phi is None and out.theta_f is None and out.theta_r is not None
    out = M.joint_angles(front_pitch=0.17)
    assert out.phi is None and out.theta_r is None and out.theta_f is not None
    out = M.joint_angles(steer_left=0.17)
    assert out.phi is not None and out.theta_r is None and out.theta_f is None
    assert M.joint_angles() == (None, None, None)


def test_joint_angles_neutral_lengths_give_zero():
    # eqs. (13), (21), (26) for the local design: all three neutral lengths by hand
    l_steer = math.sqrt(0.170**2 + 0.020**2)
    l_rear = math.sqrt(0.170**2 + 0.020**2)
    l_front = math.sqrt(0.160**2 + 0.060**2)
    out = M.joint_angles(l_steer, l_steer, l_rear, l_front)
    assert (out.theta_r, out.phi, out.theta_f) == pytest.approx((0, 0, 0), abs=1e-12)


def test_joint_angles_inconsistent_steer_lengths_raise():
    bc, _ = steer_lengths(oracles.LOCAL_STEER, 0.1)
    _, ad = steer_lengths(oracles.LOCAL_STEER, 0.2)
    with pytest.raises(ValueError) as info:
        M.joint_angles(steer_right=bc, steer_left=ad)
    assert "steer_right" in str(info.value) and "steer_left" in str(info.value)
    # an array with one inconsistent element names it
    bcs = np.array([steer_lengths(oracles.LOCAL_STEER, p)[0] for p in (0.0, 0.1, 0.2)])
    ads = np.array([steer_lengths(oracles.LOCAL_STEER, p)[1] for p in (0.0, 0.2, 0.2)])
    with pytest.raises(ValueError, match=r"steer_right\[1\]"):
        M.joint_angles(steer_right=bcs, steer_left=ads)


def test_joint_angles_limits_raise_and_nan():
    theta = 0.1
    good = rear_length(oracles.LOCAL_REAR, theta)
    with pytest.raises(ValueError, match=r"rear_pitch = 0\.149"):
        M.joint_angles(rear_pitch=0.149)
    with pytest.raises(ValueError, match=r"rear_pitch\[2\]"):
        M.joint_angles(rear_pitch=np.array([good, good, 0.204]))
    out = M.joint_angles(rear_pitch=np.array([0.149, good, 0.204]), limits="nan").theta_r
    assert np.isnan(out[0]) and np.isnan(out[2])
    assert out[1] == pytest.approx(theta, abs=1e-10)
    assert np.isnan(M.joint_angles(front_pitch=0.21, limits="nan").theta_f)


def test_joint_angles_length_in_stroke_but_outside_range():
    # BC can reach at most |B| + |C| = 0.1884 m (< 0.203); lengths above l_BC(phi_hi) map past the steer range
    top = steer_lengths(oracles.LOCAL_STEER, RANGES.steer.hi)[0]
    unreachable = 0.195
    between = 0.5 * (top + 0.1884)
    for length in (unreachable, between):
        with pytest.raises(ValueError, match="steer_right"):
            M.joint_angles(steer_right=length)
        assert np.isnan(M.joint_angles(steer_right=length, limits="nan").phi)
    # both steer lengths, one out of stroke: NaN with 'nan'
    bc, ad = steer_lengths(oracles.LOCAL_STEER, 0.1)
    phi = M.joint_angles(steer_right=np.array([bc, 0.14]), steer_left=np.array([ad, ad]), limits="nan").phi
    assert phi[0] == pytest.approx(0.1, abs=1e-10) and np.isnan(phi[1])
