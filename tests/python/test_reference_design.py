"""Mechanism.reference() against the paper (section 5 and the abstract): the joint ranges, what limits
them, the cylinders' strokes and moment arms, and the properties of Fig. 8. Every cylinder length here
is recomputed from the pins (oracles.py) rather than taken from the library."""

import asmkin
import numpy as np
import pytest
from oracles import JOINT_CYLINDERS, L_MAX, L_MIN, central_difference, geometry_tuples, lengths_of, walk_range

JOINTS = ["steer", "rear_pitch", "front_pitch"]
TOL = 0.005  # the brief's tolerance on a range end [rad]


@pytest.fixture(scope="module")
def geom(reference):
    return geometry_tuples(reference)


@pytest.fixture(scope="module")
def ranges(reference):
    return reference.joint_ranges()


def test_reference_is_a_valid_design():
    m = asmkin.Mechanism.reference()
    assert m == asmkin.Mechanism.reference()
    assert m.cylinder == asmkin.CylinderSpec(0.150, 0.053)  # section 5: all five cylinders of one type


def test_steer_is_symmetric_beyond_0_4(ranges):
    r = ranges.steer
    assert r.lo == pytest.approx(-r.hi, abs=1e-12)
    assert r.hi >= 0.40  # "the maximum steer angle is beyond 0.4 rad"


@pytest.mark.parametrize("joint, paper", [("rear_pitch", (-0.22, 0.27)), ("front_pitch", (-0.45, 0.50))])
def test_pitch_ranges_match_the_paper(ranges, joint, paper):
    r = getattr(ranges, joint)
    assert abs(r.lo - paper[0]) <= TOL, (joint, r.lo, paper)
    assert abs(r.hi - paper[1]) <= TOL, (joint, r.hi, paper)


@pytest.mark.parametrize("joint", JOINTS)
def test_no_range_ends_at_a_dead_centre(ranges, joint):
    r = getattr(ranges, joint)
    assert r.lo_limit.kind in (asmkin.LimitKind.min_length, asmkin.LimitKind.max_length)
    assert r.hi_limit.kind in (asmkin.LimitKind.min_length, asmkin.LimitKind.max_length)
    assert r.lo_limit.cylinder.name in JOINT_CYLINDERS[joint]
    assert r.hi_limit.cylinder.name in JOINT_CYLINDERS[joint]


@pytest.mark.parametrize("joint", JOINTS)
@pytest.mark.parametrize("end", ["lo", "hi"])
def test_limiting_cylinder_is_at_its_stroke_limit(ranges, geom, joint, end):
    r = getattr(ranges, joint)
    angle, limit = getattr(r, end), getattr(r, end + "_limit")
    target = {"min_length": L_MIN, "max_length": L_MAX}[limit.kind.name]
    assert lengths_of(geom, joint, angle)[limit.cylinder.name] == pytest.approx(target, abs=1e-12)


@pytest.mark.parametrize("joint", JOINTS)
@pytest.mark.parametrize("side", [-1, 1])
def test_ranges_match_walking_the_pins(ranges, geom, joint, side):
    r = getattr(ranges, joint)
    end, limit = (r.hi, r.hi_limit) if side > 0 else (r.lo, r.lo_limit)
    angle, cylinder, kind = walk_range(geom, joint, side)
    assert (limit.cylinder.name, limit.kind.name) == (cylinder, kind)
    assert end == pytest.approx(angle, abs=1e-10)


@pytest.mark.parametrize("joint", JOINTS)
def test_every_cylinder_stays_in_its_stroke_over_the_range(ranges, geom, joint):
    r = getattr(ranges, joint)
    for t in np.linspace(r.lo, r.hi, 401):
        for name, length in lengths_of(geom, joint, t).items():
            assert L_MIN - 1e-12 <= length <= L_MAX + 1e-12, (joint, name, t, length)


@pytest.mark.parametrize("joint", JOINTS)
def test_moment_arm_at_least_30_mm_over_the_range(reference, ranges, geom, joint):
    r = getattr(ranges, joint)
    for name in JOINT_CYLINDERS[joint]:
        L = reference.linkage(getattr(asmkin.Cylinder, name))
        grid = np.linspace(r.lo, r.hi, 401)
        fd = np.array([central_difference(lambda x: lengths_of(geom, joint, x)[name], t, 1e-6) for t in grid])
        assert np.min(np.abs(fd)) >= 0.030, (joint, name, float(np.min(np.abs(fd))))
        assert np.min(np.abs(L.moment_arm(grid))) >= 0.030
        np.testing.assert_allclose(L.moment_arm(grid), fd, rtol=1e-6, atol=1e-9)


@pytest.mark.parametrize("joint", JOINTS)
def test_neutral_lengths_inside_every_stroke(geom, joint):
    for name, length in lengths_of(geom, joint, 0.0).items():
        assert L_MIN < length < L_MAX, (name, length)


