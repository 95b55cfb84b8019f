"""limits="raise" | "nan" | "ignore" and the joint vector q= (..., 4) (issue 11, API habits).

q= is checked bit for bit against the separate angles (np.array_equal), the NaN mask of limits="nan"
against the joint ranges read from joint_ranges() and roll_limits, and the masked results against those
of limits="raise" on the configurations inside.
"""

import importlib
import inspect
import re
from pathlib import Path

import asmkin
import numpy as np
import pytest
from asmkin import Cylinder

ROOT = Path(__file__).resolve().parents[2]
M = asmkin.Mechanism.reference()
R = M.joint_ranges()
LO = np.array([R.rear_pitch.lo, R.steer.lo, M.roll_limits.lo, R.front_pitch.lo])
HI = np.array([R.rear_pitch.hi, R.steer.hi, M.roll_limits.hi, R.front_pitch.hi])
RNG = np.random.default_rng(11)
# 10^4 configurations within the limits, and the same with about a third of them outside one limit or
# non-finite.
INSIDE = RNG.uniform(LO, HI, size=(10_000, 4))
MIXED = INSIDE.copy()
_rows = RNG.choice(len(MIXED), 3000, replace=False)
_cols = RNG.integers(0, 4, size=3000)
MIXED[_rows, _cols] = RNG.choice([np.nan, np.inf, -np.inf, 2.0, -2.0], size=3000)
# Independently of the library: inside every range (NaN compares False).
MASK = np.all((MIXED >= LO) & (MIXED <= HI), axis=-1)
POINT = np.array([0.3, -0.1, 0.05])


def leaves(result):
    return [np.asarray(x) for x in result] if isinstance(result, tuple) else [np.asarray(result)]


def same_bits(a, b):
    return len(a) == len(b) and all(x.shape == y.shape and np.array_equal(x, y, equal_nan=True) for x, y in zip(a, b))


def test_q_of_the_three_joint_calls_ignores_psi():
    q = INSIDE.copy()
    q[:, 2] = np.nan  # ψ has no cylinder: not even checked
    lengths = M.cylinder_lengths(q=q)
    assert same_bits(leaves(lengths), leaves(M.cylinder_lengths(q[:, 0], q[:, 1], q[:, 3])))
    margins = asmkin.stroke_margins(M, q=q, limits="nan")
    assert same_bits(leaves(margins), leaves(asmkin.stroke_margins(M, q[:, 0], q[:, 1], q[:, 3], limits="nan")))
    assert np.array_equal(M.within_limits(q=INSIDE), M.within_limits(*INSIDE.T))


def test_mechanism_pins_q_through_the_binding_splitter():
    q = MIXED[:500]
    a = asmkin.mechanism_pins(M, q=q, limits="nan")
    b = asmkin.mechanism_pins(M, *q.T, limits="nan")
    assert same_bits(leaves(a), leaves(b))


def test_within_limits_is_the_mask_of_the_ranges():
    assert np.array_equal(M.within_limits(q=MIXED), MASK)
    assert M.within_limits(0.0, 0.0, 0.0, 0.0) is np.True_
    assert not M.within_limits(q=[0.0, 0.0, M.roll_limits.hi + 1e-9, 0.0])


def test_nan_masks_each_length_by_its_own_joint():
    L = M.cylinder_lengths(q=MIXED, limits="nan")
    ok = (MIXED >= LO) & (MIXED <= HI)
    for field, joint in (("steer_right", 1), ("steer_left", 1), ("rear_pitch", 0), ("front_pitch", 3)):
        values = getattr(L, field)
        assert np.array_equal(np.isnan(values), ~ok[:, joint])
        inside = ok[:, joint]
        ref = M.cylinder_lengths(q=np.where(ok, MIXED, 0.0)[inside])
        assert np.array_equal(values[inside], getattr(ref, field))
    # The pins of one linkage are masked with their length.
    angles = np.array([0.0, 2.0, np.nan, R.front_pitch.hi])
    pins = asmkin.linkage_pins(M, Cylinder.front_pitch, angles, limits="nan")
    for p in (*pins[:-1], *pins.ends):
        assert np.array_equal(np.isnan(p).all(axis=-1), [False, True, True, False])
    assert np.array_equal(pins.d[[0, 3]], asmkin.linkage_pins(M, Cylinder.front_pitch, angles[[0, 3]]).d)


