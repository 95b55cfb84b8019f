"""asmkin.pins: the pins of the linkages, checked against the library's independent layers: the pin-to-pin
distances against ``m.cylinder_lengths`` (the C++ linkage coefficients), the pivots against the joint axes of
``m.frames``, the lettered distances against the geometry's fields (the paper's l_AB, l_CD, ...)."""

import itertools

import asmkin
import numpy as np
import oracles
import pytest
from asmkin import Cylinder

MECHANISMS = {"reference": asmkin.Mechanism.reference(), "local": oracles.local_mechanism()}
CYLINDERS = {
    Cylinder.steer_right: ("steer_right", "steer"),
    Cylinder.steer_left: ("steer_left", "steer"),
    Cylinder.rear_pitch: ("rear_pitch", "rear_pitch"),
    Cylinder.front_pitch: ("front_pitch", "front_pitch"),
}


def dist(p, q):
    return np.linalg.norm(np.asarray(p) - np.asarray(q), axis=-1)


@pytest.fixture(params=sorted(MECHANISMS))
def m(request):
    return MECHANISMS[request.param]


def test_pin_distances_are_the_cylinder_lengths(m):
    q = oracles.random_q(m)
    p = asmkin.mechanism_pins(m, q=q)
    lengths = m.cylinder_lengths(q[:, 0], q[:, 1], q[:, 3])
    np.testing.assert_allclose(dist(*np.moveaxis(p.steer_right, -2, 0)), lengths.steer_right, rtol=0, atol=1e-12)
    np.testing.assert_allclose(dist(*np.moveaxis(p.steer_left, -2, 0)), lengths.steer_left, rtol=0, atol=1e-12)
    for pair in (p.rear_pitch_right, p.rear_pitch_left):
        np.testing.assert_allclose(dist(pair[:, 0], pair[:, 1]), lengths.rear_pitch, rtol=0, atol=1e-12)
    np.testing.assert_allclose(dist(p.front_pitch[:, 0], p.front_pitch[:, 1]), lengths.front_pitch, rtol=0, atol=1e-12)


def test_linkage_ends_are_the_cylinder_lengths(m):
    q = oracles.random_q(m)
    lengths = m.cylinder_lengths(q[:, 0], q[:, 1], q[:, 3])
    angle = {"steer": q[:, 1], "rear_pitch": q[:, 0], "front_pitch": q[:, 3]}
    for cylinder, (field, joint) in CYLINDERS.items():
        pins = asmkin.linkage_pins(m, cylinder, angle[joint])
        assert pins.a.shape == (len(q), 2)
        np.testing.assert_allclose(dist(*pins.ends), getattr(lengths, field), rtol=0, atol=1e-12)


def test_the_pins_match_the_oracle_of_the_steer_trapezoid(m):
    # tests/python/oracles.py builds the trapezoid's pins on its own (Rot(φ) of C and D about G).
    phi = np.linspace(m.joint_ranges().steer.lo, m.joint_ranges().steer.hi, 7)
    s = m.steer
    pins = asmkin.linkage_pins(m, Cylinder.steer_left, phi)
    for k, t in enumerate(phi):
        a, b, c, d = oracles.steer_pins(s.ab, s.cd, s.ge, s.gf, t)
        for got, want in zip((pins.a, pins.b, pins.c, pins.d), (a, b, c, d)):
            np.testing.assert_allclose(got[k], want, rtol=0, atol=1e-15)


def test_pivots_lie_on_the_joint_axes_of_the_chain(m):
    q = oracles.random_q(m, 50)
    p = asmkin.mechanism_pins(m, q=q)
    T = m.frames(q[:, 0], q[:, 1], q[:, 2], q[:, 3])
    np.testing.assert_allclose(p.origins, T[:, :, :3, 3], rtol=0, atol=0)
    L = m.chain
    # The rear pitch pivot B (Fig. 6) is O2, on the y axis of frame 2; in frame 1 it is (l1, 0, 0) whatever q.
    np.testing.assert_allclose(p.origins[:, 1], np.broadcast_to([L.l1, 0, 0], (50, 3)), atol=1e-15)
    # Each moving pin keeps its distance to its pivot, and its component along the joint's axis, at every q:
    # so it turns about that axis. Steer C, D about the z axis through O3 (G); the rear F about the y axis
    # through O2 (B); the front D about the y axis through O4 (A).
    cases = (
        (p.steer_right[:, 1], 2, 2),
        (p.steer_left[:, 1], 2, 2),
        (p.rear_pitch_right[:, 1], 1, 1),
        (p.rear_pitch_left[:, 1], 1, 1),
        (p.front_pitch[:, 1], 3, 1),
    )
    for pin, frame, axis in cases:
        origin, direction = T[:, frame, :3, 3], T[:, frame, :3, axis]
        rel = pin - origin
        along = np.einsum("ij,ij->i", rel, direction)
        np.testing.assert_allclose(along, along[0], atol=1e-12)
        radius = np.linalg.norm(rel - along[:, None] * direction, axis=-1)
        np.testing.assert_allclose(radius, radius[0], atol=1e-12)


