"""The pins of the cylinder linkages, in the plane of each figure and in the rear unit's frame (NumPy only).

The paper draws each linkage in its own plane (Fig. 4(b): steer, Fig. 6: rear pitch, Fig. 7: front pitch);
the header comments of ``steer_linkage.hpp``, ``rear_pitch_linkage.hpp`` and ``front_pitch_linkage.hpp``
state the pin coordinates that reproduce the length equations (11), (12), (22) and (25) term by term.
:func:`linkage_pins` gives those coordinates; :func:`mechanism_pins` places them on the chain of eqs.
(2)-(5), in frame 1 (the rear unit). The paper gives no out-of-plane offsets; the ones chosen here
(``docs/drawing.md``) change no length; where each pin sits on its body is stated once, in C++
(``pins.hpp``, ``Mechanism.pin_layout``, whose ``PinLayout`` and ``CylinderPins`` this module re-exports).
The pin-to-pin distances equal ``Mechanism.cylinder_lengths``,
which comes from the C++ linkage coefficients (``tests/python/test_pins.py``).

>>> import asmkin
>>> m = asmkin.Mechanism.reference()
>>> p = asmkin.mechanism_pins(m, phi=0.2)
>>> l = m.cylinder_lengths(0.0, 0.2, 0.0)
>>> bool(abs(np.linalg.norm(p.steer_right[1] - p.steer_right[0]) - l.steer_right) < 1e-12)
True
"""

from typing import Any, NamedTuple

import numpy as np

from ._core import Cylinder, CylinderLengths, CylinderPins, Mechanism, PinLayout, _docs, _integer, _joint_angles
from ._doc import with_pieces

__all__ = [
    "CylinderPins",
    "FrontPitchPins",
    "MechanismPins",
    "PinLayout",
    "RearPitchPins",
    "SteerPins",
    "linkage_pins",
    "mechanism_pins",
    "stroke_margins",
    "sweep_path",
]


class SteerPins(NamedTuple):
    """The steer trapezoid of Fig. 4(b) in its plane (x forward, y left), G at the origin [m], each (..., 2).

    A, B and F lie on the yaw and pitch block (body 2); C, D and E on the body that turns by φ about G.
    """

    a: np.ndarray
    """A = (−gf, ab/2), the left cylinder AD's fixed pin"""
    b: np.ndarray
    """B = (−gf, −ab/2), the right cylinder BC's fixed pin"""
    c: np.ndarray
    """C = Rot(φ) (ge, −cd/2), the right cylinder's moving pin"""
    d: np.ndarray
    """D = Rot(φ) (ge, cd/2), the left cylinder's moving pin"""
    e: np.ndarray
    """E = Rot(φ) (ge, 0), the foot of G on the line CD"""
    f: np.ndarray
    """F = (−gf, 0), the foot of G on the line AB"""
    g: np.ndarray
    """G = (0, 0), the steer axis"""
    pivot: np.ndarray
    """the joint's axis, G"""
    ends: tuple[np.ndarray, np.ndarray]
    """the cylinder's pins: (B, C) for steer_right, (A, D) for steer_left"""


class RearPitchPins(NamedTuple):
    """The rear pitch mechanism of Fig. 6 in its plane (x forward, z up), B at the origin [m], each (..., 2).

    A, B, C, D and E lie on the rear unit; F turns by θr about B. The paper's G (the foot of the moved F on
    the line AC, eqs. (18)-(20)) is a construction point and is left out.
    """

    a: np.ndarray
    """A = (−ab, 0), the foot of F at θr = 0 on the line AC"""
    b: np.ndarray
    """B = (0, 0), the rear pitch axis"""
    c: np.ndarray
    """C = (bc, 0)"""
    d: np.ndarray
    """D = (bc, cd)"""
    e: np.ndarray
    """E = (bc − de, cd), the cylinder's fixed pin"""
    f: np.ndarray
    """F = Rot(θr) (−ab, af), the cylinder's moving pin"""
    pivot: np.ndarray
    """the joint's axis, B"""
    ends: tuple[np.ndarray, np.ndarray]
    """the cylinder's pins (E, F)"""


