"""Inverse kinematics and the vehicle level (C++ ``inverse_kinematics.hpp``, ``vehicle.hpp``).

The computations are ``Mechanism`` methods implemented in the C++ core, which also defines their result
types (named tuples of NumPy arrays, field names as in C++); this module re-exports them and adds two
drawing functions (matplotlib is imported only when they are called). Not in the paper: ``docs/inverse-kinematics.md`` and
``docs/vehicle.md`` derive every formula.

====================================  ============================================================
call                                  returns
====================================  ============================================================
``m.orientation_ik(R, ...)``          :class:`IKSolution`: joints with ¹R₅ = R (eqs. (2)-(5))
``m.position_ik(target, ...)``        :class:`IKSolution`: joints with O5 = target
``m.turning_radius(phi)``             :class:`TurningRadius` (rear, front) [m], signed
``m.min_turning_radius()``            :class:`MinTurningRadius` at the ends of the steer range
``m.articulated_path(t, phi, ...)``   :class:`VehiclePath`: both units' paths and the offtracking
``m.nose_rise(samples, ...)``         :class:`NoseRise`: the front unit's nose over the front stroke
``orientation_from_ypr(y, p, r)``     Rz(yaw) Ry(pitch) Rx(roll), (..., 3, 3)
====================================  ============================================================

The drawings: :func:`plot_path`, :func:`plot_nose_rise`, :func:`plot_turning_radius`.

>>> import asmkin
>>> m = asmkin.Mechanism.reference()
>>> sol = m.orientation_ik(pitch=0.3)                     # nose 0.3 rad down relative to the rear
>>> bool(sol.reachable), round(float(sol.joints.theta_r + sol.joints.theta_f), 12)
(True, 0.3)
"""

from typing import TYPE_CHECKING, Any, Optional

import numpy as np

from ._core import (
    IKJoints,
    IKSolution,
    Mechanism,
    MinTurningRadius,
    NoseRise,
    PitchPolicy,
    PlanarPose,
    TurningRadius,
    UnreachableError,
    VehiclePath,
    _integer,
    orientation_from_ypr,
)
from ._doc import with_pieces

if TYPE_CHECKING:  # matplotlib is optional: imported only to draw
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = [
    "IKJoints",
    "IKSolution",
    "MinTurningRadius",
    "NoseRise",
    "PitchPolicy",
    "PlanarPose",
    "TurningRadius",
    "UnreachableError",
    "VehiclePath",
    "orientation_from_ypr",
    "plot_nose_rise",
    "plot_path",
    "plot_turning_radius",
]


def _new_figure(width: float) -> "Figure":
    try:
        from ._figure import new_figure
    except ImportError as exc:  # pragma: no cover - exercised only without matplotlib
        raise ImportError('asmkin.kinematics plotting needs matplotlib: pip install "asmkin[plot]"') from exc
    return new_figure(width, 4.2)


@with_pieces()
def plot_path(path: VehiclePath, fig: Optional["Figure"] = None) -> "Figure":
    """Draw a :class:`VehiclePath`: the paths of O1 and O5 in the ground plane, and the offtracking.

    The paths [m] on the left, the offtracking [mm] against time [s] on the right.

    Parameters
    ----------
    path : VehiclePath
        The vehicle's motion, from ``Mechanism.articulated_path``.
    {fig}

    {figure}

    Raises
    ------
    TypeError
        `path` not a VehiclePath.
    ValueError
        `fig` not empty.
    ImportError
        matplotlib is not installed (``asmkin[plot]``).
    """
    if not isinstance(path, VehiclePath):
        raise TypeError(f"path: expected a VehiclePath (from Mechanism.articulated_path), got {type(path).__name__}")
    if fig is None:
        fig = _new_figure(10.0)
    elif fig.axes:
        raise ValueError("fig: must be an empty Figure")
    ground, off = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    ground.plot(path.rear[:, 0], path.rear[:, 1], label="rear centre O1")
    ground.plot(path.front[:, 0], path.front[:, 1], label="front centre O5", linestyle="--")
    ground.plot(path.rear[0, 0], path.rear[0, 1], "o", color="C0")
    ground.plot(path.front[0, 0], path.front[0, 1], "o", color="C1")
    ground.set_aspect("equal", adjustable="datalim")
    ground.set_xlabel("x [m]")
    ground.set_ylabel("y [m]")
    ground.set_title("paths of the unit centres")
    ground.legend(loc="best")
    off.plot(path.t, path.offtracking * 1e3)
    off.set_xlabel("t [s]")
    off.set_ylabel("offtracking [mm] (O1 right of O5's path > 0)")
    off.set_title("offtracking")
    off.grid(True, alpha=0.3)
    return fig


