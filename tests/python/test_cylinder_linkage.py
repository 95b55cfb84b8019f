"""cylinder_linkage.hpp and the three linkages of section 4 (steer, rear and front pitch) against
plain pin geometry and the paper's neutral-length equations (13), (21), (26)."""

import math

import asmkin
import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from oracles import central_difference, front_length, pin_length, rear_length, steer_lengths

dim = st.floats(0.01, 0.3, allow_nan=False)
unit = st.floats(0.02, 0.98, allow_nan=False)


@st.composite
def pins(draw):
    """A fixed and a moving pin, 20-300 mm from the joint axis, not collinear with it."""
    ra, rb = draw(st.floats(0.02, 0.3)), draw(st.floats(0.02, 0.3))
    ta = draw(st.floats(-math.pi, math.pi))
    tb = ta + draw(st.sampled_from([-1.0, 1.0])) * draw(st.floats(0.06, math.pi - 0.06))  # |sin(tb - ta)| > 0.05
    a = np.array([ra * math.cos(ta), ra * math.sin(ta)])
    b = np.array([rb * math.cos(tb), rb * math.sin(tb)])
    return a, b


def assert_length(got, expected):
    """Lengths agree to 1e-12 m; where the pins nearly meet, l = sqrt(l^2) amplifies the rounding of
    l^2 (about 1e-17 m^2), so there compare l^2 instead."""
    assert abs(got**2 - expected**2) <= 1e-15
    if expected > 1e-3:
        assert got == pytest.approx(expected, abs=1e-12)


def wrap(t):
    return (t + math.pi) % (2 * math.pi) - math.pi


# ---- from_pins -------------------------------------------------------------------------------------


def test_from_pins_coefficients_by_hand():
    # a = (1, 0), b = (0, 1): l^2 = |R(t) b - a|^2 = 2 - 2 (-sin t) = 2 + 2 sin t
    L = asmkin.CylinderLinkage.from_pins((1.0, 0.0), (0.0, 1.0))
    assert (L.k0, L.kc, L.ks) == (2.0, 0.0, 2.0)
    assert L.length(math.pi / 2) == pytest.approx(2.0, abs=1e-15)
    assert L.length(-math.pi / 2) == pytest.approx(0.0, abs=1e-7)
    assert L.length_squared(0.3) == pytest.approx(2 + 2 * math.sin(0.3), abs=1e-15)


@given(pins(), st.floats(-math.pi, math.pi))
def test_from_pins_length_is_pin_distance(p, theta):
    a, b = p
    L = asmkin.CylinderLinkage.from_pins(a, b)
    assert_length(L.length(theta), pin_length(a, b, theta))
    assert L.length_squared(theta) == pytest.approx(pin_length(a, b, theta) ** 2, abs=1e-13)
    assert L.neutral_length() == pytest.approx(float(np.linalg.norm(b - a)), abs=1e-13)


@given(pins(), unit)
def test_angle_inverts_length_on_the_branch(p, u):
    a, b = p
    L = asmkin.CylinderLinkage.from_pins(a, b)
    lo, hi = L.branch()
    theta = lo + u * (hi - lo)
    assert L.angle(pin_length(a, b, theta)) == pytest.approx(theta, abs=1e-9)
    assert L.angle(L.length(theta)) == pytest.approx(theta, abs=1e-9)


@given(pins(), st.floats(0.05, 0.95))
def test_moment_arm_is_dl_dtheta(p, u):
    a, b = p
    L = asmkin.CylinderLinkage.from_pins(a, b)
    lo, hi = L.branch()
    theta = lo + u * (hi - lo)
    expected = central_difference(lambda t: pin_length(a, b, t), theta, 1e-6)
    assert L.moment_arm(theta) == pytest.approx(expected, rel=1e-5, abs=1e-9)


