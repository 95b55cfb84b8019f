"""Design tools: pin synthesis from target ranges, range-end sensitivities, Monte Carlo tolerance analysis.

None of this is in the paper, which gives the cylinder equations (section 4) and the ranges they produce
(section 5) but no dimensions. ``docs/design.md`` describes the methods and derives the formulas.

Synthesis (deterministic; a NumPy search over the C++ linkages, batched):
    :func:`synthesize_steer`, :func:`synthesize_rear_pitch`, :func:`synthesize_front_pitch` choose the pin
    dimensions of one linkage on a dimension grid from a cylinder type and target range ends;
    :func:`synthesize` does all three and builds the :class:`~asmkin.Mechanism`. The settings they share
    are one :class:`SynthesisSettings`. With the paper's cylinder (``CylinderSpec.paper()``) and the default
    settings, ``synthesize`` returns ``Mechanism.reference()``.

Sensitivity (C++ kernel):
    :func:`range_sensitivity` gives ∂(range end)/∂(pin dimension) [rad/m] in closed form.

Tolerance analysis (C++ kernel, threaded, reproducible from a seed):
    :func:`monte_carlo_ranges` evaluates the joint ranges of N designs with randomly perturbed pins and
    returns a :class:`ToleranceResult` (per-joint arrays, summary, linear prediction, histograms), whose
    :meth:`~ToleranceResult.contributions` rank the dimensions by their share of the variance of each range
    end and width (:class:`Contributions`, a table and a tornado chart).

Pin dimensions are named as the Mechanism's fields: ``"steer.ab"`` is ``m.steer.ab``
(:data:`PIN_DIMENSION_NAMES`). SI units: metres and radians.
"""

from __future__ import annotations

import abc
import math
import numbers
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable, NamedTuple

import numpy as np

from ._core import (
    PIN_DIMENSION_NAMES,
    ChainLengths,
    Cylinder,
    CylinderLinkage,
    CylinderSpec,
    Distribution,
    FrontPitchGeometry,
    Joint,
    JointRange,
    JointRanges,
    LimitKind,
    Mechanism,
    PinDimension,
    RearPitchGeometry,
    SampleStatus,
    SteerGeometry,
    _batch_ranges,
    _linkage_angles,
    _linkage_branches,
    _linkage_coefficients,
    _linkage_lengths,
    _linkage_moment_arms,
    _monte_carlo_ranges,
    _range_sensitivity,
    cylinders_of,
    joint_range,
    perturbed_pin_dimensions,
    pin_dimensions,
    with_pin_dimensions,
)
from ._core import _did_you_mean as did_you_mean
from ._doc import _F, with_method_pieces, with_pieces
from .paper import PAPER_MIN_STEER, PAPER_RANGES, _shown

if TYPE_CHECKING:  # matplotlib is optional: imported only to draw
    from matplotlib.figure import Figure

__all__ = [
    "ARM_SLACK",
    "BOUNDS",
    "BRACKET_MIN",
    "ENDS",
    "EQUAL",
    "GRID",
    "JOINTS",
    "LIMIT_CODES",
    "MAX_CANDIDATES",
    "MAX_GRID_VALUES",
    "MIN_ARM",
    "NEUTRAL_MARGIN",
    "PIN_DIMENSION_NAMES",
    "QUANTITIES",
    "REAR_MAX_SLOPE",
    "STEER_TARGET",
    "TOLERANCE",
    "BatchRanges",
    "Contribution",
    "Contributions",
    "DesignInfeasibleError",
    "Distribution",
    "LinkageDesign",
    "PinDimension",
    "RangeSamples",
    "RangeSensitivity",
    "SampleStatus",
    "Synthesis",
    "SynthesisSettings",
    "ToleranceResult",
    "batch_ranges",
    "joint_range",
    "monte_carlo_ranges",
    "perturbed_pin_dimensions",
    "pin_dimensions",
    "range_sensitivity",
    "synthesize",
    "synthesize_front_pitch",
    "synthesize_rear_pitch",
    "synthesize_steer",
    "with_pin_dimensions",
]

#: The actuated joints, in the order of JointRanges and of the sensitivity and Monte Carlo arrays.
JOINTS = ("steer", "rear_pitch", "front_pitch")
#: The ends of a range.
ENDS = ("lo", "hi")


def _own(joint: str) -> list[int]:
    """The indices in PIN_DIMENSION_NAMES of one joint's dimensions, in the order of its geometry's fields."""
    return [k for k, name in enumerate(PIN_DIMENSION_NAMES) if name.startswith(joint + ".")]


# ------------------------------------------------------------------------------------------------------
# Defaults of the synthesis: those that produced Mechanism.reference() (docs/reference-design.md). The
# settings shared by every linkage are described once, in SynthesisSettings.

#: Steer range aimed at, ±STEER_TARGET [rad]. The paper says only "more than 0.4 rad"; each 0.01 rad more
#: costs about 2.4 % of moment arm, and 0.02 rad of margin is about 1.2 mm of cylinder length.
STEER_TARGET = 0.42
#: Default of SynthesisSettings.min_arm [m].
MIN_ARM = 0.030
#: Default of SynthesisSettings.neutral_margin [m].
NEUTRAL_MARGIN = 0.005
#: Default of SynthesisSettings.tolerance [rad].
TOLERANCE = 0.001
#: Default of SynthesisSettings.arm_slack [m].
ARM_SLACK = 0.0005
#: Default of SynthesisSettings.bounds [m].
BOUNDS = (0.010, 0.300)
#: Default of SynthesisSettings.grid [m].
GRID = 0.001
#: The shorter of l_BC and l_DE of the rear linkage, which enter eqs. (18)-(22) only through l_BC - l_DE [m].
BRACKET_MIN = 0.020
#: Steepest rear pitch cylinder at θr = 0 against the line AC [rad] (section 2: it runs fore and aft).
REAR_MAX_SLOPE = math.radians(30)
#: Most candidate designs one search evaluates exactly (about 20 s); beyond it the call raises.
MAX_CANDIDATES = 20_000_000
#: Most grid values of one dimension within the bounds (steer and rear enumerate their square as moving pins).
MAX_GRID_VALUES = 1000

_PAPER = {p.joint: p for p in PAPER_RANGES}
#: The pitch ranges (lo, hi) [rad] the paper states, both ends: the default targets of the pitch synthesis.
_PAPER_PITCH: dict[str, tuple[float, float]] = {
    p.joint: (p.lo, p.hi) for p in PAPER_RANGES if p.lo is not None and p.hi is not None
}
_CHUNK = 2_000_000  # candidate designs evaluated at once (memory: about 1 kB each, transiently)


class DesignInfeasibleError(ValueError):
    """No design on the grid meets every constraint of a synthesis (a ValueError).

    Attributes
    ----------
    joint : str
        "steer", "rear_pitch" or "front_pitch".
    constraint : str
        The argument whose constraint could not be met: "tolerance", "phi_min", "neutral_margin",
        "max_slope", "min_arm", or "target" (no design reaches both ends at a stroke limit).
    best : float or None
        The best value of that constraint's quantity among the designs meeting the constraints before it
        [rad or m]; None if there were none.
    """

    def __init__(self, message: str, joint: str, constraint: str, best: float | None):
        super().__init__(message)
        self.joint, self.constraint, self.best = joint, constraint, best

    def __reduce__(self) -> tuple[Any, ...]:
        # BaseException pickles its args alone; the constructor also needs the attributes.
        return type(self), (str(self), self.joint, self.constraint, self.best)


# ------------------------------------------------------------------------------------------------------
# Argument checks: each names the argument, its value and what is allowed.


def _real(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name}: expected a real number, got {type(value).__name__}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{name} = {v!r}: must be finite")
    return v


def _in(
    name: str, value: Any, lo: float, hi: float, *, lo_open: bool = False, hi_open: bool = False, unit: str = ""
) -> float:
    v = _real(name, value)
    ok = (v > lo if lo_open else v >= lo) and (v < hi if hi_open else v <= hi)
    if not ok:
        interval = f"{'(' if lo_open else '['}{lo:.12g}, {hi:.12g}{')' if hi_open else ']'}"
        raise ValueError(f"{name} = {v!r}: must lie in {interval}{' ' + unit if unit else ''}")
    return v


def _pair(name: str, value: Any) -> tuple[float, float]:
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence) or len(value) != 2:
        raise TypeError(f"{name}: expected a pair (lo, hi), got {value!r}")
    return _real(f"{name}[0]", value[0]), _real(f"{name}[1]", value[1])


def _target(name: str, value: Any) -> tuple[float, float]:
    lo, hi = _pair(name, value)
    if not lo < 0.0 < hi:
        raise ValueError(f"{name} = ({lo!r}, {hi!r}): need lo < 0 < hi [rad] (the range holds the neutral angle 0)")
    if not hi - lo < math.pi:
        raise ValueError(
            f"{name} = ({lo!r}, {hi!r}): hi - lo = {hi - lo:.6g} rad must be less than pi, the width "
            "of the monotone branch between a cylinder's dead centres"
        )
    return lo, hi


def _flag(name: str, value: Any) -> bool:
    if not isinstance(value, bool):
        raise TypeError(f"{name}: expected True or False, got {type(value).__name__}")
    return value


def _spec(cylinder: Any) -> CylinderSpec:
    if not isinstance(cylinder, CylinderSpec):
        raise TypeError(f"cylinder: expected an asmkin.CylinderSpec, got {type(cylinder).__name__}")
    return cylinder


class _Lattice:
    """The dimension grid: dimension i·grid for whole i in [first, last]. Where 1/grid is a whole number n
    (grid = 0.001: n = 1000) a dimension is i/n, the double nearest the decimal value (0.127, not
    127·0.001)."""

    def __init__(self, bounds: Any, grid: Any):
        lo, hi = _pair("bounds", bounds)
        if not 0.0 < lo < hi:
            raise ValueError(f"bounds = ({lo!r}, {hi!r}): need 0 < lo < hi [m]")
        self.grid = _in("grid", grid, 0.0, hi - lo, lo_open=True, unit="m (positive, at most the width of bounds)")
        self.bounds = (lo, hi)
        inverse = 1.0 / self.grid
        self.denominator = round(inverse) if abs(inverse - round(inverse)) <= 1e-9 * inverse else None
        self.first = math.ceil(lo / self.grid - 1e-9)
        self.last = math.floor(hi / self.grid + 1e-9)
        if self.first > self.last:
            raise ValueError(f"bounds = ({lo!r}, {hi!r}) hold no multiple of grid = {self.grid!r} m")
        if self.last - self.first + 1 > MAX_GRID_VALUES:
            raise ValueError(
                f"grid = {self.grid!r} m with bounds = ({lo!r}, {hi!r}) m gives "
                f"{self.last - self.first + 1} values per dimension, more than MAX_GRID_VALUES = "
                f"{MAX_GRID_VALUES}: use a coarser grid or narrower bounds"
            )
        self.values = np.arange(self.first, self.last + 1, dtype=np.int64)

    @property
    def span(self) -> tuple[int, int]:
        """(first, last): the whole range of grid indices of one dimension."""
        return self.first, self.last

    def metres(self, i: Any) -> np.ndarray:
        i = np.asarray(i, dtype=np.int64)
        return i / self.denominator if self.denominator else i * self.grid

    def index(self, name: str, value: float) -> int:
        """The grid index of `value`, which must be a whole multiple of the grid within the bounds."""
        i = round(value / self.grid)
        if abs(value / self.grid - i) > 1e-9 * max(1, abs(i)) or not self.first <= i <= self.last:
            raise ValueError(
                f"{name} = {value!r}: must be a whole multiple of grid = {self.grid!r} m within "
                f"bounds = {self.bounds} m"
            )
        return i