@with_pieces()
def plot_nose_rise(rise: NoseRise, ax: Optional["Axes"] = None) -> Any:
    """Draw a :class:`NoseRise`: the nose height against the front pitch cylinder length, both [mm].

    The sample nearest theta_f = 0 is marked.

    Parameters
    ----------
    rise : NoseRise
        From ``Mechanism.nose_rise``.
    {ax}

    {figure}

    Raises
    ------
    TypeError
        `rise` of another type.
    ImportError
        matplotlib is not installed, and ``ax`` is None.
    """
    if not isinstance(rise, NoseRise):
        raise TypeError(f"rise: expected a NoseRise (from Mechanism.nose_rise), got {type(rise).__name__}")
    fig: Any  # a Figure, or the (Sub)Figure of the given axes
    if ax is None:
        fig = _new_figure(5.5)
        ax = fig.add_subplot(1, 1, 1)
    else:
        fig = ax.figure
    ax.plot(rise.front_pitch * 1e3, rise.nose[:, 2] * 1e3)
    zero = int(np.argmin(np.abs(rise.theta_f)))
    ax.plot(rise.front_pitch[zero] * 1e3, rise.nose[zero, 2] * 1e3, "o", label="sample nearest theta_f = 0")
    ax.legend(loc="best")
    ax.set_xlabel("front pitch cylinder length [mm]")
    ax.set_ylabel("nose height in the rear frame [mm]")
    ax.set_title("front unit nose vs front pitch cylinder")
    ax.grid(True, alpha=0.3)
    return fig


@with_pieces()
def plot_turning_radius(mechanism: Mechanism, samples: int = 200, fig: Optional["Figure"] = None) -> "Figure":
    """Draw ``mechanism.turning_radius`` over the left half of the steer range: both radii, and their difference.

    Left: the radii of O1 and O5 [m] against φ from 0.05 rad (where they are about 40 m for the reference
    design) to the steer range end, where the tightest turn (``min_turning_radius``) is marked. Right: R_rear
    − R_front [mm], the steady offtracking (b − a) tan(φ/2) with a = l1 + l2 and b = l3 + l4 (``docs/vehicle.md``). A right
    turn mirrors a left one. Not in the paper.

    Parameters
    ----------
    mechanism : Mechanism
        The mechanism.
    samples : int, default 200
        Steer angles drawn, 2 to 100000.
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
        fig = _new_figure(11.0)
    elif fig.axes:
        raise ValueError("fig: must be an empty Figure")
    tight = mechanism.min_turning_radius()
    phi = np.linspace(min(0.05, tight.phi_left / 2), tight.phi_left, samples)
    radii = mechanism.turning_radius(phi)
    ax, gap = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    ax.plot(phi, radii.rear, label="rear centre O1")
    ax.plot(phi, radii.front, "--", label="front centre O5")
    ax.plot(tight.phi_left, tight.left.rear, "ko")
    ax.annotate(
        f"steer range end, φ = {tight.phi_left:.3f} rad:\nO1 {tight.left.rear:.3f} m, O5 {tight.left.front:.3f} m",
        (tight.phi_left, tight.left.rear),
        xytext=(-10, 40),
        textcoords="offset points",
        ha="right",
        arrowprops={"arrowstyle": "->", "color": "grey"},
    )
    ax.set_ylim(0, None)
    ax.set_xlabel("steer angle φ [rad]")
    ax.set_ylabel("turning radius [m]")
    ax.set_title("steady turning radius (left turn)")
    ax.legend(loc="upper right")
    gap.plot(phi, 1e3 * (radii.rear - radii.front), color="C2")
    gap.set_ylim(0, None)
    gap.set_xlabel("steer angle φ [rad]")
    gap.set_ylabel("R_rear − R_front [mm]")
    gap.set_title("steady offtracking: O1's circle is the larger")
    for axis in (ax, gap):
        axis.axvline(tight.phi_left, color="grey", ls=":", lw=1)
        axis.grid(True, alpha=0.3)
    return fig