@given(pins())
def test_dead_centres_and_branch(p):
    a, b = p
    ra, rb = np.linalg.norm(a), np.linalg.norm(b)
    L = asmkin.CylinderLinkage.from_pins(a, b)
    # extreme lengths: pins aligned through the axis (|a| + |b|) or on the same side (||a| - |b||)
    assert L.max_length() == pytest.approx(ra + rb, abs=1e-12)
    assert L.min_length() == pytest.approx(abs(ra - rb), abs=1e-7)
    assert pin_length(a, b, L.max_length_angle()) == pytest.approx(ra + rb, abs=1e-12)
    assert pin_length(a, b, L.min_length_angle()) == pytest.approx(abs(ra - rb), abs=1e-7)
    # the max-length angle turns b opposite to a
    t_max = math.atan2(a[1], a[0]) + math.pi - math.atan2(b[1], b[0])
    assert wrap(L.max_length_angle() - t_max) == pytest.approx(0.0, abs=1e-12)
    # the branch is bounded by the two dead centres, contains 0 and spans pi
    lo, hi = L.branch()
    assert lo < 0.0 < hi
    assert hi - lo == pytest.approx(math.pi, abs=1e-12)
    assert sorted([L.max_length_angle(), L.min_length_angle()]) == pytest.approx([lo, hi], abs=1e-12)
    # monotone between them, in the direction() reported
    grid = np.linspace(lo, hi, 41)[1:-1]
    ls = np.array([pin_length(a, b, t) for t in grid])
    slope = np.sign(np.diff(ls))
    assert np.all(slope == L.direction())
    assert L.direction() == (1 if central_difference(lambda t: pin_length(a, b, t), 0.0) > 0 else -1)


def test_moment_arm_vanishes_at_the_max_dead_centre():
    L = asmkin.CylinderLinkage.from_pins((0.1, 0.02), (-0.05, 0.08))
    assert abs(L.moment_arm(L.max_length_angle())) < 1e-12
    assert L.length(L.max_length_angle()) == pytest.approx(L.max_length(), abs=1e-15)


def test_angle_at_the_dead_centres():
    L = asmkin.CylinderLinkage.from_pins((0.1, 0.02), (-0.05, 0.08))
    assert L.angle(L.max_length()) == pytest.approx(L.max_length_angle(), abs=1e-6)
    assert L.angle(L.min_length()) == pytest.approx(L.min_length_angle(), abs=1e-6)


# ---- the three linkages of section 4 ----------------------------------------------------------------


@given(st.tuples(dim, dim, dim, dim), st.floats(-1.5, 1.5))
def test_steer_linkages_are_pin_distances(g, phi):
    geo = asmkin.SteerGeometry(*g)
    bc, ad = steer_lengths(g, phi)
    assert_length(geo.right_linkage().length(phi), bc)
    assert_length(geo.left_linkage().length(phi), ad)


@given(st.tuples(dim, dim, dim, dim, dim), st.floats(-1.5, 1.5))
def test_rear_pitch_linkage_is_pin_distance(g, theta):
    ab, af, bc, cd, de = g
    assume(abs(af * (bc - de) + ab * cd) > 1e-6)  # ks = 0 would put the neutral position on a dead centre
    L = asmkin.RearPitchGeometry(*g).linkage()
    assert_length(L.length(theta), rear_length(g, theta))


@given(st.tuples(dim, dim, dim), st.floats(-1.5, 1.5))
def test_front_pitch_linkage_is_pin_distance(g, theta):
    L = asmkin.FrontPitchGeometry(*g).linkage()
    assert_length(L.length(theta), front_length(g, theta))
    assert L.direction() == -1  # "it shortens as theta_f grows"


def test_steer_right_is_eq11_as_printed():
    ab, cd, ge, gf = 0.11, 0.07, 0.08, 0.095
    L = asmkin.SteerGeometry(ab, cd, ge, gf).right_linkage()
    assert L.k0 == pytest.approx(ab**2 / 4 + cd**2 / 4 + ge**2 + gf**2, abs=1e-16)
    assert L.kc == pytest.approx(2 * ge * gf - ab * cd / 2, abs=1e-16)
    assert L.ks == pytest.approx(ab * ge + cd * gf, abs=1e-16)
    assert L.direction() == 1  # BC lengthens in a left turn


def test_steer_left_mirrors_right():
    geo = asmkin.SteerGeometry(0.11, 0.07, 0.08, 0.095)
    for phi in (-0.4, -0.1, 0.2, 0.45):
        assert geo.left_linkage().length(phi) == pytest.approx(geo.right_linkage().length(-phi), abs=1e-15)
    assert geo.left_linkage().direction() == -1


def test_front_pitch_is_eq25_as_printed():
    ab, bc, ad = 0.16, 0.12, 0.06
    L = asmkin.FrontPitchGeometry(ab, bc, ad).linkage()
    for t in (-0.5, 0.0, 0.3):
        expected = ab**2 + ad**2 + bc**2 - 2 * ab * ad * math.sin(t) - 2 * ad * bc * math.cos(t)
        assert L.length_squared(t) == pytest.approx(expected, abs=1e-16)


