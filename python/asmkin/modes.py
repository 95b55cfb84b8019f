"""Operating modes (section 2 of the paper), the Articulation's state, and the hydraulic transmission.

The paper names three modes, "float", "lock" and "active control", and describes them in words only;
``docs/modes.md`` gives the reading implemented here:

========  =======================================  ==============================  ===========================
mode      the oil                                  ``command()`` (valves)          ``impose()`` (terrain, load)
========  =======================================  ==============================  ===========================
float     flows freely, cylinders apply no force   ModeError                       every joint follows, up to
                                                                                   its range ends / roll stops
lock      stopped                                  ModeError                       only the roll ψ follows
active    driven by the valves                     moves θr, φ, θf                 only the roll ψ follows
========  =======================================  ==============================  ===========================

The roll bearing has no hydraulics, so the roll is passive in every mode. ``Articulation`` starts at the
neutral position in lock, the safe mode. ``ModeError`` is a ``RuntimeError``.

The transmission functions (not in the paper) broadcast their numeric arguments like the ``Mechanism``
methods: ``cylinder_speed`` and ``joint_rate`` (velocity through the moment arm dl/dθ), ``joint_torque``,
``steer_torque`` and ``pressure_torque`` (force by virtual work, τ = n·F·dl/dθ), ``cylinder_force`` and
``displaced_volume`` (piston area π/4·D², annulus π/4·(D² − d²)). ``asmkin.transmission_plot`` draws
torque and moment arm against each joint angle; :func:`plot_mode_stops` draws where float stops each joint.

>>> import asmkin
>>> a = asmkin.Articulation(asmkin.Mechanism.reference())
>>> a.mode
<Mode.lock: 1>
>>> a.mode = asmkin.Mode.active
>>> round(float(a.command(theta_f=0.2).joints.theta_f), 3)
0.2
"""

from collections.abc import Callable
from typing import TYPE_CHECKING, Any, NamedTuple, Optional, Union

import numpy as np

from ._core import (
    Articulation,
    Cylinder,
    Joint,
    JointStop,
    Mechanism,
    Mode,
    ModeError,
    MotionResult,
    OilVolume,
    OilVolumes,
    RangeEnd,
    _integer,
    cylinder_count,
    cylinder_force,
    cylinder_speed,
    cylinders_of,
    displaced_volume,
    joint_limits,
    joint_of,
    joint_rate,
    joint_torque,
    pressure_torque,
    steer_torque,
)
from ._doc import with_pieces

if TYPE_CHECKING:  # matplotlib is optional: imported only to draw
    from matplotlib.figure import Figure

__all__ = [
    "Articulation",
    "CylinderFlows",
    "CylinderMotion",
    "CylinderValues",
    "Joint",
    "JointStop",
    "Mode",
    "ModeError",
    "MotionResult",
    "OilVolume",
    "OilVolumes",
    "RangeEnd",
    "cylinder_count",
    "cylinder_flows",
    "cylinder_force",
    "cylinder_motion",
    "cylinder_speed",
    "cylinders_of",
    "displaced_volume",
    "joint_limits",
    "joint_of",
    "joint_rate",
    "joint_torque",
    "plot_mode_stops",
    "pressure_torque",
    "steer_torque",
]

#: The joints in chain order, with the keyword of Articulation.impose and the paper's symbol.
_JOINTS = (
    (Joint.rear_pitch, "theta_r", "θr"),
    (Joint.steer, "phi", "φ"),
    (Joint.roll, "psi", "ψ"),
    (Joint.front_pitch, "theta_f", "θf"),
)


