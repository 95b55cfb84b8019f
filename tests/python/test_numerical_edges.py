"""Numerical edges (docs/errors.md, "Numerical edges") through Python: the inverse joint_angles() exactly
at, and an ulp around, a stroke end; the inverse near a dead centre; angles at +-pi; rear-unit poses far
from the origin and yaws of many turns. Expected values come from the pin geometry of oracles.py, linkages
whose roots are exact in binary, rotations written out from the binary value of pi and a yaw reduced in
decimal arithmetic; the bounds are derived in the comments (and in tests/cpp/test_numerical_edges.cpp,
the same cases in C++). Also: every test the docs section names exists."""

import math
import pathlib
import re
from decimal import Decimal, localcontext

import asmkin
import numpy as np
import oracles
import pytest
from oracles import JOINT_OF

EPS = np.finfo(float).eps  # 2^-52
PI_D = math.pi  # fl(pi)
PI_GAP = 1.2246467991473532e-16  # pi - fl(pi): sin(fl(pi)) = PI_GAP to 1e-48
ROOT = pathlib.Path(__file__).resolve().parents[2]

M = oracles.local_mechanism()  # its rear pitch range ends, at lo, at the max-length dead centre
DESIGNS = {"local": M, "reference": asmkin.Mechanism.reference()}
FIELD_OF = {"steer": "phi", "rear_pitch": "theta_r", "front_pitch": "theta_f"}


def pin_length(m, name, angle):
    steer, rear, front = oracles.geometry_tuples(m)
    return oracles.lengths_of((steer, rear, front), JOINT_OF[name], angle)[name]


def inverse(m, name, length, policy="raise"):
    return float(getattr(m.joint_angles(**{name: length}, limits=policy), FIELD_OF[JOINT_OF[name]]))


# ---- the inverse at a stroke end ------------------------------------------------------------------


@pytest.mark.parametrize("design", DESIGNS)
@pytest.mark.parametrize("name", list(JOINT_OF))
@pytest.mark.parametrize("kind", ["min_length", "max_length"])
def test_stroke_end_gives_the_range_end_it_sets(design, name, kind):
    """Section 5: a range end is where the first cylinder reaches a stroke limit or a dead centre. The
    range end is solved by the closed-form inverse of eqs. (11), (12), (22), (25) at the stroke length, so
    joint_angles at exactly that length returns it bit for bit; lengths within the documented 1e-12 m past
    it count as at it; 2e-12 m past it is outside the stroke. A stroke end that sets no range end maps
    outside the joint range (another cylinder or a dead centre ends the range first)."""
    m = DESIGNS[design]
    r = getattr(m.joint_ranges(), JOINT_OF[name])
    spec = m.cylinder
    stroke_end = spec.min_length if kind == "min_length" else spec.max_length
    outward = -1.0 if kind == "min_length" else 1.0
    ends = [
        e for e, lim in ((r.lo, r.lo_limit), (r.hi, r.hi_limit)) if (lim.cylinder.name, lim.kind.name) == (name, kind)
    ]
    if not ends:
        with pytest.raises(ValueError, match="maps outside the joint range"):
            inverse(m, name, stroke_end)
        assert math.isnan(inverse(m, name, stroke_end, "nan"))
        return
    (end,) = ends
    assert inverse(m, name, stroke_end) == end
    assert inverse(m, name, stroke_end, "nan") == end
    # the pins are at the stroke end there: |dl/dtheta| * (a few ulp of theta) + rounding
    assert abs(pin_length(m, name, end) - stroke_end) <= 1e-15
    assert inverse(m, name, np.nextafter(stroke_end, outward * np.inf)) == end
    assert inverse(m, name, stroke_end + outward * 1e-12) == end
    inside = inverse(m, name, np.nextafter(stroke_end, -outward * np.inf))
    assert r.lo <= inside <= r.hi and abs(inside - end) <= 1e-14  # one ulp / |dl/dtheta| ~ 2e-15 rad
    beyond = stroke_end + outward * 2e-12
    with pytest.raises(ValueError, match=rf"^{name} = .*outside the stroke"):
        inverse(m, name, beyond)
    assert math.isnan(inverse(m, name, beyond, "nan"))
    # cylinder_lengths at the range end inverts to the range end
    angles = {"theta_r": 0.0, "phi": 0.0, "theta_f": 0.0, FIELD_OF[JOINT_OF[name]]: end}
    at = float(getattr(m.cylinder_lengths(angles["theta_r"], angles["phi"], angles["theta_f"]), name))
    assert abs(at - stroke_end) <= 1e-15
    back = inverse(m, name, at)
    assert r.lo <= back <= r.hi and abs(back - end) <= 1e-14