def test_neutral_lengths_are_eqs_13_21_26():
    ab, cd, ge, gf = 0.1, 0.06, 0.08, 0.09
    eq13 = ab**2 / 4 - ab * cd / 2 + cd**2 / 4 + ge**2 + 2 * gf * ge + gf**2
    s = asmkin.SteerGeometry(ab, cd, ge, gf)
    assert s.right_linkage().neutral_length() ** 2 == pytest.approx(eq13, abs=1e-16)
    assert s.left_linkage().neutral_length() ** 2 == pytest.approx(eq13, abs=1e-16)

    ab, af, bc, cd, de = 0.08, 0.06, 0.15, 0.04, 0.06
    eq21 = (ab + bc - de) ** 2 + (af - cd) ** 2  # l_AC = l_AB + l_BC
    assert asmkin.RearPitchGeometry(ab, af, bc, cd, de).linkage().neutral_length() ** 2 == pytest.approx(
        eq21, abs=1e-16
    )

    ab, bc, ad = 0.16, 0.12, 0.06
    eq26 = ab**2 + (bc - ad) ** 2
    assert asmkin.FrontPitchGeometry(ab, bc, ad).linkage().neutral_length() ** 2 == pytest.approx(eq26, abs=1e-16)


def test_rear_pitch_dead_centre_by_hand():
    # E = (bc - de, cd) = (0.09, 0.04); |BF| = 0.1; the max length |BE| + |BF| is reached when F' is
    # opposite E: angle(F') = pi - gamma - theta = angle(E) + pi.
    ab, af, bc, cd, de = 0.08, 0.06, 0.15, 0.04, 0.06
    L = asmkin.RearPitchGeometry(ab, af, bc, cd, de).linkage()
    gamma = math.atan(af / ab)
    theta = -gamma - math.atan2(cd, bc - de)
    assert L.max_length() == pytest.approx(math.hypot(0.09, 0.04) + 0.1, abs=1e-15)
    assert L.max_length_angle() == pytest.approx(theta, abs=1e-14)


# ---- arrays ----------------------------------------------------------------------------------------


def test_methods_are_elementwise_over_arrays():
    L = asmkin.CylinderLinkage.from_pins((0.1, 0.02), (-0.05, 0.08))
    lo, hi = L.branch()
    theta = np.linspace(lo + 0.1, hi - 0.1, 12).reshape(3, 4)
    for name in ("length", "length_squared", "moment_arm"):
        out = getattr(L, name)(theta)
        assert out.shape == (3, 4) and out.dtype == np.float64
        np.testing.assert_array_equal(out, [[getattr(L, name)(float(t)) for t in row] for row in theta])
    np.testing.assert_allclose(L.angle(L.length(theta)), theta, atol=1e-10)
    assert isinstance(L.length(0.1), np.float64)


# ---- errors ----------------------------------------------------------------------------------------


def test_constructor_rejects_negative_squared_length():
    with pytest.raises(ValueError, match="k0"):
        asmkin.CylinderLinkage(1.0, 2.0, 0.5)


def test_constructor_rejects_dead_centre_at_neutral():
    with pytest.raises(ValueError, match="ks"):
        asmkin.CylinderLinkage(2.0, 1.0, 0.0)
    with pytest.raises(ValueError, match="ks"):
        asmkin.CylinderLinkage.from_pins((0.1, 0.0), (0.2, 0.0))  # collinear with the axis


@pytest.mark.parametrize("i, name", [(0, "k0"), (1, "kc"), (2, "ks")])
@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_constructor_rejects_non_finite(i, name, bad):
    k = [2.0, 0.5, 0.5]
    k[i] = bad
    with pytest.raises(ValueError, match=name):
        asmkin.CylinderLinkage(*k)


def test_from_pins_rejects_non_finite():
    with pytest.raises(ValueError, match=r"fixed_pin\[1\]"):
        asmkin.CylinderLinkage.from_pins((0.1, math.nan), (0.0, 0.1))
    with pytest.raises(ValueError, match=r"moving_pin\[0\]"):
        asmkin.CylinderLinkage.from_pins((0.1, 0.0), (math.inf, 0.1))


def test_angle_rejects_unreachable_lengths():
    L = asmkin.CylinderLinkage.from_pins((0.1, 0.02), (-0.05, 0.08))
    with pytest.raises(ValueError, match="length"):
        L.angle(L.max_length() + 1e-6)
    with pytest.raises(ValueError, match="length"):
        L.angle(L.min_length() - 1e-6)
    with pytest.raises(ValueError, match="length"):
        L.angle(-0.1)
    with pytest.raises(ValueError, match="length"):
        L.angle(math.nan)
    with pytest.raises(ValueError, match="theta"):
        L.length(math.inf)
    with pytest.raises(ValueError, match="theta"):
        L.moment_arm(math.nan)