@with_pieces()
def plot_mode_stops(mechanism: Mechanism, samples: int = 121, fig: Optional["Figure"] = None) -> "Figure":
    """Draw where float mode stops each joint: the imposed angle against the angle reached, one panel a joint.

    Each joint alone is imposed (``Articulation.impose`` in float, from the neutral position) over its
    interval (``joint_limits``) widened by 0.3 rad each side; it follows up to an end and stops there. Each
    stop is drawn and named by its ``JointStop.limit``: the cylinder and its stroke end (or dead centre)
    for θr, φ and θf, the roll stop for ψ (section 2 and 5; ``docs/modes.md``). In lock and active only ψ
    follows, as in its panel.

    Parameters
    ----------
    mechanism : Mechanism
        The mechanism.
    samples : int, default 121
        Imposed angles per joint, 2 to 100000.
    {fig}

    {figure}

    Raises
    ------
    TypeError
        `mechanism` not a Mechanism; `samples` not an integer.
    ValueError
        `samples` out of range; `fig` not empty.
    ImportError
        matplotlib is not installed (``asmkin[plot]``).
    """
    if not isinstance(mechanism, Mechanism):
        raise TypeError(f"mechanism: expected an asmkin.Mechanism, got {type(mechanism).__name__}")
    samples = _integer(samples, "samples", 2, 100_000)
    if fig is None:
        try:
            from ._figure import new_figure
        except ImportError as exc:  # pragma: no cover - exercised only without matplotlib
            raise ImportError('asmkin.modes.plot_mode_stops needs matplotlib: pip install "asmkin[plot]"') from exc
        fig = new_figure(14, 3.8)
    elif fig.axes:
        raise ValueError("fig: must be an empty Figure")
    axes = fig.subplots(1, len(_JOINTS))
    for ax, (joint, name, symbol) in zip(axes, _JOINTS):
        lo, hi = joint_limits(mechanism, joint)
        imposed = np.linspace(lo - 0.3, hi + 0.3, samples)
        articulation = Articulation(mechanism, mode=Mode.float)
        reached, stops = [], {}
        for angle in imposed:
            result = articulation.impose(**{name: float(angle)})
            reached.append(getattr(result.joints, name))
            stops.update({s.end.name: s for s in result.stops})
        ax.plot(imposed, imposed, color="grey", ls=":", lw=1, label="imposed")
        ax.plot(imposed, reached, lw=2, label="reached (float)")
        for end, stop in stops.items():
            what = (
                "roll stop" if stop.limit is None else f"{stop.limit.cylinder.name} cylinder\nat {stop.limit.kind.name}"
            )
            upper = end == "hi"
            ax.axhline(stop.reached, color="C3", lw=0.8, ls="--")
            ax.annotate(
                f"{what.replace('_', ' ')}: {stop.reached:+.3f}",
                (imposed[0] if upper else imposed[-1], stop.reached),
                xytext=(0, -4 if upper else 4),
                textcoords="offset points",
                ha="left" if upper else "right",
                va="top" if upper else "bottom",
                fontsize="small",
            )
        ax.set_xlabel(f"imposed {symbol} [rad]")
        ax.set_ylabel(f"{symbol} reached [rad]")
        ax.set_title(f"{joint.name.replace('_', ' ')} {symbol}")
    axes[0].legend(loc="upper left", fontsize="small")
    return fig


class CylinderValues(NamedTuple):
    """One float64 array per cylinder, each of the shape of the time samples ``t``: lengths [m], speeds
    [m/s], accelerations [m/s²] or flows [m³/s], as the field of :class:`CylinderMotion` or
    :class:`CylinderFlows` holding it says. A rear pitch value is that of each cylinder of the pair."""

    steer_right: np.ndarray  #: steer cylinder BC
    steer_left: np.ndarray  #: steer cylinder AD
    rear_pitch: np.ndarray  #: each of the two rear pitch cylinders EF
    front_pitch: np.ndarray  #: front pitch cylinder CD


class CylinderMotion(NamedTuple):
    """The cylinders along a motion of the joints (:func:`cylinder_motion`); each field of `lengths`,
    `speeds` and `accelerations` is a float64 array of the shape of `t`."""

    t: np.ndarray  #: the times [s], shape (n,)
    lengths: CylinderValues  #: pin-to-pin lengths l [m]
    speeds: CylinderValues  #: dl/dt [m/s], > 0 extending
    accelerations: CylinderValues  #: d²l/dt² [m/s²]


class CylinderFlows(NamedTuple):
    """The oil flows of a motion (:func:`cylinder_flows`) [m³/s], float64 of the shape of ``t``. Sign rule:
    a chamber's flow is > 0 into it (as :func:`displaced_volume`): an extending cylinder takes oil on its cap
    side and gives it back on its rod side. `cap` and `rod` are per cylinder (each of the rear pitch pair);
    `pump_supply` and `tank_return` add every cylinder, both rear pitch ones included, and are ≥ 0."""

    cap: CylinderValues  #: cap-side flow of each cylinder, π/4·D²·dl/dt
    rod: CylinderValues  #: rod-side flow of each cylinder, −π/4·(D² − d²)·dl/dt
    pump_supply: np.ndarray  #: Σ n·max(Q, 0) over the chambers: what the pump delivers
    tank_return: np.ndarray  #: Σ n·max(−Q, 0) over the chambers: what flows back to the tank