def test_stroke_ends_as_an_array():
    """The batch path (joint_angle_batch) agrees element by element with the scalar one at the edges."""
    r = M.joint_ranges().front_pitch
    lo_len, hi_len = M.cylinder.min_length, M.cylinder.max_length
    lengths = np.array([lo_len, np.nextafter(lo_len, 0), hi_len, np.nextafter(hi_len, 1), hi_len + 2e-12])
    out = M.joint_angles(front_pitch=lengths, limits="nan").theta_f
    assert {r.lo_limit.kind.name, r.hi_limit.kind.name} == {"min_length", "max_length"}
    by_kind = {r.lo_limit.kind.name: r.lo, r.hi_limit.kind.name: r.hi}
    assert out[0] == out[1] == by_kind["min_length"]
    assert out[2] == out[3] == by_kind["max_length"]
    assert math.isnan(out[4])
    with pytest.raises(ValueError, match=r"front_pitch\[4\] = "):
        M.joint_angles(front_pitch=lengths)


# ---- the inverse near a dead centre ---------------------------------------------------------------

# l^2 = k0 + kc cos t + ks sin t (the form of eqs. (11)-(27)) with every constant exact in binary:
# R = 5/128, the max-length dead centre delta = atan(3/4) ends the branch (ks > 0), l_dc = 5/16.
K0, KC, KS, R, L_DC = 15 / 256, 1 / 32, 3 / 128, 5 / 128, 5 / 16
DC = math.atan(0.75)
DELTA_C = 1.75 * EPS  # |rounding of c = (l*l - k0)/R| <= eps/2 (l^2/R + 1), the subtraction exact (Sterbenz)
UNIFORM = 2 * math.asin(math.sqrt(DELTA_C / 2)) + 4 * EPS  # ~ sqrt(3.5 eps) = 2.8e-8 rad, any x


def angle_bound(x, dc=DELTA_C):
    """|error of theta| for 1 - c = x: acos amplifies dc by 1/sqrt(x(2 - x)) <= 1/sqrt(x - dc) for x >> dc;
    for any x, 2 asin(sqrt(x/2)) is concave, so the error is at most 2 asin(sqrt(dc/2)). Plus 4 eps for
    delta - acos and the reference."""
    return dc / math.sqrt(x - dc) + 4 * EPS if x > 4 * dc else 2 * math.asin(math.sqrt(dc / 2)) + 4 * EPS


def test_near_a_dead_centre_the_angle_stays_on_its_branch():
    L = asmkin.CylinderLinkage(K0, KC, KS)
    assert L.max_length() == L_DC
    assert abs(L.max_length_angle() - DC) <= EPS
    assert L.angle(L_DC) == L.max_length_angle()  # c = 1 exactly
    assert L.angle(np.nextafter(L_DC, 1)) == L.max_length_angle()  # c = 1 + 5 eps, within the 8 eps slack
    with pytest.raises(ValueError, match="outside the lengths this linkage reaches"):
        L.angle(L_DC + 1e-15)  # c - 1 = 72 eps
    previous = L.max_length_angle()
    for k in range(54, 19, -1):  # eps = 2^-54 (one ulp of l_dc) ... 2^-20 m
        e = 2.0**-k
        x = e * (2 * L_DC - e) / R  # 1 - c = (l_dc^2 - l^2)/R without cancellation
        exact = DC - 2 * math.asin(math.sqrt(x / 2))
        theta = float(L.angle(L_DC - e))
        assert 0 < theta <= previous, k
        if k <= 44:
            assert theta < previous, k
        previous = theta
        assert abs(theta - exact) <= angle_bound(x), k
        # conditioning: l_dc - l = e moves theta by sqrt(4 l_dc e / R) (1 + O(e)): dtheta/dl -> inf, so a
        # length error e costs ~sqrt(e) in the angle (1e-12 m <-> 5.7e-6 rad here)
        first = math.sqrt(4 * L_DC * e / R)
        assert abs((DC - theta) - first) <= 2 * e * (L_DC / (6 * R) + 1 / (4 * L_DC)) * first + angle_bound(x), k
    # the array path gives the same bits
    es = 2.0 ** -np.arange(20, 55)
    np.testing.assert_array_equal(L.angle(L_DC - es), [L.angle(L_DC - e) for e in es])


