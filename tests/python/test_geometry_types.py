"""The value types: construction (keyword and positional, in the documented order), fields, replace()
(validated as the constructor), immutability, __repr__ round trips, equality, hashing and pickling;
Mechanism fields and replace(). tests/python/test_values.py checks every field of every public class."""

import math
import pickle

import asmkin
import oracles
import pytest
from asmkin import (
    ChainLengths,
    CylinderLinkage,
    CylinderSpec,
    FrontPitchGeometry,
    JointAngles,
    Mechanism,
    RearPitchGeometry,
    RearPose,
    RollLimits,
    SteerGeometry,
)

# (class, documented field order, sample values); 1/3 and 0.1 test the shortest round-trip repr.
TYPES = [
    (ChainLengths, ("l1", "l2", "l3", "l4"), (0.55, 1 / 3, 0.17, 0.62)),
    (JointAngles, ("theta_r", "phi", "psi", "theta_f"), (0.1, -0.2, 1 / 3, -0.4)),
    (RearPose, ("x1", "y1", "z1", "psi1", "theta1", "phi1"), (1.0, -2.5, 1 / 3, 0.1, -0.2, 3.0)),
    (CylinderSpec, ("retracted_length", "stroke"), (0.15, 0.053)),
    (SteerGeometry, ("ab", "cd", "ge", "gf"), (0.1, 0.06, 1 / 30, 0.09)),
    (RearPitchGeometry, ("ab", "af", "bc", "cd", "de"), (0.08, 0.06, 0.15, 0.04, 1 / 30)),
    (FrontPitchGeometry, ("ab", "bc", "ad"), (0.16, 0.12, 1 / 30)),
]
IDS = [t[0].__name__ for t in TYPES]

# The types whose fields must stay positive and finite.
POSITIVE = [t for t in TYPES if t[0] not in (JointAngles, RearPose)]
POSITIVE_FIELDS = [(cls, f, values) for cls, fields, values in POSITIVE for f in fields]


def namespace():
    ns = {}
    exec("from asmkin import *", ns)
    return ns


@pytest.mark.parametrize("cls, fields, values", TYPES, ids=IDS)
def test_positional_and_keyword_construction(cls, fields, values):
    a = cls(*values)
    b = cls(**dict(zip(fields, values)))
    for f, v in zip(fields, values):
        assert getattr(a, f) == v
        assert getattr(b, f) == v
    assert a == b and a == b


@pytest.mark.parametrize("cls, fields, values", TYPES, ids=IDS)
def test_replace_changes_one_field_and_equality_and_hash_follow(cls, fields, values):
    a, b = cls(*values), cls(*values)
    assert hash(a) == hash(b) and len({a, b}) == 1
    for f, v in zip(fields, values):
        c = a.replace(**{f: v * 1.5})
        assert getattr(c, f) == v * 1.5 and all(getattr(c, g) == getattr(a, g) for g in fields if g != f)
        assert c != a and a == b  # a is unchanged
        assert c.replace(**{f: v}) == a and hash(c.replace(**{f: v})) == hash(a)
    assert a.replace() == a


@pytest.mark.parametrize("cls, fields, values", TYPES, ids=IDS)
def test_assignment_raises_and_shows_the_replace_spelling(cls, fields, values):
    a = cls(*values)
    for f in fields:
        with pytest.raises(AttributeError, match=rf"^{cls.__name__} is immutable: use \w+ = \w+\.replace\({f}=0\.2\)"):
            setattr(a, f, 0.2)
    assert a == cls(*values)


@pytest.mark.parametrize("cls, fields, values", TYPES, ids=IDS)
def test_replace_refuses_an_unknown_field_and_lists_the_fields(cls, fields, values):
    with pytest.raises(TypeError, match=rf"unexpected keyword argument 'nope'; the fields are {', '.join(fields)}"):
        cls(*values).replace(nope=1.0)
    with pytest.raises(TypeError, match=rf"^{cls.__name__}\.replace: {fields[0]}: expected float, got str"):
        cls(*values).replace(**{fields[0]: "x"})


@pytest.mark.parametrize("cls, fields, values", TYPES, ids=IDS)
def test_repr_round_trips(cls, fields, values):
    a = cls(*values)
    text = repr(a)
    assert text.startswith(cls.__name__ + "(")
    for f in fields:
        assert f + "=" in text
    assert eval(text, namespace()) == a