class FrontPitchPins(NamedTuple):
    """The front pitch mechanism of Fig. 7 in its plane (x forward, z up), A at the origin [m], each (..., 2).

    A, B and C lie on the front roll block (frame 4); D turns by θf about A with the front unit.
    """

    a: np.ndarray
    """A = (0, 0), the front pitch axis"""
    b: np.ndarray
    """B = (ab, 0)"""
    c: np.ndarray
    """C = (ab, bc), the cylinder's fixed pin"""
    d: np.ndarray
    """D = Rot(θf) (0, ad), the cylinder's moving pin"""
    pivot: np.ndarray
    """the joint's axis, A"""
    ends: tuple[np.ndarray, np.ndarray]
    """the cylinder's pins (C, D)"""


class MechanismPins(NamedTuple):
    """The pins of every cylinder and the frame origins, in frame 1 (the rear unit) [m].

    Each cylinder is an array (..., 2, 3): row 0 its pin on the body on the rear side of its joint (B, A, E,
    E, C), row 1 its pin on the body the joint turns (C, D, F, F, D). The rear pitch pair are two fields,
    since they are two cylinders side by side, whereas ``CylinderLengths`` holds their one length.
    """

    steer_right: np.ndarray
    """BC, eq. (11): B on body 2, C on body 3"""
    steer_left: np.ndarray
    """AD, eq. (12) corrected: A on body 2, D on body 3"""
    rear_pitch_right: np.ndarray
    """EF at y = −w: E on the rear unit, F on body 2, eq. (22)"""
    rear_pitch_left: np.ndarray
    """EF at y = +w"""
    front_pitch: np.ndarray
    """CD, eq. (25): C on the front roll block (frame 4), D on the front unit"""
    origins: np.ndarray
    """O1 … O5, shape (..., 5, 3), from ``Mechanism.frames``"""


#: The joint each cylinder drives, as ``Mechanism.cylinder_lengths`` names its angle.
_JOINT = {
    Cylinder.steer_right: "phi",
    Cylinder.steer_left: "phi",
    Cylinder.rear_pitch: "theta_r",
    Cylinder.front_pitch: "theta_f",
}
#: The letters of each cylinder's two pins in its linkage's figure, as ``ends`` gives them.
_ENDS = {"steer_right": "bc", "steer_left": "ad", "rear_pitch": "ef", "front_pitch": "cd"}
# The binding's numpydoc of limits= and q= (python/src/bindings.hpp), indented for a function's docstring.
_PIECES = {name: text.rstrip().replace("\n", "\n    ") for name, text in _docs.items()}


def _check_mechanism(m: Any) -> Mechanism:
    if not isinstance(m, Mechanism):
        raise TypeError(f"m: expected an asmkin.Mechanism, got {type(m).__name__}")
    return m


def _check_cylinder(cylinder: Any) -> Cylinder:
    """A Cylinder, or its name as a str (ValueError from ``Cylinder(name)`` for another str)."""
    if isinstance(cylinder, str):
        return Cylinder(cylinder)
    if not isinstance(cylinder, Cylinder):
        raise TypeError(f"cylinder: expected an asmkin.Cylinder or its name, got {type(cylinder).__name__}")
    return cylinder


def _turned(angle: np.ndarray, u: float, v: float) -> np.ndarray:
    """(u, v) turned by `angle` in the figure's plane, (..., 2). The steer turns by Rot(z, φ) of eq. (3),
    counterclockwise in (x, y); the pitches by Rot(y, θ) of eqs. (2) and (5), which in (x, z) is
    (x, z) → (x cos θ + z sin θ, −x sin θ + z cos θ), clockwise."""
    c, s = np.cos(angle), np.sin(angle)
    return np.stack(np.broadcast_arrays(u * c - v * s, u * s + v * c), axis=-1)


