"""Torque and moment arm against the joint angle over each joint range (not in the paper), and the
cylinders along a motion over time (:func:`plot_cylinder_motion`).

:func:`transmission_data` returns the curves as NumPy arrays in SI units, on which statements can be
checked without an image; :func:`plot_transmission` draws them (moment arm in mm/rad, torque in N·m) and
returns the ``matplotlib.figure.Figure``. matplotlib is imported only when drawing (``asmkin[plot]``).

The torque is that of the joint driven towards +θ (``torque_positive``) and towards −θ
(``torque_negative``), either by a supply ``pressure`` [Pa] (:func:`asmkin.pressure_torque`: the cap side
of each cylinder that lengthens, the rod side of each that shortens) or by a cylinder ``force`` [N] of
that size (each cylinder that lengthens pushes with it, each that shortens pulls with it). The rear pitch
pair counts twice; both steer cylinders add up.
"""

import math
from typing import TYPE_CHECKING, Any, NamedTuple, Optional, cast

import numpy as np

from ._core import Cylinder, Joint, Mechanism, _integer, cylinders_of, joint_limits, joint_torque, pressure_torque
from ._doc import with_pieces
from .modes import CylinderFlows, CylinderMotion

if TYPE_CHECKING:  # matplotlib is optional: imported only to draw
    from matplotlib.figure import Figure

__all__ = ["TransmissionCurve", "TransmissionData", "plot_cylinder_motion", "plot_transmission", "transmission_data"]


class TransmissionCurve(NamedTuple):
    """One joint over its range: n sample angles, the k cylinders that drive it, and the curves."""

    joint: Joint  #: the joint
    angle: np.ndarray  #: (n,) [rad], from the lower to the upper end of the joint range
    cylinders: tuple[Cylinder, ...]  #: the k cylinders of the joint
    moment_arm: np.ndarray  #: (k, n) dl/dθ of each cylinder [m/rad]
    torque_positive: np.ndarray  #: (n,) torque driving towards +θ [N·m], ≥ 0
    torque_negative: np.ndarray  #: (n,) torque driving towards −θ [N·m], ≤ 0


class TransmissionData(NamedTuple):
    """The three actuated joints and what drives them (one of pressure [Pa] and force [N] is set)."""

    rear_pitch: TransmissionCurve  #: θr
    steer: TransmissionCurve  #: φ
    front_pitch: TransmissionCurve  #: θf
    pressure: Optional[float]  #: supply pressure [Pa], or None
    force: Optional[float]  #: cylinder force [N], or None


#: Most sample angles per joint: the curves of all three joints then take about 100 MB.
MAX_SAMPLES = 1_000_000

_JOINTS = (("rear_pitch", Joint.rear_pitch), ("steer", Joint.steer), ("front_pitch", Joint.front_pitch))
_TITLES = {"rear_pitch": "rear pitch θr", "steer": "steer φ", "front_pitch": "front pitch θf"}


def _positive(name: str, value: Any) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name}: expected a real number, got {type(value).__name__}")
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{name} = {value!r}: must be positive and finite")
    return float(value)


def transmission_data(
    mechanism: Mechanism,
    *,
    pressure: Optional[float] = None,
    force: Optional[float] = None,
    samples: int = 201,
) -> TransmissionData:
    """Moment arms and drive torques of the three actuated joints over their ranges.

    Parameters
    ----------
    mechanism : Mechanism
        The design.
    pressure : float or None, default None
        The supply gauge pressure [Pa]; the cylinder type needs bore and rod diameters.
    force : float or None, default None
        Each cylinder's push or pull [N]. Give exactly one of `pressure` and `force`.
    samples : int, default 201
        Angles per joint, evenly spaced over the joint range, ends included: from 2 to MAX_SAMPLES.

    Returns
    -------
    TransmissionData
        A TransmissionCurve per joint, and the drive.

    Raises
    ------
    TypeError
        `mechanism` not a Mechanism; `pressure` or `force` not a real number; `samples` not an integer.
    ValueError
        Both or neither of `pressure` and `force`, one not positive and finite; `samples` out of range; a
        pressure for a cylinder type without diameters.
    """
    if not isinstance(mechanism, Mechanism):
        raise TypeError(f"mechanism: expected an asmkin.Mechanism, got {type(mechanism).__name__}")
    if (pressure is None) == (force is None):
        raise ValueError("give exactly one of pressure [Pa] and force [N]")
    samples = _integer(samples, "samples", 2, MAX_SAMPLES)
    if pressure is not None:
        pressure = _positive("pressure", pressure)
    else:
        force = _positive("force", force)

    curves = {}
    for name, joint in _JOINTS:
        lo, hi = joint_limits(mechanism, joint)
        angle = np.linspace(lo, hi, int(samples))  # the ends exactly
        cylinders = tuple(cylinders_of(joint))
        arms = np.array([mechanism.linkage(c).moment_arm(angle) for c in cylinders])
        up: Any  # float64 array (n,) [N·m]
        if pressure is not None:
            up = pressure_torque(mechanism, joint, angle, pressure, 1)
            down = pressure_torque(mechanism, joint, angle, pressure, -1)
        else:
            # Driving towards +θ, a cylinder whose length grows with θ pushes (+F), one that shrinks pulls (−F).
            push = cast(float, force)  # set: pressure is None
            up = sum(joint_torque(mechanism, c, angle, push * mechanism.linkage(c).direction()) for c in cylinders)
            down = -up
        curves[name] = TransmissionCurve(joint, angle, cylinders, arms, np.asarray(up), np.asarray(down))
    return TransmissionData(curves["rear_pitch"], curves["steer"], curves["front_pitch"], pressure, force)


