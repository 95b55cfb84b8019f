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

from typing import TYPE_CHECKING, Optional

import numpy as np

from ._core import (
    Articulation,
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
    "Joint",
    "JointStop",
    "Mode",
    "ModeError",
    "MotionResult",
    "OilVolume",
    "OilVolumes",
    "RangeEnd",
    "cylinder_count",
    "cylinder_force",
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