def test_near_the_dead_centre_range_end_of_the_local_design():
    r = M.joint_ranges().rear_pitch
    assert (r.lo_limit.cylinder.name, r.lo_limit.kind.name) == ("rear_pitch", "dead_centre")
    ab, af, bc, cd, de = oracles.LOCAL_REAR
    # Fig. 6: E = (bc - de, cd), F' at radius bf; the dead centre has F' opposite E, and by the law of
    # cosines l_dc^2 - l^2 = 4 |E| bf sin^2((theta - theta_dc)/2).
    ex, ey = bc - de, cd
    E, bf = math.hypot(ex, ey), math.hypot(ab, af)
    theta_dc, l_dc, Rk = math.atan2(-ey, ex) - math.atan(af / ab), E + bf, 2 * E * bf
    assert abs(r.lo - theta_dc) <= 4 * EPS
    dx = 8 * EPS * l_dc**2 / Rk  # k0, R and l_dc rounded too: |dx| <= 8 eps (k0 + R)/R
    previous = r.lo
    for e in (1e-12, 3e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6):
        length = l_dc - e
        x = (l_dc - length) * (l_dc + length) / Rk
        exact = theta_dc + 2 * math.asin(math.sqrt(x / 2))
        theta = inverse(M, "rear_pitch", length)
        assert r.lo <= theta < 0 and theta > previous, e
        previous = theta
        assert abs(theta - exact) <= dx / math.sqrt(x - dx) + 4 * EPS, e
    l_max = M.linkage(asmkin.Cylinder.rear_pitch).max_length()
    for length in (l_dc, l_max, np.nextafter(l_max, 1), l_max + 1e-12):
        theta = inverse(M, "rear_pitch", length)
        assert r.lo <= theta <= r.lo + 2 * math.asin(math.sqrt(dx)) + 4 * EPS, length
    assert l_max + 2e-12 < M.cylinder.max_length
    with pytest.raises(ValueError, match=r"rear_pitch \(dead_centre\)"):
        inverse(M, "rear_pitch", l_max + 2e-12)


# ---- angles at +-pi -------------------------------------------------------------------------------

EDGE_ANGLES = [
    PI_D,
    -PI_D,
    np.nextafter(PI_D, 4),
    np.nextafter(PI_D, 0),
    -np.nextafter(PI_D, 4),
    -np.nextafter(PI_D, 0),
]


def sin_near_pi(a):
    """sin a = sign(a) (pi - |a|), with pi - |a| = PI_GAP - (|a| - fl(pi)) and |a| - fl(pi) exact."""
    return math.copysign(1.0, a) * (PI_GAP - (abs(a) - PI_D))


def rx(c, s):
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def ry(c, s):
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def rz(c, s):
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def orthonormality_error(R):
    return max(np.abs(R.T @ R - np.eye(3)).max(), abs(np.linalg.det(R) - 1))


