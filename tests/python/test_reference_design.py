"""Mechanism.reference() through Python: its joint ranges and what limits them against walking the pins
(oracles.py), its range ends as check_limits takes them, and the properties of Fig. 8. The paper's targets
(section 5 and the abstract: the ranges, no dead centre, the strokes, the moment arms of at least 30 mm)
are asserted in tests/cpp/test_mechanism.cpp and tests/cpp/test_joint_range.cpp."""

import numpy as np
import pytest
from oracles import geometry_tuples, walk_range

JOINTS = ["steer", "rear_pitch", "front_pitch"]


@pytest.fixture(scope="module")
def geom(reference):
    return geometry_tuples(reference)


@pytest.fixture(scope="module")
def ranges(reference):
    return reference.joint_ranges()


@pytest.mark.parametrize("joint", JOINTS)
@pytest.mark.parametrize("side", [-1, 1])
def test_ranges_match_walking_the_pins(ranges, geom, joint, side):
    r = getattr(ranges, joint)
    end, limit = (r.hi, r.hi_limit) if side > 0 else (r.lo, r.lo_limit)
    angle, cylinder, kind = walk_range(geom, joint, side)
    assert (limit.cylinder.name, limit.kind.name) == (cylinder, kind)
    assert end == pytest.approx(angle, abs=1e-10)


def test_reference_range_ends_are_accepted_and_beyond_rejected(reference, ranges):
    q_lo = (ranges.rear_pitch.lo, ranges.steer.lo, reference.roll_limits.lo, ranges.front_pitch.lo)
    q_hi = (ranges.rear_pitch.hi, ranges.steer.hi, reference.roll_limits.hi, ranges.front_pitch.hi)
    assert reference.forward(*q_lo).shape == (4, 4)
    assert reference.forward(*q_hi).shape == (4, 4)
    with pytest.raises(ValueError, match=r"^phi"):
        reference.forward(0.0, ranges.steer.hi + 1e-6, 0.0, 0.0)
    with pytest.raises(ValueError, match=r"^theta_r"):
        reference.forward(ranges.rear_pitch.lo - 1e-6, 0.0, 0.0, 0.0)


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
