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
torque and moment arm against each joint angle.

>>> import asmkin
>>> a = asmkin.Articulation(asmkin.Mechanism.reference())
>>> a.mode
<Mode.lock: 1>
>>> a.mode = asmkin.Mode.active
>>> round(float(a.command(theta_f=0.2).joints.theta_f), 3)
0.2
"""

from ._core import (
    Articulation,
    Joint,
    JointStop,
    Mode,
    ModeError,
    MotionResult,
    OilVolume,
    OilVolumes,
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