@with_pieces()
def plot_transmission(
    mechanism: Mechanism,
    *,
    pressure: Optional[float] = None,
    force: Optional[float] = None,
    samples: int = 201,
    fig: Optional["Figure"] = None,
) -> "Figure":
    """Draw :func:`transmission_data`: one column per joint, moment arms (mm/rad) above, torques (N·m) below.

    Parameters
    ----------
    mechanism : Mechanism
        As in :func:`transmission_data`.
    pressure, force : float or None, default None
        As in :func:`transmission_data`.
    samples : int, default 201
        As in :func:`transmission_data`.
    {fig}

    {figure}

    Raises
    ------
    TypeError, ValueError
        As :func:`transmission_data`.
    ImportError
        matplotlib is not installed (``asmkin[plot]``).
    """
    data = transmission_data(mechanism, pressure=pressure, force=force, samples=samples)
    try:
        from ._figure import new_figure
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError('asmkin.transmission_plot needs matplotlib: pip install "asmkin[plot]"') from exc
    if fig is None:
        fig = new_figure(12, 6)
    axes = fig.subplots(2, 3, sharex="col", squeeze=False)
    drive = f"p = {data.pressure / 1e5:g} bar" if data.pressure is not None else f"F = {data.force:g} N"
    for column, (name, _) in enumerate(_JOINTS):
        curve = getattr(data, name)
        top, bottom = axes[0][column], axes[1][column]
        for cylinder, arm in zip(curve.cylinders, curve.moment_arm):
            top.plot(curve.angle, 1e3 * arm, label=cylinder.name)
        top.axhline(0.0, color="0.6", linewidth=0.8)
        top.set_title(_TITLES[name])
        top.set_ylabel("moment arm dl/dθ [mm/rad]")
        top.legend(fontsize="small")
        bottom.plot(curve.angle, curve.torque_positive, label="driven towards +θ")
        bottom.plot(curve.angle, curve.torque_negative, label="driven towards −θ")
        bottom.axhline(0.0, color="0.6", linewidth=0.8)
        bottom.set_xlabel("joint angle [rad]")
        bottom.set_ylabel(f"torque [N·m], {drive}")
        bottom.legend(fontsize="small")
    return fig


@with_pieces()
def plot_cylinder_motion(
    motion: CylinderMotion, flows: Optional[CylinderFlows] = None, fig: Optional["Figure"] = None
) -> "Figure":
    """Draw a :func:`asmkin.cylinder_motion` against time, and its flows.

    Lengths [mm], speeds [mm/s] and accelerations [mm/s²] of the four cylinders, one panel each; with
    `flows` (:func:`asmkin.cylinder_flows`) a fourth panel: the pump supply and the tank return [L/min], and
    each cylinder's cap-side flow (dashed).

    Parameters
    ----------
    motion : CylinderMotion
        The motion.
    flows : CylinderFlows or None, default None
        Its flows, or None for no flow panel.
    {fig}

    {figure}

    Raises
    ------
    TypeError
        `motion` not a CylinderMotion, `flows` not a CylinderFlows or None.
    ImportError
        matplotlib is not installed (``asmkin[plot]``).
    """
    if not isinstance(motion, CylinderMotion):
        raise TypeError(f"motion: expected an asmkin.CylinderMotion, got {type(motion).__name__}")
    if flows is not None and not isinstance(flows, CylinderFlows):
        raise TypeError(f"flows: expected an asmkin.CylinderFlows or None, got {type(flows).__name__}")
    try:
        from ._figure import new_figure
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError('asmkin.transmission_plot needs matplotlib: pip install "asmkin[plot]"') from exc
    if fig is None:
        fig = new_figure(8, 9 if flows is not None else 7)
    panels = 3 + (flows is not None)
    axes = fig.subplots(panels, 1, sharex=True, squeeze=False)[:, 0]
    for ax, values, label in zip(
        axes,
        (motion.lengths, motion.speeds, motion.accelerations),
        ("length [mm]", "speed dl/dt [mm/s]", "acceleration [mm/s²]"),
    ):
        for name, value in zip(values._fields, values):
            ax.plot(motion.t, 1e3 * value, label=name)
        ax.set_ylabel(label)
    axes[0].legend(fontsize="small")
    if flows is not None:
        ax = axes[3]
        ax.plot(motion.t, 6e4 * flows.pump_supply, label="pump supply", color="k")
        ax.plot(motion.t, 6e4 * flows.tank_return, label="tank return", color="0.5")
        for name, value in zip(flows.cap._fields, flows.cap):
            ax.plot(motion.t, 6e4 * value, linestyle="--", linewidth=0.8, label=f"{name} cap")
        ax.axhline(0.0, color="0.6", linewidth=0.8)
        ax.set_ylabel("flow [L/min], > 0 into a chamber")
        ax.legend(fontsize="small", ncol=2)
    axes[-1].set_xlabel("t [s]")
    return fig