def test_pins_on_one_body_keep_their_distances(m):
    q = oracles.random_q(m, 100)
    p = asmkin.mechanism_pins(m, q=q)
    # Rear unit: both E and O1; body 2: B, A of the steer, both F, O2; body 3: C, D, O3; frame 4: the front C, O4;
    # the front unit: D, O5.
    bodies = (
        (p.rear_pitch_right[:, 0], p.rear_pitch_left[:, 0], p.origins[:, 0]),
        (p.steer_right[:, 0], p.steer_left[:, 0], p.rear_pitch_right[:, 1], p.rear_pitch_left[:, 1], p.origins[:, 1]),
        (p.steer_right[:, 1], p.steer_left[:, 1], p.origins[:, 2]),
        (p.front_pitch[:, 0], p.origins[:, 3]),
        (p.front_pitch[:, 1], p.origins[:, 4]),
    )
    for pins in bodies:
        for u, v in itertools.combinations(pins, 2):
            d = dist(u, v)
            np.testing.assert_allclose(d, d[0], rtol=0, atol=1e-12)


def test_the_paper_distances_hold_between_the_lettered_pins(m):
    s, r, f = m.steer, m.rear_pitch, m.front_pitch
    for angle in (0.0, 0.1, -0.1):
        st = asmkin.linkage_pins(m, Cylinder.steer_right, angle)
        np.testing.assert_allclose(
            [dist(st.a, st.b), dist(st.c, st.d), dist(st.g, st.e), dist(st.g, st.f), dist(st.e, st.c)],
            [s.ab, s.cd, s.ge, s.gf, s.cd / 2],
            rtol=1e-14,
        )
        # GE and GF are perpendicular to CD and AB (E, F their feet).
        assert abs(np.dot(st.e - st.g, st.d - st.c)) < 1e-15
        assert abs(np.dot(st.f - st.g, st.a - st.b)) < 1e-15
        rp = asmkin.linkage_pins(m, Cylinder.rear_pitch, angle)
        np.testing.assert_allclose(
            [dist(rp.a, rp.b), dist(rp.b, rp.c), dist(rp.c, rp.d), dist(rp.d, rp.e), dist(rp.b, rp.f)],
            [r.ab, r.bc, r.cd, r.de, np.hypot(r.ab, r.af)],
            rtol=1e-14,
        )
        fp = asmkin.linkage_pins(m, Cylinder.front_pitch, angle)
        np.testing.assert_allclose(
            [dist(fp.a, fp.b), dist(fp.b, fp.c), dist(fp.a, fp.d)], [f.ab, f.bc, f.ad], rtol=1e-14
        )
    # At neutral F sits l_AF above A, D of the front l_AD above A (Figs. 6, 7).
    rp = asmkin.linkage_pins(m, Cylinder.rear_pitch)
    np.testing.assert_allclose(rp.f - rp.a, [0.0, r.af], atol=1e-15)
    fp = asmkin.linkage_pins(m, Cylinder.front_pitch)
    np.testing.assert_allclose(fp.d - fp.a, [0.0, f.ad], atol=1e-15)


def test_the_moving_pins_turn_as_the_chain_turns_them(m):
    # The rear pitch pin F and the front pitch pin D turn by Rot(y, θ) of eqs. (2), (5): in the figure's (x, z)
    # F = (−ab, af) goes to (−ab cos θ + af sin θ, ab sin θ + af cos θ). The figure's pins are those of the
    # chain seen from the pivot: F in frame 1 minus B, (x, z); the steer's C minus G, (x, y).
    t = 0.2
    r = m.rear_pitch
    rp = asmkin.linkage_pins(m, Cylinder.rear_pitch, t, limits="ignore")
    p = asmkin.mechanism_pins(m, theta_r=t, limits="ignore")
    F = p.rear_pitch_right[1] - p.origins[1]
    np.testing.assert_allclose(rp.f, F[[0, 2]], atol=1e-15)
    np.testing.assert_allclose(
        rp.f, [-r.ab * np.cos(t) + r.af * np.sin(t), r.ab * np.sin(t) + r.af * np.cos(t)], atol=1e-15
    )
    fp = asmkin.linkage_pins(m, Cylinder.front_pitch, t, limits="ignore")
    p = asmkin.mechanism_pins(m, theta_f=t, limits="ignore")
    np.testing.assert_allclose(fp.d, (p.front_pitch[1] - p.origins[3])[[0, 2]], atol=1e-15)
    np.testing.assert_allclose(fp.c, (p.front_pitch[0] - p.origins[3])[[0, 2]], atol=1e-15)
    st = asmkin.linkage_pins(m, Cylinder.steer_right, t, limits="ignore")
    p = asmkin.mechanism_pins(m, phi=t, limits="ignore")
    np.testing.assert_allclose(st.c, (p.steer_right[1] - p.origins[2])[:2], atol=1e-15)
    np.testing.assert_allclose(p.steer_right[:, 2], 0.0, atol=0)