def test_reference_range_ends_are_accepted_and_beyond_rejected(reference, ranges):
    q_lo = (ranges.rear_pitch.lo, ranges.steer.lo, reference.roll_limits.lo, ranges.front_pitch.lo)
    q_hi = (ranges.rear_pitch.hi, ranges.steer.hi, reference.roll_limits.hi, ranges.front_pitch.hi)
    assert reference.forward(*q_lo).shape == (4, 4)
    assert reference.forward(*q_hi).shape == (4, 4)
    with pytest.raises(ValueError, match=r"^phi"):
        reference.forward(0.0, ranges.steer.hi + 1e-6, 0.0, 0.0)
    with pytest.raises(ValueError, match=r"^theta_r"):
        reference.forward(ranges.rear_pitch.lo - 1e-6, 0.0, 0.0, 0.0)


@pytest.mark.parametrize("end", ["lo", "hi"])
def test_inverse_accepts_the_lengths_at_the_range_ends(reference, ranges, end):
    """forward accepts the closed range; joint_angles must accept the lengths cylinder_lengths gives there."""
    q = {
        "rear_pitch": getattr(ranges.rear_pitch, end),
        "steer": getattr(ranges.steer, end),
        "front_pitch": getattr(ranges.front_pitch, end),
    }
    lengths = reference.cylinder_lengths(q["rear_pitch"], q["steer"], q["front_pitch"])
    failures = []
    for name in lengths._fields:
        joint = "steer" if name.startswith("steer") else name
        length = float(getattr(lengths, name))
        try:
            a = reference.joint_angles(**{name: length})
        except ValueError as e:
            failures.append(f"{name}: cylinder_lengths gives {length!r} at {q[joint]!r}; joint_angles raises: {e}")
            continue
        value = {"steer": a.phi, "rear_pitch": a.theta_r, "front_pitch": a.theta_f}[joint]
        if abs(value - q[joint]) > 1e-9:
            failures.append(f"{name}: {length!r} maps to {value!r}, expected {q[joint]!r}")
    assert not failures, "\n".join(failures)


# ---- Fig. 8: steer elongation and shortening -----------------------------------------------------


@pytest.fixture(scope="module")
def fig8(reference, ranges):
    """phi grid, elongation of BC and shortening of AD, from the library's cylinder lengths."""
    phi = np.linspace(ranges.steer.lo, ranges.steer.hi, 201)
    lengths = reference.cylinder_lengths(0.0, phi, 0.0)
    neutral = reference.cylinder_lengths(0.0, 0.0, 0.0)
    elongation = lengths.steer_right - neutral.steer_right
    shortening = neutral.steer_left - lengths.steer_left
    return phi, elongation, shortening


def test_fig8_lengths_are_pin_distances(geom, fig8):
    phi, elongation, shortening = fig8
    for p, e, s in zip(phi, elongation, shortening):
        bc, ad = lengths_of(geom, "steer", p).values()
        bc0, ad0 = lengths_of(geom, "steer", 0.0).values()
        assert e == pytest.approx(bc - bc0, abs=1e-12)
        assert s == pytest.approx(ad0 - ad, abs=1e-12)


def test_fig8_curves_are_symmetric_about_the_origin(fig8):
    # (2): the point (phi, elongation) maps to (-phi, -elongation) on the shortening curve,
    # i.e. BC lengthened at phi by as much as AD lengthens at -phi.
    phi, elongation, shortening = fig8
    np.testing.assert_allclose(phi, -phi[::-1], atol=1e-15)  # the grid is symmetric
    np.testing.assert_allclose(shortening[::-1], -elongation, rtol=0, atol=1e-13)


def test_fig8_elongation_equals_shortening_for_small_angles(reference):
    # (1): for small phi the two are approximately the same; their difference is second order.
    phi = np.array([-0.05, -0.02, -0.01, 0.01, 0.02, 0.05])
    lengths = reference.cylinder_lengths(0.0, phi, 0.0)
    neutral = reference.cylinder_lengths(0.0, 0.0, 0.0)
    elongation = lengths.steer_right - neutral.steer_right
    shortening = neutral.steer_left - lengths.steer_left
    assert np.all(np.abs(elongation - shortening) <= 0.01 * np.abs(elongation))
    # second order: halving phi quarters the difference (within 10 %)
    d = np.abs(elongation - shortening)
    assert d[3] / d[4] == pytest.approx(0.25, rel=0.1)


def test_fig8_signs_and_trapezoid(fig8):
    phi, elongation, shortening = fig8
    # (3): both curves are negative for phi < 0 (the rod moves the other way) and positive for phi > 0
    assert np.all(elongation[phi < 0] < 0) and np.all(elongation[phi > 0] > 0)
    assert np.all(shortening[phi < 0] < 0) and np.all(shortening[phi > 0] > 0)
    # (5): at a given phi the two differ, because of the trapezoid of Fig. 4(b)
    assert np.max(np.abs(elongation - shortening)) > 1e-6