@pytest.mark.parametrize("cls, fields, values", TYPES, ids=IDS)
def test_pickle_round_trips(cls, fields, values):
    a = cls(*values)
    b = pickle.loads(pickle.dumps(a))
    assert type(b) is cls and b == a
    assert b is not a


@pytest.mark.parametrize("bad", [0.0, -0.01, math.nan, math.inf])
@pytest.mark.parametrize(
    "cls, field, values", POSITIVE_FIELDS, ids=[f"{c.__name__}.{f}" for c, f, _ in POSITIVE_FIELDS]
)
def test_positive_field_replace_is_validated(cls, field, values, bad):
    # The refusals at construction and in replace() are rows P-10, P-14 and P-26 of the errors table (P-9 and
    # P-11 those of RearPose and JointAngles); here a refused replace also leaves the value as it was.
    a = cls(*values)
    with pytest.raises(ValueError, match=rf"{cls.__name__}\.{field}\b"):
        a.replace(**{field: bad})
    assert a == cls(*values)


@pytest.mark.parametrize("field", ["theta_r", "phi", "psi", "theta_f"])
def test_joint_angles_zero_and_negative_are_valid(field):
    q = JointAngles().replace(**{field: -0.3})
    assert getattr(q, field) == -0.3
    assert q.replace(**{field: 0.0}) == JointAngles()


def test_defaults():
    assert JointAngles() == JointAngles(0.0, 0.0, 0.0, 0.0)
    assert RearPose() == RearPose(0, 0, 0, 0, 0, 0)
    assert CylinderSpec.paper() == CylinderSpec(0.150, 0.053)  # section 5
    spec = CylinderSpec.paper()
    assert spec.min_length == 0.150
    assert spec.max_length == pytest.approx(0.203, abs=1e-15)
    assert spec.contains(0.150) and spec.contains(0.18) and spec.contains(0.150 + 0.053)
    assert not spec.contains(0.1499) and not spec.contains(0.2031)


# ---- RollLimits, CylinderLinkage, RangeLimit, JointRange -------------------------------------------


def test_roll_limits():
    r = RollLimits(-0.5, 0.4)
    assert (r.lo, r.hi) == (-0.5, 0.4) == tuple(r)
    assert len(r) == 2 and r[0] == -0.5 and r[1] == 0.4 and r[-1] == 0.4
    assert RollLimits(lo=-0.5, hi=0.4) == r != RollLimits(-0.5, 0.5)
    assert eval(repr(r), namespace()) == r


def test_roll_limits_pickle():
    r = RollLimits(-0.5, 0.4)
    assert pickle.loads(pickle.dumps(r)) == r


def test_cylinder_linkage_value_semantics():
    L = CylinderLinkage(0.0293, 0.0114, 1 / 75)
    assert (L.k0, L.kc, L.ks) == (0.0293, 0.0114, 1 / 75)
    assert CylinderLinkage(k0=0.0293, kc=0.0114, ks=1 / 75) == L != CylinderLinkage(0.0293, 0.0114, 0.013)
    assert eval(repr(L), namespace()) == L
    assert pickle.loads(pickle.dumps(L)) == L


def test_range_limit_value_semantics():
    a = asmkin.RangeLimit(asmkin.Cylinder.steer_right, asmkin.LimitKind.min_length)
    assert a.cylinder == asmkin.Cylinder.steer_right and a.kind == asmkin.LimitKind.min_length
    assert a == asmkin.RangeLimit(cylinder=asmkin.Cylinder.steer_right, kind=asmkin.LimitKind.min_length)
    assert a != asmkin.RangeLimit(asmkin.Cylinder.steer_left, asmkin.LimitKind.min_length)
    assert a != asmkin.RangeLimit(asmkin.Cylinder.steer_right, asmkin.LimitKind.max_length)


def test_range_limit_repr_round_trips():
    a = asmkin.RangeLimit(asmkin.Cylinder.front_pitch, asmkin.LimitKind.dead_centre)
    assert eval(repr(a), namespace()) == a


def test_joint_range_behaves_as_a_pair(mech):
    r = mech.joint_ranges().steer
    assert len(r) == 2 and tuple(r) == (r.lo, r.hi) and r[0] == r.lo and r[-1] == r.hi
    assert r.contains(0.0) and r.contains(r.lo) and r.contains(r.hi)
    assert not r.contains(r.hi + 1e-9) and not r.contains(r.lo - 1e-9)
    assert r == mech.joint_ranges().steer
    assert r != mech.joint_ranges().front_pitch


# ---- Mechanism ---------------------------------------------------------------------------------


parts = oracles.local_parts