def _fixed(shape: tuple[int, ...], u: float, v: float) -> np.ndarray:
    return np.broadcast_to(np.array([u, v]), (*shape, 2)).copy()


@with_pieces(**_PIECES)
def linkage_pins(m: Mechanism, cylinder: Cylinder, angle: Any = 0.0, *, limits: str = "raise") -> Any:
    """The pins of one cylinder's linkage in the plane of its figure, by the paper's letters.

    The coordinates are those of the header comments of the C++ geometries, which reproduce eqs. (11),
    (12), (22) and (25): steer Fig. 4(b) in (x, y) with G at the origin, rear pitch Fig. 6 in (x, z) with B
    at the origin, front pitch Fig. 7 in (x, z) with A at the origin. The two steer cylinders share one
    figure and differ only in ``ends``.

    Parameters
    ----------
    m : Mechanism
        The mechanism.
    cylinder : Cylinder or str
        The cylinder, or its name ("rear_pitch"); its joint's angle is `angle`.
    angle : array_like of float, default 0.0
        The angle of the cylinder's joint [rad]: φ for the steer, θr or θf for a pitch.
    {limits}
        With 'nan', every pin of a masked angle is NaN.

    Returns
    -------
    SteerPins, RearPitchPins or FrontPitchPins
        Every lettered pin [m], float64 of shape (..., 2) (... the shape of `angle`), the pivot and the two
        ends of the cylinder, whose distance is ``m.cylinder_lengths`` of that cylinder.

    Raises
    ------
    TypeError
        `m` not a Mechanism, `cylinder` not a Cylinder, `angle` of a dtype other than integer or float,
        `limits` not a str.
    ValueError
        `angle` not finite, or outside its joint range with limits='raise'; `limits` not 'raise', 'nan' or
        'ignore'.
    """
    m, cylinder = _check_mechanism(m), _check_cylinder(cylinder)
    joint = _JOINT[cylinder]
    # The Mechanism checks the angle (dtype, finite, its range) and names it as its own calls do; with
    # limits='nan' its length of this cylinder is NaN exactly where the pins are masked.
    lengths = m.cylinder_lengths(**{"theta_r": 0.0, "phi": 0.0, "theta_f": 0.0, joint: angle}, limits=limits)
    outside = np.isnan(getattr(lengths, cylinder.name))
    # A masked angle may be infinite: the pins are drawn at 0 (cos(inf) would warn), then masked.
    pins = _linkage_pins(m, cylinder, joint, np.where(outside, 0.0, np.asarray(angle, dtype=np.float64)))
    if not outside.any():
        return pins
    fields = {k: np.where(outside[..., None], np.nan, v) for k, v in pins._asdict().items() if k != "ends"}
    return type(pins)(**fields, ends=tuple(fields[letter] for letter in _ENDS[cylinder.name]))


def _linkage_pins(m: Mechanism, cylinder: Cylinder, joint: str, t: np.ndarray) -> Any:
    """The pins of `linkage_pins` at the angles `t`, unchecked."""
    shape = t.shape
    if joint == "phi":
        g = m.steer
        a, b = _fixed(shape, -g.gf, g.ab / 2), _fixed(shape, -g.gf, -g.ab / 2)
        c, d = _turned(t, g.ge, -g.cd / 2), _turned(t, g.ge, g.cd / 2)
        origin = _fixed(shape, 0.0, 0.0)
        ends = (b, c) if cylinder == Cylinder.steer_right else (a, d)
        return SteerPins(a, b, c, d, _turned(t, g.ge, 0.0), _fixed(shape, -g.gf, 0.0), origin, origin, ends)
    if joint == "theta_r":
        r = m.rear_pitch
        # Rot(y, θr) in (x, z) is a clockwise turn: the in-plane angle is −θr.
        e, f = _fixed(shape, r.bc - r.de, r.cd), _turned(-t, -r.ab, r.af)
        origin = _fixed(shape, 0.0, 0.0)
        return RearPitchPins(
            _fixed(shape, -r.ab, 0.0), origin, _fixed(shape, r.bc, 0.0), _fixed(shape, r.bc, r.cd), e, f, origin, (e, f)
        )
    p = m.front_pitch
    origin = _fixed(shape, 0.0, 0.0)
    c, d = _fixed(shape, p.ab, p.bc), _turned(-t, 0.0, p.ad)
    return FrontPitchPins(origin, _fixed(shape, p.ab, 0.0), c, d, origin, (c, d))