def test_nan_of_the_vehicle_and_transmission_calls():
    phi = np.array([0.1, R.steer.hi + 0.01, np.nan, -0.2])
    r = M.turning_radius(phi, limits="nan")
    assert np.array_equal(np.isnan(r.rear), [False, True, True, False])
    assert np.array_equal(r.front[[0, 3]], M.turning_radius(phi[[0, 3]]).front)
    speed = asmkin.cylinder_speed(M, Cylinder.front_pitch, [0.0, 2.0, np.nan], 0.5, limits="nan")
    assert np.array_equal(np.isnan(speed), [False, True, True])
    assert speed[0] == asmkin.cylinder_speed(M, Cylinder.front_pitch, 0.0, 0.5)
    torque = asmkin.steer_torque(M, phi, 100.0, -100.0, limits="nan")
    assert np.array_equal(np.isnan(torque), [False, True, True, False])
    with pytest.raises(ValueError, match="limits = nan: a path integrates"):
        M.articulated_path(np.linspace(0.0, 1.0, 5), np.zeros(5), limits="nan")


def test_joint_angles_ignore_inverts_on_the_neutral_branch():
    # A length past the stroke that the front pitch linkage still reaches: its angle lies outside the range,
    # and the linkage gives the length back there.
    L, spec = M.linkage(Cylinder.front_pitch), M.cylinder
    reach = [
        x
        for x in (0.5 * (spec.max_length + L.max_length()), 0.5 * (spec.min_length + L.min_length()))
        if not spec.min_length <= x <= spec.max_length and L.min_length() <= x <= L.max_length()
    ]
    assert reach, "the reference front pitch linkage reaches past its stroke"
    theta = M.joint_angles(front_pitch=np.array(reach), limits="ignore").theta_f
    assert not R.front_pitch.contains(float(theta[0]))
    np.testing.assert_allclose(L.length(theta), reach, rtol=0, atol=1e-12)
    assert np.isnan(M.joint_angles(front_pitch=reach[0], limits="nan").theta_f)
    with pytest.raises(ValueError, match=r"front_pitch\[1\] = .*: the linkage cannot reach it"):
        M.joint_angles(front_pitch=[0.17, L.max_length() + 0.1], limits="ignore")


# --- Every call of the four joints, found by introspection, so that a new one cannot be missed --------------

PACKAGES = (
    "asmkin",
    "asmkin.pins",
    "asmkin.kinematics",
    "asmkin.modes",
    "asmkin.design",
    "asmkin.workspace",
    "asmkin.paper",
    "asmkin.plotting",
    "asmkin.transmission_plot",
    "asmkin.widgets",
)
# Calls with the joints as parameters that do not take q, and why.
NOT_JOINT_CALLS = {
    # A value type: its fields are the four angles (JointAngles(*q) builds one).
    "JointAngles.__init__": "a value type",
    # Scalar targets of any subset of the joints ("joints not named keep their angle").
    "Articulation.impose": "targets, any subset",
    "Articulation.command": "targets, any subset",
    # Motions over time (samples or callables of t), any subset: not a configuration q.
    "cylinder_motion": "motions over time, any subset",
}
# The four-joint calls and how the tests call them: keyword arguments besides the joints, and whether ψ is
# one of them.
THREE = ("theta_r", "phi", "theta_f")
Q_CALLS = {
    "Mechanism.forward": (M.forward, {}, True),
    "Mechanism.frames": (M.frames, {}, True),
    "Mechanism.front_center": (M.front_center, {}, True),
    "Mechanism.point_in_rear": (M.point_in_rear, {"point": POINT}, True),
    "Mechanism.point_in_world": (M.point_in_world, {"point": POINT, "rear_pose": np.ones(6) * 0.1}, True),
    "Mechanism.jacobian": (M.jacobian, {}, True),
    "Mechanism.within_limits": (M.within_limits, {}, True),
    "Mechanism.cylinder_lengths": (M.cylinder_lengths, {}, False),
    "stroke_margins": (lambda **k: asmkin.stroke_margins(M, **k), {}, False),
    "mechanism_pins": (lambda **k: asmkin.mechanism_pins(M, **k), {}, True),
}