def test_out_of_plane_offsets():
    m = MECHANISMS["reference"]
    p = asmkin.mechanism_pins(m)
    w = m.steer.ab / 2
    np.testing.assert_array_equal(p.rear_pitch_right[:, 1], [-w, -w])
    np.testing.assert_array_equal(p.rear_pitch_left[:, 1], [w, w])
    np.testing.assert_array_equal(p.front_pitch[:, 1], [0.0, 0.0])


def test_broadcasting_and_q():
    m = MECHANISMS["reference"]
    phi = np.linspace(-0.3, 0.3, 4)[:, None]
    tf = np.array([0.0, 0.1, 0.2])
    p = asmkin.mechanism_pins(m, 0.0, phi, 0.0, tf)
    assert p.steer_right.shape == (4, 3, 2, 3) and p.origins.shape == (4, 3, 5, 3)
    q = np.stack(np.broadcast_arrays(0.0, phi, 0.0, tf), axis=-1)
    for got, want in zip(asmkin.mechanism_pins(m, q=q), p):
        np.testing.assert_array_equal(got, want)
    scalar = asmkin.mechanism_pins(m, phi=0.1)
    assert scalar.steer_right.shape == (2, 3) and scalar.origins.shape == (5, 3)
    assert asmkin.linkage_pins(m, Cylinder.steer_right).a.shape == (2,)


def test_stroke_margins_are_those_of_the_ik():
    m = MECHANISMS["reference"]
    q = oracles.random_q(m, 20)
    got = asmkin.stroke_margins(m, q[:, 0], q[:, 1], q[:, 3])
    # IK at the orientation those joints give: its stroke_margin is computed in C++ (make_solution).
    lengths = m.cylinder_lengths(q[:, 0], q[:, 1], q[:, 3])
    lo, hi = m.cylinder.min_length, m.cylinder.max_length
    for g, l in zip(got, lengths):
        np.testing.assert_allclose(g, np.minimum(l - lo, hi - l), rtol=0, atol=0)
        assert np.all(g >= 0)
    # At the steer range's top the limiting cylinder is at a stroke end: margin 0 (docs/reference-design.md).
    top = asmkin.stroke_margins(m, 0.0, m.joint_ranges().steer.hi, 0.0)
    assert min(top.steer_right, top.steer_left) == pytest.approx(0.0, abs=1e-12)
    beyond = asmkin.stroke_margins(m, 0.0, 0.6, 0.0, limits="ignore")
    assert min(beyond.steer_right, beyond.steer_left) < 0


def test_sweep_path():
    m = MECHANISMS["reference"]
    r = m.joint_ranges()
    path = asmkin.sweep_path(m, n=9)
    assert path.shape == (25, 4)
    np.testing.assert_array_equal(path[0], 0.0)
    np.testing.assert_array_equal(path[-1], 0.0)
    np.testing.assert_array_equal(path[:, 2], 0.0)
    # The steer first, then the rear pitch, then the front pitch, each reaching both range ends.
    assert path[:9, 1].max() == r.steer.hi and path[:9, 1].min() == r.steer.lo
    assert path[8:17, 0].max() == r.rear_pitch.hi and path[8:17, 0].min() == r.rear_pitch.lo
    assert path[16:, 3].max() == r.front_pitch.hi and path[16:, 3].min() == r.front_pitch.lo
    np.testing.assert_array_equal(path[:9, [0, 3]], 0.0)
    m.cylinder_lengths(path[:, 0], path[:, 1], path[:, 3])  # all within the ranges


def test_errors():
    m = MECHANISMS["reference"]
    with pytest.raises(TypeError, match=r"^cylinder: expected an asmkin.Cylinder or its name, got int"):
        asmkin.linkage_pins(m, 0)
    with pytest.raises(ValueError, match=r"\(did you mean 'steer_right'\?\)$"):
        asmkin.linkage_pins(m, "steer_rigt")
    with pytest.raises(TypeError, match=r"^m: expected an asmkin.Mechanism, got NoneType"):
        asmkin.mechanism_pins(None)
    with pytest.raises(TypeError, match=r"give either q or the angles, not both: got q and phi, theta_f"):
        asmkin.mechanism_pins(m, phi=0.0, theta_f=0.1, q=[0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"^q: expected shape \(\.\.\., 4\)"):
        asmkin.mechanism_pins(m, q=np.zeros((2, 3)))
    with pytest.raises(TypeError, match=r"^q: expected real numbers"):
        asmkin.mechanism_pins(m, q=["a", "b", "c", "d"])
    with pytest.raises(ValueError, match=r"phi = nan"):
        asmkin.linkage_pins(m, Cylinder.steer_left, np.nan)
    with pytest.raises(ValueError, match=r"theta_f = 0\.9.*outside"):
        asmkin.mechanism_pins(m, q=[0.0, 0.0, 0.0, 0.9])
    with pytest.raises(ValueError, match=r"^n = 4: must be an integer from 5 to 100000"):
        asmkin.sweep_path(m, 4)