def _in_frame(T: np.ndarray, p: np.ndarray) -> np.ndarray:
    """The point p of a frame, (3,), in frame 1 through that frame's ¹T_i, (..., 4, 4)."""
    return T[..., :3, :3] @ np.asarray(p) + T[..., :3, 3]


@with_pieces(**_PIECES)
def mechanism_pins(
    m: Mechanism,
    theta_r: Any = None,
    phi: Any = None,
    psi: Any = None,
    theta_f: Any = None,
    *,
    q: Any = None,
    limits: str = "raise",
) -> MechanismPins:
    """The two pins of every cylinder and the frame origins O1 … O5, in frame 1 (the rear unit).

    Each linkage's pins (:func:`linkage_pins`) are placed on the bodies of the chain, eqs. (2)-(5), where
    ``m.pin_layout()`` (C++ ``pins.hpp``, the one statement of the layout) fixes them: the steer pins A, B in frame 2 at G − (gf, ∓ab/2, 0) with G = (l2, 0, 0), C, D in frame 3 at
    (ge, ∓cd/2, 0); the rear pitch pins E = (l1 + bc − de, ±w, cd) in frame 1 and F = (−ab, ±w, af) in
    frame 2; the front pitch pins C = (ab, 0, bc) in frame 4 and D = (−l4, 0, ad) in frame 5. The paper
    gives no offsets out of the figures' planes; the steer pins lie at z = 0, the front pitch cylinder at
    y = 0 and the two rear pitch cylinders at y = ±w with w = ``m.steer.ab`` / 2 (``docs/drawing.md``).
    None of these change a length.

    Parameters
    ----------
    m : Mechanism
        The mechanism.
    theta_r, phi, psi, theta_f : array_like of float or None, broadcast together
        Joint angles θr, φ, ψ, θf [rad]; None for 0 (neutral).
    {q}
    {limits}
        With 'nan', every pin and origin of a masked configuration is NaN.

    Returns
    -------
    MechanismPins
        The pins of each cylinder, float64 of shape (..., 2, 3), and the origins, (..., 5, 3) [m], ... the
        broadcast shape of the angles.

    Raises
    ------
    TypeError
        `m` not a Mechanism; both `q` and an angle given; an angle or `q` of a dtype other than integer or
        float; `limits` not a str.
    ValueError
        `q` not of shape (..., 4); an angle not finite, outside its joint range or the roll limits (with
        limits='raise'), or shapes that do not broadcast; `limits` not 'raise', 'nan' or 'ignore'.
    """
    m = _check_mechanism(m)
    angles = _joint_angles(theta_r, phi, psi, theta_f, q=q, neutral=True)
    T = m.frames(*angles, limits=limits)  # ⁰T_i with the rear unit at the origin: ¹T_i
    layout = m.pin_layout()  # the C++ statement of where each pin sits (pins.hpp)

    def pair(p: CylinderPins) -> np.ndarray:
        return np.stack(
            [
                _in_frame(T[..., p.fixed_frame - 1, :, :], p.fixed_pin),
                _in_frame(T[..., p.moving_frame - 1, :, :], p.moving_pin),
            ],
            axis=-2,
        )

    return MechanismPins(
        steer_right=pair(layout.steer_right),
        steer_left=pair(layout.steer_left),
        rear_pitch_right=pair(layout.rear_pitch_right),
        rear_pitch_left=pair(layout.rear_pitch_left),
        front_pitch=pair(layout.front_pitch),
        origins=np.ascontiguousarray(T[..., :, :3, 3]),
    )