#: The keyword of each cylinder's joint angle in cylinder_motion.
_KEYWORD = {joint: keyword for joint, keyword, _ in _JOINTS}

_Angle = Union[None, float, np.ndarray, Callable[[np.ndarray], Any]]


def _samples(t: Any) -> np.ndarray:
    out = np.asarray(t)
    if out.dtype.kind not in "iuf":
        raise TypeError(f"t: expected real numbers, got dtype {out.dtype}")
    out = out.astype(np.float64)
    if out.ndim != 1 or out.size < 3:
        raise ValueError(f"t: expected shape (n,) with n >= 3 times [s], got shape {out.shape}")
    if not np.all(np.isfinite(out)) or not np.all(np.diff(out) > 0):
        raise ValueError("t: the times must be finite and strictly increasing")
    return out


def _angle_motion(name: str, value: _Angle, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """θ, dθ/dt, d²θ/dt² at the times t: central differences of a callable (steps h = 1e-4 s·max(1, |t|),
    errors O(h²)), second-order finite differences (np.gradient) of samples, zeros for a constant."""
    if callable(value):
        h = 1e-4 * np.maximum(1.0, np.abs(t))
        f = [np.asarray(value(x), dtype=np.float64) for x in (t - h, t, t + h)]
        if f[1].shape not in ((), t.shape):
            raise ValueError(f"{name}: expected shape {t.shape} of t from the callable, got {f[1].shape}")
        f = [np.broadcast_to(x, t.shape) for x in f]
        return f[1].copy(), (f[2] - f[0]) / (2 * h), (f[2] - 2 * f[1] + f[0]) / (h * h)
    theta = np.asarray(0.0 if value is None else value)
    if theta.dtype.kind not in "iuf":
        raise TypeError(f"{name}: expected real numbers, a callable of t or None, got dtype {theta.dtype}")
    theta = theta.astype(np.float64)
    if theta.ndim == 0:
        zero = np.zeros_like(t)
        return np.full_like(t, theta), zero, zero.copy()
    if theta.shape != t.shape:
        raise ValueError(f"{name}: expected shape {t.shape} of t, got {theta.shape}")
    rate = np.gradient(theta, t, edge_order=2)
    return theta, rate, np.gradient(rate, t, edge_order=2)


def cylinder_motion(
    mechanism: Mechanism,
    t: Any,
    *,
    theta_r: _Angle = None,
    phi: _Angle = None,
    theta_f: _Angle = None,
    limits: str = "raise",
) -> CylinderMotion:
    """The lengths, speeds and accelerations of the cylinders along a motion of the joints over time.

    With l² = k0 + kc·cos θ + ks·sin θ (``CylinderLinkage``, the form of eqs. (11), (12), (22), (25)), the
    chain rule gives dl/dt = l′·θ̇ and d²l/dt² = l″·θ̇² + l′·θ̈, where l′ = dl/dθ is the moment arm
    (``CylinderLinkage.moment_arm``) and l″ = (−(kc·cos θ + ks·sin θ)/2 − l′²)/l, from differentiating
    2·l·l′ = ks·cos θ − kc·sin θ once more. Only θ̇ and θ̈ are numerical (below); the linkage part is exact.
    Not in the paper; ``docs/modes.md``.

    Parameters
    ----------
    mechanism : Mechanism
        The mechanism.
    t : array_like of float, shape (n,)
        The times [s], n ≥ 3, strictly increasing.
    theta_r, phi, theta_f : array_like of float, shape (n,), float, callable or None, keyword-only
        Each joint angle [rad] over time: its samples at `t` (rates by second-order finite differences,
        ``numpy.gradient``), a callable of a float64 array of times returning the angles (rates by central
        differences with steps of 1e-4 s, errors of order 1e-8 relative), a constant, or None (0, neutral).
    limits : {'raise', 'nan', 'ignore'}, default 'raise'
        As in ``Mechanism.cylinder_lengths``: an angle outside its range raises (the message names it), or
        gives NaN for every value of its cylinders at that time, or is evaluated anyway.

    Returns
    -------
    CylinderMotion
        ``t`` and ``lengths`` [m], ``speeds`` [m/s], ``accelerations`` [m/s²], each a CylinderValues of one
        float64 array of shape (n,) per cylinder (``motion.speeds.rear_pitch``).

    Raises
    ------
    TypeError
        `mechanism` not a Mechanism; `t` or an angle of a dtype that is not real.
    ValueError
        `t` not 1-D with 3 or more finite increasing times; an angle array not of the shape of `t`; an
        angle outside its range or a length outside the stroke (with limits='raise').
    """
    if not isinstance(mechanism, Mechanism):
        raise TypeError(f"mechanism: expected an asmkin.Mechanism, got {type(mechanism).__name__}")
    t = _samples(t)
    angles = {k: _angle_motion(k, v, t) for k, v in (("theta_r", theta_r), ("phi", phi), ("theta_f", theta_f))}
    lengths = mechanism.cylinder_lengths(*(angles[k][0] for k in ("theta_r", "phi", "theta_f")), limits=limits)
    speeds, accelerations = {}, {}
    for cylinder in Cylinder.__members__.values():
        theta, rate, acceleration = angles[_KEYWORD[joint_of(cylinder)]]
        linkage, length = mechanism.linkage(cylinder), getattr(lengths, cylinder.name)
        arm = np.where(np.isnan(length), np.nan, linkage.moment_arm(np.where(np.isnan(length), 0.0, theta)))
        curvature = (-(linkage.kc * np.cos(theta) + linkage.ks * np.sin(theta)) / 2 - arm**2) / length
        speeds[cylinder.name] = arm * rate
        accelerations[cylinder.name] = curvature * rate**2 + arm * acceleration
    return CylinderMotion(
        t,
        CylinderValues(*(np.asarray(x, dtype=np.float64) for x in lengths)),
        CylinderValues(**speeds),
        CylinderValues(**accelerations),
    )


def cylinder_flows(mechanism: Mechanism, motion: CylinderMotion) -> CylinderFlows:
    """The oil flows of a motion: cap and rod side of each cylinder, the pump supply and the tank return.

    Each chamber's flow is its area times the speed (:func:`displaced_volume` of the speed): cap
    π/4·D²·dl/dt, rod −π/4·(D² − d²)·dl/dt, > 0 into the chamber. The valves connect each chamber that fills
    to the pump and each that empties to the tank (active mode, no regeneration), so the pump supplies
    Σ n·max(Q, 0) and the tank takes Σ n·max(−Q, 0) over the chambers, n = ``cylinder_count`` (2 for the rear
    pitch pair). Their difference is the rod volume swept, Σ n·π/4·d²·dl/dt. Not in the paper;
    ``docs/modes.md``.

    Parameters
    ----------
    mechanism : Mechanism
        The mechanism, whose ``cylinder`` gives the bore and rod diameters.
    motion : CylinderMotion
        From :func:`cylinder_motion` (its speeds).

    Returns
    -------
    CylinderFlows
        ``cap`` and ``rod`` (CylinderValues) [m³/s], ``pump_supply`` and ``tank_return`` [m³/s] ≥ 0, float64
        of the shape of ``motion.t``. The sign rule is that of CylinderFlows.

    Raises
    ------
    TypeError
        `mechanism` not a Mechanism, `motion` not a CylinderMotion.
    ValueError
        The mechanism's CylinderSpec has no diameters.
    """
    if not isinstance(mechanism, Mechanism):
        raise TypeError(f"mechanism: expected an asmkin.Mechanism, got {type(mechanism).__name__}")
    if not isinstance(motion, CylinderMotion):
        raise TypeError(f"motion: expected an asmkin.CylinderMotion, got {type(motion).__name__}")
    volumes = {
        c.name: displaced_volume(mechanism.cylinder, getattr(motion.speeds, c.name))
        for c in Cylinder.__members__.values()
    }
    supply = np.zeros_like(motion.t)
    back = np.zeros_like(motion.t)
    for cylinder in Cylinder.__members__.values():
        n = cylinder_count(cylinder)
        for q in volumes[cylinder.name]:
            supply = supply + n * np.maximum(q, 0.0)
            back = back + n * np.maximum(-q, 0.0)
    return CylinderFlows(
        CylinderValues(**{k: np.asarray(v.cap, dtype=np.float64) for k, v in volumes.items()}),
        CylinderValues(**{k: np.asarray(v.rod, dtype=np.float64) for k, v in volumes.items()}),
        supply,
        back,
    )
