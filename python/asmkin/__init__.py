"""asmkin: kinematics of a 4-DOF articulated steering mechanism.

The C++ core (``asmkin._core``) implements the chain of section 3 (eqs. (1)-(6)), the hydraulic cylinder
linkages of section 4 (eqs. (7)-(27), corrected where the paper is wrong: docs/errata.md) and the joint
ranges of section 5. SI units throughout: metres and radians.

>>> import asmkin
>>> m = asmkin.Mechanism.reference()
>>> m.joint_ranges().rear_pitch[0] < 0 < m.joint_ranges().rear_pitch[1]
True

``asmkin.cli``, ``asmkin.plotting``, ``asmkin.reproduce`` and ``asmkin.transmission_plot`` are loaded on first
use, so that ``import asmkin`` stays fast and never imports matplotlib.
"""

import importlib
from types import ModuleType

from . import design, design_file, kinematics, modes, paper, pins
from ._core import (
    T_0_1,
    T_1_2,
    T_2_3,
    T_3_4,
    T_4_5,
    ActuatedAngles,
    AsmkinUnitWarning,
    Axis,
    ChainLengths,
    Cylinder,
    CylinderLengths,
    CylinderLinkage,
    CylinderSpec,
    FrontPitchGeometry,
    JointAngles,
    JointRange,
    JointRanges,
    LimitKind,
    Mechanism,
    RangeLimit,
    RearPitchGeometry,
    RearPose,
    RollLimits,
    SteerGeometry,
    Workspace,
    WorkspaceBounds,
    WorkspaceCancelled,
    WorkspaceTooLargeError,
    WorkspaceVoxels,
    __version__,
    forward,
    frames,
    front_center,
    get_num_threads,
    point_in_rear,
    point_in_world,
    rot,
    set_num_threads,
    trans,
)
from .kinematics import *  # noqa: F403  (inverse kinematics, vehicle level; listed in kinematics.__all__)
from .modes import *  # noqa: F403  (operating modes, transmission; listed in modes.__all__)
from .pins import *  # noqa: F403  (the pins of the linkages, for drawings; listed in pins.__all__)

__all__ = [
    "T_0_1",
    "T_1_2",
    "T_2_3",
    "T_3_4",
    "T_4_5",
    "ActuatedAngles",
    "AsmkinUnitWarning",
    "Axis",
    "ChainLengths",
    "Cylinder",
    "CylinderLengths",
    "CylinderLinkage",
    "CylinderSpec",
    "FrontPitchGeometry",
    "JointAngles",
    "JointRange",
    "JointRanges",
    "LimitKind",
    "Mechanism",
    "RangeLimit",
    "RearPitchGeometry",
    "RearPose",
    "RollLimits",
    "SteerGeometry",
    "Workspace",
    "WorkspaceBounds",
    "WorkspaceCancelled",
    "WorkspaceTooLargeError",
    "WorkspaceVoxels",
    "__version__",
    "forward",
    "frames",
    "front_center",
    "paper",
    "point_in_rear",
    "point_in_world",
    "rot",
    "trans",
]
__all__ += ["design", "design_file"]
__all__ += ["get_num_threads", "set_num_threads"]  # the thread count of threads=None (docs/threads.md)
__all__ += kinematics.__all__
__all__ += modes.__all__
__all__ += pins.__all__

# Submodules loaded on first attribute access (``asmkin.plotting``), not by ``import asmkin``.
_LAZY = ("cli", "plotting", "reproduce", "transmission_plot", "widgets", "workspace")


def __getattr__(name: str) -> ModuleType:
    if name in _LAZY:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