@pytest.mark.parametrize("a", EDGE_ANGLES, ids=["pi", "-pi", "pi+ulp", "pi-ulp", "-pi-ulp", "-pi+ulp"])
def test_rotations_and_the_chain_at_plus_minus_pi(a):
    s = sin_near_pi(a)
    for axis, hand in (("x", rx(-1, s)), ("y", ry(-1, s)), ("z", rz(-1, s))):
        T = asmkin.rot(axis, a)
        assert np.isfinite(T).all()
        assert np.abs(T[:3, :3] - hand).max() <= 1e-31  # an ulp of s
        assert orthonormality_error(T[:3, :3]) <= 2 * EPS
    # eq. (1): Rz(phi1) Ry(theta1) Rx(psi1) against the hand factors
    T = asmkin.T_0_1(asmkin.RearPose(1.0, 2.0, 3.0, a, a, a))
    expected = rz(-1, s) @ ry(-1, s) @ rx(-1, s)
    assert np.abs(T[:3, :3] - expected).max() <= 4 * EPS and orthonormality_error(T[:3, :3]) <= 8 * EPS
    # eq. (6) with every joint at the edge (outside every joint range: limits="ignore"). Ry Rz Rx Ry at
    # pi is diag(-1, 1, -1) and O5 = (l1 - l2 + l3 - l4, 0, 0) up to terms s*l.
    l1, l2, l3, l4 = oracles.LOCAL_CHAIN
    e = np.array([1.0, 0, 0])
    R_hand = ry(-1, s) @ rz(-1, s) @ rx(-1, s) @ ry(-1, s)
    o5 = l1 * e + ry(-1, s) @ (l2 * e + rz(-1, s) @ (l3 * e + rx(-1, s) @ (ry(-1, s) @ (l4 * e))))
    scale = l1 + l2 + l3 + l4
    batch = M.forward(a, a, a, a, limits="ignore")  # the batch kernels (vectorised sin/cos)
    single = asmkin.forward(M.chain, asmkin.JointAngles(a, a, a, a))
    many = M.forward(np.full(5, a), a, a, a, limits="ignore")
    for T in (batch, single, *many):
        assert np.isfinite(T).all()
        assert np.abs(T[:3, :3] - R_hand).max() <= 4 * EPS
        assert orthonormality_error(T[:3, :3]) <= 16 * EPS
        assert np.abs(T[:3, 3] - o5).max() <= 8 * EPS * scale
        assert abs(T[0, 3] - (l1 - l2 + l3 - l4)) <= 4 * (abs(s) + EPS) * scale
    assert np.abs(M.front_center(a, a, a, a, limits="ignore") - o5).max() <= 8 * EPS * scale
    # CylinderLinkage.length (eqs. (11)-(27)): |R(a) b - fixed| with R(a) = [[-1, -s], [s, -1]]
    fixed, moving = np.array([-0.15, 0.02]), np.array([0.03, 0.05])
    C = asmkin.CylinderLinkage.from_pins(fixed, moving)
    turned = np.array([-moving[0] - s * moving[1], s * moving[0] - moving[1]])
    assert float(C.length(a)) == pytest.approx(np.linalg.norm(turned - fixed), rel=4 * EPS)
    assert np.isfinite(C.moment_arm(a))
    lengths = M.cylinder_lengths(a, a, a, limits="ignore")
    assert all(np.isfinite(v) for v in lengths)


# ---- large rear-unit poses ------------------------------------------------------------------------


def reduce(yaw):
    """yaw mod 2 pi into [-pi, pi], in 60-digit decimal arithmetic, then rounded once: within 2.2e-16."""
    with localcontext() as ctx:
        ctx.prec = 60
        two_pi = 2 * Decimal("3.14159265358979323846264338327950288419716939937510582097494")
        y = Decimal(yaw)
        return float(y - (y / two_pi).to_integral_value() * two_pi)


@pytest.mark.parametrize("X", [1e3, 1e6, 1e9])
@pytest.mark.parametrize("yaw", [0.0, PI_D, -PI_D, 2.5, 1e6, -1e6, 1e6 + 0.5, 1e9])
def test_large_rear_poses_keep_the_relative_position(X, yaw):
    """0p = 0R1 1p + t (eq. (1)): only the addition of t scales with |t|, rounding by <= eps/2 |0p_i|;
    subtracting t again is exact (Sterbenz). The rest is a few eps |1p|: cos, sin (1 ulp), the reduced yaw
    here, the 3-term products. So |(0p - t) - Rz(yaw) 1p|_i <= k eps/2 |0p_i| + 16 eps |1p|_1, with k = 1
    addition of t for point_in_world and at most 4 for forward (eq. (6), one per product): |x1| eps,
    2.2e-7 m at 1e9 m. The orientation does not see t at all."""
    r = M.joint_ranges()
    q = (0.6 * r.rear_pitch.hi, 0.7 * r.steer.lo, 0.3, 0.8 * r.front_pitch.hi)
    nose = np.array([0.3, -0.1, 0.2])
    p1 = M.point_in_rear(nose, *q)
    o5 = M.front_center(*q)
    np.testing.assert_array_equal(M.point_in_world(nose, *q), p1)  # the zero pose is exactly the identity
    y = reduce(yaw)
    Rz = rz(math.cos(y), math.sin(y))
    for t in (np.array([X, 0.0, 0.0]), np.array([-X, 0.7 * X, 0.3 * X])):
        pose = np.array([*t, 0.0, 0.0, yaw])
        T01 = asmkin.T_0_1(asmkin.RearPose(*pose))
        assert np.abs(T01[:3, :3] - Rz).max() <= 4 * EPS and orthonormality_error(T01[:3, :3]) <= 4 * EPS
        w = M.point_in_world(nose, *q, rear_pose=pose)
        assert (np.abs((w - t) - Rz @ p1) <= 0.5 * EPS * np.abs(w) + 16 * EPS * np.abs(p1).sum()).all()
        T = M.forward(*q, rear_pose=pose)
        assert (np.abs((T[:3, 3] - t) - Rz @ o5) <= 2 * EPS * np.abs(T[:3, 3]) + 16 * EPS * np.abs(o5).sum()).all()
        at_origin = M.forward(*q, rear_pose=[0, 0, 0, 0, 0, yaw])
        np.testing.assert_array_equal(T[:3, :3], at_origin[:3, :3])
        assert np.abs(T[:3, :3] - Rz @ M.forward(*q)[:3, :3]).max() <= 8 * EPS
        # the single-configuration chain (4x4 products) too
        T1 = asmkin.forward(M.chain, asmkin.JointAngles(*q), pose)
        assert (np.abs((T1[:3, 3] - t) - Rz @ o5) <= 2 * EPS * np.abs(T1[:3, 3]) + 16 * EPS * np.abs(o5).sum()).all()


