"""Figures 8-11 of section 5 of the paper, drawn from the library (needs matplotlib: ``asmkin[plot]``).

Each figure has a pure-data function, which returns a named tuple of NumPy arrays in SI units (metres,
radians) on which the paper's statements can be checked without looking at an image, and a drawing
function, which plots that data (lengths in millimetres, angles in radians) and returns the
``matplotlib.figure.Figure``:

========  ==========================  ============================
figure    data                        drawing
========  ==========================  ============================
Fig. 8    :func:`fig08_data`          :func:`fig08_steer`
Fig. 9    :func:`fig09_data`          :func:`fig09_rear_pitch`
Fig. 10   :func:`fig10_data`          :func:`fig10_front_pitch`
Fig. 11   :func:`fig11_data`          :func:`fig11_workspace`
========  ==========================  ============================

The data functions quote what the paper says of each figure (section 5). Every figure uses only the
library's public API (``linkage``, ``joint_ranges``, ``cylinder``, ``workspace``). Figs. 8-10 draw the
user's target ranges (``targets=``, a ``design.Synthesis`` or a range per joint), and the paper's values for
the reference design only, unless ``paper=True``.
:func:`save_figures` writes all four as PNG and SVG; ``asmkin reproduce --out DIR`` calls it.

The mechanism itself is drawn by :func:`draw_mechanism` (3-D, at one or several configurations),
:func:`draw_linkage` (the schematics of Figs. 4(b), 6 and 7 with their dimensions) and
:func:`animate_mechanism`, from the pins of :mod:`asmkin.pins` (``docs/drawing.md``).

>>> from asmkin import plotting
>>> d = plotting.fig09_data(n=101)
>>> bool(abs(d.theta[0] + 0.22) < 0.005 and abs(d.theta[-1] - 0.27) < 0.005)
True
>>> fig = plotting.fig09_rear_pitch()   # matplotlib.figure.Figure; fig.savefig("fig09.png")
"""

from collections.abc import Sequence
from pathlib import Path
from typing import Any, Callable, Literal, NamedTuple, Optional, Union, cast

import numpy as np

try:
    import matplotlib
    import matplotlib.cm
    import matplotlib.colors
    import matplotlib.ticker
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ._figure import new_figure
except ImportError as exc:  # pragma: no cover - exercised by the CLI test without matplotlib
    raise ImportError('asmkin.plotting needs matplotlib: pip install "asmkin[plot]"') from exc

from ._core import Cylinder, JointRange, Mechanism, _integer
from ._doc import PIECES, with_pieces
from .design import _targets
from .paper import PAPER_MIN_STEER, PAPER_RANGES, _shown
from .pins import (
    _ENDS,
    _JOINT,
    _check_cylinder,
    _check_mechanism,
    linkage_pins,
    mechanism_pins,
    stroke_margins,
    sweep_path,
)

__all__ = [
    "FIG11_SAMPLES",
    "FIGURES",
    "MARGIN_CMAP",
    "SWEEP_GIF",
    "SWEEP_ROWS",
    "UNIT_HEIGHT",
    "UNIT_WIDTH",
    "Fig08Data",
    "Fig11Data",
    "PitchCurve",
    "angles_below_horizontal",
    "animate_mechanism",
    "chord_deviation",
    "draw_linkage",
    "draw_mechanism",
    "fig08_data",
    "fig08_steer",
    "fig09_data",
    "fig09_rear_pitch",
    "fig10_data",
    "fig10_front_pitch",
    "fig11_data",
    "fig11_workspace",
    "save_figures",
    "save_sweep",
]

MM = 1e3  #: metres to millimetres, for the axes

#: Sample counts of Fig. 11 (O5 over θr × φ × θf, each cylinder length evenly across its stroke, range
#: ends included, ψ = 0): 21 · 41 · 41 = 35 301 points. Enough for every view to read as a region; the
#: depression and elevation are set by range ends, which every grid contains, so they do not depend on
#: the counts. Computing the grid takes milliseconds; drawing it and saving PNG and SVG about 2 s, and
#: ``asmkin reproduce --out`` writes all four figures in under 10 s on 2 cores.
FIG11_SAMPLES = {"n_steer": 41, "n_rear": 21, "n_front": 41}

_PAPER = {p.joint: p for p in PAPER_RANGES}
_CURVE: dict[str, Any] = {"color": "C0", "lw": 2.0}
_CURVE2: dict[str, Any] = {"color": "C3", "lw": 2.0, "ls": (0, (6, 2))}
_STROKE: dict[str, Any] = {"color": "0.35", "ls": "--", "lw": 1.0}
_END: dict[str, Any] = {"color": "0.35", "ls": ":", "lw": 1.0}
_PAPER_LINE: dict[str, Any] = {"color": "C2", "ls": "-.", "lw": 1.0}
_TARGET_LINE: dict[str, Any] = {"color": "C4", "lw": 4.0, "alpha": 0.4, "zorder": 1}  # a band behind the range end


def _reference(m: Optional[Mechanism]) -> Mechanism:
    if m is not None and not isinstance(m, Mechanism):
        raise TypeError(f"m: expected an asmkin.Mechanism or None, got {type(m).__name__}")
    return Mechanism.reference() if m is None else m


#: Most samples of one curve (Figs. 8-10): 8 MB an array, far more than a figure can show.
MAX_CURVE_SAMPLES = 1_000_000


def _check_n(n: int, minimum: int = 3) -> int:
    return _integer(n, "n", minimum, MAX_CURVE_SAMPLES)


# The docstring pieces that several functions here share, written once: _shared_doc fills a docstring's {name}
# with them and with those of asmkin._doc.
_DOC = {
    "m": """m : Mechanism or None, default None
        The mechanism; None for ``Mechanism.reference()``.""",
    "n_raises": """Raises
    ------
    TypeError
        `m` not a Mechanism or None; `n` not an integer.
    ValueError
        `n` out of range.""",
    "array_raises": """Raises
    ------
    TypeError
        An array of a dtype other than integer or float.
    ValueError
        An array of another shape, or a value not finite""",  # the caller ends the sentence
}
# The parameters of the curves of Figs. 8-10, and the tails of their drawing and of the data of Figs. 9-10.
_DOC["curve"] = """Parameters
    ----------
    {m}
    n : int, default 201
        Samples across the joint range, ends included: an integer from 3 to MAX_CURVE_SAMPLES.""".format(**_DOC)
_DOC["drawing"] = """{curve}
    {ax}
    {targets}
    {paper}

    {figure}

    Raises
    ------
    TypeError
        `m` not a Mechanism or None; `n` not an integer; `targets` or `paper` of another type.
    ValueError
        `n` out of range; a target not lo < 0 < hi, or of an unknown joint (the message suggests the
        nearest).""".format(**PIECES, **_DOC)
_DOC["pitch_data"] = """{curve}

    Returns
    -------
    PitchCurve
        The pitch angle [rad] against the length change [m] of its cylinder.

    {n_raises}""".format(**_DOC)
_shared_doc = with_pieces(**_DOC)


def _real_array(name: str, value: Any, shape_text: str, ok: Callable[[tuple[int, ...]], bool]) -> np.ndarray:
    """`value` as float64 (integer and float dtypes promoted), TypeError for another dtype, ValueError
    naming the shape when ok(shape) fails or a value is not finite."""
    a = np.asarray(value)
    if a.dtype.kind not in "iuf":
        raise TypeError(f"{name}: expected real numbers, got dtype {a.dtype}")
    if not ok(a.shape):
        raise ValueError(f"{name}: expected shape {shape_text}, got {a.shape}")
    a = a.astype(np.float64)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} = {a!r}: must be finite")
    return a


