"""Mechanism.reference() through Python: its joint ranges and what limits them against walking the pins
(oracles.py), and its range ends as limits="raise" takes them. The paper's targets (section 5 and the
abstract: the ranges, no dead centre, the strokes, the moment arms of at least 30 mm) are asserted in
tests/cpp/test_mechanism.cpp and tests/cpp/test_joint_range.cpp, the properties of Fig. 8 of the reference
design in test_plotting.py (fig08_data)."""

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