def test_mechanism_construction_and_fields():
    p = parts()
    a = Mechanism(*p.values())  # documented order
    b = Mechanism(**p)
    assert a == b
    for name, value in p.items():
        assert getattr(a, name) == value
    c = Mechanism(**{**p, "roll_limits": (-0.5, 0.4)})  # a pair is accepted for the roll limits
    assert c == a and c.roll_limits == RollLimits(-0.5, 0.4)


def test_mechanism_repr_and_equality():
    a = Mechanism(**parts())
    assert eval(repr(a), namespace()) == a
    assert a == Mechanism(**parts())
    assert a != a.replace(roll_limits=RollLimits(-0.5, 0.5))
    assert a != a.replace(cylinder=CylinderSpec(0.150, 0.054))


def test_mechanism_pickle():
    a = Mechanism(**parts())
    b = pickle.loads(pickle.dumps(a))
    assert b == a and b == a
    assert b.joint_ranges().steer == a.joint_ranges().steer
    assert a != a.replace(chain=ChainLengths(0.5, 0.11, 0.17, 0.62))


def test_mechanism_fields_are_immutable():
    # m.steer.ab = 0.2 validated and then changed only a copy (issue 11): now it raises, spelling the fix.
    m = Mechanism(**parts())
    with pytest.raises(AttributeError, match=r"m = m\.replace\(steer=m\.steer\.replace\(ab=0\.2\)\)"):
        m.steer.ab = 0.2
    with pytest.raises(AttributeError, match=r"m = m\.replace\(chain=m\.chain\.replace\(l1=9\.0\)\)"):
        m.chain.l1 = 9.0
    with pytest.raises(AttributeError, match=r"^Mechanism is immutable: use m = m\.replace\(front_pitch="):
        m.front_pitch = FrontPitchGeometry(0.16, 0.13, 0.07)
    with pytest.raises(
        AttributeError, match=r"^Mechanism is immutable: use m = m\.replace\(roll_limits=\(-0\.2, 0\.3\)\)"
    ):
        m.roll_limits = (-0.2, 0.3)
    assert m == Mechanism(**parts())
    r = m.replace(steer=m.steer.replace(ab=0.13))
    assert r.steer.ab == 0.13 and m.steer.ab == oracles.LOCAL_STEER[0]


def test_mechanism_replace_revalidates():
    m = Mechanism(**parts())
    before = m.joint_ranges().front_pitch
    new_front = FrontPitchGeometry(0.16, 0.13, 0.07)  # |CD(0)|^2 = 0.16^2 + 0.06^2: still inside the stroke
    r = m.replace(front_pitch=new_front)
    assert r.front_pitch == new_front
    assert r.joint_ranges().front_pitch != before  # ranges recomputed
    # |CD(0)|^2 = 0.22^2 + (0.1 - 0.1)^2: neutral length 0.22 m, outside the stroke
    with pytest.raises(ValueError, match="front_pitch"):
        m.replace(front_pitch=FrontPitchGeometry(0.22, 0.1, 0.1))
    with pytest.raises(ValueError, match="rear_pitch"):
        m.replace(rear_pitch=RearPitchGeometry(0.08, 0.06, 0.15, 0.04, 0.02))  # |EF(0)| = 0.2110 > 0.203
    assert m.replace(roll_limits=(-0.2, 0.3)).roll_limits == RollLimits(-0.2, 0.3)


def test_mechanism_replace_of_the_wrong_type():
    m = Mechanism(**parts())
    with pytest.raises(TypeError, match=r"^steer: expected SteerGeometry, got ChainLengths"):
        m.replace(steer=ChainLengths(0.1, 0.1, 0.1, 0.1))
    with pytest.raises(TypeError):
        m.replace(chain=SteerGeometry(*oracles.LOCAL_STEER))
    assert m == Mechanism(**parts())


def test_mechanism_hash_follows_equality():
    a, b = Mechanism(**parts()), Mechanism(**parts())
    assert hash(a) == hash(b) and len({a, b, a.replace(roll_limits=(-0.1, 0.1))}) == 2


def test_mechanism_replace():
    m = Mechanism(**parts())
    new_chain = ChainLengths(0.5, 0.1, 0.2, 0.6)
    r = m.replace(chain=new_chain)
    assert r.chain == new_chain and m.chain == ChainLengths(*oracles.LOCAL_CHAIN)
    assert r.steer == m.steer and r.rear_pitch == m.rear_pitch and r.front_pitch == m.front_pitch
    assert m.replace() == m