def parameters(f):
    """The parameter names of a Python function, or of a pybind11 one from its docstring's signatures."""
    try:
        return set(inspect.signature(f).parameters)
    except (TypeError, ValueError):
        pass
    names = set()
    for line in (f.__doc__ or "").splitlines():
        head = re.match(r"^(?:\d+\. )?\w+\((.*)\)( -> .*)?$", line.strip())
        if not head:
            continue
        text = re.sub(r"'[^']*'|\"[^\"]*\"", "", head.group(1))
        while re.search(r"\[[^\[\]]*\]|\([^()]*\)", text):
            text = re.sub(r"\[[^\[\]]*\]|\([^()]*\)", "", text)
        names |= {part.split(":")[0].split("=")[0].strip().lstrip("*") for part in text.split(",")}
    return names


def public_calls():
    """(name, callable) of every public function and method of the package (optional extras skipped)."""
    seen = {}
    for module_name in PACKAGES:
        try:
            module = importlib.import_module(module_name)
        except ImportError:  # pragma: no cover - an extra not installed (plot, widgets)
            continue
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if inspect.isclass(obj):
                for attr in ("__init__", *(a for a in vars(obj) if not a.startswith("_"))):
                    member = getattr(obj, attr, None)
                    if callable(member) and not inspect.isclass(member):
                        seen.setdefault(f"{obj.__name__}.{attr}", member)
            elif callable(obj):
                seen.setdefault(name, obj)
    return seen


def test_every_call_of_the_joints_takes_q_and_is_tested_here():
    calls = {name: f for name, f in public_calls().items() if set(THREE) <= parameters(f)}
    assert "Mechanism.forward" in calls and "mechanism_pins" in calls  # the introspection works
    drawings = {"draw_mechanism"} & set(calls)  # plotting: tested in test_drawing_takes_q_bit_for_bit
    untested = set(calls) - set(Q_CALLS) - set(NOT_JOINT_CALLS) - drawings
    assert not untested, f"calls of the joints without q tests here: {sorted(untested)}"
    for name in (*Q_CALLS, *drawings):
        assert "q" in parameters(calls[name]), name
    for name in set(NOT_JOINT_CALLS) & set(calls):
        assert "q" not in parameters(calls[name]), name


def test_every_limits_keyword_is_in_the_errors_table():
    # P-58 names every call with limits= (docs/errors.md); a new one has to be added there.
    row = next(line for line in (ROOT / "docs" / "errors.md").read_text().splitlines() if line.startswith("| P-58 |"))
    documented = set(re.findall(r"`([^`]+)`", row.split("|")[2]))
    have = {name for name, f in public_calls().items() if "limits" in parameters(f)}
    batch = {
        "Mechanism.forward",
        "Mechanism.frames",
        "Mechanism.front_center",
        "Mechanism.point_in_rear",
        "Mechanism.point_in_world",
        "Mechanism.jacobian",
    }  # "the batch methods" of the row
    assert "the batch methods" in row
    missing = have - documented - batch
    assert not missing, f"limits= calls missing from P-58: {sorted(missing)}"


def arguments(name, q, limits=None):
    """The call's arguments with q, and with its columns, for the joints of Q_CALLS[name]."""
    f, extra, psi = Q_CALLS[name]
    names = ("theta_r", "phi", "psi", "theta_f")
    cols = {n: q[..., k] for k, n in enumerate(names) if psi or n != "psi"} if np.shape(q)[-1:] == (4,) else {}
    more = {} if limits is None or name == "Mechanism.within_limits" else {"limits": limits}
    return f, {**extra, **more, "q": q}, {**extra, **more, **cols}