@with_pieces(**_PIECES)
def stroke_margins(
    m: Mechanism, theta_r: Any = None, phi: Any = None, theta_f: Any = None, *, q: Any = None, limits: str = "raise"
) -> CylinderLengths:
    """How far each cylinder is from the nearer end of its stroke: min(l − l_min, l_max − l).

    The same margin as ``IKSolution.stroke_margin`` (C++ ``make_solution``), from
    ``m.cylinder_lengths`` (eqs. (11), (12), (22), (25)) and the cylinder type's stroke; here not clipped
    at 0, so that with ``limits="ignore"`` a cylinder beyond an end has a negative margin.

    Parameters
    ----------
    m : Mechanism
        The mechanism.
    theta_r, phi, theta_f : array_like of float, broadcast together
        Rear pitch θr, steer φ and front pitch θf [rad]; all three, or `q`.
    {q}
        As for ``m.cylinder_lengths``: q[..., 2] (ψ, which has no cylinder) is ignored.
    {limits}
        With 'nan', a margin is NaN where its cylinder's joint is masked.

    Returns
    -------
    CylinderLengths
        The margins [m], each float64 of the broadcast shape; 0 at a stroke end.

    Raises
    ------
    TypeError
        `m` not a Mechanism; an angle or `q` of a dtype other than integer or float; both `q` and an angle,
        or neither; `limits` not a str.
    ValueError
        An angle not finite, outside its joint range (with limits='raise'), or shapes that do not broadcast;
        `q` not of shape (..., 4); `limits` not 'raise', 'nan' or 'ignore'.
    """
    m = _check_mechanism(m)
    lengths = m.cylinder_lengths(theta_r, phi, theta_f, q=q, limits=limits)
    lo, hi = m.cylinder.min_length, m.cylinder.max_length
    return CylinderLengths(*(np.minimum(np.subtract(l, lo), np.subtract(hi, l)) for l in lengths))


def sweep_path(m: Mechanism, n: int = 41) -> np.ndarray:
    """A path through the joint space that sweeps the steer, then the rear pitch, then the front pitch.

    Each joint goes from neutral to the top of its range, down to the bottom and back to neutral,
    following hi·sin(s) for sin(s) > 0 and −lo·sin(s) below, s over [0, 2π] in `n` steps (so the motion
    slows at each range end); the other joints and the roll ψ stay at 0. Consecutive sweeps share their
    neutral row, so the path has 3n − 2 rows.

    Parameters
    ----------
    m : Mechanism
        The mechanism, whose ``joint_ranges()`` the sweeps span.
    n : int, default 41
        Rows per joint: an integer from 5 to 100000; with n − 1 a multiple of 4 the range ends are rows.

    Returns
    -------
    numpy.ndarray of float64, shape (3n − 2, 4)
        The rows (θr, φ, ψ, θf) [rad], within the joint ranges.

    Raises
    ------
    TypeError
        `m` not a Mechanism; `n` not an integer.
    ValueError
        `n` out of range.
    """
    m = _check_mechanism(m)
    n = _integer(n, "n", 5, 100_000)
    ranges = m.joint_ranges()
    s = np.sin(np.linspace(0.0, 2.0 * np.pi, n))
    s[[0, -1]] = 0.0  # sin(2π) is −2.4e-16, not neutral
    rows = []
    for k, (column, joint) in enumerate(((1, ranges.steer), (0, ranges.rear_pitch), (3, ranges.front_pitch))):
        q = np.zeros((n, 4))
        q[:, column] = np.where(s > 0, joint.hi * s, -joint.lo * s)
        rows.append(q if k == 0 else q[1:])
    return np.concatenate(rows)