# ---- the docs section names tests that exist ------------------------------------------------------


@pytest.mark.parametrize("ab", [0.164, 0.191])
def test_a_neutral_length_inside_the_stroke_by_rounding_only_is_refused(ab):
    """N-8: the local design's front pitch with l_AB = ab and a stroke ending one ulp above the neutral length
    |CD| = sqrt(ab^2 + (bc - ad)^2) (Fig. 7). The joint could turn |dl / (dl/dtheta)| < 1e-15 rad on that
    side, below rounding, and the end computed as 0 rad; Mechanism and design.joint_range refuse it, and
    2**20 ulps of stroke give a proper end at dl / (dl/dtheta)."""
    bc, ad = 0.12, 0.06
    front = asmkin.FrontPitchGeometry(ab, bc, ad)
    l0 = math.hypot(ab, bc - ad)
    linkage = front.linkage()
    assert linkage.neutral_length() == pytest.approx(l0, abs=1e-16)
    rate = -ab * ad / l0  # dl/dtheta at 0 from eq. (25): ks / (2 l) with ks = -2 ab ad
    assert oracles.central_difference(lambda t: oracles.front_length((ab, bc, ad), t), 0.0) == pytest.approx(rate)
    top = math.nextafter(linkage.neutral_length(), 1.0)
    spec = asmkin.CylinderSpec(0.1, top - 0.1)
    assert spec.max_length == top and abs((top - l0) / rate) < 1e-15
    message = r"neutral length of front_pitch = .* m: must lie strictly inside the stroke .* by more than rounding"
    with pytest.raises(ValueError, match=message):
        M.replace(front_pitch=front, cylinder=spec)
    with pytest.raises(ValueError, match=message + r" \(it is at l_max = .* the lower range end computes as 0 rad"):
        asmkin.design.joint_range([(asmkin.Cylinder.front_pitch, linkage)], spec)
    spec = asmkin.CylinderSpec(0.1, top + 2**20 * math.ulp(top) - 0.1)
    r = M.replace(front_pitch=front, cylinder=spec).joint_ranges().front_pitch
    assert r.lo < 0 < r.hi
    assert r.lo == pytest.approx((spec.max_length - linkage.neutral_length()) / rate, rel=1e-4)


def test_numerical_edges_section_names_existing_tests():
    """docs/errors.md "## Numerical edges": every backticked C++ test name is a TEST_CASE of tests/cpp and
    every Python one (file.py::test_name) a function of that file; every row names both."""
    text = (ROOT / "docs" / "errors.md").read_text(encoding="utf-8")
    section = text.split("\n## Numerical edges", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in section.splitlines() if re.match(r"^\| N-\d+ \|", line)]
    assert len(rows) >= 4
    cpp = "".join(p.read_text(encoding="utf-8") for p in (ROOT / "tests" / "cpp").glob("test_*.cpp"))
    cases = set(re.findall(r'TEST_CASE\("([^"]+)"', cpp))
    for row in rows:
        cells = re.split(r"(?<!\\)\|", row)[1:-1]  # markdown cells; \| is a pipe inside one
        assert len(cells) == 4, row
        tests = cells[3]
        names = re.findall(r"`([^`]+)`", tests)
        py = [n for n in names if "::" in n and n.split("::")[0].endswith(".py")]
        cc = [n for n in names if n not in py]
        assert py and cc, row
        for n in cc:
            assert n in cases, f"{row.split('|')[1].strip()}: no TEST_CASE named {n!r}"
        for n in py:
            file, func = n.split("::")
            source = (ROOT / "tests" / "python" / file).read_text(encoding="utf-8")
            assert re.search(rf"^def {re.escape(func)}\(", source, re.M), f"{file} has no {func}"