@pytest.mark.parametrize("name", Q_CALLS)
@pytest.mark.parametrize("limits", ["raise", "nan", "ignore"])
def test_q_gives_the_bits_of_the_separate_angles(name, limits):
    q = INSIDE if limits == "raise" else np.where(np.isfinite(MIXED), MIXED, 0.5) if limits == "ignore" else MIXED
    for shaped in (q, q[:6].reshape(2, 3, 4), q[7]):
        f, with_q, with_cols = arguments(name, shaped, limits)
        a, b = leaves(f(**with_q)), leaves(f(**with_cols))
        assert same_bits(a, b), name
        assert a[0].shape[: shaped.ndim - 1] == shaped.shape[:-1], name


def test_drawing_takes_q_bit_for_bit():
    plotting = pytest.importorskip("asmkin.plotting")
    q = np.array([0.1, -0.2, 0.05, 0.15])
    a = plotting.draw_mechanism(M, q=q)
    b = plotting.draw_mechanism(M, *q)
    lines = lambda ax: [(l.get_gid(), np.asarray(l.get_data_3d())) for l in ax.lines]  # noqa: E731
    assert len(lines(a)) > 10
    assert all(g == h and np.array_equal(x, y, equal_nan=True) for (g, x), (h, y) in zip(lines(a), lines(b)))
    import matplotlib.pyplot as plt

    plt.close("all")


@pytest.mark.parametrize("name", Q_CALLS)
@pytest.mark.parametrize("shape", [(3,), (2, 5), (10, 3), ()])
def test_q_of_a_wrong_last_dimension_names_q_its_shape_and_the_shape_needed(name, shape):
    f, with_q, _ = arguments(name, np.zeros(shape))
    expect = re.escape(f"q: expected shape (..., 4) of (theta_r, phi, psi, theta_f), got {shape}")
    with pytest.raises(ValueError, match="^" + expect + "$"):
        f(**with_q)


@pytest.mark.parametrize("name", Q_CALLS)
def test_q_and_an_angle_together_raise_naming_both(name):
    f, extra, _ = Q_CALLS[name]
    for joints in (("phi",), ("theta_r", "theta_f")):
        with pytest.raises(TypeError, match=r"^give either q or the angles, not both: got q and " + ", ".join(joints)):
            f(**extra, q=np.zeros(4), **dict.fromkeys(joints, 0.0))


def test_limits_nan_masks_exactly_the_configurations_outside():
    # The mask is computed here from joint_ranges() and roll_limits (MASK), not by the library.
    for name in (
        "Mechanism.forward",
        "Mechanism.frames",
        "Mechanism.front_center",
        "Mechanism.point_in_rear",
        "Mechanism.point_in_world",
        "mechanism_pins",
    ):
        f, with_q, _ = arguments(name, MIXED, "nan")
        _, inside, _ = arguments(name, MIXED[MASK], "raise")
        for out, ref in zip(leaves(f(**with_q)), leaves(f(**inside)), strict=True):
            flat = out.reshape(len(MIXED), -1)
            assert np.array_equal(np.isnan(flat).all(axis=1), ~MASK), name
            assert not np.isnan(flat[MASK]).any(), name
            assert np.array_equal(out[MASK], ref), name  # the bits of limits='raise' inside


@pytest.mark.parametrize("name", [n for n in Q_CALLS if n != "Mechanism.within_limits"])
@pytest.mark.parametrize("bad", ["clip", "NaN", "", "raise "])
def test_a_bad_limits_string_names_the_allowed_values(name, bad):
    f, with_q, _ = arguments(name, INSIDE[:3], bad)
    with pytest.raises(
        ValueError, match=r"^limits = " + re.escape(repr(bad)) + ": must be 'raise', 'nan' or 'ignore'$"
    ):
        f(**with_q)
