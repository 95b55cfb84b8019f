"""Operating modes (section 2 of the paper), the Articulation's state, and the hydraulic transmission.

The paper names three modes, "float", "lock" and "active control", and describes them in words only;
``docs/modes.md`` gives the reading implemented here:

========  =====================================  ==============================  ===========================
mode      the oil                                ``command()`` (valves)          ``impose()`` (terrain, load)
========  =====================================  ==============================  ===========================
FLOAT     flows freely, cylinders apply no force ModeError                       every joint follows, up to
                                                                                 its range ends / roll stops
LOCK      stopped                                ModeError                       only the roll ψ follows
ACTIVE    driven by the valves                   moves θr, φ, θf                 only the roll ψ follows
========  =====================================  ==============================  ===========================

The roll bearing has no hydraulics, so the roll is passive in every mode. ``Articulation`` starts at the
neutral position in LOCK, the safe mode. ``ModeError`` is a ``RuntimeError``.

The transmission functions (not in the paper) broadcast their numeric arguments like the ``Mechanism``
methods: ``cylinder_speed`` and ``joint_rate`` (velocity through the moment arm dl/dθ), ``joint_torque``,
``steer_torque`` and ``pressure_torque`` (force by virtual work, τ = n·F·dl/dθ), ``cylinder_force`` and
``displaced_volume`` (piston area π/4·D², annulus π/4·(D² − d²)). ``asmkin.transmission_plot`` draws
torque and moment arm against each joint angle.

>>> import asmkin
>>> a = asmkin.Articulation(asmkin.Mechanism.reference())
>>> a.mode
<Mode.LOCK: 1>
>>> a.mode = asmkin.Mode.ACTIVE
>>> round(float(a.command(theta_f=0.2).joints.theta_f), 3)
0.2
"""

from typing import NamedTuple

import numpy as np

from ._core import (
    Articulation,
    Joint,
    JointStop,
    Mode,
    ModeError,
    MotionResult,
    RangeEnd,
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


class OilVolume(NamedTuple):
    """Oil into the two chambers of one cylinder [m³], signed: > 0 flows in, < 0 flows out.

    For an elongation Δl: ``cap = π/4·D²·Δl`` and ``rod = −π/4·(D² − d²)·Δl``. Each field is float64 of the
    call's broadcast shape (a NumPy scalar for a scalar call).
    """

    cap: np.ndarray  #: cap side (full bore)
    rod: np.ndarray  #: rod side (annulus)

    @property
    def net(self) -> np.ndarray:
        """cap + rod: what the circuit supplies to the cylinder (> 0) or takes back (< 0), π/4·d²·Δl."""
        return self.cap + self.rod


class OilVolumes(NamedTuple):
    """The oil a motion displaces, per cylinder, for the pair of rear pitch cylinders, and in total."""

    steer_right: OilVolume  #: BC
    steer_left: OilVolume  #: AD
    rear_pitch: OilVolume  #: ONE of the two identical rear pitch cylinders
    rear_pitch_total: OilVolume  #: both rear pitch cylinders
    front_pitch: OilVolume  #: CD
    total: OilVolume  #: all five cylinders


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
    "pressure_torque",
    "steer_torque",
]