@_shared_doc
def chord_deviation(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """y minus the straight line through the curve's first and last points, at each x.

    The largest absolute value measures how far a relation departs from a linear one over its whole
    range (for Figs. 9-10: how far θ(Δl) departs from the straight line through the range ends).

    Parameters
    ----------
    x : array_like of float, shape (n,)
        The abscissae, n >= 2, x[-1] != x[0] (Figs. 9-10: Δl [m]).
    y : array_like of float, shape (n,)
        The ordinates (Figs. 9-10: θ [rad]).

    Returns
    -------
    numpy.ndarray of float64, shape (n,)
        y minus the line, in the unit of y.

    {array_raises}; or x[-1] == x[0].
    """
    x = _real_array("x", x, "(n,), n >= 2", lambda s: len(s) == 1 and s[0] >= 2)
    y = _real_array("y", y, f"{x.shape} like x", lambda s: s == x.shape)
    if x[-1] == x[0]:
        raise ValueError(f"x: the first and last values are equal ({x[0]!r}), so no line passes through both ends")
    return y - (y[0] + (x - x[0]) * (y[-1] - y[0]) / (x[-1] - x[0]))


# --------------------------------------------------------------------------------------------- Fig. 8


class Fig08Data(NamedTuple):
    """Fig. 8: the steer angle against the length change of both steer cylinders (SI units)."""

    phi: np.ndarray  #: steer angle φ [rad], n samples across the steer range, ends included
    elongation: np.ndarray  #: Δl_BC = l_BC(φ) − l_BC(0) of BC, the right cylinder [m] (eq. (11))
    shortening: np.ndarray  #: Δl_AD = l_AD(0) − l_AD(φ) of AD, the left cylinder [m] (eq. (12))
    steer_range: JointRange  #: the computed steer range and what limits each end
    elongation_stroke: tuple[float, float]  #: Δl_BC at BC's (min, max) length [m]
    shortening_stroke: tuple[float, float]  #: Δl_AD at AD's (max, min) length [m] (ascending)

    def difference(self) -> np.ndarray:
        """Δl_BC − Δl_AD at each φ [m], even in φ: the paper's point (5), that the two differ (Fig. 4(b))."""
        return self.elongation - self.shortening


@_shared_doc
def fig08_data(m: Optional[Mechanism] = None, n: int = 201) -> Fig08Data:
    """The data of Fig. 8: Δl_BC (elongation) and Δl_AD (shortening) at n steer angles over the range.

    The paper, section 5: "(1) when the steer angle φ is small, the elongation and the shortening
    distance are approximately the same; (2) the 'elongation' curve and the 'shortening' curve are
    symmetrical about the origin; (3) the part of the 'elongation' curve less than zero means that the
    piston rod of steer cylinder moves inward, similarily, the part of the 'shortening' curve less than
    zero means that the piston rod has an outward movement; (4) the maximum steer angle is more than
    0.4 rad; (5) when the steer angle φ is certain, the elongation length and the shorten length of steer
    cylinders are different". Symmetry (2) is exact: l_AD(φ) = l_BC(−φ), so Δl_AD(φ) = −Δl_BC(−φ). With an
    odd n the samples are symmetric about φ = 0 and include it.

    {curve}

    Returns
    -------
    Fig08Data
        The curves [m] over φ [rad] (eqs. (11)-(12)), the steer range and the strokes.

    {n_raises}
    """
    m = _reference(m)
    n = _check_n(n)
    steer = m.joint_ranges().steer
    phi = np.linspace(steer.lo, steer.hi, n)
    bc, ad = m.linkage(Cylinder.steer_right), m.linkage(Cylinder.steer_left)
    spec = m.cylinder
    return Fig08Data(
        phi=phi,
        elongation=np.asarray(bc.length(phi), dtype=float) - bc.neutral_length(),
        shortening=ad.neutral_length() - np.asarray(ad.length(phi), dtype=float),
        steer_range=steer,
        elongation_stroke=(spec.min_length - bc.neutral_length(), spec.max_length - bc.neutral_length()),
        shortening_stroke=(ad.neutral_length() - spec.max_length, ad.neutral_length() - spec.min_length),
    )


def _finish_axes(
    ax: Axes,
    labels: tuple[str, str],
    title: str,
    limits: tuple[tuple[float, float], tuple[float, float]],
    legend_at: tuple[Literal["lower left", "lower right"], tuple[float, float]],
    inset: tuple[Any, ...],
) -> None:
    """What Figs. 8-10 share after their curves: the lines through the origin, the labels (x; the angle,
    in [rad] on the left and [°] on the right), the title, the (x, y) limits, the legend at (loc, anchor),
    the inset (the arguments of _inset after `ax`) and the grid."""
    ax.axhline(0, color="0.8", lw=0.6, zorder=0)
    ax.axvline(0, color="0.8", lw=0.6, zorder=0)
    ax.set_xlabel(labels[0])
    ax.set_ylabel(f"{labels[1]} [rad]")
    ax.set_title(title, fontsize=10)
    ax.set_xlim(*limits[0])
    ax.set_ylim(*limits[1])
    _degrees_axis(ax, f"{labels[1]} [°]")
    ax.legend(loc=legend_at[0], bbox_to_anchor=legend_at[1], fontsize=8, framealpha=0.95)
    _inset(ax, *inset)
    ax.grid(True, lw=0.4, alpha=0.5)


def _curve_axes(ax: Optional[Axes], x: np.ndarray, y: np.ndarray, gid: str, label: str) -> tuple[Any, Axes]:
    """The figure and axes of Figs. 8-10 (`ax`, or new ones), with their main curve: y against x [m] in mm."""
    if ax is None:
        fig = new_figure(6.4, 4.8)
        ax = fig.add_subplot()
    ax.plot(x * MM, y, **_CURVE, gid=gid, label=label)
    return ax.figure, ax


def _minus(text: str) -> str:
    """Typographic minus signs, as on matplotlib's tick labels."""
    return text.replace("-", "\u2212")


def _degrees_axis(ax: Axes, label: str) -> None:
    sec = ax.secondary_yaxis("right", functions=(np.degrees, np.radians))
    sec.set_ylabel(label)


def _mark_strokes(ax: Axes, xs: Sequence[float], label: str = "stroke limits") -> None:
    for i, x in enumerate(sorted(set(np.round(np.asarray(xs, dtype=float) * MM, 9)))):
        ax.axvline(x, **_STROKE, label=label if i == 0 else "_nolegend_", gid="stroke_limit")


#: The paper's names of the cylinders (Figs. 4(b), 6, 7).
_PIN_NAMES = {"steer_right": "BC", "steer_left": "AD", "rear_pitch": "EF", "front_pitch": "CD"}
_KIND_NAMES = {"min_length": "fully retracted", "max_length": "fully extended", "dead_centre": "at a dead centre"}


def _mark_range_ends(
    ax: Axes, r: JointRange, symbol: str, paper: tuple[Optional[float], Optional[float]], side: tuple[str, str]
) -> None:
    """Dotted lines at the computed range ends (lo, hi), annotated on the given side ("left"/"right") with
    the value, the paper's value and the stroke limit that sets the end."""
    for i, (value, p, limit, where) in enumerate(zip((r.lo, r.hi), paper, (r.lo_limit, r.hi_limit), side)):
        ax.axhline(value, **_END, label="range ends (computed)" if i == 0 else "_nolegend_", gid="range_end")
        text = f"{symbol} = {value:+.4f} rad"
        if p is not None:
            text += f" (paper {p:+.2f})"
        text += f", {_PIN_NAMES[limit.cylinder.name]} {_KIND_NAMES[limit.kind.name]}"
        x, ha = (0.015, "left") if where == "left" else (0.985, "right")
        above = value > 0
        ax.annotate(
            _minus(text),
            (x, value),
            xycoords=("axes fraction", "data"),
            ha=ha,
            va="bottom" if above else "top",
            fontsize=8,
            color="0.15",
            xytext=(0, 2 if above else -2),
            textcoords="offset points",
            gid="range_end_label",
        )


def _mark_target(ax: Axes, target: Optional[tuple[float, float]], symbol: str) -> None:
    """Dashed lines at the target range ends (lo, hi) [rad], if any, in the legend as one entry."""
    if target is None:
        return
    label = _minus(f"target {symbol} = ({target[0]:+.3f}, {target[1]:+.3f}) rad")
    for i, value in enumerate(target):
        ax.axhline(value, **_TARGET_LINE, gid="target", label=label if i == 0 else "_nolegend_")


def _inset(
    ax: Axes,
    bounds: tuple[float, float, float, float],
    x: np.ndarray,
    y: np.ndarray,
    xlabel: str,
    ylabel: str,
    color: str,
    gid: str,
) -> Axes:
    inset = ax.inset_axes(bounds)
    inset.plot(x, y, color=color, lw=1.2, gid=gid)
    inset.axhline(0, color="0.6", lw=0.6)
    inset.set_xlabel(xlabel, fontsize=7, labelpad=1)
    inset.set_ylabel(ylabel, fontsize=7, labelpad=1)
    inset.tick_params(labelsize=7, pad=1.5)
    inset.locator_params(nbins=4)
    inset.grid(True, lw=0.4, alpha=0.6)
    return inset


@_shared_doc
def fig08_steer(
    m: Optional[Mechanism] = None,
    *,
    n: int = 201,
    ax: Optional[Axes] = None,
    targets: Any = None,
    paper: Optional[bool] = None,
) -> Figure:
    """Fig. 8 of the paper, "Relationship between Steer Angle and Length Variation of Steer Cylinder".

    The steer angle φ [rad] against the elongation Δl_BC = l_BC − l_BC(0) of the right cylinder BC and
    the shortening Δl_AD = l_AD(0) − l_AD of the left cylinder AD [mm], over the computed steer range
    (data: :func:`fig08_data`). Dashed: the stroke limits (both cylinders are at mid-stroke at φ = 0, so
    BC's and AD's limits coincide); dotted: the range ends, each reached with a cylinder fully retracted;
    a wide purple band behind: the target (``gid="target"``); dash-dotted: the paper's "more than 0.4 rad"
    (``gid="paper"``, by default for the reference design only). The inset shows Δl_BC − Δl_AD [µm], the paper's
    point (5): the two differ, by a few tens of micrometres in this design, and agree to first order
    for small φ (point (1)).

    {drawing}
    """
    d = fig08_data(m, n)
    target = _targets(targets).get("steer")
    show_paper = _shown(_reference(m), paper)
    fig, ax = _curve_axes(
        ax, d.elongation, d.phi, "elongation", r"elongation $\Delta l_{BC} = l_{BC} - l_{BC}(0)$ (BC, right)"
    )
    ax.plot(
        d.shortening * MM,
        d.phi,
        **_CURVE2,
        gid="shortening",
        label=r"shortening $\Delta l_{AD} = l_{AD}(0) - l_{AD}$ (AD, left)",
    )
    _mark_strokes(ax, d.elongation_stroke + d.shortening_stroke)
    _mark_range_ends(ax, d.steer_range, r"$\varphi$", (None, None), ("right", "left"))
    _mark_target(ax, target, r"$\varphi$")
    if show_paper:
        text = rf"paper: $|\varphi|_{{\mathrm{{max}}}} > {PAPER_MIN_STEER:.1f}$ rad"
        for i, s in enumerate((-1, 1)):
            ax.axhline(s * PAPER_MIN_STEER, **_PAPER_LINE, gid="paper", label=text if i == 0 else "_nolegend_")
    ax.plot([0], [0], "k+", ms=8, label="_nolegend_", gid="origin")
    half = max(abs(x) for x in d.elongation_stroke + d.shortening_stroke) * MM
    top = 1.25 * max(d.steer_range.hi, -d.steer_range.lo, *(abs(t) for t in target or ()))
    _finish_axes(
        ax,
        ("length change of the steer cylinders [mm]", r"steer angle $\varphi$"),
        "Fig. 8  Steer angle against length change of the steer cylinders",
        ((-1.12 * half, 1.12 * half), (-top, top)),
        ("lower right", (0.985, 0.17)),
        (
            (0.19, 0.56, 0.27, 0.22),
            d.phi,
            d.difference() * 1e6,
            r"$\varphi$ [rad]",
            r"$\Delta l_{BC} - \Delta l_{AD}$ [µm]",
            "k",
            "difference",
        ),
    )
    return fig


# ------------------------------------------------------------------------------------------ Figs. 9, 10


class PitchCurve(NamedTuple):
    """Figs. 9 and 10: a pitch angle against its cylinder's length change (SI units)."""

    joint: str  #: "rear_pitch" or "front_pitch" (a field of JointRanges)
    theta: np.ndarray  #: pitch angle [rad], n samples across the range, ends included
    elongation: np.ndarray  #: Δl = l(θ) − l(0) [m] (the paper's Δl_EF, Δl_CD)
    moment_arm: np.ndarray  #: dl/dθ at each θ [m]
    pitch_range: JointRange  #: the computed range and what limits each end
    paper_range: tuple[Optional[float], Optional[float]]  #: the range the paper states [rad] (None: not stated)
    stroke: tuple[float, float]  #: Δl at the cylinder's (min, max) length [m]

    def slope_variation(self) -> float:
        """max ``|dθ/dΔl|`` / min ``|dθ/dΔl|`` − 1 over the range: 0 for a linear relation."""
        arm = np.abs(self.moment_arm)
        return float(arm.max() / arm.min() - 1.0)

    def nonlinearity(self) -> float:
        """The largest ``|θ − straight line through the range ends|`` [rad] (:func:`chord_deviation`)."""
        return float(np.abs(chord_deviation(self.elongation, self.theta)).max())


def _pitch_data(m: Optional[Mechanism], joint: str, cylinder: Cylinder, n: int) -> PitchCurve:
    m = _reference(m)
    n = _check_n(n)
    r = getattr(m.joint_ranges(), joint)
    theta = np.linspace(r.lo, r.hi, n)
    link = m.linkage(cylinder)
    l0 = link.neutral_length()
    p = _PAPER[joint]
    return PitchCurve(
        joint=joint,
        theta=theta,
        elongation=np.asarray(link.length(theta), dtype=float) - l0,
        moment_arm=np.asarray(link.moment_arm(theta), dtype=float),
        pitch_range=r,
        paper_range=(p.lo, p.hi),
        stroke=(m.cylinder.min_length - l0, m.cylinder.max_length - l0),
    )


@_shared_doc
def fig09_data(m: Optional[Mechanism] = None, n: int = 201) -> PitchCurve:
    """The data of Fig. 9: the rear pitch angle θr against the elongation Δl_EF = l_EF − l_EF(0).

    The paper, section 5: "Fig. 9 and Fig. 10 sugest that: (1) the relationsip between the pitch angle
    and the lenthen variation of pitch cylinders is nonlinear; (2) the range of the rear pitch angle is
    (−0.22, 0.27) rad". Lengths from eqs. (18)-(22); θr > 0 turns the front unit down and shortens EF.

    {pitch_data}
    """
    return _pitch_data(m, "rear_pitch", Cylinder.rear_pitch, n)


@_shared_doc
def fig10_data(m: Optional[Mechanism] = None, n: int = 201) -> PitchCurve:
    """The data of Fig. 10: the front pitch angle θf against the elongation Δl_CD = l_CD − l_CD(0).

    The paper, section 5: "(1) the relationsip between the pitch angle and the lenthen variation of pitch
    cylinders is nonlinear; ... (3) the range of the front pitch angle is (−0.45, 0.5) rad". Lengths from
    eq. (25); θf > 0 turns the front unit down and shortens CD (docs/errata.md, front pitch convention).

    {pitch_data}
    """
    return _pitch_data(m, "front_pitch", Cylinder.front_pitch, n)


def _pitch_figure(
    m: Optional[Mechanism],
    d: PitchCurve,
    ax: Optional[Axes],
    symbol: str,
    cylinder: str,
    title: str,
    targets: Any,
    paper: Optional[bool],
) -> Figure:
    target = _targets(targets).get(d.joint)
    show_paper = _shown(_reference(m), paper)
    fig, ax = _curve_axes(
        ax,
        d.elongation,
        d.theta,
        "curve",
        rf"${symbol}$ against $\Delta l_{{{cylinder}}} = l_{{{cylinder}}} - l_{{{cylinder}}}(0)$",
    )
    name = d.joint.replace("_", " ")
    ax.plot(
        d.elongation[[0, -1]] * MM,
        d.theta[[0, -1]],
        color="C1",
        lw=1.0,
        ls=(0, (4, 2)),
        gid="chord",
        label="straight line through the range ends",
    )
    ax.plot(
        d.elongation[[0, -1]] * MM, d.theta[[0, -1]], "o", color="C0", ms=5, gid="range_end_points", label="_nolegend_"
    )
    _mark_strokes(ax, d.stroke)
    _mark_range_ends(ax, d.pitch_range, f"${symbol}$", d.paper_range if show_paper else (None, None), ("left", "right"))
    _mark_target(ax, target, f"${symbol}$")
    xs = np.array(d.stroke) * MM
    # each stroke limit labelled on its outer side, in the margin left by the x limits
    for x, text, ha, dx in zip(
        xs, (f"{cylinder} fully retracted", f"{cylinder} fully extended"), ("right", "left"), (-2, 2)
    ):
        ax.annotate(
            text,
            (x, 0.5),
            xycoords=("data", "axes fraction"),
            rotation=90,
            ha=ha,
            va="center",
            fontsize=7,
            color="0.35",
            xytext=(dx, 0),
            textcoords="offset points",
            gid="stroke_label",
        )
    ends = (*d.pitch_range, *(target or ()))  # the y limits hold the range and the target
    lo, hi = min(ends), max(ends)
    span = hi - lo
    pad = 0.08 * (xs[1] - xs[0])
    _finish_axes(
        ax,
        (rf"length change $\Delta l_{{{cylinder}}}$ of the {name} cylinder [mm]", rf"{name} angle ${symbol}$"),
        title,
        ((xs[0] - pad, xs[1] + pad), (lo - 0.22 * span, hi + 0.22 * span)),
        ("lower left", (0.11, 0.17)),
        (
            (0.56, 0.54, 0.3, 0.22),
            d.elongation * MM,
            chord_deviation(d.elongation, d.theta) * 1e3,
            rf"$\Delta l_{{{cylinder}}}$ [mm]",
            f"${symbol}$ − line [mrad]",
            "C1",
            "deviation",
        ),
    )
    return fig


@_shared_doc
def fig09_rear_pitch(
    m: Optional[Mechanism] = None,
    *,
    n: int = 201,
    ax: Optional[Axes] = None,
    targets: Any = None,
    paper: Optional[bool] = None,
) -> Figure:
    """Fig. 9 of the paper, "Relationship between Rear Pitch Angle and Length Variation of Rear Pitch Cylinder".

    θr [rad] against Δl_EF [mm] (data: :func:`fig09_data`). Dashed: the stroke limits; dotted: the range
    ends, annotated with the computed value, the paper's (−0.22, 0.27) rad (by default for the reference
    design only) and the stroke limit that sets each; a wide purple band: the target (``gid="target"``); thin
    dashed: the straight line through the range ends. The inset shows θr minus that line
    [mrad], the curvature the paper calls nonlinear.

    {drawing}
    """
    return _pitch_figure(
        m,
        fig09_data(m, n),
        ax,
        r"\theta_r",
        "EF",
        "Fig. 9  Rear pitch angle against length change of the rear pitch cylinder",
        targets,
        paper,
    )


@_shared_doc
def fig10_front_pitch(
    m: Optional[Mechanism] = None,
    *,
    n: int = 201,
    ax: Optional[Axes] = None,
    targets: Any = None,
    paper: Optional[bool] = None,
) -> Figure:
    """Fig. 10 of the paper, "Relationship between Front Pitch Angle and Length Variation of Front Pitch Cylinder".

    θf [rad] against Δl_CD [mm] (data: :func:`fig10_data`), marked as in :func:`fig09_rear_pitch`, with the
    paper's range (−0.45, 0.5) rad (by default for the reference design only).

    {drawing}
    """
    return _pitch_figure(
        m,
        fig10_data(m, n),
        ax,
        r"\theta_f",
        "CD",
        "Fig. 10  Front pitch angle against length change of the front pitch cylinder",
        targets,
        paper,
    )


# -------------------------------------------------------------------------------------------- Fig. 11


@_shared_doc
def angles_below_horizontal(points: np.ndarray, vertex: Sequence[float] = (0.0, 0.0, 0.0)) -> np.ndarray:
    """The angle of each point below the rear unit's horizontal plane, seen from ``vertex`` [rad].

    For p − vertex = (dx, dy, dz) in the rear frame 1, the angle is atan2(−dz, √(dx² + dy²)): positive
    below the x1–y1 plane through the vertex, negative above. For a point with y = 0 it is the angle below
    the x-axis in the left view (Fig. 11(d)); for a steered point it is still the angle below the
    horizontal, not its projection.

    Parameters
    ----------
    points : array_like of float, shape (..., 3)
        Points in the rear frame 1 [m].
    vertex : array_like of float, shape (3,), default (0, 0, 0)
        The point they are seen from [m]; the default is O1, the rear unit's centre.

    Returns
    -------
    numpy.ndarray of float64, shape (...)
        The angle of each point [rad].

    {array_raises}.
    """
    p = _real_array("points", points, "(..., 3)", lambda s: len(s) >= 1 and s[-1] == 3)
    d = p - _real_array("vertex", vertex, "(3,)", lambda s: s == (3,))
    return np.arctan2(-d[..., 2], np.hypot(d[..., 0], d[..., 1]))


class Fig11Data(NamedTuple):
    """Fig. 11: the workspace of O5, the front unit's centre, in the rear frame 1 (SI units).

    ``depression`` and ``elevation`` are seen from O1, the rear unit's centre; :meth:`angles` gives them
    from any vertex (see :func:`fig11_data`).
    """

    points: np.ndarray  #: (N, 3) O5 in the rear frame [m]
    joints: np.ndarray  #: (N, 4) the joint angles of each point [rad]: theta_r, phi, psi, theta_f
    shape: tuple[int, int, int, int]  #: (n_rear, n_steer, n_roll, n_front): ``points.reshape(*shape, 3)``
    axes: dict[str, np.ndarray]  #: the samples of each joint [rad], keys theta_r, phi, psi, theta_f
    rear_pitch_axis: np.ndarray  #: (3,) where the rear pitch axis crosses the x1-axis, (l1, 0, 0) [m]
    depression: float  #: the largest angle of O5 below the rear unit's horizontal plane, from O1 [rad]
    elevation: float  #: the largest angle of O5 above it, from O1 [rad]

    def angles(self, vertex: Sequence[float] = (0.0, 0.0, 0.0)) -> tuple[float, float]:
        """The largest angles of a point below, and above, the horizontal plane through ``vertex``.

        Parameters
        ----------
        vertex : array_like of float, shape (3,), default (0, 0, 0)
            The point they are seen from [m], O1 by default (:func:`angles_below_horizontal`).

        Returns
        -------
        (float, float)
            (depression, elevation) [rad].
        """
        a = angles_below_horizontal(self.points, vertex)
        return float(a.max()), float(-a.min())

    def extreme_points(self, vertex: Sequence[float] = (0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
        """The points that set the depression and the elevation seen from ``vertex``.

        Parameters
        ----------
        vertex : array_like of float, shape (3,), default (0, 0, 0)
            As in :meth:`angles`.

        Returns
        -------
        (numpy.ndarray, numpy.ndarray)
            The lowest and the highest point, each (3,) [m].
        """
        a = angles_below_horizontal(self.points, vertex)
        return self.points[int(np.argmax(a))], self.points[int(np.argmin(a))]


@_shared_doc
def fig11_data(
    m: Optional[Mechanism] = None,
    *,
    n_steer: int = FIG11_SAMPLES["n_steer"],
    n_rear: int = FIG11_SAMPLES["n_rear"],
    n_front: int = FIG11_SAMPLES["n_front"],
    n_roll: int = 1,
    by: str = "cylinder",
) -> Fig11Data:
    """The data of Fig. 11: O5 over a grid of the joints, from ``Mechanism.workspace`` (eq. (6)).

    The paper, section 5: the rear unit is fixed at the world origin with pose (0, 0, 0, 0, 0, 0), so the
    world frame is the rear frame 1, and "(1) the workspace is a part of the arched surface, but with
    some varying thinkness; (2) the workspace is symmetrical about the plane y = 0; (3) the depression
    angle of the vehicle is bigger than elevation angle."

    Depression and elevation, defined from the points: the largest angle of O5 below (depression) and
    above (elevation) the rear unit's horizontal x1-y1 plane, seen from O1, the rear unit's centre
    (:func:`angles_below_horizontal`). O1 is the vertex because the paper's Fig. 11 is drawn in the frame
    of O1 (at the world origin): the angles are those of the line joining the two units' centres,
    read in the left view (d) as the slope of the line from the origin to the lowest and highest points,
    and they need no knowledge of the mechanism beyond the frame. Seen from the rear pitch axis
    (``rear_pitch_axis``, the hinge about which the whole front assembly pitches) both angles are larger
    and their order is the same. Either way the order follows from the ranges: θr + θf, the front unit's
    pitch, reaches 0.27 + 0.50 rad down but 0.22 + 0.45 rad up.

    Parameters
    ----------
    {m}
    n_steer, n_rear, n_front : int, default FIG11_SAMPLES
        Samples of the actuated φ, θr, θf across their ranges, ends included (``Mechanism.workspace``).
    n_roll : int, default 1
        Samples of the passive roll ψ across the roll limits; 1 for ψ = 0 alone, as the paper derives only
        the actuated angles and gives no roll stops (the ±0.5 rad of the reference design are an
        assumption). Roll turns O5 about the front roll axis: it widens the workspace sideways and never
        lowers or raises O5 beyond the ψ = 0 extremes.
    by : str, default 'cylinder'
        'cylinder' spreads each cylinder's length evenly across its stroke, as the paper sweeps the
        cylinders; 'angle' spreads the angles evenly.

    Returns
    -------
    Fig11Data
        The points [m], their joint angles [rad], the grid, the depression and the elevation [rad].

    Raises
    ------
    TypeError, ValueError, WorkspaceTooLargeError
        As ``Mechanism.workspace``; TypeError also for `m` not a Mechanism or None.
    """
    m = _reference(m)
    ws = m.workspace(n_steer, n_rear, n_front, n_roll=n_roll, by=by, joints=True)
    points = np.asarray(ws.points, dtype=float)
    below = angles_below_horizontal(points)
    return Fig11Data(
        points=points,
        joints=np.asarray(ws.joints, dtype=float),
        shape=ws.shape,
        axes={k: np.asarray(v, dtype=float) for k, v in ws.axes.items()},
        rear_pitch_axis=np.array([m.chain.l1, 0.0, 0.0]),
        depression=float(below.max()),
        elevation=float(-below.min()),
    )


def _scatter(
    ax: Axes, x: np.ndarray, y: np.ndarray, c: np.ndarray, norm: matplotlib.colors.Normalize, *z: np.ndarray
) -> Any:
    kwargs: dict[str, Any] = dict(c=c, s=1.5, linewidths=0, cmap="viridis", norm=norm, rasterized=True, gid="workspace")
    return ax.scatter(x, y, *z, **kwargs)


@_shared_doc
def fig11_workspace(m: Optional[Mechanism] = None, *, fig: Optional[Figure] = None, **grid: Any) -> Figure:
    """Fig. 11 of the paper, "Workspace of Front Unit Relative to Rear Unit": O5 in the rear frame [m].

    From :func:`fig11_data`, as (a) 3-D, (b) the top view (x-y plane), (c) the front view along the x-axis
    (y-z plane, +y to the right as seen from ahead) and (d) the left view along the y-axis (x-z plane,
    drawn with x to the right), coloured by height z. Views (b)-(d) are to scale. The dash-dotted lines in
    (b) and (c) mark the symmetry plane y = 0; (d) marks O1, the rear pitch axis and the lines from O1 to
    the points of largest depression and elevation, with their angles. The points are rasterised in vector
    output, the axes and text are not. The default sample counts (:data:`FIG11_SAMPLES`) draw in about a
    second.

    Parameters
    ----------
    {m}
    {fig}
    \\*\\*grid
        The keyword arguments of :func:`fig11_data` after `m`: the grid.

    {figure}

    Raises
    ------
    TypeError, ValueError, WorkspaceTooLargeError
        As :func:`fig11_data`.
    """
    d = fig11_data(m, **grid)
    if fig is None:
        fig = new_figure(11.0, 9.0)
        # room for the 3-D axes' labels, which the layout does not see
        new: Any = fig  # the branches are for different matplotlib versions: typed for neither
        if hasattr(new, "get_layout_engine"):
            new.get_layout_engine().set(hspace=0.08)
        else:  # pragma: no cover - matplotlib < 3.6
            new.set_constrained_layout_pads(hspace=0.08)
    x, y, z = d.points.T
    norm = matplotlib.colors.Normalize(vmin=z.min(), vmax=z.max())
    ax3 = fig.add_subplot(2, 2, 1, projection="3d")
    top = fig.add_subplot(2, 2, 2)
    front = fig.add_subplot(2, 2, 3)
    left = fig.add_subplot(2, 2, 4)

    sc = _scatter(ax3, x, y, z, norm, z)
    ax3.set_xlabel("x [m]")
    ax3.set_ylabel("y [m]")
    ax3.set_zlabel("z [m]")
    ax3.set_box_aspect(np.ptp(d.points, axis=0))  # to scale
    ax3.view_init(elev=14, azim=-55)
    ax3.set_xticks(np.round(np.linspace(x.min(), x.max(), 3)[[0, 2]], 1))  # x spans only ~0.3 m
    for axis in (ax3.yaxis, ax3.zaxis):
        axis.set_major_locator(matplotlib.ticker.MaxNLocator(4))
    ax3.tick_params(labelsize=8, pad=1)
    ax3.zaxis.labelpad = 9
    ax3.set_title("(a) workspace of O5", fontsize=10)

    _scatter(top, x, y, z, norm)
    top.set(xlabel="x [m]", ylabel="y [m]")
    top.set_title("(b) top view", fontsize=10)
    _scatter(front, y, z, z, norm)
    front.set(xlabel="y [m]", ylabel="z [m]")
    front.set_title("(c) front view (along the x-axis)", fontsize=10)
    top.axhline(0, color="C3", ls="-.", lw=1.0, gid="symmetry")
    front.axvline(0, color="C3", ls="-.", lw=1.0, gid="symmetry")
    for ax in (top, front):
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, lw=0.4, alpha=0.5)
    top.legend(handles=top.lines, labels=["symmetry plane y = 0"], loc="upper left", fontsize=8)

    _scatter(left, x, z, z, norm)
    low, high = d.extreme_points()
    left.plot([0.0], [0.0], "ko", ms=5, gid="O1")
    left.annotate("O$_1$", (0.0, 0.0), xytext=(4, 4), textcoords="offset points", fontsize=9)
    left.plot([d.rear_pitch_axis[0]], [0.0], "k^", ms=5, gid="rear_pitch_axis", label="rear pitch axis")
    for p, angle, name, color in ((low, d.depression, "depression", "C3"), (high, d.elevation, "elevation", "C1")):
        left.plot([0.0, p[0]], [0.0, p[2]], color=color, lw=1.2, gid=name, label=f"{name} from O$_1$: {angle:.3f} rad")
    left.axhline(0, color="0.5", lw=0.7, ls="--", gid="horizontal")
    left.set(xlabel="x [m]", ylabel="z [m]")
    left.set_title("(d) left view (along the y-axis)", fontsize=10)
    left.set_aspect("equal", adjustable="datalim")
    left.grid(True, lw=0.4, alpha=0.5)
    left.legend(loc="upper left", fontsize=8)
    fig.colorbar(sc, ax=[top, left], label="height z of O5 [m]", shrink=0.6, aspect=30)
    fig.suptitle("Fig. 11  Workspace of the front unit relative to the rear unit (O5 in the rear frame)", fontsize=11)
    return fig


# --------------------------------------------------------------------- drawings of the mechanism (issue 10)

#: The colormap of the stroke margins: red at a stroke end, green at mid-stroke.
MARGIN_CMAP = "RdYlGn"
#: The cylinders of :func:`asmkin.mechanism_pins`: its field, the pins' letters, the field of
#: ``CylinderLengths`` (and of ``stroke_margins``) that gives the length.
_CYLINDERS = (
    ("steer_right", "BC", "steer_right"),
    ("steer_left", "AD", "steer_left"),
    ("rear_pitch_right", "EF", "rear_pitch"),
    ("rear_pitch_left", "EF", "rear_pitch"),
    ("front_pitch", "CD", "front_pitch"),
)
#: The units' width and height as fractions of their half length l (l1, l4). The paper draws cuboids of
#: length 2·l1 and 2·l4 (section 3) and gives no width or height; these make the reference units
#: 1.5 m × 0.5 m × 0.375 m, with every pin of the articulation within their height.
UNIT_WIDTH, UNIT_HEIGHT = 2.0 / 3.0, 0.5
_SIGNS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
_BOX_EDGES = [(i, j) for i in range(8) for j in range(i + 1, 8) if bin(i ^ j).count("1") == 1]


def _margin_norm(m: Mechanism) -> Any:
    """Margins [mm] from 0 (a stroke end, red) to half the stroke (mid-stroke, green)."""
    return matplotlib.colors.Normalize(0.0, m.cylinder.stroke / 2 * MM)


def _unit_corners(m: Mechanism, T: np.ndarray, stub: Optional[tuple[float, float]] = None) -> list[np.ndarray]:
    """The 8 corners (8, 3) of the rear unit (about O1, along frame 1) and the front unit (O5, frame 5); with
    `stub` (rear, front) [m], only the near end of each: its face at the articulation (at O2 and O4) and a
    box that long behind it. Corners 0-3 are the rear ends (-x), 4-7 the front ends (+x) of each box."""
    out = []
    for frame, l, near, depth in (
        (0, m.chain.l1, 1.0, None if stub is None else stub[0]),
        (4, m.chain.l4, -1.0, None if stub is None else stub[1]),
    ):
        length = l if depth is None else depth / 2
        centre = T[frame, :3, 3] + (near * (l - length)) * T[frame, :3, 0]
        half = np.array([length, UNIT_WIDTH * l / 2, UNIT_HEIGHT * l / 2])
        out.append(centre + (_SIGNS * half) @ T[frame, :3, :3].T)
    return out


def _stub_depths(m: Mechanism, T: np.ndarray, pins: Any) -> tuple[float, float]:
    """How much of each unit the articulation view draws behind its near face [m]: deep enough to hold every
    pin inside the unit (the rear pitch's E and F, the front pitch's C), and at least a fifth of its half
    length; a margin of a twentieth beyond the deepest pin."""
    points = np.concatenate([getattr(pins, n).reshape(len(T), -1, 3) for n, _, _ in _CYLINDERS], axis=1)
    depths = []
    for frame, l, near in ((0, m.chain.l1, 1.0), (4, m.chain.l4, -1.0)):
        face = T[:, frame, :3, 3] + near * l * T[:, frame, :3, 0]
        inward = -near * np.einsum("kpj,kj->kp", points - face[:, None, :], T[:, frame, :3, 0])
        depths.append(max(0.2 * l, float(inward.max()) + 0.05 * l))
    return depths[0], depths[1]


def _set_equal_limits(ax: Any, points: np.ndarray, pad: float = 0.03) -> None:
    """Limits about `points` (k, 3), unioned with those of earlier drawings in `ax`, widened by `pad` times
    the largest extent on every side; equal scales."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    before = getattr(ax, "_asmkin_extent", None)
    if before is not None:
        lo, hi = np.minimum(lo, before[0]), np.maximum(hi, before[1])
    ax._asmkin_extent = (lo, hi)
    pad *= float(np.max(hi - lo))
    ax.set(xlim=(lo[0] - pad, hi[0] + pad), ylim=(lo[1] - pad, hi[1] + pad), zlim=(lo[2] - pad, hi[2] + pad))
    ax.set_box_aspect(tuple(hi - lo + 2 * pad))


def _configurations(m: Mechanism, theta_r: Any, phi: Any, psi: Any, theta_f: Any, q: Any) -> np.ndarray:
    """The configurations to draw, (k, 4): the scalar angles, or q of shape (4,) or (k, 4)."""
    if q is None:
        for name, v in zip(("theta_r", "phi", "psi", "theta_f"), (theta_r, phi, psi, theta_f)):
            if np.ndim(v) != 0:
                raise ValueError(
                    f"{name}: expected a scalar (several configurations are q, (k, 4)), got shape {np.shape(v)}"
                )
        q = [0.0 if v is None else v for v in (theta_r, phi, psi, theta_f)]
        m.frames(*q)  # the Mechanism checks and names each angle (dtype, finite, range)
    elif any(v is not None for v in (theta_r, phi, psi, theta_f)):
        mechanism_pins(m, theta_r, phi, psi, theta_f, q=q)  # raises the TypeError naming both
    ok = lambda s: s == (4,) or (len(s) == 2 and s[0] >= 1 and s[1] == 4)  # noqa: E731
    return _real_array("q", q, "(4,) or (k, 4) of (theta_r, phi, psi, theta_f), k >= 1", ok).reshape(-1, 4)


def _axes3d(given: Optional[Axes]) -> Any:
    """`given` if it is 3-D (ValueError otherwise), or new 3-D axes in a new bare Figure."""
    ax: Any = given
    if ax is None:
        # The axes overfill the figure but a strip for the colorbar: a 3-D box leaves wide margins of its
        # own, and zooming it instead (set_box_aspect's zoom) clips artists near its edges.
        fig = new_figure(11, 5.2, layout=None)
        ax = fig.add_axes((-0.05, -0.12, 0.97, 1.22), projection="3d", gid="asmkin:own_figure")
        ax.view_init(elev=24, azim=-62)
        fig.add_axes((0.9, 0.18, 0.015, 0.64), gid="colorbar_slot")
    elif getattr(ax, "name", "") != "3d":
        raise ValueError(f"ax: expected 3-D axes (projection='3d'), got {getattr(ax, 'name', type(ax).__name__)!r}")
    return ax


def _polyline(ax: Any, segments: list[np.ndarray], **style: Any) -> None:
    """Segments (2, 3) as one 3-D line, broken by NaN rows: one artist whose get_data_3d gives them all."""
    gap = np.full((1, 3), np.nan)
    ax.plot(*np.concatenate([part for seg in segments for part in (seg, gap)]).T, **style)


def _margin_colorbar(m: Mechanism, ax: Any) -> None:
    """One colorbar of the stroke margins per figure, however many drawings it overlays."""
    fig = ax.get_figure()
    if any(a.get_gid() == "colorbar:stroke_margin" for a in fig.axes):
        return
    sm = matplotlib.cm.ScalarMappable(norm=_margin_norm(m), cmap=MARGIN_CMAP)
    slot = [a for a in fig.axes if a.get_gid() == "colorbar_slot"]
    where = {"cax": slot[0]} if slot else {"ax": ax, "shrink": 0.55, "pad": 0.02}
    cb = fig.colorbar(sm, **where, label="stroke margin min(l − l_min, l_max − l) [mm]")
    cb.ax.set_gid("colorbar:stroke_margin")


@_shared_doc
def draw_mechanism(
    m: Mechanism,
    theta_r: Any = None,
    phi: Any = None,
    psi: Any = None,
    theta_f: Any = None,
    *,
    q: Any = None,
    ax: Optional[Axes] = None,
    labels: bool = True,
    alpha: float = 1.0,
    view: str = "vehicle",
    title: Optional[str] = None,
) -> Axes:
    """A 3-D drawing of the mechanism at one or several configurations, in frame 1 (the rear unit) [m].

    It shows the rear and front units (cuboids of length 2·l1 about O1 and 2·l4 about O5, section 3; their
    width and height, which the paper does not give, are ``UNIT_WIDTH`` and ``UNIT_HEIGHT`` times l1 or
    l4), the blocks between them (O2-O3 and O3-O4), the four joint axes (labelled θr, φ, ψ, θf), the frames
    O1 … O5 (x, y, z triads in red, green, blue), and every cylinder pin to pin (:func:`asmkin.mechanism_pins`)
    with the links that carry its pins, coloured by its stroke margin (:func:`asmkin.stroke_margins`,
    colormap ``MARGIN_CMAP``: red at a stroke end) and labelled with its length in mm. Every artist has a
    gid: ``unit:rear``, ``unit:front``, ``block:O2-O3``, ``block:O3-O4``, ``axis:rear_pitch``,
    ``axis:steer``, ``axis:roll``, ``axis:front_pitch``, ``frame:O1`` … ``frame:O5``, ``cylinder:<name>``,
    ``length:<name>`` (its label), ``link:<name>``; with several configurations each gid ends in ``@i``,
    the row of `q`. Calling again with the same `ax` overlays another drawing.

    The view ``"vehicle"`` frames both units whole; ``"articulation"`` frames the pins and the frames
    O2 … O4 (the 0.45 m between the units of the reference design), draws only the near end of each unit
    (its face at O2 or O4 and a stub deep enough to hold the pins inside it), leaves out the frames O1
    and O5, and letters every pin.

    Parameters
    ----------
    m : Mechanism
        The mechanism.
    theta_r, phi, psi, theta_f : float or None, default None
        Joint angles θr, φ, ψ, θf [rad]; None for 0 (neutral).
    q : array_like of float, shape (4,) or (k, 4), optional
        Instead of the angles: k configurations (θr, φ, ψ, θf) [rad], overlaid with an opacity growing
        from alpha/4 (row 0) to `alpha` (the last row), which alone is labelled.
    {ax} Or 3-D axes to draw into, which may hold earlier drawings.
    labels : bool, default True
        Whether to write the lengths, the joint symbols and the frame names.
    alpha : float, default 1.0
        The opacity of the drawing (of its last configuration), from 0 to 1.
    view : {{"vehicle", "articulation"}}, default "vehicle"
        What the axes frame: the whole vehicle, or the articulation between the units' near ends.
    title : str or None, default None
        The title (of the figure, when the function makes it; else of `ax`, if it has none yet); None for
        one that names the view and the colouring.

    Returns
    -------
    matplotlib.axes.Axes
        The 3-D axes drawn into, with equal scales on x, y and z.

    Raises
    ------
    TypeError
        `m` not a Mechanism; both `q` and an angle given; an angle or `q` of a dtype other than integer
        or float.
    ValueError
        `q` not of shape (4,) or (k, 4), an angle not a scalar; a value not finite, outside its joint range
        or the roll limits; `alpha` not within 0 … 1; `view` not one of the two; `ax` not 3-D.
    """
    m = _check_mechanism(m)
    if title is not None and not isinstance(title, str):
        raise TypeError(f"title: expected a str or None, got {type(title).__name__}")
    if not isinstance(alpha, (int, float)) or not 0.0 <= alpha <= 1.0:
        raise ValueError(f"alpha = {alpha!r}: must be a number from 0 to 1")
    view = _check_view(view)
    rows = _configurations(m, theta_r, phi, psi, theta_f, q)
    ax3 = _axes3d(ax)
    if not any(str(line.get_gid()).startswith("unit:") for line in ax3.lines):
        ax3._asmkin_extent = None  # new or cleared axes: the extent of this drawing alone
    extent = _draw(m, rows, ax3, labels, alpha, view, None, title)
    _set_equal_limits(ax3, extent, _PADS[view])
    _fit_into_figure(ax3)
    return ax3


#: The views of :func:`draw_mechanism` and the margin about what each frames (a fraction of the largest
#: extent): the articulation's labels reach further out of its smaller box.
_PADS = {"vehicle": 0.03, "articulation": 0.06}


def _check_view(view: Any) -> str:
    if not isinstance(view, str) or view not in _PADS:
        raise ValueError(f"view = {view!r}: must be one of {', '.join(map(repr, _PADS))}")
    return view


def _draw(
    m: Mechanism,
    rows: np.ndarray,
    ax3: Any,
    labels: bool,
    alpha: float,
    view: str,
    stub: Optional[tuple[float, float]],
    title: Optional[str],
) -> np.ndarray:
    """Draw the configurations `rows` (k, 4) into `ax3`; return the points (n, 3) [m] the limits must hold.
    In the articulation view the units are stubs `stub` deep (None: deep enough for these rows); `title`
    None for the default."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # type: ignore[import-untyped]

    pins = mechanism_pins(m, q=rows)
    T = m.frames(q=rows)
    margins = stroke_margins(m, q=rows)
    lengths = m.cylinder_lengths(q=rows)
    whole = view == "vehicle"
    if not whole and stub is None:
        stub = _stub_depths(m, T, pins)
    cmap, norm = matplotlib.colormaps[MARGIN_CMAP], _margin_norm(m)
    k = len(rows)
    for i in range(k):
        a = alpha * (0.25 + 0.75 * (i + 1) / k) if k > 1 else alpha
        tag = f"@{i}" if k > 1 else ""
        last = i == k - 1
        Ti = T[i]
        for name, corners, far in zip(("rear", "front"), _unit_corners(m, Ti, None if whole else stub), (0, 4)):
            # A stub is open at its far end: the unit goes on beyond the axes.
            edges = [(p, r) for p, r in _BOX_EDGES if whole or not (far <= p < far + 4 and far <= r < far + 4)]
            _polyline(ax3, [corners[[p, r]] for p, r in edges], color="0.3", lw=0.8, alpha=a, gid=f"unit:{name}{tag}")
            faces = [
                corners[[0, 1, 3, 2]],
                corners[[4, 5, 7, 6]],
                corners[[0, 1, 5, 4]],
                corners[[2, 3, 7, 6]],
                corners[[0, 2, 6, 4]],
                corners[[1, 3, 7, 5]],
            ]
            if not whole:
                faces = [faces[1 - far // 4]]  # the near face alone
            ax3.add_collection3d(
                Poly3DCollection(
                    faces, facecolors="0.75", alpha=(0.06 if whole else 0.12) * a, gid=f"unit_faces:{name}{tag}"
                )
            )
        O = Ti[:, :3, 3]
        for gid, (p, r) in (("block:O2-O3", (1, 2)), ("block:O3-O4", (2, 3))):
            ax3.plot(*O[[p, r]].T, color="0.25", lw=6, alpha=a, solid_capstyle="butt", gid=gid + tag)
        # The joint axes: rear pitch y of frame 2 at O2, steer z of frame 3 at O3, roll x and front pitch y of
        # frame 4 at O4 (eqs. (2)-(5)).
        half = 0.18 * m.chain.l1
        for joint, symbol, frame, column in (
            ("rear_pitch", r"$\theta_r$", 1, 1),
            ("steer", r"$\varphi$", 2, 2),
            ("roll", r"$\psi$", 3, 0),
            ("front_pitch", r"$\theta_f$", 3, 1),
        ):
            u = Ti[frame, :3, column]
            ends = np.array([O[frame] - half * u, O[frame] + half * u])
            ax3.plot(*ends.T, color="k", lw=1.2, ls="-.", alpha=a, gid=f"axis:{joint}{tag}")
            if labels and last:
                ax3.text(*(ends[1] + 0.02 * u), symbol, fontsize=11, alpha=a, gid=f"axis_label:{joint}")
        triad = 0.12 * m.chain.l1
        for j in range(5) if whole else range(1, 4):  # O1 and O5, at the units' centres, are out of the view
            for c, (direction, colour) in enumerate(zip("xyz", ("C3", "C2", "C0"))):
                ends = np.array([O[j], O[j] + triad * Ti[j, :3, c]])
                ax3.plot(*ends.T, color=colour, lw=1.5, alpha=a, gid=f"frame:O{j + 1}:{direction}{tag}")
            if labels and last:
                # Below the origin in the vehicle view; in the articulation view, where pins crowd the
                # origins, below and behind them, clear of the block O2-O4, of the pins ahead and of the tags beside.
                offset = np.array([0.0, 0.0, 0.03 if j in (0, 2, 4) else -0.06])
                if not whole:
                    # O3: behind the lower end of the steer axis, left of the right steer cylinder's tag.
                    offset = Ti[j, :3, :3] @ np.array([-0.12, 0.0, -0.2] if j == 2 else [-0.04, 0.0, -0.09])
                    offset *= m.chain.l1
                ax3.text(*(O[j] + offset), f"O$_{j + 1}$", fontsize=9, alpha=a, gid=f"frame_label:O{j + 1}")
        # The links that carry the pins: the steer's AB (body 2) and CD (body 3), the rear brackets (E on the
        # rear unit, F on its arm from O2), the front C on its bracket from O4, D on its arm from O4.
        pin = {name: getattr(pins, name)[i] for name, _, _ in _CYLINDERS}
        links = [
            np.array([pin["steer_right"][0], pin["steer_left"][0]]),
            np.array([pin["steer_right"][1], pin["steer_left"][1]]),
            np.array([O[2], (pin["steer_right"][1] + pin["steer_left"][1]) / 2]),
        ]
        for side in ("rear_pitch_right", "rear_pitch_left"):
            e, f = pin[side]
            links += [np.array([e, [e[0], e[1], 0.0]]), np.array([f, [O[1][0], f[1], O[1][2]]])]
        links += [np.array([pin["front_pitch"][0], O[3]]), np.array([pin["front_pitch"][1], O[3]])]
        _polyline(ax3, links, color="0.45", lw=1.3, alpha=a, gid=f"links{tag}")
        for name, letters, field in _CYLINDERS:
            ends = pin[name]
            margin = float(getattr(margins, field)[i]) * MM
            ax3.plot(
                *ends.T, color=cmap(norm(margin)), lw=4.5, alpha=a, solid_capstyle="round", gid=f"cylinder:{name}{tag}"
            )
            ax3.scatter(*ends.T, color="k", s=10, alpha=a, depthshade=False, gid=f"pins:{name}{tag}")
            if labels and last and name != "rear_pitch_left":  # the pair: one tag
                ax3.text(*_tag_position(name, ends, m, whole, Ti), letters, fontsize=8, ha="center", gid=f"tag:{name}")
            if labels and last and not whole:
                for where, letter in zip(_pin_label_positions(ends, m), letters):
                    ax3.text(
                        *where,
                        letter,
                        fontsize=8,
                        fontweight="bold",
                        ha="center",
                        va="center",
                        gid=f"pin_label:{name}:{letter}",
                    )
    if labels:
        # The lengths as a table of two rows under the title, one cell a cylinder in its margin's colour:
        # at the scale of the units, labels beside the cylinders would overlap, and in a column at the
        # side the table would hide the rear pitch cylinders of the articulation view.
        for j, (field, letters) in enumerate(
            (("steer_right", "BC"), ("steer_left", "AD"), ("rear_pitch", "EF ×2"), ("front_pitch", "CD"))
        ):
            margin = float(getattr(margins, field)[-1]) * MM
            length = float(getattr(lengths, field)[-1]) * MM
            ax3.text2D(
                0.02 + 0.36 * (j % 2),
                0.935 - 0.06 * (j // 2),
                f"{letters}  {field}: {length:.1f} mm  (margin {_fixed(margin)} mm)",
                transform=ax3.get_figure().transFigure if ax3.get_gid() == "asmkin:own_figure" else ax3.transAxes,
                fontsize=8.5,
                va="top",
                family="monospace",
                bbox={"boxstyle": "round,pad=0.25", "fc": cmap(norm(margin)), "ec": "0.4", "alpha": alpha},
                gid=f"length:{field}",
            )
    ax3.set(xlabel="x [m]", ylabel="y [m]", zlabel="z [m]")
    ax3.xaxis.labelpad = 16
    for axis in (ax3.yaxis, ax3.zaxis):
        axis.set_major_locator(matplotlib.ticker.MaxNLocator(3))
    ax3.tick_params(labelsize=8)
    if title is None:
        shown = "mechanism" if whole else "articulation"
        title = f"The {shown} in frame 1 (the rear unit); cylinders coloured by their stroke margin"
    if ax3.get_gid() == "asmkin:own_figure":
        ax3.get_figure().suptitle(title, fontsize=10, x=0.6, y=0.97)
    elif ax3.get_title() == "":
        ax3.set_title(title, fontsize=10)
    _margin_colorbar(m, ax3)
    return _extent(m, T, pins, stub)


def _extent(m: Mechanism, T: np.ndarray, pins: Any, stub: Optional[tuple[float, float]]) -> np.ndarray:
    """The points (n, 3) [m] that the limits must hold for the frames `T` (k, 5, 4, 4) and `pins` of k rows:
    the units' corners (their stubs' with `stub`) and the pins; in the articulation view (`stub` given)
    also the joint axes and the triads of O2 … O4, which reach out of the stubs."""
    points = [c for Ti in T for c in _unit_corners(m, Ti, stub)]
    points += [getattr(pins, n).reshape(-1, 3) for n, _, _ in _CYLINDERS]
    if stub is not None:
        half, triad = 0.18 * m.chain.l1, 0.12 * m.chain.l1  # as _draw draws them
        O = T[:, 1:4, None, :3, 3]
        directions = T[:, 1:4, :3, :3].swapaxes(-1, -2)  # row c: the frame's axis c
        points += [(O + s * half * directions).reshape(-1, 3) for s in (-1.0, 1.0)]
        points.append((O + triad * directions).reshape(-1, 3))
    return np.concatenate(points)


def _fixed(value: float, digits: int = 1) -> str:
    """`value` to `digits` decimals, a value that rounds to zero as 0.0, never -0.0 (a margin at a range
    end comes out a rounding error below zero); a real negative value keeps its sign."""
    return f"{round(value, digits) + 0.0:.{digits}f}"


def _fit_into_figure(ax3: Any) -> None:
    """Move and scale axes in a figure of their own until the 3-D box, its tick and axis labels and the
    labels in it fill the figure below the title and the length table and left of the colorbar: the axes' own rectangle is far
    larger than the box it shows, so that ``constrained`` layout would leave wide margins, and a fixed
    rectangle cuts off the labels of some extents (of an overlay of the range ends)."""
    from matplotlib.transforms import Bbox
    from mpl_toolkits.mplot3d.art3d import Text3D

    if ax3.get_gid() != "asmkin:own_figure":
        return
    fig = ax3.get_figure()
    target = fig.transFigure.transform(np.array([[0.01, 0.02], [0.87, 0.81]]))  # under the table
    for _ in range(4):  # the box scales with the axes, the text does not: a few steps converge
        renderer = _drawn(fig)  # 3-D text knows where it is once drawn
        boxes = [axis.get_tightbbox(renderer) for axis in (ax3.xaxis, ax3.yaxis, ax3.zaxis)]
        boxes += [_text3d_extent(t, renderer) for t in ax3.texts if isinstance(t, Text3D) and t.get_visible()]
        content = Bbox.union([b for b in boxes if b is not None])
        (x0, y0), (x1, y1) = target
        scale = min((x1 - x0) / content.width, (y1 - y0) / content.height)
        if abs(scale - 1.0) < 0.02 and content.x0 >= x0 - 2 and content.y0 >= y0 - 2:
            break
        pos = ax3.get_position().transformed(fig.transFigure)
        centre = np.array([(pos.x0 + pos.x1) / 2, (pos.y0 + pos.y1) / 2])
        # The content scales about the axes' centre with them: put its centre at the target's.
        new_centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2]) - scale * (
            np.array([(content.x0 + content.x1) / 2, (content.y0 + content.y1) / 2]) - centre
        )
        w, h = scale * pos.width, scale * pos.height
        box = Bbox.from_bounds(new_centre[0] - w / 2, new_centre[1] - h / 2, w, h)
        ax3.set_position(box.transformed(fig.transFigure.inverted()))
    # The axes' rectangle overfills the figure on purpose: a tight crop must keep the figure as it is.
    fig.framed = True


def _text3d_extent(t: Any, renderer: Any) -> Any:
    """The window extent [px] of 3-D text as drawn. Its own get_window_extent places it at its x and y as
    2-D data (it projects its position only while it draws): that gives the box about the anchor, moved
    here to the anchor's projection."""
    from mpl_toolkits.mplot3d import proj3d  # type: ignore[import-untyped]

    ax = t.axes
    box = t.get_window_extent(renderer)
    x, y = t.get_position()
    z = t.get_position_3d()[2] if hasattr(t, "get_position_3d") else t._z  # get_position_3d: matplotlib >= 3.7
    px, py, _ = proj3d.proj_transform(x, y, z, ax.M)
    shift = ax.transData.transform((float(px), float(py))) - ax.transData.transform((x, y))
    return box.translated(*shift)


def _drawn(fig: Figure) -> Any:
    """Draw `fig` (on an Agg canvas if it has none that renders) and return the renderer, to measure with."""
    canvas: Any = fig.canvas
    if not hasattr(canvas, "get_renderer"):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        canvas = FigureCanvasAgg(fig)
    renderer = canvas.get_renderer()
    # Laid out but not rasterized, as Figure.draw_without_rendering does: the fit only measures.
    with renderer._draw_disabled():
        fig.draw(renderer)
    return renderer


def _tag_position(name: str, ends: np.ndarray, m: Mechanism, whole: bool, T: np.ndarray) -> np.ndarray:
    """Where a cylinder's letters go: beside its midpoint, the steer's out to their side, the pitches' above
    (in the articulation view, where the pins are lettered, the steer's further out and the front pitch's
    ahead). The offsets turn with the frame of the joint (frames `T` (5, 4, 4)): 3 for the steer, 2 for the
    rear pitch, 4 for the front pitch."""
    d = 0.12 * m.chain.l1
    offset = {
        "steer_right": (0.0, -d if whole else -1.4 * d, 0.0),
        "steer_left": (0.0, d if whole else 1.4 * d, 0.0),
        "rear_pitch_right": (-0.5 * d, -d, 0.5 * d),
        "front_pitch": (0.6 * d, 0.0, 0.9 * d) if whole else (0.8 * d, 0.0, 0.3 * d),
    }
    frame = {"steer_right": 2, "steer_left": 2, "rear_pitch_right": 1, "front_pitch": 3}[name]
    return ends.mean(axis=0) + T[frame, :3, :3] @ np.array(offset[name])


def _pin_label_positions(ends: np.ndarray, m: Mechanism) -> np.ndarray:
    """Where the letters of a cylinder's two pins `ends` (2, 3) go: beyond each end along the cylinder,
    and out to its side of the mechanism (y), clear of the cylinder's tag at its midpoint."""
    along = ends - ends.mean(axis=0)
    along /= np.linalg.norm(along, axis=1, keepdims=True)
    side = np.array([0.0, np.sign(ends[:, 1].mean()), 0.0])
    return ends + 0.05 * m.chain.l1 * (along + side)


#: What :func:`draw_linkage` draws of each linkage: the figure, the joint's angle symbol, the dimensions
#: (field, from-letter, to-letter, the offset of the arrow from the pins [mm], drawn at neutral), the pin
#: whose turn the angle's arc shows, the pins that move, the bodies' outlines by letters, label directions.
_LINKAGES: dict[str, dict[str, Any]] = {
    "steer": {
        "figure": "Fig. 4(b) steer",
        "symbol": r"\varphi",
        "plane": ("x", "y"),
        "dimensions": (
            ("ab", "a", "b", (-30, 0)),
            ("cd", "c", "d", (30, 0)),
            ("ge", "g", "e", (0, -20)),
            ("gf", "g", "f", (0, 12)),
        ),
        "angle_pin": "e",
        "label_dirs": {"g": (0.6, -0.8)},
        "moving": "cde",
        "outline": ("ab", "gf", "cd", "ge"),
    },
    "rear_pitch": {
        "figure": "Fig. 6 rear pitch",
        "symbol": r"\theta_r",
        "plane": ("x", "z"),
        "dimensions": (
            ("ab", "a", "b", (0, -15)),
            ("af", "a", "f", (-20, 0)),
            ("bc", "b", "c", (0, -32)),
            ("cd", "c", "d", (20, 0)),
            ("de", "d", "e", (0, 28)),
        ),
        "angle_pin": "f",
        "label_dirs": {},
        "moving": "f",
        "outline": ("ac", "cd", "de", "bf"),
    },
    "front_pitch": {
        "figure": "Fig. 7 front pitch",
        "symbol": r"\theta_f",
        "plane": ("x", "z"),
        "dimensions": (("ab", "a", "b", (0, -15)), ("bc", "b", "c", (15, 0)), ("ad", "a", "d", (-15, 0))),
        "angle_pin": "d",
        "label_dirs": {"c": (-1.0, 0.3)},
        "moving": "d",
        "outline": ("ab", "bc", "ad"),
    },
}


def _dimension(ax: Axes, p: np.ndarray, r: np.ndarray, offset: tuple[float, float], text: str, gid: str) -> None:
    """A dimension arrow from p to r [mm], moved by `offset` [mm] with extension lines, labelled `text`
    beyond it on the same side."""
    off = np.asarray(offset, dtype=float)
    ax.annotate(
        "",
        xy=r + off,
        xytext=p + off,
        arrowprops={"arrowstyle": "<|-|>", "color": "C4", "lw": 0.9, "shrinkA": 0, "shrinkB": 0},
        gid=gid,
    )
    for q in (p, r):
        ax.plot(*np.array([q, q + off * 1.15]).T, color="C4", lw=0.5, gid=gid + ":extension")
    horizontal = abs(off[0]) > abs(off[1])
    ha = ("right" if off[0] < 0 else "left") if horizontal else "center"
    va = "center" if horizontal else ("top" if off[1] < 0 else "bottom")
    ax.annotate(
        text,
        (p + r) / 2 + off,
        xytext=tuple(3 * np.sign(off)),
        textcoords="offset points",
        color="C4",
        fontsize=8.5,
        ha=ha,
        va=va,
        bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.85},
        gid=gid + ":label",
    )


@_shared_doc
def draw_linkage(m: Mechanism, cylinder: Cylinder, angle: float = 0.0, ax: Optional[Axes] = None) -> Axes:
    """The schematic of one cylinder's linkage, as in Figs. 4(b), 6 and 7, in the plane of its figure [mm].

    The pins at `angle` (:func:`asmkin.linkage_pins`) with the paper's letters; the dimensions of the
    geometry as arrows labelled by their field names and values (``ab = 127.0 mm``), drawn on the neutral
    position; the cylinder, coloured by its stroke margin and labelled with its length; the neutral
    position of the moving pins ghosted; the joint's angle as an arc about the pivot; the path of the
    moving pin over the joint range (solid) and beyond (dotted); and the two dead centres
    (``CylinderLinkage.min_length_angle`` and ``max_length_angle``), where the cylinder is shortest and
    longest and its moment arm vanishes. Gids: ``pin:a`` …, ``dimension:ab`` … (the label
    ``dimension:ab:label``), ``cylinder:<cylinder>``, ``length:<cylinder>``, ``neutral``, ``angle``,
    ``dead_centre:min``, ``dead_centre:max``, ``path``.

    Parameters
    ----------
    m : Mechanism
        The mechanism.
    cylinder : Cylinder
        The cylinder: ``steer_right`` (BC) or ``steer_left`` (AD) in Fig. 4(b), ``rear_pitch`` (EF, Fig. 6)
        or ``front_pitch`` (CD, Fig. 7).
    angle : float, default 0.0
        The angle of its joint [rad] (φ, θr or θf), within the joint range.
    {ax}

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn into, equal scales, in mm.

    Raises
    ------
    TypeError
        `m` not a Mechanism, `cylinder` not a Cylinder, `angle` of a dtype other than integer or float.
    ValueError
        `angle` not a scalar, not finite or outside its joint range.
    """
    m, cylinder = _check_mechanism(m), _check_cylinder(cylinder)
    if np.ndim(angle) != 0:
        raise ValueError(f"angle: expected a scalar, got shape {np.shape(angle)}")
    pins = linkage_pins(m, cylinder, angle)
    t = float(angle)
    neutral = linkage_pins(m, cylinder, 0.0)
    name = cylinder.name
    kind = "steer" if name.startswith("steer") else name
    spec = _LINKAGES[kind]
    geometry = getattr(m, kind)
    linkage = m.linkage(cylinder)
    joint = _JOINT[cylinder]
    if ax is None:
        ax = new_figure(8, 6.5).add_subplot()
    letters = [f for f in pins._fields if len(f) == 1]
    P = {k: getattr(pins, k) * MM for k in letters}
    N = {k: getattr(neutral, k) * MM for k in letters}
    centre = np.mean([N[k] for k in letters], axis=0)

    # The bodies: fixed in dark grey, moving in blue, the neutral moving body ghosted.
    for seg in spec["outline"]:
        moving = any(c in spec["moving"] for c in seg)
        ax.plot(
            *np.array([P[seg[0]], P[seg[1]]]).T,
            color="C0" if moving else "0.3",
            lw=2.2 if moving else 1.6,
            gid=f"body:{seg}",
        )
        if moving and t != 0.0:
            ax.plot(
                *np.array([N[seg[0]], N[seg[1]]]).T,
                color="C0",
                lw=1.5,
                alpha=0.25,
                ls="--",
                gid=f"neutral:{seg}",
            )
    # The path of the moving end over the joint range and the whole turn; the dead centres on it.
    r = m.joint_ranges()
    rng = {"phi": r.steer, "theta_r": r.rear_pitch, "theta_f": r.front_pitch}[joint]
    moving_letter = _ENDS[name][1]

    def at(angles: np.ndarray) -> np.ndarray:
        return getattr(linkage_pins(m, cylinder, angles, limits="ignore"), moving_letter) * MM

    ax.plot(*at(np.linspace(-np.pi, np.pi, 361)).T, color="0.6", lw=0.7, ls=":", gid="path:circle")
    ax.plot(*at(np.linspace(rng.lo, rng.hi, 101)).T, color="0.4", lw=1.2, gid="path")
    for which, a in (("min", linkage.min_length_angle()), ("max", linkage.max_length_angle())):
        xy = tuple(at(np.array(a)))
        ax.plot(*xy, "X", color="C1", ms=9, gid=f"dead_centre:{which}")
        ax.annotate(
            f"dead centre ({which}. length)\n${spec['symbol']}$ = {a:+.3f} rad",
            xy,
            xytext=(8, -4),
            textcoords="offset points",
            fontsize=7.5,
            color="C1",
            gid=f"dead_centre:{which}:label",
        )
    # The cylinder, coloured by its margin and labelled with its length.
    angles: dict[str, Any] = {"theta_r": 0.0, "phi": 0.0, "theta_f": 0.0, joint: t}
    margins, lengths = stroke_margins(m, **angles), m.cylinder_lengths(**angles)
    margin, length = float(getattr(margins, name)) * MM, float(getattr(lengths, name)) * MM
    e0, e1 = pins.ends[0] * MM, pins.ends[1] * MM
    colour = matplotlib.colormaps[MARGIN_CMAP](_margin_norm(m)(margin))
    ax.plot(*np.array([e0, e1]).T, color=colour, lw=6, solid_capstyle="round", gid=f"cylinder:{name}", zorder=3)
    ax.plot(*np.array([e0, e1]).T, color="k", lw=0.6, zorder=3.1, gid=f"cylinder_axis:{name}")
    cyl_letters = _ENDS[name].upper()
    mid = (e0 + e1) / 2
    ax.annotate(
        f"$l_{{{cyl_letters}}}$ = {length:.1f} mm\n(margin {_fixed(margin)} mm)",
        mid,
        xytext=(0, 0),
        textcoords="offset points",
        fontsize=9,
        ha="center",
        va="center",
        bbox={"boxstyle": "round,pad=0.2", "fc": colour, "ec": "0.3", "alpha": 0.9},
        gid=f"length:{name}",
        zorder=5,
    )
    # The angle: an arc about the pivot from the neutral direction of the moving pin to its direction now.
    pivot = pins.pivot * MM
    u0, u1 = N[spec["angle_pin"]] - pivot, P[spec["angle_pin"]] - pivot
    a0, a1 = np.arctan2(u0[1], u0[0]), np.arctan2(u1[1], u1[0])
    radius = 0.35 * float(np.hypot(*u0))
    arc = np.linspace(a0, a0 + np.angle(np.exp(1j * (a1 - a0))), 50)
    ax.plot(pivot[0] + radius * np.cos(arc), pivot[1] + radius * np.sin(arc), color="C3", lw=1.2, gid="angle")
    ax.annotate(
        f"${spec['symbol']}$ = {t:+.3f} rad",
        pivot + radius * np.array([np.cos(arc[-1]), np.sin(arc[-1])]),
        xytext=(6, 8),
        textcoords="offset points",
        color="C3",
        fontsize=9,
        gid="angle:label",
    )
    ax.plot(*pivot, "o", ms=9, mfc="white", mec="k", mew=1.5, gid="pivot", zorder=4)
    # The dimensions, on the neutral position.
    for field_name, p, q, offset in spec["dimensions"]:
        value = getattr(geometry, field_name)
        _dimension(ax, N[p], N[q], offset, f"{field_name} = {value * MM:.1f} mm", f"dimension:{field_name}")
    # The pins and their letters.
    for k in letters:
        on_cylinder = k in _ENDS[name]
        ax.plot(*P[k], "o", ms=6 if on_cylinder else 4, color="k", gid=f"pin:{k}", zorder=6)
        away = np.asarray(spec["label_dirs"].get(k, P[k] - centre), dtype=float)
        away = away / max(float(np.hypot(*away)), 1e-9)
        ax.annotate(
            k.upper(),
            P[k],
            xytext=tuple(12 * away),
            textcoords="offset points",
            fontsize=11,
            fontweight="bold",
            ha="center",
            va="center",
            gid=f"pin_label:{k}",
            zorder=6,
        )
    u, v = spec["plane"]
    ax.set(xlabel=f"{u} [mm]", ylabel=f"{v} [mm]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.3, alpha=0.5)
    ax.margins(0.12)
    ax.set_title(
        f"{spec['figure']} linkage: cylinder {cyl_letters} ({name}) at ${spec['symbol']}$ = {t:+.3f} rad", fontsize=10
    )
    return ax


def animate_mechanism(
    m: Mechanism,
    q_path: Any,
    *,
    interval: int = 50,
    ax: Optional[Axes] = None,
    labels: bool = True,
    view: str = "vehicle",
) -> Any:
    """An animation of :func:`draw_mechanism` over the rows of `q_path`, one frame a row.

    The axes keep one extent (that of the whole path) and their view, so that only the mechanism moves.
    Save it with ``anim.save("sweep.gif", writer="pillow")`` (Pillow, in the ``plot`` extra); a standard
    path is :func:`asmkin.sweep_path`.

    Parameters
    ----------
    m : Mechanism
        The mechanism.
    q_path : array_like of float, shape (N, 4)
        The configurations (θr, φ, ψ, θf) [rad], N >= 1, each within the joint ranges and roll limits.
    interval : int, default 50
        The delay between frames [ms]: an integer from 1 to 60000.
    ax : matplotlib.axes.Axes or None, default None
        3-D axes to draw into (cleared at each frame); None for a new bare ``Figure``.
    labels : bool, default True
        As for :func:`draw_mechanism`.
    view : {"vehicle", "articulation"}, default "vehicle"
        As for :func:`draw_mechanism`; the units' stubs of the articulation view are as deep at every frame
        (deep enough for the whole path).

    Returns
    -------
    matplotlib.animation.FuncAnimation
        N frames; frame i is ``draw_mechanism(m, q=q_path[i])``.

    Raises
    ------
    TypeError
        `m` not a Mechanism; `q_path` of a dtype other than integer or float; `interval` not an integer.
    ValueError
        `q_path` not of shape (N, 4); a value not finite, outside its joint range or the roll limits;
        `interval` out of range; `view` not one of the two.
    """
    from matplotlib.animation import FuncAnimation

    fig, frame, n = _animation(m, q_path, ax, labels, view)
    interval = _integer(interval, "interval", 1, 60_000)
    return FuncAnimation(fig, frame, frames=n, interval=interval, blit=False)


def _animation(
    m: Any, q_path: Any, ax: Optional[Axes], labels: bool, view: Any
) -> tuple[Figure, Callable[[int], list[Any]], int]:
    """The figure of :func:`animate_mechanism`, its frame function (drawn and fitted at frame 0) and the
    number of frames."""
    m = _check_mechanism(m)
    path = _real_array(
        "q_path",
        q_path,
        "(N, 4) of (theta_r, phi, psi, theta_f), N >= 1",
        lambda s: len(s) == 2 and s[0] >= 1 and s[1] == 4,
    )
    view = _check_view(view)
    pins = mechanism_pins(m, q=path)  # checks every row before any drawing
    T = m.frames(q=path)
    stub = None if view == "vehicle" else _stub_depths(m, T, pins)
    extent = _extent(m, T, pins, stub)
    ax3 = _axes3d(ax)
    angles = (ax3.elev, ax3.azim)

    def frame(i: int) -> list[Any]:
        ax3.cla()
        ax3.view_init(*angles)
        _draw(m, path[i : i + 1], ax3, labels, 1.0, view, stub, None)
        ax3._asmkin_extent = None
        _set_equal_limits(ax3, extent, _PADS[view])
        return list(ax3.get_children())

    frame(0)
    _fit_into_figure(ax3)  # once: the extent, and so the layout, is that of every frame
    return ax3.get_figure(), frame, len(path)


# ------------------------------------------------------------------------------------------------ saving


def _figure(ax: Axes) -> Figure:
    """The figure of axes the drawings made themselves (a whole Figure, never a SubFigure)."""
    return cast(Figure, ax.get_figure())


def _range_ends(joint: str, column: int, symbol: str) -> Callable[[Mechanism], Figure]:
    """The drawing of :data:`FIGURES` that overlays one joint's range ends on the neutral position."""

    def draw(m: Mechanism) -> Figure:
        r = getattr(m.joint_ranges(), joint)
        q = np.zeros((3, 4))
        q[1, column], q[2, column] = r.lo, r.hi  # drawn neutral, lo, hi: the table gives the hi end
        name = joint.replace("_", " ")
        title = (
            f"The {name} range ends, {symbol} = {r.lo:+.3f} and {r.hi:+.3f} rad: neutral faintest, the upper end solid"
        )
        return _figure(draw_mechanism(m, q=q, title=title))

    return draw


def _linkage_at(cylinder: Cylinder) -> Callable[[Mechanism], Figure]:
    """The drawing of :data:`FIGURES` of one linkage's schematic at half its joint's upper range end."""
    joint = "steer" if cylinder in (Cylinder.steer_right, Cylinder.steer_left) else cylinder.name

    def draw(m: Mechanism) -> Figure:
        return _figure(draw_linkage(m, cylinder, 0.5 * getattr(m.joint_ranges(), joint).hi))

    return draw


#: The figures :func:`save_figures` writes, by file stem: the paper's Figs. 8-11 (figure number first),
#: then the drawings of the reference design (:func:`draw_mechanism`): the articulation at neutral, the
#: whole vehicle at neutral and over it each actuated joint's range ends; and the schematic of each linkage
#: (:func:`draw_linkage`).
FIGURES: tuple[tuple[str, Callable[..., Figure]], ...] = (
    ("fig08_steer", fig08_steer),
    ("fig09_rear_pitch", fig09_rear_pitch),
    ("fig10_front_pitch", fig10_front_pitch),
    ("fig11_workspace", fig11_workspace),
    ("mechanism_neutral", lambda m: _figure(draw_mechanism(m, view="articulation"))),
    ("mechanism_vehicle", lambda m: _figure(draw_mechanism(m))),
    ("mechanism_steer_ends", _range_ends("steer", 1, "φ")),
    ("mechanism_rear_pitch_ends", _range_ends("rear_pitch", 0, "θr")),
    ("mechanism_front_pitch_ends", _range_ends("front_pitch", 3, "θf")),
    *((f"linkage_{c.name}", _linkage_at(c)) for c in Cylinder.__members__.values()),
)
_CURVES = (fig08_steer, fig09_rear_pitch, fig10_front_pitch)  # the FIGURES that take targets= and paper=
#: The file :func:`save_sweep` writes.
SWEEP_GIF = "sweep.gif"
#: The rows per joint of :func:`save_sweep`'s path (:func:`asmkin.sweep_path`): 3 · 17 - 2 = 49 frames, the
#: range ends among them (17 - 1 is a multiple of 4), in about 4 s at 80 ms a frame.
SWEEP_ROWS = 17


@_shared_doc
def save_figures(
    out: Union[str, Path],
    m: Optional[Mechanism] = None,
    formats: Sequence[str] = ("png", "svg"),
    dpi: int = 200,
    stems: Optional[Sequence[str]] = None,
    *,
    targets: Any = None,
    paper: Optional[bool] = None,
) -> list[Path]:
    """Draw Figs. 8-11 and the drawings of :data:`FIGURES`, each as ``out/<stem>.<format>`` (``fig08_steer.png``).

    The SVGs carry no date and fixed element ids, so reruns write identical files. `targets` and `paper` go
    to Figs. 8-10 (:func:`fig08_steer`, :func:`fig09_rear_pitch`, :func:`fig10_front_pitch`).

    Parameters
    ----------
    {out}
    {m}
    {formats}
    dpi : int, default 200
        The resolution of raster formats [dots per inch].
    stems : sequence of str or None, default None
        The figures to draw, by their stems in :data:`FIGURES`; None for all.
    {targets}
    {paper}

    Returns
    -------
    list of pathlib.Path
        The paths written, in order.

    Raises
    ------
    ValueError
        A stem not in :data:`FIGURES`; as :func:`fig08_steer` for `targets`.
    TypeError
        As :func:`fig08_steer` for `targets` and `paper`.
    OSError
        `out` cannot be created or written.
    """
    known = [stem for stem, _ in FIGURES]
    if stems is not None and not set(stems) <= set(known):
        raise ValueError(f"unknown figure(s) {sorted(set(stems) - set(known))}; known: {known}")
    m = _reference(m)
    curves = {"targets": _targets(targets), "paper": _shown(m, paper)}  # checked before anything is written
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for stem, draw in FIGURES:
        if stems is not None and stem not in stems:
            continue
        fig = draw(m, **curves) if draw in _CURVES else draw(m)
        for fmt in formats:
            path = out / f"{stem}.{fmt}"
            with matplotlib.rc_context({"svg.hashsalt": "asmkin"}):
                fig.savefig(path, dpi=dpi, metadata={"Date": None} if fmt == "svg" else None)
            paths.append(path)
    return paths


@_shared_doc
def save_sweep(out: Union[str, Path], m: Optional[Mechanism] = None, n: int = SWEEP_ROWS, dpi: int = 80) -> Path:
    """Write ``out/sweep.gif``: :func:`animate_mechanism` over :func:`asmkin.sweep_path` (steer, then the pitches).

    Parameters
    ----------
    {out}
    {m}
    n : int, default SWEEP_ROWS = 17
        Rows per joint of the path, as :func:`asmkin.sweep_path` takes them (3n - 2 frames).
    dpi : int, default 80
        The resolution of the frames [dots per inch]: an integer from 10 to 1000.

    Returns
    -------
    pathlib.Path
        The GIF written (Pillow's writer, 80 ms a frame, looping).

    Raises
    ------
    TypeError
        `m` not a Mechanism or None; `n` or `dpi` not an integer.
    ValueError
        `n` or `dpi` out of range.
    OSError
        `out` cannot be created or written.
    """
    m = _reference(m)
    path_q = sweep_path(m, n)
    dpi = _integer(dpi, "dpi", 10, 1000)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / SWEEP_GIF
    from matplotlib.animation import PillowWriter

    # Frame by frame rather than FuncAnimation.save, which draws every frame twice (once for the canvas
    # it flushes, once for the writer).
    fig, frame, n_frames = _animation(m, path_q, None, True, "vehicle")
    # 80 ms a frame; Animation.save too passes fps = 1000 / interval, a float the stubs call int.
    writer = PillowWriter(fps=1000 / 80)  # type: ignore[arg-type]
    with writer.saving(fig, path, dpi):
        for i in range(n_frames):
            frame(i)
            writer.grab_frame()
    return path