@dataclass(frozen=True)
class SynthesisSettings:
    """The settings every synthesis shares: constraints besides the target, the dimension grid, the selection.

    Pass one to ``synthesize_steer``, ``synthesize_rear_pitch``, ``synthesize_front_pitch`` or ``synthesize``
    as ``settings=``. The defaults are those that produced ``Mechanism.reference()``
    (``docs/reference-design.md``); ``dataclasses.replace(settings, grid=0.005)`` gives a checked copy.

    Parameters
    ----------
    min_arm : float, default MIN_ARM = 0.030
        Smallest ``|dl/dθ|`` (moment arm, from eqs. (11), (12), (22), (25)) allowed over a range [m], in [0, inf).
    neutral_margin : float, default NEUTRAL_MARGIN = 0.005
        Smallest distance of each neutral length l(0) from a stroke limit [m], in [0, inf); the synthesis
        also requires it less than half the cylinder's stroke.
    tolerance : float, default TOLERANCE = 0.001
        Largest range-end error ``|achieved - target|`` [rad], in (0, π).
    arm_slack : float, default ARM_SLACK = 0.0005
        Moment arms within this of the best feasible one count as equal in the selection [m], in [0, inf).
    bounds : (float, float), default BOUNDS = (0.010, 0.300)
        Bounds (lo, hi) of every pin dimension [m], 0 < lo < hi.
    grid : float, default GRID = 0.001
        Dimension grid [m]: every dimension is a whole multiple of it; in (0, hi - lo], with at most
        MAX_GRID_VALUES multiples within the bounds.
    best_effort : bool, default False
        With no design within `tolerance`, return the feasible design with the smallest range-end error
        (``LinkageDesign.within_tolerance`` False) instead of raising DesignInfeasibleError.

    Raises
    ------
    TypeError
        A field of the wrong type (a number not real, `bounds` not a pair, `best_effort` not a bool).
    ValueError
        A field NaN or out of its range, or a grid too fine for the bounds (more than MAX_GRID_VALUES).
    """

    min_arm: float = MIN_ARM
    neutral_margin: float = NEUTRAL_MARGIN
    tolerance: float = TOLERANCE
    arm_slack: float = ARM_SLACK
    bounds: tuple[float, float] = BOUNDS
    grid: float = GRID
    best_effort: bool = False
    _lattice: _Lattice = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        checked = {
            "min_arm": _in("min_arm", self.min_arm, 0.0, math.inf, hi_open=True, unit="m"),
            "neutral_margin": _in("neutral_margin", self.neutral_margin, 0.0, math.inf, hi_open=True, unit="m"),
            "tolerance": _in("tolerance", self.tolerance, 0.0, math.pi, lo_open=True, hi_open=True, unit="rad"),
            "arm_slack": _in("arm_slack", self.arm_slack, 0.0, math.inf, hi_open=True, unit="m"),
            "bounds": (lattice := _Lattice(self.bounds, self.grid)).bounds,
            "grid": lattice.grid,
            "best_effort": _flag("best_effort", self.best_effort),
            "_lattice": lattice,
        }
        for name, value in checked.items():
            object.__setattr__(self, name, value)


@dataclass(frozen=True)
class _Settings:
    """One synthesis's settings with its cylinder's stroke limits [m]."""

    spec: CylinderSpec
    l_min: float
    l_max: float
    settings: SynthesisSettings

    @property
    def lattice(self) -> _Lattice:
        return self.settings._lattice


def _settings(cylinder: Any, settings: Any) -> _Settings:
    spec = _spec(cylinder)
    if not isinstance(settings, SynthesisSettings):
        raise TypeError(f"settings: expected an asmkin.design.SynthesisSettings, got {type(settings).__name__}")
    _in(
        "neutral_margin",
        settings.neutral_margin,
        0.0,
        spec.stroke / 2,
        hi_open=True,
        unit="m (less than half the stroke)",
    )
    return _Settings(spec, spec.min_length, spec.max_length, settings)


# ------------------------------------------------------------------------------------------------------
# The cylinder equations come from the C++ linkages, N candidate designs per call (_core's private kernels):
# a linkage is its (n, 3) coefficients (k0, kc, ks) of l² = k0 + kc cos θ + ks sin θ [m²] (eqs. (11), (12)
# corrected (errata E1), (22) and (25), from the (n, fields) dimensions in the order of the geometry's
# fields), NaN where the candidate has none (the neutral position a dead centre); lengths, angles and moment
# arms are NaN where the linkage refuses the value (a length it does not reach).


def _angles(k: np.ndarray, lengths: Sequence[float]) -> np.ndarray:
    """(n, len(lengths)) angles [rad] on the neutral branch at the lengths [m], NaN if a dead centre comes
    first (CylinderLinkage.angle)."""
    return _linkage_angles(k[:, None, :], np.asarray(lengths, dtype=np.float64))


def _neutral(k: np.ndarray) -> np.ndarray:
    """l(0) [m] of each linkage."""
    return _linkage_lengths(k, 0.0)


def _min_abs_rate(k: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """min |dl/dθ| over [lo, hi] on a monotone branch: at an end, as (dl/dθ)² = R²(1 - x²)/(4(k0 + R x)),
    x = cos(θ - δ) monotone on the branch, has no interior minimum (docs/design.md)."""
    return np.abs(_linkage_moment_arms(k[:, None, :], np.stack([lo, hi], axis=-1))).min(axis=-1)


def _arm_of(k: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> Callable[[np.ndarray], np.ndarray]:
    """rows -> min |dl/dθ| over [lo, hi] of the designs of the mask `rows` (_Evaluation.arm)."""
    return lambda rows: _min_abs_rate(k[rows], lo[rows], hi[rows])


def _rot(p: np.ndarray, angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.stack([c * p[..., 0] - s * p[..., 1], s * p[..., 0] + c * p[..., 1]], axis=-1)


# ------------------------------------------------------------------------------------------------------
# Two-position synthesis. Each cylinder joins a fixed pin P to a moving pin Q that turns with the joint.
# A range end within t of its target θa, where the stroke limit is La, puts P within t·|Q| of the circle of
# radius La about Q(θa), as |dl/dθ| ≤ |Q|; likewise for the other end. For every grid position of Q the
# intersection of the two annuli is bounded by boxes, and every grid P inside is evaluated exactly.


def _fixed_pin_boxes(
    q_a: np.ndarray, q_b: np.ndarray, l_a: float, l_b: float, width: np.ndarray
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Boxes holding every P within `width` of the circle of radius l_a about q_a and of the circle of
    radius l_b about q_b ((n, 2) positions, (n,) widths); (lo, hi) corners for each side of the chord.

    P = q_a + s e ± h n, e along the chord (length d), n normal to it, with s = (r_a² - r_b² + d²)/(2d)
    increasing in r_a and decreasing in r_b, and h² = r_a² - s²: interval arithmetic bounds P.
    """
    chord = q_b - q_a
    d = np.hypot(chord[:, 0], chord[:, 1])
    e = chord / d[:, None]
    n = np.stack([-e[:, 1], e[:, 0]], axis=-1)
    w = width
    s_lo = ((l_a - w) ** 2 - (l_b + w) ** 2 + d**2) / (2 * d)
    s_hi = ((l_a + w) ** 2 - (l_b - w) ** 2 + d**2) / (2 * d)
    s2_max = np.maximum(s_lo**2, s_hi**2)
    s2_min = np.where(s_lo * s_hi <= 0, 0.0, np.minimum(s_lo**2, s_hi**2))
    h2_max = (l_a + w) ** 2 - s2_min  # < 0: the annuli do not meet
    h_lo = np.sqrt(np.clip((l_a - w) ** 2 - s2_max, 0.0, None))
    h_hi = np.sqrt(np.clip(h2_max, 0.0, None))
    along = np.stack([s_lo[:, None] * e, s_hi[:, None] * e])
    boxes = []
    for side in (1, -1):
        across = np.stack([side * h_lo[:, None] * n, side * h_hi[:, None] * n])
        lo = q_a + along.min(axis=0) + across.min(axis=0)
        hi = q_a + along.max(axis=0) + across.max(axis=0)
        lo[h2_max < 0] = hi[h2_max < 0] = np.nan
        boxes.append((lo, hi))
    return boxes


class _Box(NamedTuple):
    """The grid points (i, j) of a box, for each moving pin: i in first[:, 0] + [0, count[:, 0]), etc."""

    first: np.ndarray  # (n, 2) int64
    count: np.ndarray  # type: ignore[assignment]  # (n, 2) int64; shadows tuple.count, unused here

    @property
    def total(self) -> np.ndarray:
        return self.count[:, 0] * self.count[:, 1]


def _grid_box(
    lo: np.ndarray, hi: np.ndarray, step: np.ndarray, bounds: tuple[tuple[int, int], tuple[int, int]]
) -> _Box:
    """The whole (i, j) with (i, j)·step inside [lo, hi] and within bounds ((i_min, i_max), (j_min, j_max));
    step is negative where the dimension runs against the axis."""
    a = np.sort(np.stack([lo / step, hi / step]), axis=0)
    first = np.maximum(np.ceil(a[0]), [bounds[0][0], bounds[1][0]])
    last = np.minimum(np.floor(a[1]), [bounds[0][1], bounds[1][1]])
    count = np.nan_to_num(np.maximum(last - first + 1, 0)).astype(np.int64)  # NaN: no box
    return _Box(np.nan_to_num(first).astype(np.int64), count)


#: The boxes of a search's fixed pins, each with assemble(row, i, j) -> (n, fields) int64 designs.
_Boxes = list[tuple[_Box, Callable[..., np.ndarray]]]


def _box_points(box: _Box, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(row, i, j) of every grid point of the boxes of `rows`."""
    total = box.total[rows]
    row = np.repeat(rows, total)
    k = np.arange(total.sum()) - np.repeat(np.cumsum(total) - total, total)
    return row, box.first[row, 0] + k // box.count[row, 1], box.first[row, 1] + k % box.count[row, 1]


class _Linkage(abc.ABC):
    """One linkage's search: the boxes of its fixed pins about its moving pins, and the exact evaluation."""

    joint: str
    geometry: type  #: the geometry type whose fields are the design's dimensions, in order
    sense: int  #: the moving pin Q at θ = 0 turns to rot(Q, sense·θ)
    target: tuple[float, float]  #: the target range ends (lo, hi) [rad]

    def __init__(self, s: _Settings, target: tuple[float, float]):
        self.s, self.target = s, target
        self.tolerance = s.settings.tolerance  # widened by best effort (_run)

    @property
    def function(self) -> str:
        """The public function of this search, which its messages name."""
        return f"synthesize_{self.joint}"

    @abc.abstractmethod
    def boxes(self) -> _Boxes:
        """The boxes of the fixed pins about every grid position of the moving pin."""

    @abc.abstractmethod
    def evaluate(self, dims: np.ndarray) -> _Evaluation:
        """The constraint quantities of the designs `dims` ((n, fields) grid indices)."""

    def _boxes(self, q: np.ndarray, strokes: list, step: np.ndarray, bounds: tuple, assemble: Callable) -> _Boxes:
        """The grid boxes (step and index bounds as in _grid_box) of the fixed pins of the moving pins `q` at
        θ = 0 ((n, 2) [m]), for each (length at the low end, length at the high end) of `strokes`, each with
        `assemble`; the annuli are t·|Q| wide (_fixed_pin_boxes)."""
        lo_t, hi_t = self.target
        width = self.tolerance * np.hypot(q[:, 0], q[:, 1])
        q_lo, q_hi = _rot(q, self.sense * lo_t), _rot(q, self.sense * hi_t)
        return [
            (_grid_box(lo, hi, step, bounds), assemble)
            for l_lo, l_hi in strokes
            for lo, hi in _fixed_pin_boxes(q_lo, q_hi, l_lo, l_hi, width)
        ]


def _pairs(lattice: _Lattice) -> tuple[np.ndarray, np.ndarray]:
    a, b = np.meshgrid(lattice.values, lattice.values, indexing="ij")
    return a.ravel(), b.ravel()


class _Steer(_Linkage):
    joint, geometry, sense = "steer", SteerGeometry, 1

    def __init__(self, s: _Settings, phi_max: float, phi_min: float | None):
        super().__init__(s, (-phi_max, phi_max))
        self.phi_max, self.phi_min = phi_max, phi_min

    def boxes(self) -> _Boxes:
        """C = (ge, -cd/2) turns by φ; BC at l_min at -phi_max and l_max at +phi_max, which (as
        l_AD(φ) = l_BC(-φ)) puts both cylinders at their stroke limits at +phi_max. B = (-gf, -ab/2)."""
        L = self.s.lattice
        ge, cd = _pairs(L)
        return self._boxes(
            np.stack([L.metres(ge), -L.metres(cd) / 2], axis=-1),
            [(self.s.l_min, self.s.l_max)],
            np.array([-L.grid, -L.grid / 2]),
            (L.span, L.span),
            lambda row, gf, ab: np.stack([ab, cd[row], ge[row], gf], axis=-1),
        )

    def evaluate(self, dims: np.ndarray) -> _Evaluation:
        s = self.s
        metres = s.lattice.metres(dims)
        k = _linkage_coefficients(Cylinder.steer_right, metres)
        bc_full = _angles(k, (s.l_max,))[:, 0]
        ad_retracted = _angles(_linkage_coefficients(Cylinder.steer_left, metres), (s.l_min,))[:, 0]
        phi_max = np.fmin(bc_full, ad_retracted)
        branch = _linkage_branches(k)  # BC's; AD's is its mirror
        neutral = _neutral(k)
        with np.errstate(invalid="ignore"):
            stroke = (-phi_max > branch[:, 0]) & (phi_max < branch[:, 1]) & (neutral > s.l_min) & (neutral < s.l_max)
            # both cylinders reach their stroke limits near the target; NaN (a dead centre first) fails
            err = np.maximum(np.abs(bc_full - self.phi_max), np.abs(ad_retracted - self.phi_max))
        stages = {"target": stroke, "tolerance": err}
        if self.phi_min is not None:
            stages["phi_min"] = phi_max
        ab, cd, ge, gf = metres.T
        reach = np.maximum(np.hypot(gf, ab / 2), np.hypot(ge, cd / 2))
        # AD's arms over the range are BC's mirrored
        return _Evaluation(stages, err, _arm_of(k, -phi_max, phi_max), neutral, reach)


class _Pitch(_Linkage):
    """A pitch linkage: one cylinder, each range end where it reaches a stroke limit on the neutral branch."""

    cylinder: Cylinder
    sense = -1

    @abc.abstractmethod
    def own_quantities(self, *dims: np.ndarray) -> tuple[dict[str, np.ndarray], np.ndarray]:
        """The linkage's own constraint quantities and the reach of the designs of the dimension columns [m]."""

    def evaluate(self, dims: np.ndarray) -> _Evaluation:
        s = self.s
        metres = s.lattice.metres(dims)
        k = _linkage_coefficients(self.cylinder, metres)
        # the angles at the two stroke limits; a side ending at a dead centre is NaN
        at_min, at_max = _angles(k, (s.l_min, s.l_max)).T
        neutral = _neutral(k)
        stroke = np.isfinite(at_min) & np.isfinite(at_max) & (neutral > s.l_min) & (neutral < s.l_max)
        shortens_up = at_min > at_max
        lo, hi = np.where(shortens_up, at_max, at_min), np.where(shortens_up, at_min, at_max)
        err = np.maximum(np.abs(lo - self.target[0]), np.abs(hi - self.target[1]))
        own, reach = self.own_quantities(*metres.T)
        return _Evaluation({"target": stroke, "tolerance": err, **own}, err, _arm_of(k, lo, hi), neutral, reach)


class _RearPitch(_Pitch):
    joint, geometry, cylinder = "rear_pitch", RearPitchGeometry, Cylinder.rear_pitch

    def __init__(self, s: _Settings, target: tuple[float, float], max_slope: float, bracket_min: int):
        super().__init__(s, target)
        self.max_slope, self.bracket_min = max_slope, bracket_min

    def boxes(self) -> _Boxes:
        """F = (-ab, af) turns by -θr; either end may be at either stroke limit. E = (u, cd), u = bc - de,
        split so that the shorter of bc and de is bracket_min."""
        L = self.s.lattice
        ab, af = _pairs(L)
        b = self.bracket_min

        def assemble(row: np.ndarray, u: np.ndarray, cd: np.ndarray) -> np.ndarray:
            bc = np.maximum(u, 0) + b
            return np.stack([ab[row], af[row], bc, cd, bc - u], axis=-1)

        return self._boxes(
            np.stack([-L.metres(ab), L.metres(af)], axis=-1),
            [(self.s.l_min, self.s.l_max), (self.s.l_max, self.s.l_min)],
            np.array([L.grid, L.grid]),
            ((b - L.last, L.last - b), L.span),
            assemble,
        )

    def own_quantities(self, *dims: np.ndarray) -> tuple[dict[str, np.ndarray], np.ndarray]:
        ab, af, bc, cd, de = dims
        # E - F at θr = 0 is (l_AC - l_DE, l_CD - l_AF), eq. (21)
        slope = np.arctan2(np.abs(cd - af), np.abs(ab + bc - de))
        return {"max_slope": slope}, np.maximum(np.hypot(ab, af), np.hypot(bc - de, cd))


class _FrontPitch(_Pitch):
    joint, geometry, cylinder = "front_pitch", FrontPitchGeometry, Cylinder.front_pitch

    def boxes(self) -> _Boxes:
        """D = (0, ad) turns by -θf; CD is at l_max at the low end and l_min at the high end (ks < 0: it
        shortens as θf grows). C = (ab, bc)."""
        L = self.s.lattice
        ad = L.values
        return self._boxes(
            np.stack([np.zeros(len(ad)), L.metres(ad)], axis=-1),
            [(self.s.l_max, self.s.l_min)],
            np.array([L.grid, L.grid]),
            (L.span, L.span),
            lambda row, ab, bc: np.stack([ab, bc, ad[row]], axis=-1),
        )

    def own_quantities(self, *dims: np.ndarray) -> tuple[dict[str, np.ndarray], np.ndarray]:
        ab, bc, ad = dims
        return {}, np.maximum(ad, np.hypot(ab, bc))


class _Evaluation(NamedTuple):
    """Per-candidate arrays. stages: constraint name -> the quantity it bounds (a bool mask for "target");
    _apply adds neutral_margin and min_arm. arm(rows) gives the smallest moment arm of the designs of a mask:
    the costliest quantity, evaluated only for those meeting every constraint before min_arm."""

    stages: dict
    err: np.ndarray
    arm: Callable[[np.ndarray], np.ndarray]
    neutral: np.ndarray
    reach: np.ndarray


class _Tally:
    """Survivors of each constraint, applied in order, and the best value of each quantity among the designs
    meeting the constraints before it."""

    def __init__(self) -> None:
        self.order: list[str] = []
        self.count: dict[str, int] = {}
        self.best: dict[str, float | None] = {}
        self.candidates = 0

    def add(self, name: str, values: np.ndarray | None, sense: str | None, survivors: int) -> None:
        """Tallies one constraint on one chunk: `values` of the designs meeting the earlier constraints
        (None for a mask), whether they should be small ("min") or large ("max"), and how many designs meet
        it and the earlier ones."""
        if name not in self.count:
            self.order.append(name)
            self.count[name], self.best[name] = 0, None
        self.count[name] += survivors
        if sense is None or values is None or not np.any(np.isfinite(values)):
            return
        v = float(np.nanmin(values) if sense == "min" else np.nanmax(values))
        old = self.best[name]
        self.best[name] = v if old is None else (min(old, v) if sense == "min" else max(old, v))


class _Constraint(NamedTuple):
    """One constraint of the synthesis and the words DesignInfeasibleError says of it."""

    sense: str | None  #: whether the quantity must be small ("min") or large ("max"); None: it is a mask
    what: str  #: what none of the designs can do, with its {limit} (and for the tolerance the {target})
    best: str = ""  #: the best {best} among the designs meeting the constraints before it


# The constraints in the order in which they are applied and reported: first whether the designs reach the
# target within the tolerance at all, then what rules out those that do.
_CONSTRAINTS = {
    "target": _Constraint(
        None,
        "reach both range ends with a cylinder at a stroke limit, before a dead centre, from a neutral length "
        "inside the stroke",
    ),
    "tolerance": _Constraint(
        "min",
        "have every range end within tolerance = {limit} rad of the target {target}, even before the other constraints",
        "the closest of them comes within {best:.6g} rad",
    ),
    "phi_min": _Constraint("max", "reach phi_min = {limit} rad", "the largest phi_max is {best:.6g} rad"),
    "max_slope": _Constraint(
        "min",
        "incline the cylinder at most max_slope = {limit} rad to the line AC at θr = 0",
        "the least inclined is at {best:.6g} rad",
    ),
    "neutral_margin": _Constraint(
        "max", "keep every neutral length neutral_margin = {limit} m inside the stroke", "the best keeps {best:.6g} m"
    ),
    "min_arm": _Constraint(
        "max", "keep |dl/dθ| >= min_arm = {limit} m over the whole range", "the best keeps {best:.6g} m"
    ),
}


def _limits(link: _Linkage) -> dict[str, float | None]:
    """Each constraint's limit, by the argument it is named after: the search's own (the tolerance as best
    effort widens it, phi_min, max_slope), else the setting; None where the linkage has no such constraint."""
    return {
        name: getattr(link, name, getattr(link.s.settings, name, None)) for name in _CONSTRAINTS if name != "target"
    }


def _apply(link: _Linkage, ev: _Evaluation, tally: _Tally) -> tuple[np.ndarray, np.ndarray]:
    """The mask of designs meeting every constraint, tallying each in turn, and the smallest moment arms
    (NaN where an earlier constraint fails)."""
    s = link.s
    limits = _limits(link)
    arm = np.full(len(ev.err), np.nan)
    quantities = dict(ev.stages, neutral_margin=np.minimum(ev.neutral - s.l_min, s.l_max - ev.neutral), min_arm=arm)
    ok = np.ones(len(ev.err), dtype=bool)
    with np.errstate(invalid="ignore"):
        for name, constraint in _CONSTRAINTS.items():
            if name not in quantities:
                continue
            if name == "min_arm":  # the last constraint: where the others are met
                arm[ok] = ev.arm(ok)
            values, sense = quantities[name], constraint.sense
            before = values[ok] if sense else None
            if sense is None:
                ok &= values
            elif sense == "min":
                ok &= values <= limits[name]
            else:
                ok &= values >= limits[name]
            tally.add(name, before, sense, int(np.count_nonzero(ok)))
    return ok, arm


class _Found(NamedTuple):
    dims: np.ndarray  # (n, len(names)) int64 grid indices of the designs meeting every constraint
    err: np.ndarray
    arm: np.ndarray
    reach: np.ndarray
    tally: _Tally


class _TooMany(Exception):
    def __init__(self, count: int):
        self.count = count


def _search(link: _Linkage) -> _Found:
    boxes = link.boxes()
    total = sum(int(box.total.sum()) for box, _ in boxes)
    if total > MAX_CANDIDATES:
        raise _TooMany(total)
    tally = _Tally()
    found: list[tuple[np.ndarray, ...]] = []
    # Chunks of moving pins with about _CHUNK candidates. Duplicates (overlapping boxes) share a moving pin,
    # so removing them within a chunk removes them all.
    cumulative = np.cumsum(sum(box.total for box, _ in boxes))
    start = 0
    while start < len(cumulative):
        base = int(cumulative[start - 1]) if start else 0
        stop = max(int(np.searchsorted(cumulative, base + _CHUNK, side="right")), start + 1)
        rows = np.arange(start, stop)
        start = stop
        if int(cumulative[stop - 1]) == base:
            continue  # no candidate in these rows
        dims = np.unique(np.concatenate([assemble(*_box_points(box, rows)) for box, assemble in boxes]), axis=0)
        tally.candidates += len(dims)
        ev = link.evaluate(dims)
        ok, arm = _apply(link, ev, tally)
        found.append((dims[ok], ev.err[ok], arm[ok], ev.reach[ok]))
    if found:
        dims, err, arm, reach = (np.concatenate(x) for x in zip(*found))
    else:
        dims, err, arm, reach = np.empty((0, len(_own(link.joint))), np.int64), np.empty(0), np.empty(0), np.empty(0)
    return _Found(dims, err, arm, reach, tally)


#: Errors [rad], reaches and moment arms [m] closer than this count as equal in the selection, so that designs
#: with the same kinematics (such as the steer's (ab, cd, ge, gf) and (cd, ab, gf, ge)) are told apart by
#: their dimensions, not by rounding.
EQUAL = 1e-9


def _select(f: _Found, arm_slack: float, closest: bool) -> int:
    """Index of the chosen design. Normal: (1) the largest smallest moment arm, designs within arm_slack of
    the best counting as equal; (2) the smallest largest range-end error; (3) the most compact (distance from
    the joint axis to the farther pin), then the smaller dimensions in table order. closest (best effort):
    the smallest error first, then the largest arm, then (3). Keys (2), (3) and the arm of best effort are
    compared in steps of EQUAL."""
    keys = [f.dims[:, j] for j in reversed(range(f.dims.shape[1]))]
    err, reach, arm = (np.round(x / EQUAL) for x in (f.err, f.reach, f.arm))
    if closest:
        return int(np.lexsort([*keys, reach, -arm, err])[0])
    idx = np.flatnonzero(f.arm >= f.arm.max() - arm_slack)
    order = np.lexsort([k[idx] for k in keys] + [reach[idx], err[idx]])
    return int(idx[order[0]])


def _failure(link: _Linkage, tally: _Tally, prefix: str = "") -> DesignInfeasibleError:
    """The error for a search without a feasible design; `prefix` (non-empty) for one of best effort."""
    L = link.s.lattice
    limits = _limits(link)
    target = tuple(float(f"{t:.12g}") for t in link.target)
    where = f"on the grid ({L.grid:g} m steps in [{L.bounds[0]:g}, {L.bounds[1]:g}] m)"
    hint = (
        ". Relax that constraint, or pass best_effort=True for the feasible design closest to the target."
        if not prefix
        else ". Use a coarser grid or narrower bounds, relax the other constraints, or choose a nearer target."
    )
    if tally.candidates == 0:
        message = (
            f"{link.function}: {prefix}no design {where} can have both range ends within tolerance = "
            f"{link.tolerance:g} rad of the target {target} with a {link.s.l_min:g}-{link.s.l_max:g} m "
            "cylinder at its stroke limits"
        )
        return DesignInfeasibleError(message + hint, link.joint, "tolerance", None)
    passed = [f"{tally.candidates} candidate designs {where}"]
    for name in tally.order:
        if tally.count[name] == 0:
            constraint = _CONSTRAINTS[name]
            what = constraint.what.format(limit=f"{limits.get(name)}", target=target)
            best = tally.best[name]
            detail = "" if best is None or not constraint.best else "; " + constraint.best.format(best=best)
            if name == "tolerance" and not prefix:
                detail += " (best_effort=True finds the closest on the grid)"
            message = (
                f"{link.function}: {prefix}no design meets every constraint. Of "
                + ", ".join(passed)
                + f", none can {what}{detail}"
            )
            return DesignInfeasibleError(message + hint, link.joint, name, best)
        passed.append(f"{tally.count[name]} meet {name}")
    raise AssertionError("_failure called for a feasible search")


# ------------------------------------------------------------------------------------------------------
# Results


@dataclass(frozen=True)
class LinkageDesign:
    """The synthesised pins of one linkage and how close they come to the target.

    Attributes
    ----------
    joint : str
        "steer", "rear_pitch" or "front_pitch".
    geometry : SteerGeometry, RearPitchGeometry or FrontPitchGeometry
        The pin dimensions [m].
    range : JointRange
        The achieved range [rad] (as Mechanism.joint_ranges() computes it), with the cylinder and limit that
        end each side.
    target : (float, float)
        The target (lo, hi) [rad]; for the steer (-phi_max, phi_max).
    error : (float, float)
        range - target at each end (lo, hi) [rad].
    min_moment_arm : float
        The smallest ``|dl/dθ|`` of the joint's cylinders over the range [m].
    neutral_length : float
        l(0) of the joint's cylinders [m] (the steer's two are equal by symmetry).
    feasible : int
        How many designs on the grid meet every constraint at `tolerance`.
    candidates : int
        How many designs were evaluated exactly.
    tolerance : float
        The range-end tolerance the design meets [rad]: the one asked for, or with best effort and no design
        within it, the widened one at which the best design was found.
    within_tolerance : bool
        True if every range end is within the tolerance asked for.
    """

    joint: str
    geometry: Any
    range: JointRange
    target: tuple[float, float]
    error: tuple[float, float]
    min_moment_arm: float
    neutral_length: float
    feasible: int
    candidates: int
    tolerance: float
    within_tolerance: bool

    @property
    def max_error(self) -> float:
        """The largest ``|range end - target|`` [rad]."""
        return max(abs(self.error[0]), abs(self.error[1]))


def _run(link: _Linkage) -> LinkageDesign:
    """The search at the requested tolerance; with best effort and no feasible design, again at doubled
    tolerances until one is found (the smallest-error feasible design on the grid) or the search grows past
    MAX_CANDIDATES."""
    requested = tolerance = link.s.settings.tolerance
    last: _Found | None = None  # the previous search, once best effort has doubled the tolerance
    while True:
        link.tolerance = tolerance
        try:
            found = _search(link)
        except _TooMany as e:
            if tolerance == requested:
                L = link.s.lattice
                raise ValueError(
                    f"{link.function}: tolerance = {requested!r} rad on grid = {L.grid!r} m within bounds = "
                    f"{L.bounds} m needs {e.count} candidate designs, more than MAX_CANDIDATES = {MAX_CANDIDATES}: "
                    "use a smaller tolerance, a coarser grid or narrower bounds"
                ) from None
            link.tolerance = tolerance / 2
            assert last is not None  # tolerance > requested: an earlier search found nothing
            raise _failure(
                link,
                last.tally,
                f"best_effort gave up at tolerance = {tolerance / 2:g} rad (doubling "
                f"it would evaluate {e.count} designs, more than MAX_CANDIDATES = {MAX_CANDIDATES}); at "
                "that tolerance ",
            ) from None
        if len(found.dims):
            break
        if not link.s.settings.best_effort:
            raise _failure(link, found.tally)
        if tolerance >= math.pi:
            raise _failure(link, found.tally, "best_effort: even with any range-end error, ")
        last, tolerance = found, min(2 * tolerance, math.pi)
    i = _select(found, link.s.settings.arm_slack, closest=tolerance != requested)
    values = link.s.lattice.metres(found.dims[i])
    geometry = link.geometry(*(float(v) for v in values))
    # the linkages from the kernel that evaluated the search
    cylinders = [
        (c, CylinderLinkage(*_linkage_coefficients(c, values))) for c in cylinders_of(Joint.__members__[link.joint])
    ]
    r = joint_range(cylinders, link.s.spec)
    arms = [abs(float(L.moment_arm(t))) for _, L in cylinders for t in (r.lo, r.hi)]
    error = (r.lo - link.target[0], r.hi - link.target[1])
    return LinkageDesign(
        joint=link.joint,
        geometry=geometry,
        range=r,
        target=link.target,
        error=error,
        min_moment_arm=min(arms),
        neutral_length=float(cylinders[0][1].neutral_length()),
        feasible=len(found.dims),
        candidates=found.tally.candidates,
        tolerance=tolerance,
        within_tolerance=bool(float(found.err[i]) <= requested),
    )


# The docstring pieces the three synthesis functions share, written once: _synthesis_doc fills a docstring's
# {target} (the pitch functions') and {tail}, which ends at the name of DesignInfeasibleError.
_TARGET_DOC = """target : (float, float), default the paper's {default}
        The range (lo, hi) aimed at [rad], lo < 0 < hi, hi - lo < π."""
_TAIL_DOC = """settings : SynthesisSettings, default SynthesisSettings()
        The constraints, grid and selection shared by every linkage.

    Returns
    -------
    LinkageDesign
        The chosen {geometry} [m], its achieved range and how close it comes to the target.

    Raises
    ------
    DesignInfeasibleError"""


def _synthesis_doc(link: type[_Linkage]) -> Callable[[_F], _F]:
    return with_pieces(
        target=_TARGET_DOC.format(default=_PAPER_PITCH.get(link.joint)),
        tail=_TAIL_DOC.format(geometry=link.geometry.__name__),
    )


@_synthesis_doc(_Steer)
def synthesize_steer(
    cylinder: CylinderSpec,
    phi_max: float = STEER_TARGET,
    *,
    phi_min: float | None = None,
    settings: SynthesisSettings = SynthesisSettings(),
) -> LinkageDesign:
    """Pin dimensions (ab, cd, ge, gf) of the steer trapezoid (Fig. 4(b), eqs. (11)-(12)) for a range ±phi_max.

    Hard constraints: both cylinders use their whole stroke, i.e. BC reaches max_length and AD min_length
    within ``settings.tolerance`` of +phi_max (so the range ends, at ±phi_max, are stroke limits, not dead
    centres); phi_max >= phi_min if given; and those of `settings` (neutral margin, moment arm, grid,
    bounds). Selection: the largest smallest moment arm (within ``settings.arm_slack`` counting as equal),
    then the smallest error, then the most compact design. The search is exhaustive on the grid
    (``docs/design.md``).

    Parameters
    ----------
    cylinder : CylinderSpec
        The type of both steer cylinders (stroke limits [m]).
    phi_max : float, default STEER_TARGET = 0.42
        The range end aimed at [rad], in (0, π/2); the target is (-phi_max, phi_max).
    phi_min : float or None, default None
        If given, the smallest acceptable phi_max [rad], in (0, π/2).
    {tail}
        (A ValueError.) No design on the grid meets every constraint; it names the constraint. Not with
        ``settings.best_effort``, which returns the feasible design with the smallest range-end error.
    TypeError
        `cylinder` not a CylinderSpec, `settings` not a SynthesisSettings, `phi_max` or `phi_min` not real.
    ValueError
        `phi_max` or `phi_min` NaN or out of range; ``settings.neutral_margin`` not less than half the stroke;
        the search would evaluate more than MAX_CANDIDATES designs.
    """
    s = _settings(cylinder, settings)
    phi_max = _in("phi_max", phi_max, 0.0, math.pi / 2, lo_open=True, hi_open=True, unit="rad")
    if phi_min is not None:
        phi_min = _in("phi_min", phi_min, 0.0, math.pi / 2, lo_open=True, hi_open=True, unit="rad")
    return _run(_Steer(s, phi_max, phi_min))


@_synthesis_doc(_RearPitch)
def synthesize_rear_pitch(
    cylinder: CylinderSpec,
    target: tuple[float, float] = _PAPER_PITCH["rear_pitch"],
    *,
    max_slope: float = REAR_MAX_SLOPE,
    bracket_min: float = BRACKET_MIN,
    settings: SynthesisSettings = SynthesisSettings(),
) -> LinkageDesign:
    """Pin dimensions (ab, af, bc, cd, de) of the rear pitch linkage (Fig. 6, eqs. (18)-(22)) for a range.

    Hard constraints: each end reached with the cylinder at a stroke limit (either way round), within
    ``settings.tolerance`` of its target; the cylinder inclined at most `max_slope` to the line AC at θr = 0
    (section 2: it runs fore and aft); and those of `settings`. Selection, DesignInfeasibleError and best
    effort as in :func:`synthesize_steer`.

    Parameters
    ----------
    cylinder : CylinderSpec
        The type of the rear pitch cylinders (stroke limits [m]).
    {target}
    max_slope : float, default REAR_MAX_SLOPE = π/6
        Steepest cylinder at θr = 0 against the line AC [rad], in (0, π/2].
    bracket_min : float, default BRACKET_MIN = 0.020
        The shorter of bc and de [m] (they enter eqs. (18)-(22) only through bc - de): a whole multiple of
        ``settings.grid`` within ``settings.bounds``.
    {tail}
        As in :func:`synthesize_steer`.
    TypeError
        `cylinder`, `settings` of the wrong class; `target` not a pair; a number not real.
    ValueError
        `target`, `max_slope` or `bracket_min` NaN or out of range; as in :func:`synthesize_steer`.
    """
    s = _settings(cylinder, settings)
    target = _target("target", target)
    max_slope = _in("max_slope", max_slope, 0.0, math.pi / 2, lo_open=True, unit="rad")
    b = s.lattice.index("bracket_min", _real("bracket_min", bracket_min))
    return _run(_RearPitch(s, target, max_slope, b))


@_synthesis_doc(_FrontPitch)
def synthesize_front_pitch(
    cylinder: CylinderSpec,
    target: tuple[float, float] = _PAPER_PITCH["front_pitch"],
    *,
    settings: SynthesisSettings = SynthesisSettings(),
) -> LinkageDesign:
    """Pin dimensions (ab, bc, ad) of the front pitch linkage (Fig. 7, eq. (25)) for a range.

    The cylinder CD always shortens as θf grows (ks = -2 ab ad < 0), so it is fully extended at lo and fully
    retracted at hi. Constraints, selection, DesignInfeasibleError and best effort as in
    :func:`synthesize_steer`.

    Parameters
    ----------
    cylinder : CylinderSpec
        The type of the front pitch cylinder (stroke limits [m]).
    {target}
    {tail}
        As in :func:`synthesize_steer`.
    TypeError
        `cylinder`, `settings` of the wrong class; `target` not a pair of real numbers.
    ValueError
        `target` NaN or out of range; as in :func:`synthesize_steer`.
    """
    return _run(_FrontPitch(_settings(cylinder, settings), _target("target", target)))


@dataclass(frozen=True)
class Synthesis:
    """A whole synthesised design (from :func:`synthesize`).

    Attributes
    ----------
    mechanism : Mechanism
        The design.
    steer, rear_pitch, front_pitch : LinkageDesign
        The report of each linkage.
    """

    mechanism: Mechanism
    steer: LinkageDesign
    rear_pitch: LinkageDesign
    front_pitch: LinkageDesign

    @property
    def joints(self) -> tuple[LinkageDesign, LinkageDesign, LinkageDesign]:
        """(steer, rear_pitch, front_pitch), the three linkage designs."""
        return self.steer, self.rear_pitch, self.front_pitch

    def table(self) -> str:
        """A Markdown table: achieved range, error per end, limiting cylinder per end, smallest moment arm,
        feasible designs, the tolerance met [rad] and whether it is the one asked for (``within_tolerance``:
        False for a best-effort design, whose tolerance is the widened one)."""
        rows = [
            "| joint | target [rad] | achieved [rad] | error lo, hi [rad] | lower end | upper end | "
            "min dl/dθ [mm] | feasible | tolerance [rad] | within_tolerance |",
            "|---|---|---|---|---|---|---|---|---|---|",
        ]
        for d in self.joints:
            r = d.range
            rows.append(
                f"| {d.joint} | ({d.target[0]:+.4f}, {d.target[1]:+.4f}) | ({r.lo:+.4f}, {r.hi:+.4f}) | "
                f"{d.error[0]:+.5f}, {d.error[1]:+.5f} | {r.lo_limit.cylinder.name} {r.lo_limit.kind.name} | "
                f"{r.hi_limit.cylinder.name} {r.hi_limit.kind.name} | {d.min_moment_arm * 1e3:.1f} | {d.feasible} | "
                f"{d.tolerance:.4g} | {d.within_tolerance} |"
            )
        return "\n".join(rows)


def _targets(value: Any) -> dict[str, tuple[float, float]]:
    """`targets=` of the drawings (``PIECES["targets"]`` of asmkin._doc) as a mapping from joint to (lo, hi)
    [rad], checked."""
    if value is None:
        return {}
    if isinstance(value, Synthesis):
        return {d.joint: d.target for d in value.joints}
    if not isinstance(value, Mapping):
        raise TypeError(
            f"targets: expected a Synthesis, a mapping from joint to (lo, hi) [rad] or None, got {type(value).__name__}"
        )
    out = {}
    for joint, target in value.items():
        if joint not in JOINTS:
            raise ValueError(
                f"targets: unknown joint {joint!r}{did_you_mean(joint, JOINTS)}; the joints are {', '.join(JOINTS)}"
            )
        if joint == "steer" and isinstance(target, numbers.Real) and not isinstance(target, bool):
            phi_max = _in("targets['steer']", target, 0.0, math.pi / 2, lo_open=True, hi_open=True, unit="rad")
            out[joint] = (-phi_max, phi_max)
        else:
            out[joint] = _target(f"targets[{joint!r}]", target)
    return out


def _joint_kwargs(name: str, value: Any, positional: str, settings: SynthesisSettings) -> dict[str, Any]:
    kwargs: dict[str, Any] = {"settings": settings}
    if value is None:
        return kwargs
    if isinstance(value, Mapping):
        kwargs.update(value)
        return kwargs
    if positional == "phi_max" and isinstance(value, numbers.Real) and not isinstance(value, bool):
        kwargs["phi_max"] = value
        return kwargs
    if positional == "target" and isinstance(value, Sequence) and not isinstance(value, (str, bytes)):
        kwargs["target"] = value
        return kwargs
    expected = "phi_max [rad]" if positional == "phi_max" else "a target (lo, hi) [rad]"
    raise TypeError(
        f"{name}: expected None, {expected} or a mapping of keyword arguments of "
        f"synthesize_{name}, got {type(value).__name__}"
    )


def synthesize(
    cylinder: CylinderSpec,
    *,
    steer: Any = None,
    rear_pitch: Any = None,
    front_pitch: Any = None,
    chain: ChainLengths | None = None,
    roll_limits: Any = None,
    settings: SynthesisSettings = SynthesisSettings(),
) -> Synthesis:
    """Synthesize all three linkages and build the Mechanism.

    The linkages come from :func:`synthesize_steer`, :func:`synthesize_rear_pitch` and
    :func:`synthesize_front_pitch`.

    With ``cylinder=CylinderSpec.paper()`` and the defaults this is ``Mechanism.reference()`` (the search
    that chose its pins).

    Parameters
    ----------
    cylinder : CylinderSpec
        The type of every cylinder (stroke limits [m]).
    steer : None, float or mapping, default None
        None (phi_max = STEER_TARGET), phi_max [rad], or a mapping of keyword arguments of
        :func:`synthesize_steer`.
    rear_pitch, front_pitch : None, (float, float) or mapping, default None
        None (the paper's ranges, section 5), a target (lo, hi) [rad], or a mapping of keyword arguments of
        :func:`synthesize_rear_pitch` / :func:`synthesize_front_pitch`.
    chain : ChainLengths or None, default None
        The chain lengths [m]; None for those of ``Mechanism.reference()``.
    roll_limits : RollLimits, (float, float) or None, default None
        The roll stops [rad]; None for those of ``Mechanism.reference()``.
    settings : SynthesisSettings, default SynthesisSettings()
        The settings of every linkage; a ``"settings"`` entry of a joint's mapping overrides them for it.

    Returns
    -------
    Synthesis
        The Mechanism and the LinkageDesign of each linkage.

    Raises
    ------
    DesignInfeasibleError
        As in :func:`synthesize_steer`, for the first linkage without a design.
    TypeError
        `cylinder` or `chain` of the wrong class; `steer`, `rear_pitch` or `front_pitch` of the wrong type;
        as the three functions for their arguments.
    ValueError
        As the three functions and the Mechanism constructor.
    """
    spec = _spec(cylinder)
    reference = Mechanism.reference()
    if chain is None:
        chain = reference.chain
    elif not isinstance(chain, ChainLengths):
        raise TypeError(f"chain: expected an asmkin.ChainLengths, got {type(chain).__name__}")
    if roll_limits is None:
        roll_limits = reference.roll_limits
    s = synthesize_steer(spec, **_joint_kwargs("steer", steer, "phi_max", settings))
    r = synthesize_rear_pitch(spec, **_joint_kwargs("rear_pitch", rear_pitch, "target", settings))
    f = synthesize_front_pitch(spec, **_joint_kwargs("front_pitch", front_pitch, "target", settings))
    mechanism = Mechanism(chain, s.geometry, r.geometry, f.geometry, spec, roll_limits)
    return Synthesis(mechanism, s, r, f)


# ------------------------------------------------------------------------------------------------------
# Sensitivity


class _Frozen:
    """A result class whose attributes are set once, in __init__ (through _set): assigning or deleting one
    raises AttributeError, so that nothing changes a result that other code holds (issue 11). Pickles
    through the constructor, with the attributes of __slots__ in order as its arguments."""

    __slots__ = ()
    _arguments: tuple[str, ...] = ()  # the constructor's arguments, which are attributes

    def _set(self, **attributes: Any) -> None:
        for name, value in attributes.items():
            object.__setattr__(self, name, value)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"{type(self).__name__} is immutable: a result of the library, it cannot be changed")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"{type(self).__name__} is immutable: cannot delete {name!r}")

    def __reduce__(self) -> tuple[Any, ...]:
        return type(self), tuple(getattr(self, n) for n in self._arguments)


_SYMBOLS = {"steer": "φ", "rear_pitch": "θr", "front_pitch": "θf"}
_WIDENS = {True: "C2", False: "C3"}  # the colours of the tornado charts' bars that widen, narrow the range


def _tornado_figure(fig: Figure | None, columns: int, size: tuple[float, float], what: str) -> Figure:
    """The figure of a tornado chart (`fig`, which must be empty, or a new one of `size` inches) with its
    axes: a row per joint, `columns` columns."""
    try:
        from ._figure import new_figure
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError(f'{what} needs matplotlib: pip install "asmkin[plot]"') from exc
    if fig is None:
        fig = new_figure(*size)
    elif fig.axes:
        raise ValueError("fig: must be an empty Figure")
    fig.subplots(len(JOINTS), columns, squeeze=False)
    return fig


def _tornado(
    ax: Any, joint: str, dims: Sequence[int], values: np.ndarray, texts: Sequence[str], quantity: str, reach: float
) -> None:
    """One panel of a tornado chart: a bar per pin dimension (indices `dims` into PIN_DIMENSION_NAMES, of
    `joint`'s linkage, bottom up) of length `values` [mrad], labelled `texts`, green where it widens the range
    (for the lo end, a negative value: the end moving down), red where it narrows it; x from -reach to reach."""
    widens = [(v > 0) == (quantity != "lo") for v in values]
    ax.barh(range(len(dims)), values, color=[_WIDENS[w] for w in widens], height=0.6)
    ax.set_yticks(range(len(dims)), [PIN_DIMENSION_NAMES[k].split(".")[1] for k in dims])
    ax.set_ylabel(f"m.{joint}")
    ax.axvline(0.0, color="k", lw=0.8)
    for y, (v, text) in enumerate(zip(values, texts)):
        ax.annotate(
            text,
            (v, y),
            xytext=(3 if v >= 0 else -3, 0),
            textcoords="offset points",
            ha="left" if v >= 0 else "right",
            va="center",
            fontsize="small",
        )
    ax.set_xlim(-reach, reach)
    ax.grid(True, axis="x", alpha=0.3)


def _tornado_legend(fig: Figure, change: str) -> None:
    """The legend of the bar colours of a tornado chart: `change` ("1 mm longer") widens, narrows the range."""
    from matplotlib.patches import Patch

    legend = [
        Patch(color=_WIDENS[w], label=f"{change} {what} the range")
        for w, what in [(True, "widens"), (False, "narrows")]
    ]
    fig.legend(handles=legend, loc="outside lower center", ncols=2)


class RangeSensitivity(_Frozen):
    """∂(range end)/∂(pin dimension) [rad/m] of a Mechanism (from :func:`range_sensitivity`).

    ``s["front_pitch", "hi", "front_pitch.ad"]`` is one value; ``s["steer", "lo"]`` the (12,) row.

    Parameters
    ----------
    values : array_like
        (3, 2, 12) [rad/m], [joint, end, dimension] in the order of JOINTS, ENDS and PIN_DIMENSION_NAMES.
    ranges : JointRanges
        The ranges the derivatives are taken at.

    Attributes
    ----------
    values : numpy.ndarray
        (3, 2, 12) float64 [rad/m], read-only. An end depends only on its own linkage's dimensions (others
        exactly 0).
    ranges : JointRanges
        The ranges the derivatives are taken at.

    Raises
    ------
    ValueError
        `values` not of shape (3, 2, 12).
    """

    __slots__ = ("ranges", "values")
    _arguments = ("values", "ranges")
    values: np.ndarray
    ranges: JointRanges

    def __init__(self, values: np.ndarray, ranges: JointRanges):
        values = np.array(values, dtype=np.float64)
        if values.shape != (len(JOINTS), len(ENDS), len(PIN_DIMENSION_NAMES)):
            raise ValueError(f"values: expected shape (3, 2, 12), got {values.shape}")
        values.setflags(write=False)
        self._set(values=values, ranges=ranges)

    def __eq__(self, other: object) -> bool:
        """Equal if the values (element by element) and the ranges are."""
        if not isinstance(other, RangeSensitivity):
            return NotImplemented
        return _same_array(self.values, other.values) and self.ranges == other.ranges

    __hash__ = None  # type: ignore[assignment]  # holds an array

    def __getitem__(self, key: Any) -> Any:
        if not isinstance(key, tuple) or len(key) not in (2, 3):
            raise KeyError(f"{key!r}: use (joint, end) or (joint, end, dimension), e.g. ('steer', 'lo', 'steer.ab')")
        j, e = _index(JOINTS, key[0], "joint"), _index(ENDS, key[1], "end")
        if len(key) == 2:
            return self.values[j, e]
        return float(self.values[j, e, _dimension_index(key[2])])

    def linear_std(self, sigma: Any) -> np.ndarray:
        """The first-order standard deviation of each range end: sqrt(Σ_d (∂θ/∂d · σ_d)²).

        Parameters
        ----------
        sigma : float or array_like (12,)
            Standard deviation of each independent pin deviation [m], non-negative and finite; one number for
            all, or 12 in the order of PIN_DIMENSION_NAMES.

        Returns
        -------
        numpy.ndarray
            (3, 2) float64 [rad], [joint, end].

        Raises
        ------
        TypeError
            `sigma` not of a real dtype.
        ValueError
            `sigma` not one or 12 values, negative, NaN or infinite.
        """
        given = np.asarray(sigma)
        if given.dtype.kind not in "iuf":
            raise TypeError(f"sigma: expected real numbers [m], got dtype {given.dtype}")
        if given.shape not in ((), (len(PIN_DIMENSION_NAMES),)):
            raise ValueError(
                f"sigma: expected a number or 12 values [m] in the order of PIN_DIMENSION_NAMES, got "
                f"shape {given.shape}"
            )
        sigma = np.broadcast_to(given.astype(np.float64), (len(PIN_DIMENSION_NAMES),))
        if not np.all(np.isfinite(sigma)) or np.any(sigma < 0):
            raise ValueError(f"sigma = {sigma!r}: must be non-negative and finite [m]")
        return np.sqrt(np.sum((self.values * sigma) ** 2, axis=-1))

    def table(self) -> str:
        """A Markdown table of the non-zero sensitivities, one row per joint end [rad/m = mrad/mm]."""
        rows = []
        for j, joint in enumerate(JOINTS):
            own = _own(joint)
            header = " | ".join(PIN_DIMENSION_NAMES[k].split(".")[1] for k in own)
            rows += [f"| {joint} end | {header} |", "|---" * (len(own) + 1) + "|"]
            for e, end in enumerate(ENDS):
                rows.append(f"| {end} | " + " | ".join(f"{self.values[j, e, k]:+.3f}" for k in own) + " |")
            rows.append("")
        return "\n".join(rows).rstrip()

    @with_method_pieces()
    def plot(self, fig: Figure | None = None) -> Figure:
        """A tornado chart of the sensitivities: per range end, one bar per pin dimension of its own linkage.

        Rows steer, rear pitch, front pitch; columns lo, hi. A bar's length is ∂(range end)/∂(dimension)
        [mrad/mm, the same number as rad/m]: how far the end moves, and which way, for a dimension 1 mm
        longer; green where that widens the range (lo down, hi up), red where it narrows it. Both ends of a
        joint share one scale. The largest bar is on top; each is labelled with its value and, on the axis, with its
        dimension's field name (``ab`` of the steer row is ``m.steer.ab``). The other linkages' dimensions (exactly 0) are not drawn.
        Needs matplotlib (``asmkin[plot]``).

        Parameters
        ----------
        {fig}

        {figure}

        {fig_raises}
        """
        fig = _tornado_figure(fig, len(ENDS), (10, 7.5), "RangeSensitivity.plot")
        axes = fig.axes
        for j, joint in enumerate(JOINTS):
            own = _own(joint)
            reach = 1.35 * np.abs(self.values[j][:, own]).max()  # one scale for both ends of a joint
            for e, end in enumerate(ENDS):
                ax = axes[len(ENDS) * j + e]
                order = sorted(own, key=lambda k: abs(self.values[j, e, k]))  # barh draws bottom-up
                values = self.values[j, e, order]
                _tornado(ax, joint, order, values, [f"{v:+.2f}" for v in values], end, reach)
                end_value = getattr(self.ranges, joint)[e]
                ax.set_title(f"{joint} {end}: {_SYMBOLS[joint]} = {end_value:+.3f} rad")
                ax.set_xlabel(f"∂{_SYMBOLS[joint]}_{end}/∂dimension [mrad/mm]")
        _tornado_legend(fig, "1 mm longer")
        fig.suptitle("Sensitivity of the range ends to the pin dimensions (1 mm longer moves the end by the bar)")
        return fig

    def __repr__(self) -> str:
        return f"RangeSensitivity(values=<(3, 2, 12) rad/m>, largest |value| = {np.abs(self.values).max():.4g} rad/m)"


def range_sensitivity(mechanism: Mechanism) -> RangeSensitivity:
    """∂(range end)/∂(pin dimension) of every range end of `mechanism`, in closed form.

    Implicit differentiation of the limiting cylinder's l(θ_end)² = L², with the coefficients of eqs. (11),
    (12) corrected (errata E1), (22) and (25); at a dead centre, of θ = atan2(ks, kc) + const
    (``docs/design.md``).

    Parameters
    ----------
    mechanism : Mechanism
        The design whose range ends (section 5) are differentiated.

    Returns
    -------
    RangeSensitivity
        ``values`` (3, 2, 12) float64 [rad/m]: joints steer, rear_pitch, front_pitch × ends lo, hi ×
        :data:`PIN_DIMENSION_NAMES`, with the ``mechanism.joint_ranges()`` they are taken at.

    Raises
    ------
    TypeError
        `mechanism` is not an :class:`~asmkin.Mechanism` ("incompatible function arguments").
    ValueError
        An end is not differentiable (a stroke limit at a dead centre).
    """
    return RangeSensitivity(_range_sensitivity(mechanism), mechanism.joint_ranges())


def _index(options: tuple[str, ...], value: Any, what: str) -> int:
    if value not in options:
        raise KeyError(f"{what} {value!r}: must be one of {', '.join(options)}")
    return options.index(value)


def _dimension_index(value: Any) -> int:
    if isinstance(value, PinDimension):
        return int(value)
    return _index(PIN_DIMENSION_NAMES, value, "dimension")


# ------------------------------------------------------------------------------------------------------
# Monte Carlo results

#: (Cylinder, LimitKind) of each limit code of RangeSamples.lo_limit / hi_limit (code = 3·cylinder + kind).
LIMIT_CODES = {
    3 * int(c) + int(k): (c, k) for c in Cylinder.__members__.values() for k in LimitKind.__members__.values()
}


class RangeSamples(NamedTuple):
    """One joint's range over the Monte Carlo samples, each field an (N,) array.

    Where a sample has no range for the joint (status != SampleStatus.valid): lo = hi = NaN, limits -1.
    """

    lo: np.ndarray  #: lower end [rad]
    hi: np.ndarray  #: upper end [rad]
    lo_limit: np.ndarray  #: int8 code of the RangeLimit ending lo (LIMIT_CODES), -1 if none
    hi_limit: np.ndarray  #: int8 code of the RangeLimit ending hi, -1 if none
    status: np.ndarray  #: uint8 SampleStatus value

    @property
    def valid(self) -> np.ndarray:
        """(N,) bool: the samples with a range."""
        return self.status == int(SampleStatus.valid)

    def end(self, end: str) -> np.ndarray:
        """The range ends at one end.

        Parameters
        ----------
        end : {"lo", "hi"}

        Returns
        -------
        numpy.ndarray
            (N,) float64 [rad], NaN for invalid samples.

        Raises
        ------
        KeyError
            `end` not "lo" or "hi".
        """
        return self.lo if _index(ENDS, end, "end") == 0 else self.hi

    def limit_counts(self, end: str) -> dict[tuple[Cylinder, LimitKind], int]:
        """How many valid samples each (cylinder, limit kind) ends at one end.

        Parameters
        ----------
        end : {"lo", "hi"}

        Returns
        -------
        dict of (Cylinder, LimitKind) to int

        Raises
        ------
        KeyError
            `end` not "lo" or "hi".
        """
        codes = self.lo_limit if _index(ENDS, end, "end") == 0 else self.hi_limit
        values, counts = np.unique(codes[codes >= 0], return_counts=True)
        return {LIMIT_CODES[int(v)]: int(n) for v, n in zip(values, counts)}

    def status_counts(self) -> dict[SampleStatus, int]:
        """How many samples have each status (valid ones included)."""
        values, counts = np.unique(self.status, return_counts=True)
        return {SampleStatus(int(v)): int(n) for v, n in zip(values, counts)}

    def __eq__(self, other: object) -> bool:
        """Equal if every field is, element by element (NaN ends equal NaN) and of the same dtype."""
        return isinstance(other, RangeSamples) and all(_same_array(a, b) for a, b in zip(self, other))

    def __ne__(self, other: object) -> bool:
        return not self == other

    __hash__ = None  # type: ignore[misc]  # holds arrays


def _same_array(a: Any, b: Any) -> bool:
    """Whether two arrays have the same dtype, shape and elements, NaN equal to NaN."""
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and np.array_equal(a, b, equal_nan=a.dtype.kind == "f")


class ToleranceResult(_Frozen):
    """The joint ranges of Monte Carlo samples of a design with perturbed pins (from :func:`monte_carlo_ranges`).

    Attributes
    ----------
    mechanism : Mechanism
        The nominal design.
    tolerances : numpy.ndarray
        (12,) float64 tolerance of each pin dimension [m].
    distribution : tuple of str
        12 names, "uniform" or "normal".
    sigma : numpy.ndarray
        (12,) float64 standard deviation of each dimension [m] (tolerance/√3 uniform, tolerance/3 normal).
    seed : int
        The seed; ``perturbed_pin_dimensions(pin_dimensions(mechanism), ..., seed, i)`` is row i.
    dimensions : numpy.ndarray
        (N, 12) float64 sampled pin dimensions [m].
    steer, rear_pitch, front_pitch : RangeSamples
        Each joint's range over the samples.
    """

    __slots__ = (
        "dimensions",
        "distribution",
        "front_pitch",
        "mechanism",
        "rear_pitch",
        "seed",
        "sigma",
        "steer",
        "tolerances",
    )
    _arguments = (
        "mechanism",
        "tolerances",
        "distribution",
        "sigma",
        "seed",
        "dimensions",
        "steer",
        "rear_pitch",
        "front_pitch",
    )
    mechanism: Mechanism
    tolerances: np.ndarray
    distribution: tuple[str, ...]
    sigma: np.ndarray
    seed: int
    dimensions: np.ndarray
    steer: RangeSamples
    rear_pitch: RangeSamples
    front_pitch: RangeSamples

    def __init__(
        self,
        mechanism: Mechanism,
        tolerances: np.ndarray,
        distribution: Sequence[str],
        sigma: np.ndarray,
        seed: int,
        dimensions: np.ndarray,
        steer: RangeSamples,
        rear_pitch: RangeSamples,
        front_pitch: RangeSamples,
    ):
        self._set(
            mechanism=mechanism,
            tolerances=tolerances,
            distribution=tuple(distribution),
            sigma=sigma,
            seed=int(seed),
            dimensions=dimensions,
            steer=steer,
            rear_pitch=rear_pitch,
            front_pitch=front_pitch,
        )

    @property
    def samples(self) -> int:
        """N, the number of sampled designs."""
        return len(self.dimensions)

    def joint(self, name: str) -> RangeSamples:
        """The RangeSamples of one joint.

        Parameters
        ----------
        name : {"steer", "rear_pitch", "front_pitch"}

        Returns
        -------
        RangeSamples

        Raises
        ------
        KeyError
            An unknown joint.
        """
        return getattr(self, JOINTS[_index(JOINTS, name, "joint")])

    def linear_std(self) -> np.ndarray:
        """(3, 2) first-order standard deviation of each range end [rad] from range_sensitivity()."""
        return range_sensitivity(self.mechanism).linear_std(self.sigma)

    def contributions(self) -> Contributions:
        """Which dimension matters: each pin dimension's share of the variance of each range end and width.

        Linearised about the nominal design (``docs/design.md``): the rate of a range end is its
        :func:`range_sensitivity` ∂θ/∂d, that of the width hi − lo the difference of the two ends' rates, and
        a dimension's variance contribution is (rate · σ_d)², σ_d its standard deviation (:attr:`sigma`:
        t/√3 uniform, t/3 normal); its share is that over the sum, whose square root is the linear standard
        deviation. The ranking of the ends and of the width can differ: a dimension that moves both ends one
        way moves the range, not its width. The Monte Carlo standard deviation of the samples is kept beside
        it, to show where the linearisation holds.

        Returns
        -------
        Contributions
            Rates, variances and shares (3, 3, 12), per joint × (lo, hi, width) × dimension; ``table()``,
            ``ranking(joint, quantity)`` and ``plot()`` (a tornado chart).
        """
        s = range_sensitivity(self.mechanism).values
        rate = np.concatenate([s, s[:, 1:] - s[:, :1]], axis=1)  # lo, hi, width = hi - lo
        sampled = np.full((len(JOINTS), len(QUANTITIES)), np.nan)
        for j, name in enumerate(JOINTS):
            r = self.joint(name)
            lo, hi = r.lo[r.valid], r.hi[r.valid]
            if len(lo) > 1:
                sampled[j] = [lo.std(ddof=1), hi.std(ddof=1), (hi - lo).std(ddof=1)]
        return Contributions(rate, self.sigma, sampled)

    def summary(self) -> str:
        """A Markdown table per range end: nominal, mean, standard deviation (and its linear prediction),
        the 0.135 % and 99.865 % quantiles (±3σ for a normal distribution), and the invalid samples."""
        nominal = self.mechanism.joint_ranges()
        linear = self.linear_std()
        rows = [
            "| joint | end | nominal [rad] | mean [rad] | std [rad] | linear std [rad] | q0.135% | q99.865% | "
            "invalid |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for j, name in enumerate(JOINTS):
            r = self.joint(name)
            invalid = int(np.count_nonzero(~r.valid))
            for e, end in enumerate(ENDS):
                x = r.end(end)[r.valid]
                stats = (
                    (
                        f"{x.mean():+.5f} | {x.std(ddof=1) if len(x) > 1 else 0.0:.5f} | {linear[j, e]:.5f} | "
                        f"{np.quantile(x, 0.00135):+.5f} | {np.quantile(x, 0.99865):+.5f}"
                    )
                    if len(x)
                    else "- | - | - | - | -"
                )
                rows.append(f"| {name} | {end} | {getattr(nominal, name)[e]:+.5f} | {stats} | {invalid} |")
        return "\n".join(rows)

    @with_method_pieces()
    def plot(
        self, fig: Figure | None = None, bins: int = 60, *, targets: Any = None, paper: bool | None = None
    ) -> Figure:
        """Histograms of the six range ends with the nominal end, and the targets and the paper's values if
        drawn.

        Rows steer, rear pitch, front pitch; columns lo, hi. The nominal end is a solid black line
        (``gid="nominal"``), a target dashed (``gid="target"``), the paper's value of section 5 dash-dotted
        (``gid="paper"``; the steer's "more than 0.4 rad" as ±0.40). Needs matplotlib (``asmkin[plot]``).

        Parameters
        ----------
        fig : matplotlib.figure.Figure or None, default None
            The figure to draw in; None for a new bare Figure.
        bins : int, default 60
            Histogram bins, 1 to 10000.
        {targets}
        {paper}

        Returns
        -------
        matplotlib.figure.Figure

        Raises
        ------
        ValueError
            `bins` not an integer in [1, 10000]; a target not lo < 0 < hi, or of an unknown joint (the
            message suggests the nearest).
        TypeError
            `targets` or `paper` of another type.
        ImportError
            matplotlib is not installed.
        """
        try:
            from ._figure import new_figure
        except ImportError as exc:  # pragma: no cover - depends on the environment
            raise ImportError('ToleranceResult.plot needs matplotlib: pip install "asmkin[plot]"') from exc
        if isinstance(bins, bool) or not isinstance(bins, numbers.Integral) or not 1 <= bins <= 10_000:
            raise ValueError(f"bins = {bins!r}: must be an integer in [1, 10000]")
        goals = _targets(targets)
        show_paper = _shown(self.mechanism, paper)
        fig = new_figure(10, 9) if fig is None else fig
        axes = fig.subplots(len(JOINTS), len(ENDS), squeeze=False)
        nominal = self.mechanism.joint_ranges()
        symbols = _SYMBOLS
        for j, name in enumerate(JOINTS):
            r = self.joint(name)
            p = _PAPER[name]
            for e, end in enumerate(ENDS):
                ax = axes[j][e]
                x = r.end(end)[r.valid]
                if len(x):
                    ax.hist(x, bins=bins, color="C0", alpha=0.8)
                ax.axvline(getattr(nominal, name)[e], color="k", lw=1.2, label="nominal", gid="nominal")
                if name in goals:
                    ax.axvline(goals[name][e], color="C4", ls="--", lw=1.2, label="target", gid="target")
                if show_paper:
                    value = (p.lo, p.hi)[e] if p.lo is not None else (-PAPER_MIN_STEER, PAPER_MIN_STEER)[e]
                    label = "paper" if p.lo is not None else "paper: |φ| > 0.40"
                    ax.axvline(value, color="C2", ls="-.", lw=1.2, label=label, gid="paper")
                invalid = int(np.count_nonzero(~r.valid))
                ax.set_title(f"{symbols[name]} {end}" + (f" ({invalid} invalid of {self.samples})" if invalid else ""))
                ax.set_xlabel(f"{symbols[name]} [rad]")
                ax.set_ylabel("samples")
                ax.legend(fontsize="small")
        fig.suptitle(f"Range ends of {self.samples} designs with toleranced pins (seed {self.seed})")
        return fig

    def __repr__(self) -> str:
        invalid = {n: int(np.count_nonzero(~self.joint(n).valid)) for n in JOINTS}
        return f"ToleranceResult(samples={self.samples}, seed={self.seed}, invalid={invalid})"

    def __eq__(self, other: object) -> bool:
        """Equal if every attribute is (arrays element by element, NaN equal to NaN)."""
        if not isinstance(other, ToleranceResult):
            return NotImplemented
        return all(
            _same_array(a, b) if isinstance(a, np.ndarray) else a == b
            for a, b in ((getattr(self, n), getattr(other, n)) for n in self.__slots__)
        )

    __hash__ = None  # type: ignore[assignment]  # holds arrays


#: The quantities of :class:`Contributions` per joint: the two range ends and the width hi − lo.
QUANTITIES = ("lo", "hi", "width")


class Contribution(NamedTuple):
    """One pin dimension's part in the spread of one range end or width (a row of
    :meth:`Contributions.ranking`)."""

    dimension: str  #: its name in PIN_DIMENSION_NAMES ("front_pitch.ad")
    share: float  #: its share of the linear variance, 0 to 1
    rate: float  #: ∂(end or width)/∂(dimension) [mrad/mm, the same number as rad/m]
    std: float  #: abs(rate) · σ, the standard deviation it alone gives [rad]


class Contributions(_Frozen):
    """Each pin dimension's share of the variance of each range end and width (from
    :meth:`ToleranceResult.contributions`), linearised.

    Parameters
    ----------
    rate : array_like
        (3, 3, 12) [rad/m]: ∂q/∂d per joint (JOINTS) × quantity (QUANTITIES: lo, hi, width) × dimension
        (PIN_DIMENSION_NAMES).
    sigma : array_like
        (12,) standard deviation of each dimension [m].
    sampled_std : array_like
        (3, 3) the Monte Carlo standard deviation of each quantity [rad], NaN where fewer than 2 samples are
        valid.

    Attributes
    ----------
    rate : numpy.ndarray
        (3, 3, 12) float64 [rad/m = mrad/mm], read-only; exactly 0 for another linkage's dimensions.
    sigma : numpy.ndarray
        (12,) float64 [m], read-only.
    sampled_std : numpy.ndarray
        (3, 3) float64 [rad], read-only.

    Raises
    ------
    ValueError
        An array of another shape.
    """

    __slots__ = ("rate", "sampled_std", "sigma")
    _arguments = ("rate", "sigma", "sampled_std")
    rate: np.ndarray
    sigma: np.ndarray
    sampled_std: np.ndarray

    def __init__(self, rate: Any, sigma: Any, sampled_std: Any):
        shapes = {"rate": (3, 3, 12), "sigma": (12,), "sampled_std": (3, 3)}
        arrays = {}
        for name, value in (("rate", rate), ("sigma", sigma), ("sampled_std", sampled_std)):
            a = np.array(value, dtype=np.float64)
            if a.shape != shapes[name]:
                raise ValueError(f"{name}: expected shape {shapes[name]}, got {a.shape}")
            a.setflags(write=False)
            arrays[name] = a
        self._set(**arrays)

    @property
    def variance(self) -> np.ndarray:
        """(3, 3, 12) float64 [rad²]: (rate · σ)², each dimension's linear variance contribution."""
        return (self.rate * self.sigma) ** 2

    @property
    def linear_std(self) -> np.ndarray:
        """(3, 3) float64 [rad]: the linear standard deviation of each quantity, √Σ_d (rate · σ_d)²."""
        return np.sqrt(self.variance.sum(axis=-1))

    @property
    def share(self) -> np.ndarray:
        """(3, 3, 12) float64: each dimension's share of its quantity's linear variance (0 where that is 0)."""
        total = self.variance.sum(axis=-1, keepdims=True)
        return np.divide(self.variance, total, out=np.zeros_like(self.variance), where=total > 0)

    def ranking(self, joint: str, quantity: str) -> list[Contribution]:
        """The dimensions of `joint`'s linkage by their share of one quantity's variance, largest first.

        Parameters
        ----------
        joint : {"steer", "rear_pitch", "front_pitch"}
        quantity : {"lo", "hi", "width"}

        Returns
        -------
        list of Contribution
            One per dimension of the linkage (4 steer, 5 rear pitch, 3 front pitch); equal shares in the order
            of PIN_DIMENSION_NAMES.

        Raises
        ------
        KeyError
            An unknown joint or quantity.
        """
        j, q = _index(JOINTS, joint, "joint"), _index(QUANTITIES, quantity, "quantity")
        share, rate = self.share[j, q], self.rate[j, q]
        own = sorted(_own(joint), key=lambda k: -share[k])  # sorted is stable: ties keep the names' order
        return [
            Contribution(PIN_DIMENSION_NAMES[k], float(share[k]), float(rate[k]), float(abs(rate[k]) * self.sigma[k]))
            for k in own
        ]

    def table(self) -> str:
        """A Markdown table: per joint and quantity, the linear and the Monte Carlo standard deviation
        [mrad], then the dimensions by share of the variance [%], with their rates [mrad/mm] and σ [mm]."""
        rows = [
            "| joint | quantity | std linear, Monte Carlo [mrad] | dimension | share [%] | rate [mrad/mm] | σ [mm] |",
            "|---|---|---|---|---|---|---|",
        ]
        for j, joint in enumerate(JOINTS):
            for q, quantity in enumerate(QUANTITIES):
                for i, c in enumerate(self.ranking(joint, quantity)):
                    std = f"{self.linear_std[j, q] * 1e3:.4g}, {self.sampled_std[j, q] * 1e3:.4g}" if i == 0 else ""
                    sigma = self.sigma[PIN_DIMENSION_NAMES.index(c.dimension)] * 1e3
                    rows.append(
                        f"| {joint if i == 0 else ''} | {quantity if i == 0 else ''} | {std} | {c.dimension} | "
                        f"{100 * c.share:.1f} | {c.rate:+.3f} | {sigma:.4g} |"
                    )
        return "\n".join(rows)

    @with_method_pieces()
    def plot(self, fig: Figure | None = None) -> Figure:
        """A tornado chart of the contributions: per joint and quantity (lo, hi, width), a bar per dimension.

        Rows steer, rear pitch, front pitch; columns lo, hi, width. A bar's length is rate · σ [mrad], the
        standard deviation the dimension alone gives and its sign, the largest share on top, labelled with
        its share of the variance [%]; green where a dimension larger by σ widens the range, red where it
        narrows it. The panels of a joint share one scale; each title gives the linear and the Monte Carlo
        standard deviation. Needs matplotlib (``asmkin[plot]``).

        Parameters
        ----------
        {fig}

        {figure}

        {fig_raises}
        """
        fig = _tornado_figure(fig, len(QUANTITIES), (13, 7.5), "Contributions.plot")
        swing = self.rate * self.sigma * 1e3  # [mrad]
        for j, joint in enumerate(JOINTS):
            own = _own(joint)
            reach = 1.45 * max(float(np.abs(swing[j][:, own]).max()), 1e-12)
            for q, quantity in enumerate(QUANTITIES):
                ax = fig.axes[len(QUANTITIES) * j + q]
                ranked = self.ranking(joint, quantity)[::-1]  # barh draws bottom-up
                order = [PIN_DIMENSION_NAMES.index(c.dimension) for c in ranked]
                _tornado(
                    ax, joint, order, swing[j, q, order], [f"{100 * c.share:.0f} %" for c in ranked], quantity, reach
                )
                name = f"{_SYMBOLS[joint]} {quantity}" if quantity != "width" else f"{_SYMBOLS[joint]} hi − lo"
                ax.set_title(
                    f"{name}: std {self.linear_std[j, q] * 1e3:.3g} mrad (Monte Carlo {self.sampled_std[j, q] * 1e3:.3g})",
                    fontsize="medium",
                )
                ax.set_xlabel("rate × σ [mrad]")
        _tornado_legend(fig, "a dimension larger by σ")
        fig.suptitle("Which dimension matters: each pin's share of the variance of the range ends and widths")
        return fig

    def __eq__(self, other: object) -> bool:
        """Equal if every array is, element by element (NaN equal to NaN)."""
        if not isinstance(other, Contributions):
            return NotImplemented
        return all(_same_array(getattr(self, n), getattr(other, n)) for n in self._arguments)

    __hash__ = None  # type: ignore[assignment]  # holds arrays

    def __repr__(self) -> str:
        top = {j: self.ranking(j, q)[0].dimension for j in JOINTS for q in ("width",)}
        return f"Contributions(largest share of each width: {top})"


class BatchRanges(_Frozen):
    """The joint ranges of N given designs and what limits each end (from :func:`batch_ranges`).

    Row i is design i, the pins of ``dimensions[i]`` on the chain, cylinder type and roll limits of `base`.
    The (N, 3) arrays hold the joints in the order of :data:`JOINTS` (steer φ, rear pitch θr, front pitch
    θf). A design without a range for a joint (only with ``invalid="nan"``) has NaN ends, limit code -1 and
    its :class:`SampleStatus` there. Pickles, compares equal by value, and :meth:`concatenate` joins the
    results of chunks (a Dask sweep, docs/sweeps.md).

    Attributes
    ----------
    base : Mechanism
        The design whose chain, cylinder type and roll limits every row keeps.
    dimensions : numpy.ndarray
        (N, 12) float64 pin dimensions [m], in the order of ``PIN_DIMENSION_NAMES``.
    steer, rear_pitch, front_pitch : RangeSamples
        Each joint's (N,) arrays.
    """

    __slots__ = ("base", "dimensions", "front_pitch", "rear_pitch", "steer")
    _arguments = ("base", "dimensions", "steer", "rear_pitch", "front_pitch")
    base: Mechanism
    dimensions: np.ndarray
    steer: RangeSamples
    rear_pitch: RangeSamples
    front_pitch: RangeSamples

    def __init__(
        self,
        base: Mechanism,
        dimensions: np.ndarray,
        steer: RangeSamples,
        rear_pitch: RangeSamples,
        front_pitch: RangeSamples,
    ):
        self._set(base=base, dimensions=dimensions, steer=steer, rear_pitch=rear_pitch, front_pitch=front_pitch)

    def __len__(self) -> int:
        """N, the number of designs."""
        return len(self.dimensions)

    def _stack(self, field: str) -> np.ndarray:
        return np.stack([getattr(getattr(self, n), field) for n in JOINTS], axis=-1)

    @property
    def lo(self) -> np.ndarray:
        """(N, 3) float64 lower ends [rad] of φ, θr, θf; NaN where a design has no range."""
        return self._stack("lo")

    @property
    def hi(self) -> np.ndarray:
        """(N, 3) float64 upper ends [rad] of φ, θr, θf; NaN where a design has no range."""
        return self._stack("hi")

    @property
    def lo_limit(self) -> np.ndarray:
        """(N, 3) int8 code of the RangeLimit ending each lo (:data:`LIMIT_CODES`: 3·cylinder + kind), -1 if none."""
        return self._stack("lo_limit")

    @property
    def hi_limit(self) -> np.ndarray:
        """(N, 3) int8 code of the RangeLimit ending each hi (:data:`LIMIT_CODES`), -1 if none."""
        return self._stack("hi_limit")

    @property
    def status(self) -> np.ndarray:
        """(N, 3) uint8 :class:`SampleStatus` of each joint of each design."""
        return self._stack("status")

    @property
    def valid(self) -> np.ndarray:
        """(N,) bool: the designs with all three ranges, those ``Mechanism(...)`` accepts."""
        return np.all(self.status == int(SampleStatus.valid), axis=-1)

    def joint(self, name: str) -> RangeSamples:
        """The RangeSamples of one joint.

        Parameters
        ----------
        name : {"steer", "rear_pitch", "front_pitch"}

        Returns
        -------
        RangeSamples

        Raises
        ------
        KeyError
            An unknown joint.
        """
        return getattr(self, JOINTS[_index(JOINTS, name, "joint")])

    @classmethod
    def concatenate(cls, parts: Sequence[BatchRanges]) -> BatchRanges:
        """The results of consecutive chunks of designs as one, in their order.

        Parameters
        ----------
        parts : sequence of BatchRanges
            At least one, all of one base.

        Returns
        -------
        BatchRanges
            The rows of `parts`, one after the other.

        Raises
        ------
        ValueError
            `parts` empty, or of different bases.
        """
        parts = list(parts)
        if not parts:
            raise ValueError("parts: expected at least one BatchRanges, got none")
        if any(p.base != parts[0].base for p in parts):
            raise ValueError("parts: the chunks have different bases")

        def joined(name: str) -> RangeSamples:
            return RangeSamples(*(np.concatenate(f) for f in zip(*(getattr(p, name) for p in parts))))

        return cls(
            parts[0].base,
            np.concatenate([p.dimensions for p in parts]),
            *(joined(n) for n in JOINTS),
        )

    def __eq__(self, other: object) -> bool:
        """Equal if the base and every array are (NaN ends equal NaN)."""
        if not isinstance(other, BatchRanges):
            return NotImplemented
        return (
            self.base == other.base
            and _same_array(self.dimensions, other.dimensions)
            and all(getattr(self, n) == getattr(other, n) for n in JOINTS)
        )

    __hash__ = None  # type: ignore[assignment]  # holds arrays

    def __repr__(self) -> str:
        return f"BatchRanges(designs={len(self)}, invalid={int(np.count_nonzero(~self.valid))})"


def batch_ranges(
    dimensions: Any, base: Mechanism, *, invalid: str = "raise", threads: int | None = None
) -> BatchRanges:
    """The joint ranges of N designs at once, and what limits each end (section 5): a design sweep.

    Design i is `base` with its twelve pin dimensions replaced by ``dimensions[i]`` (chain, cylinder type and
    roll limits kept), as :func:`with_pin_dimensions` builds it; its ranges are those of
    ``with_pin_dimensions(base, dimensions[i]).joint_ranges()``, bit for bit. The loop runs in C++ on the
    threads of the one pool, with the GIL released, on the evaluation :func:`monte_carlo_ranges` uses; the
    result is the same whatever `threads`. Beyond one machine, split the rows into chunks for Dask
    (docs/sweeps.md).

    Parameters
    ----------
    dimensions : array_like of float, shape (N, 12)
        The pin dimensions [m] of each design, in the order of ``PIN_DIMENSION_NAMES`` (the Monte Carlo
        dimensions: steer ab, cd, ge, gf; rear pitch ab, af, bc, cd, de; front pitch ab, bc, ad).
    base : Mechanism
        The design whose chain, cylinder type and roll limits every design keeps.
    invalid : {"raise", "nan"}, default "raise"
        What a design that ``Mechanism(...)`` refuses (a dimension ≤ 0, a neutral length outside a stroke, a
        neutral dead centre) gets: ValueError naming its row (``dimensions[17]: ...``, then the Mechanism's
        message), or NaN ends, limit code -1 and its SampleStatus for the joints without a range (the
        others keep theirs).
    threads : int or None, default None
        1 to 1024 worker threads; None for the default count (docs/threads.md).

    Returns
    -------
    BatchRanges
        The (N, 3) ``lo``, ``hi``, ``lo_limit``, ``hi_limit`` and ``status`` arrays, per joint as
        :class:`RangeSamples` of (N,) arrays.

    Raises
    ------
    TypeError
        `base` not a Mechanism; `dimensions` not real numbers; `invalid` not a str; `threads` not an integer.
    ValueError
        `dimensions` not of shape (N, 12) with N ≥ 1 (at most 10**7), or an element not finite
        (``dimensions[17, 3] = inf``); with ``invalid="raise"``, a design Mechanism refuses; `invalid` not
        "raise" or "nan"; `threads` out of range.
    """
    if not isinstance(base, Mechanism):
        raise TypeError(f"base: expected a Mechanism, got {type(base).__name__}")
    if not isinstance(invalid, str):
        raise TypeError(f"invalid: expected 'raise' or 'nan', got {type(invalid).__name__}")
    joints = _batch_ranges(base, dimensions, invalid, threads)  # checks `dimensions` and `threads`
    return BatchRanges(base, np.array(dimensions, dtype=np.float64), *(RangeSamples(*j) for j in joints))


def monte_carlo_ranges(
    mechanism: Mechanism,
    tolerances: Any,
    distribution: Any = "uniform",
    samples: int = 10000,
    seed: int = 0,
    threads: int | None = None,
) -> ToleranceResult:
    """Monte Carlo tolerance analysis: the joint ranges (section 5) of designs with perturbed pins.

    Each sample is `mechanism` (chain, cylinder type and roll limits kept) with its twelve pin dimensions
    drawn about the nominal ones, row i being ``perturbed_pin_dimensions(pin_dimensions(mechanism),
    tolerances, distribution, seed, i)``. Designs without a range for a joint (a neutral length outside the
    stroke, a dimension ≤ 0) are kept, with NaN ends and their status.

    Parameters
    ----------
    mechanism : Mechanism
        The nominal design.
    tolerances : float, mapping or array_like (12,)
        Tolerance of each pin dimension [m], as in :func:`perturbed_pin_dimensions`.
    distribution : {"uniform", "normal"}, Distribution, mapping or sequence of 12, default "uniform"
        As in :func:`perturbed_pin_dimensions`.
    samples : int, default 10000
        Number of sampled designs N, 1 to 10**7.
    seed : int, default 0
        0 to 2**64 - 1. The result is the same bit for bit for a seed whatever `threads`.
    threads : int or None, default None
        1 to 1024 worker threads; None for the default count (docs/threads.md).

    Returns
    -------
    ToleranceResult
        The sampled dimensions (N, 12) float64 [m] and, per joint, :class:`RangeSamples` of (N,) arrays.

    Raises
    ------
    TypeError
        `mechanism` not a Mechanism; `samples` or `threads` not an integer (a float, bool, str); as
        :func:`perturbed_pin_dimensions` for `tolerances`, `distribution` and `seed`.
    ValueError
        `samples` or `threads` out of range; as :func:`perturbed_pin_dimensions` for `tolerances`,
        `distribution` and `seed`.
    """
    tol, dist, sigma, s, dims, *joints = _monte_carlo_ranges(
        mechanism, tolerances, distribution, samples, seed, threads
    )
    return ToleranceResult(mechanism, tol, dist, sigma, s, dims, *(RangeSamples(*j) for j in joints))
