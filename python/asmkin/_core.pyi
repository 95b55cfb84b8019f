"""
Kinematics of a 4-DOF articulated steering mechanism (C++ core). Import it as `asmkin`.
"""

from __future__ import annotations

import collections.abc
import typing

import numpy
import numpy.typing

__all__: list[str] = [
    "PIN_DIMENSION_NAMES",
    "T_0_1",
    "T_1_2",
    "T_2_3",
    "T_3_4",
    "T_4_5",
    "Articulation",
    "Axis",
    "ChainLengths",
    "Cylinder",
    "CylinderLinkage",
    "CylinderSpec",
    "Distribution",
    "FrontPitchGeometry",
    "Joint",
    "JointAngles",
    "JointRange",
    "JointRanges",
    "JointStop",
    "LimitKind",
    "Mechanism",
    "Mode",
    "ModeError",
    "MotionResult",
    "PinDimension",
    "PitchPolicy",
    "PlanarPose",
    "RangeEnd",
    "RangeLimit",
    "RearPitchGeometry",
    "RearPose",
    "RollLimits",
    "SampleStatus",
    "SteerGeometry",
    "UnreachableError",
    "WorkspaceBounds",
    "WorkspaceCancelled",
    "WorkspaceTooLargeError",
    "WorkspaceVoxels",
    "cylinder_count",
    "cylinder_force",
    "cylinder_speed",
    "cylinders_of",
    "displaced_volume",
    "forward",
    "frames",
    "front_center",
    "joint_limits",
    "joint_of",
    "joint_range",
    "joint_rate",
    "joint_torque",
    "monte_carlo_ranges",
    "orientation_from_ypr",
    "paper",
    "perturbed_pin_dimensions",
    "pin_dimensions",
    "point_in_rear",
    "point_in_world",
    "pressure_torque",
    "range_sensitivity",
    "rot",
    "steer_torque",
    "trans",
    "with_pin_dimensions",
]

class Axis:
    """
    The axis of an elementary rotation Rot(axis, θ).

    Members:

      x

      y

      z
    """

    __members__: typing.ClassVar[dict[str, Axis]]
    x: typing.ClassVar[Axis]
    y: typing.ClassVar[Axis]
    z: typing.ClassVar[Axis]
    @typing.overload
    def __eq__(self, other: Axis) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __int__(self) -> int: ...
    @typing.overload
    def __ne__(self, other: Axis) -> bool: ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __str__(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class RearPose:
    """
    Pose of the rear unit in the world, (x1, y1, z1, psi1, theta1, phi1) of section 3 [m, rad]: position of O1, roll ψ1, pitch θ1, yaw φ1.
    """

    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: RearPose) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float, float, float, float]: ...
    def __init__(
        self,
        x1: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        y1: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        z1: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        psi1: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        theta1: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        phi1: typing.SupportsFloat | typing.SupportsIndex = 0.0,
    ) -> None: ...
    def __iter__(self) -> collections.abc.Iterator: ...
    def __ne__(self, arg0: RearPose) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    @property
    def phi1(self) -> float:
        """
        Yaw φ1 about z [rad].
        """
    @phi1.setter
    def phi1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def psi1(self) -> float:
        """
        Roll ψ1 about x [rad].
        """
    @psi1.setter
    def psi1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def theta1(self) -> float:
        """
        Pitch θ1 about y [rad].
        """
    @theta1.setter
    def theta1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def x1(self) -> float:
        """
        Position of O1 along x0 [m].
        """
    @x1.setter
    def x1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def y1(self) -> float:
        """
        Position of O1 along y0 [m].
        """
    @y1.setter
    def y1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def z1(self) -> float:
        """
        Position of O1 along z0 [m].
        """
    @z1.setter
    def z1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...

class ChainLengths:
    """
    Link lengths l1..l4 of the chain, section 3 [m].
    """

    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: ChainLengths) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float, float]: ...
    def __init__(
        self,
        l1: typing.SupportsFloat | typing.SupportsIndex,
        l2: typing.SupportsFloat | typing.SupportsIndex,
        l3: typing.SupportsFloat | typing.SupportsIndex,
        l4: typing.SupportsFloat | typing.SupportsIndex,
    ) -> None: ...
    def __ne__(self, arg0: ChainLengths) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    @property
    def l1(self) -> float:
        """
        O1 to the rear pitch axis; 2·l1 is the rear unit's length [m].
        """
    @l1.setter
    def l1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def l2(self) -> float:
        """
        Rear pitch axis to steer axis [m].
        """
    @l2.setter
    def l2(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def l3(self) -> float:
        """
        Steer axis to front pitch axis [m].
        """
    @l3.setter
    def l3(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def l4(self) -> float:
        """
        Front pitch axis to O5; 2·l4 is the front unit's length [m].
        """
    @l4.setter
    def l4(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...

class JointAngles:
    """
    The four joint angles (theta_r, phi, psi, theta_f) [rad].
    """

    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: JointAngles) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float, float]: ...
    def __init__(
        self,
        theta_r: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        phi: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        psi: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        theta_f: typing.SupportsFloat | typing.SupportsIndex = 0.0,
    ) -> None: ...
    def __ne__(self, arg0: JointAngles) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    @property
    def phi(self) -> float:
        """
        φ, steer about z [rad]; > 0 turns the front unit left.
        """
    @phi.setter
    def phi(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def psi(self) -> float:
        """
        ψ, passive roll about x [rad].
        """
    @psi.setter
    def psi(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def theta_f(self) -> float:
        """
        θf, front pitch about y [rad].
        """
    @theta_f.setter
    def theta_f(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def theta_r(self) -> float:
        """
        θr, rear pitch about y [rad]; > 0 turns the front down.
        """
    @theta_r.setter
    def theta_r(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...

class CylinderSpec:
    """
    A cylinder type: pin-to-pin length from retracted_length to retracted_length + stroke [m] (section 5: mounting distance 150 mm, stroke 53 mm), and optionally the bore and rod diameters [m] (not in the paper; both or neither, rod < bore), which the oil volumes and pressure torques need.
    """

    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def paper() -> CylinderSpec:
        """
        The paper's type: 0.150 m retracted, 0.053 m stroke, no diameters.
        """
    def __eq__(self, arg0: CylinderSpec) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float | None, float | None]: ...
    def __init__(
        self,
        retracted_length: typing.SupportsFloat | typing.SupportsIndex,
        stroke: typing.SupportsFloat | typing.SupportsIndex,
        bore_diameter: typing.SupportsFloat | typing.SupportsIndex | None = None,
        rod_diameter: typing.SupportsFloat | typing.SupportsIndex | None = None,
    ) -> None: ...
    def __ne__(self, arg0: CylinderSpec) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def contains(self, length: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        min_length ≤ length ≤ max_length.
        """
    def has_areas(self) -> bool:
        """
        True if bore_diameter and rod_diameter are given.
        """
    @property
    def annulus_area(self) -> float:
        """
        π/4·(D² − d²) [m²], where the rod-side pressure acts; ValueError without diameters.
        """
    @property
    def bore_diameter(self) -> float | None:
        """
        Piston (bore) diameter D [m], or None; not in the paper. Set it with rod_diameter, or build a new spec.
        """
    @bore_diameter.setter
    def bore_diameter(self, arg1: typing.SupportsFloat | typing.SupportsIndex | None) -> None: ...
    @property
    def max_length(self) -> float:
        """
        retracted_length + stroke [m].
        """
    @property
    def min_length(self) -> float:
        """
        retracted_length [m].
        """
    @property
    def piston_area(self) -> float:
        """
        π/4·D² [m²], where the cap-side pressure acts; ValueError without diameters.
        """
    @property
    def retracted_length(self) -> float:
        """
        Pin-to-pin length fully retracted, the mounting distance [m].
        """
    @retracted_length.setter
    def retracted_length(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def rod_diameter(self) -> float | None:
        """
        Piston rod diameter d < D [m], or None; not in the paper.
        """
    @rod_diameter.setter
    def rod_diameter(self, arg1: typing.SupportsFloat | typing.SupportsIndex | None) -> None: ...
    @property
    def stroke(self) -> float:
        """
        Extension from retracted to extended [m].
        """
    @stroke.setter
    def stroke(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...

class CylinderLinkage:
    """
    A cylinder pinned across one revolute joint: l(θ)² = k0 + kc·cos θ + ks·sin θ [m², rad], the common form of eqs. (11), (12), (22), (25). Methods take scalars or float arrays of any shape, elementwise.
    """

    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def from_pins(
        fixed_pin: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"],
        moving_pin: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"],
    ) -> CylinderLinkage:
        """
        From planar pin positions (2,) [m] about the joint axis at the origin; `moving_pin` is at θ = 0 and turns counter-clockwise by θ.
        """
    def __eq__(self, arg0: CylinderLinkage) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float]: ...
    def __init__(
        self,
        k0: typing.SupportsFloat | typing.SupportsIndex,
        kc: typing.SupportsFloat | typing.SupportsIndex,
        ks: typing.SupportsFloat | typing.SupportsIndex,
    ) -> None: ...
    def __ne__(self, arg0: CylinderLinkage) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def angle(self, length: typing.Any) -> typing.Any:
        """
        Closed-form inverse on the neutral branch [rad], elementwise over length [m] of any shape; ValueError outside [min_length(), max_length()].
        """
    def branch(self) -> tuple[float, float]:
        """
        The neutral branch (lo, hi) between the dead centres; lo < 0 < hi, hi − lo = π [rad].
        """
    def direction(self) -> int:
        """
        +1 if l grows with θ through 0, else −1.
        """
    def length(self, theta: typing.Any) -> typing.Any:
        """
        Pin-to-pin length l(θ) [m], elementwise over theta [rad] of any shape.
        """
    def length_squared(self, theta: typing.Any) -> typing.Any:
        """
        l(θ)² = k0 + kc cos θ + ks sin θ [m²], elementwise over theta [rad] of any shape.
        """
    def max_length(self) -> float:
        """
        √(k0 + R), at the max-length dead centre [m].
        """
    def max_length_angle(self) -> float:
        """
        Dead centre of greatest length [rad].
        """
    def min_length(self) -> float:
        """
        √(k0 − R), at the min-length dead centre [m].
        """
    def min_length_angle(self) -> float:
        """
        Dead centre of least length [rad].
        """
    def moment_arm(self, theta: typing.Any) -> typing.Any:
        """
        dl/dθ = (ks cos θ − kc sin θ) / (2 l) [m/rad], elementwise over theta [rad] of any shape.
        """
    def neutral_length(self) -> float:
        """
        l(0) [m].
        """
    @property
    def k0(self) -> float:
        """
        Constant term [m²].
        """
    @property
    def kc(self) -> float:
        """
        cos θ coefficient [m²].
        """
    @property
    def ks(self) -> float:
        """
        sin θ coefficient [m²].
        """

class SteerGeometry:
    """
    Steer trapezoid of Fig. 4(b), eqs. (7)–(13) [m]: A, B on one body, C, D on the other, which turns by φ about the steer axis G.
    """

    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: SteerGeometry) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float, float]: ...
    def __init__(
        self,
        ab: typing.SupportsFloat | typing.SupportsIndex,
        cd: typing.SupportsFloat | typing.SupportsIndex,
        ge: typing.SupportsFloat | typing.SupportsIndex,
        gf: typing.SupportsFloat | typing.SupportsIndex,
    ) -> None: ...
    def __ne__(self, arg0: SteerGeometry) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def left_linkage(self) -> CylinderLinkage:
        """
        Cylinder AD (left, y > 0), eq. (12) corrected (errata E1).
        """
    def right_linkage(self) -> CylinderLinkage:
        """
        Cylinder BC (right, y < 0), eq. (11).
        """
    @property
    def ab(self) -> float:
        """
        l_AB, between the pins A and B [m].
        """
    @ab.setter
    def ab(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def cd(self) -> float:
        """
        l_CD, between the pins C and D [m].
        """
    @cd.setter
    def cd(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def ge(self) -> float:
        """
        l_GE, steer axis G to the line CD [m].
        """
    @ge.setter
    def ge(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def gf(self) -> float:
        """
        l_GF, steer axis G to the line AB [m].
        """
    @gf.setter
    def gf(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...

class RearPitchGeometry:
    """
    Rear pitch mechanism of Fig. 6, eqs. (18)–(22) [m]; pitch axis at B, moving pin F, fixed pin E.
    """

    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: RearPitchGeometry) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float, float, float]: ...
    def __init__(
        self,
        ab: typing.SupportsFloat | typing.SupportsIndex,
        af: typing.SupportsFloat | typing.SupportsIndex,
        bc: typing.SupportsFloat | typing.SupportsIndex,
        cd: typing.SupportsFloat | typing.SupportsIndex,
        de: typing.SupportsFloat | typing.SupportsIndex,
    ) -> None: ...
    def __ne__(self, arg0: RearPitchGeometry) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def linkage(self) -> CylinderLinkage:
        """
        Cylinder EF, eq. (22).
        """
    @property
    def ab(self) -> float:
        """
        l_AB, A to the pitch axis B along AC [m].
        """
    @ab.setter
    def ab(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def af(self) -> float:
        """
        l_AF, line AC to the moving pin F [m].
        """
    @af.setter
    def af(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def bc(self) -> float:
        """
        l_BC, B to C along AC [m].
        """
    @bc.setter
    def bc(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def cd(self) -> float:
        """
        l_CD, line AC to D [m].
        """
    @cd.setter
    def cd(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def de(self) -> float:
        """
        l_DE, D to the fixed pin E [m].
        """
    @de.setter
    def de(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...

class FrontPitchGeometry:
    """
    Front pitch mechanism of Fig. 7, eqs. (25)–(26) [m]; pitch axis at A, moving pin D, fixed pin C.
    """

    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: FrontPitchGeometry) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float]: ...
    def __init__(
        self,
        ab: typing.SupportsFloat | typing.SupportsIndex,
        bc: typing.SupportsFloat | typing.SupportsIndex,
        ad: typing.SupportsFloat | typing.SupportsIndex,
    ) -> None: ...
    def __ne__(self, arg0: FrontPitchGeometry) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def linkage(self) -> CylinderLinkage:
        """
        Cylinder CD, eq. (25).
        """
    @property
    def ab(self) -> float:
        """
        l_AB, pitch axis A to B [m].
        """
    @ab.setter
    def ab(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def ad(self) -> float:
        """
        l_AD, pitch axis A to the moving pin D [m].
        """
    @ad.setter
    def ad(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...
    @property
    def bc(self) -> float:
        """
        l_BC, B to the fixed pin C [m].
        """
    @bc.setter
    def bc(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None: ...

class Cylinder:
    """
    The cylinders: two steer (BC right, AD left), rear pitch (a pair), front pitch.

    Members:

      steer_right : Steer cylinder BC, right side (y < 0), Fig. 4(b).

      steer_left : Steer cylinder AD, left side (y > 0), Fig. 4(b).

      rear_pitch : The two rear pitch cylinders EF, Fig. 6.

      front_pitch : The front pitch cylinder CD, Fig. 7.
    """

    __members__: typing.ClassVar[dict[str, Cylinder]]
    front_pitch: typing.ClassVar[Cylinder]
    rear_pitch: typing.ClassVar[Cylinder]
    steer_left: typing.ClassVar[Cylinder]
    steer_right: typing.ClassVar[Cylinder]
    @typing.overload
    def __eq__(self, other: Cylinder) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __int__(self) -> int: ...
    @typing.overload
    def __ne__(self, other: Cylinder) -> bool: ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __str__(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class LimitKind:
    """
    What stops a joint at one end of its range.

    Members:

      min_length : The cylinder is fully retracted.

      max_length : The cylinder is fully extended.

      dead_centre : dl/dθ = 0: the cylinder cannot drive the joint further.
    """

    __members__: typing.ClassVar[dict[str, LimitKind]]
    dead_centre: typing.ClassVar[LimitKind]
    max_length: typing.ClassVar[LimitKind]
    min_length: typing.ClassVar[LimitKind]
    @typing.overload
    def __eq__(self, other: LimitKind) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __int__(self) -> int: ...
    @typing.overload
    def __ne__(self, other: LimitKind) -> bool: ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __str__(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class RangeLimit:
    """
    The cylinder and the kind of limit that end a joint range.
    """

    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: RangeLimit) -> bool: ...
    def __init__(self, cylinder: Cylinder, kind: LimitKind) -> None: ...
    def __ne__(self, arg0: RangeLimit) -> bool: ...
    def __repr__(self) -> str: ...
    @property
    def cylinder(self) -> Cylinder:
        """
        The Cylinder that ends the range.
        """
    @property
    def kind(self) -> LimitKind:
        """
        The LimitKind: a stroke end or a dead centre.
        """

class JointRange:
    """
    A joint range [lo, hi] ∋ 0 [rad] and what limits each end; indexable as (lo, hi).
    """

    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: JointRange) -> bool: ...
    def __getitem__(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> float: ...
    def __iter__(self) -> collections.abc.Iterator: ...
    def __len__(self) -> int: ...
    def __ne__(self, arg0: JointRange) -> bool: ...
    def __repr__(self) -> str: ...
    def contains(self, angle: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        lo ≤ angle ≤ hi.
        """
    @property
    def hi(self) -> float:
        """
        Upper end [rad].
        """
    @property
    def hi_limit(self) -> RangeLimit:
        """
        What stops the joint at hi.
        """
    @property
    def lo(self) -> float:
        """
        Lower end [rad].
        """
    @property
    def lo_limit(self) -> RangeLimit:
        """
        What stops the joint at lo.
        """

class JointRanges:
    """
    Ranges of the steer φ, rear pitch θr and front pitch θf (section 5).
    """
    def __repr__(self) -> str: ...
    @property
    def front_pitch(self) -> JointRange:
        """
        Range of θf [rad].
        """
    @property
    def rear_pitch(self) -> JointRange:
        """
        Range of θr [rad].
        """
    @property
    def steer(self) -> JointRange:
        """
        Range of φ [rad].
        """

class RollLimits:
    """
    Stops of the passive roll ψ [rad], lo ≤ 0 ≤ hi; indexable as (lo, hi).
    """

    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: RollLimits) -> bool: ...
    def __getitem__(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> float: ...
    def __getstate__(self) -> tuple[float, float]: ...
    def __init__(
        self, lo: typing.SupportsFloat | typing.SupportsIndex, hi: typing.SupportsFloat | typing.SupportsIndex
    ) -> None: ...
    def __iter__(self) -> collections.abc.Iterator: ...
    def __len__(self) -> int: ...
    def __ne__(self, arg0: RollLimits) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    @property
    def hi(self) -> float:
        """
        Upper roll stop [rad], ≥ 0.
        """
    @property
    def lo(self) -> float:
        """
        Lower roll stop [rad], ≤ 0.
        """

class Mechanism:
    """
    The articulated steering mechanism: chain (section 3), steer and pitch cylinder linkages (section 4), one cylinder type for all five cylinders, and roll stops. The neutral position must lie inside every stroke. Fields return copies; assign a whole new value (m.steer = SteerGeometry(...)) or use replace() to change one. Threads: one Mechanism may serve calls from any number of threads at once (the batch calls release the GIL; results are those of serial calls, bit for bit), but do not assign a field while another thread is calling it: share a replace()d copy instead (docs/threads.md).
    """

    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def reference() -> Mechanism:
        """
        The reference design (docs/reference-design.md), which reproduces the paper's ranges.
        """
    def __eq__(self, arg0: Mechanism) -> bool: ...
    def __getstate__(
        self,
    ) -> tuple[ChainLengths, SteerGeometry, RearPitchGeometry, FrontPitchGeometry, CylinderSpec, RollLimits]: ...
    def __init__(
        self,
        chain: ChainLengths,
        steer: SteerGeometry,
        rear_pitch: RearPitchGeometry,
        front_pitch: FrontPitchGeometry,
        cylinder: CylinderSpec,
        roll_limits: typing.Any,
    ) -> None: ...
    def __ne__(self, arg0: Mechanism) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def articulated_path(
        self,
        t: typing.Any,
        phi: typing.Any,
        speed: typing.Any = 1.0,
        *,
        start: typing.Any = ...,
        substeps: typing.Any = 10,
        check_limits: bool = True,
    ) -> typing.Any:
        """
        Paths of both units for a steering profile (planar kinematic model, no track slip; not in the paper, docs/vehicle.md): O1 moves at `speed` along the rear heading chi, chi' = (v sin phi - b phi') / (a cos phi + b), O5 = O1 + a e(chi) + b e(chi + phi), a = l1 + l2, b = l3 + l4. t: (n,) strictly increasing times [s], n >= 2. phi: (n,) steer angles [rad], or a callable called once with the array t (returning (n,) or a scalar); linear between samples. speed: scalar or (n,) [m/s], linear between samples. start: PlanarPose or (x, y, heading) of O1 [m, m, rad]. substeps: RK4 steps per interval, 1..10000. check_limits: ValueError for phi outside the steer range. Returns a VehiclePath(t, phi, rear (n, 3), front (n, 3), offtracking (n,)): rows (x, y, heading) of O1 and O5, and the signed distance of O1 from the path O5 has traced [m], positive to the right of it, NaN where O1 has no foot on it yet.
        """
    def cylinder_lengths(
        self, theta_r: typing.Any, phi: typing.Any, theta_f: typing.Any, check_limits: bool = True
    ) -> typing.Any:
        """
        Pin-to-pin cylinder lengths [m] at (θr, φ, θf), broadcast together: a CylinderLengths with steer_right (BC, eq. (11)), steer_left (AD, eq. (12) corrected), rear_pitch (EF, eq. (22)) and front_pitch (CD, eq. (25)), each float64 of the broadcast shape. check_limits as for forward().
        """
    def forward(
        self,
        theta_r: typing.Any,
        phi: typing.Any,
        psi: typing.Any,
        theta_f: typing.Any,
        rear_pose: typing.Any = None,
        check_limits: bool = True,
        *,
        out: typing.Any = None,
        threads: typing.Any = None,
    ) -> typing.Any:
        """
        ⁰T₅, eq. (6): float64 array (..., 4, 4). theta_r, phi, psi, theta_f: joint angles [rad], scalars or arrays that broadcast together (integer and float dtypes are promoted to float64). check_limits: if True (default), ValueError for an angle outside its joint range or the roll limits; if False, the chain is evaluated at any finite angle. rear_pose: (..., 6) as (x1, y1, z1, psi1, theta1, phi1) [m, rad] or a RearPose, zeros if None. out: None (a new array) or an existing C-contiguous, writeable float64 numpy.ndarray of exactly the result shape, which is filled and returned (it may be one of the inputs); anything else raises TypeError (not an ndarray, not float64) or ValueError (shape, layout). threads: None (every hardware thread for batches of 32768 configurations or more, one below) or a count; the result is the same bit for bit whatever the count.
        """
    def frames(
        self,
        theta_r: typing.Any,
        phi: typing.Any,
        psi: typing.Any,
        theta_f: typing.Any,
        rear_pose: typing.Any = None,
        check_limits: bool = True,
    ) -> numpy.typing.NDArray[numpy.float64]:
        """
        ⁰T₁ … ⁰T₅, eq. (6): float64 array (..., 5, 4, 4). theta_r, phi, psi, theta_f: joint angles [rad], scalars or arrays that broadcast together (integer and float dtypes are promoted to float64). check_limits: if True (default), ValueError for an angle outside its joint range or the roll limits; if False, the chain is evaluated at any finite angle.
        """
    def front_center(
        self,
        theta_r: typing.Any,
        phi: typing.Any,
        psi: typing.Any,
        theta_f: typing.Any,
        check_limits: bool = True,
        *,
        out: typing.Any = None,
        threads: typing.Any = None,
    ) -> typing.Any:
        """
        O5, the front unit's centre, in the rear frame 1: float64 array (..., 3) [m]. theta_r, phi, psi, theta_f: joint angles [rad], scalars or arrays that broadcast together (integer and float dtypes are promoted to float64). check_limits: if True (default), ValueError for an angle outside its joint range or the roll limits; if False, the chain is evaluated at any finite angle. out: None (a new array) or an existing C-contiguous, writeable float64 numpy.ndarray of exactly the result shape, which is filled and returned (it may be one of the inputs); anything else raises TypeError (not an ndarray, not float64) or ValueError (shape, layout). threads: None (every hardware thread for batches of 32768 configurations or more, one below) or a count; the result is the same bit for bit whatever the count.
        """
    def joint_angles(
        self,
        steer_right: typing.Any = None,
        steer_left: typing.Any = None,
        rear_pitch: typing.Any = None,
        front_pitch: typing.Any = None,
        out_of_stroke: str = "raise",
    ) -> typing.Any:
        """
        Joint angles from pin-to-pin cylinder lengths [m] (closed-form inverse on the neutral branch, eqs. (11), (12), (22), (25)): an ActuatedAngles(theta_r, phi, theta_f) [rad], each float64 of the shape of its length (the two steer lengths broadcast together), None where no length was given. Both steer lengths may be given; they must describe one φ. A length outside the stroke, or one that maps outside the joint range, raises ValueError, or gives NaN with out_of_stroke='nan'.
        """
    def joint_ranges(self) -> JointRanges:
        """
        Ranges of φ, θr, θf: the interval around 0 in which every cylinder of the joint is within its stroke and its relation monotone, with what limits each end (section 5).
        """
    def linkage(self, cylinder: Cylinder) -> CylinderLinkage:
        """
        The CylinderLinkage of one cylinder.
        """
    def min_turning_radius(self) -> typing.Any:
        """
        The tightest turns, at the ends of the steer range: a MinTurningRadius(phi_left, left, phi_right, right), phi_left = steer range hi and phi_right = lo [rad], left and right TurningRadius [m] (see turning_radius).
        """
    def nose_rise(
        self,
        samples: typing.Any = 101,
        *,
        nose: typing.Any = None,
        theta_r: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        phi: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        psi: typing.SupportsFloat | typing.SupportsIndex = 0.0,
    ) -> typing.Any:
        """
        The front unit's nose as the front pitch cylinder strokes (active control mode, section 2; docs/vehicle.md): a NoseRise(front_pitch (samples,) cylinder lengths [m] increasing across the range of theta_f, theta_f (samples,) [rad] (inverse of eq. (25)), nose (samples, 3) the point in the rear frame [m] (nose[:, 2] its height), dz_dl (samples,) d(height)/d(length) [m/m]). nose: a point (3,) of the front unit in frame 5 [m], default (l4, 0, 0), the front end of its centre line. theta_r, phi, psi: the other joints, held [rad]. With the library's conventions dz_dl > 0: retracting the cylinder lowers the nose (docs/errata.md).
        """
    def orientation_ik(
        self,
        R: typing.Any = None,
        *,
        yaw: typing.Any = None,
        pitch: typing.Any = None,
        roll: typing.Any = None,
        policy: typing.Any = None,
        theta_r: typing.Any = None,
        unreachable: str = "raise",
        tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09,
    ) -> typing.Any:
        """
        Orientation IK: joints with 1R5 = Ry(theta_r) Rz(phi) Rx(psi) Ry(theta_f) (eqs. (2)-(5)) equal to the target, within the joint ranges. Not in the paper; docs/inverse-kinematics.md. R: rotation matrices (..., 3, 3) of the front unit relative to the rear (finite, max |R^T R - I| <= 1e-6, det > 0), or yaw, pitch, roll [rad] (Rz Ry Rx as in eq. (1); missing ones are 0), broadcast together. policy: a PitchPolicy or its name; default 'max_margin' (or 'fixed_rear' when theta_r [rad] is given, which broadcasts with the targets). unreachable: 'raise' (UnreachableError, whose .nearest is the nearest reachable solution) or 'nearest' (return it, reachable False). tolerance: the largest residual [rad] that counts as reached. Returns an IKSolution(joints, lengths, stroke_margin, residual, reachable) of arrays of the broadcast shape (NumPy scalars for one target): joints an IKJoints(theta_r, phi, psi, theta_f) [rad] within the joint ranges and roll limits (so m.forward(*sol.joints) evaluates them), lengths the pin-to-pin CylinderLengths [m] (eqs. (11), (12), (22), (25)), stroke_margin per cylinder min(l - l_min, l_max - l) [m], residual the distance from the target, reachable (bool) residual <= tolerance. residual: the rotation angle between 1R5(joints) and the target [rad].
        """
    def point_in_rear(
        self,
        point: typing.Any,
        theta_r: typing.Any,
        phi: typing.Any,
        psi: typing.Any,
        theta_f: typing.Any,
        check_limits: bool = True,
        *,
        out: typing.Any = None,
        threads: typing.Any = None,
    ) -> typing.Any:
        """
        A point of the front unit, point (..., 3) in frame 5 [m] (e.g. its nose), in the rear frame 1: ¹T₅ p, float64 array (..., 3) [m]. theta_r, phi, psi, theta_f: joint angles [rad], scalars or arrays that broadcast together (integer and float dtypes are promoted to float64). check_limits: if True (default), ValueError for an angle outside its joint range or the roll limits; if False, the chain is evaluated at any finite angle. out: None (a new array) or an existing C-contiguous, writeable float64 numpy.ndarray of exactly the result shape, which is filled and returned (it may be one of the inputs); anything else raises TypeError (not an ndarray, not float64) or ValueError (shape, layout). threads: None (every hardware thread for batches of 32768 configurations or more, one below) or a count; the result is the same bit for bit whatever the count.
        """
    def point_in_world(
        self,
        point: typing.Any,
        theta_r: typing.Any,
        phi: typing.Any,
        psi: typing.Any,
        theta_f: typing.Any,
        rear_pose: typing.Any = None,
        check_limits: bool = True,
        *,
        out: typing.Any = None,
        threads: typing.Any = None,
    ) -> typing.Any:
        """
        A point of the front unit, point (..., 3) in frame 5 [m], in the world frame 0: ⁰T₅ p, float64 array (..., 3) [m]. rear_pose: (..., 6), zeros if None. theta_r, phi, psi, theta_f: joint angles [rad], scalars or arrays that broadcast together (integer and float dtypes are promoted to float64). check_limits: if True (default), ValueError for an angle outside its joint range or the roll limits; if False, the chain is evaluated at any finite angle. out: None (a new array) or an existing C-contiguous, writeable float64 numpy.ndarray of exactly the result shape, which is filled and returned (it may be one of the inputs); anything else raises TypeError (not an ndarray, not float64) or ValueError (shape, layout). threads: None (every hardware thread for batches of 32768 configurations or more, one below) or a count; the result is the same bit for bit whatever the count.
        """
    def position_ik(
        self,
        target: typing.Any,
        *,
        unreachable: str = "raise",
        tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09,
    ) -> typing.Any:
        """
        Position IK: joints that put O5 (front_center) at target (..., 3) in the rear frame [m], within the joint ranges; of the one-parameter family of solutions the one nearest the neutral position (smallest theta_r^2 + phi^2 + psi^2 + theta_f^2). Not in the paper; docs/inverse-kinematics.md. unreachable: 'raise' (UnreachableError with .nearest, the least-squares point) or 'nearest'. tolerance: the largest residual [m] that counts as reached. Returns an IKSolution(joints, lengths, stroke_margin, residual, reachable) of arrays of the broadcast shape (NumPy scalars for one target): joints an IKJoints(theta_r, phi, psi, theta_f) [rad] within the joint ranges and roll limits (so m.forward(*sol.joints) evaluates them), lengths the pin-to-pin CylinderLengths [m] (eqs. (11), (12), (22), (25)), stroke_margin per cylinder min(l - l_min, l_max - l) [m], residual the distance from the target, reachable (bool) residual <= tolerance. residual: |O5(joints) - target| [m].
        """
    def replace(self, **kwargs) -> Mechanism:
        """
        A copy with the given fields (chain=, steer=, rear_pitch=, front_pitch=, cylinder=, roll_limits=) replaced, validated like a new Mechanism.
        """
    def turning_radius(self, phi: typing.Any, check_limits: bool = True) -> typing.Any:
        """
        Steady turning radii [m] at steer angle phi [rad] (broadcast): a TurningRadius(rear, front), the signed radii of the paths of O1 and O5, R_rear = (a cos phi + b) / sin phi and R_front = (a + b cos phi) / sin phi with a = l1 + l2 and b = l3 + l4 (planar model, no track slip; not in the paper, docs/vehicle.md). Positive for a left turn (phi > 0), negative for a right turn, inf for phi = 0. check_limits: ValueError for phi outside the steer range (always for |phi| >= pi/2).
        """
    def workspace(
        self,
        n_steer: typing.Any,
        n_rear: typing.Any,
        n_front: typing.Any,
        n_roll: typing.Any = 1,
        by: str = "cylinder",
        roll: typing.Any = None,
        threads: typing.Any = None,
        out: typing.Any = None,
        joints: bool = True,
        poses: bool = False,
        progress: typing.Any = None,
    ) -> typing.Any:
        """
        The workspace of the front unit relative to the rear unit (section 5, Fig. 11) on a grid: an asmkin.Workspace with points (N, 3) float64 [m] (O5 in the rear frame), joints (N, 4) (theta_r, phi, psi, theta_f) [rad] if joints=True, poses (N, 4, 4) ¹T₅ if poses=True, and shape (n_rear, n_steer, n_roll, n_front), the C-order layout of the N points. out: a writeable C-contiguous float64 (N, 3) array for the points. A grid that would not fit in memory raises WorkspaceTooLargeError (a MemoryError) before anything is allocated: use workspace_voxels or workspace_bounds. n_steer, n_rear, n_front, n_roll: samples of φ, θr, θf, ψ (positive integers; one sample is the neutral angle). by: 'cylinder' spreads each cylinder's length evenly across its usable stroke (the steer by the extending cylinder, symmetric in φ); 'angle' spreads each joint angle evenly across its range, ends included. roll: (lo, hi) [rad] within the roll limits, default the roll limits. threads: None for every hardware thread; results are identical bit for bit whatever the count. progress: None (a bar for large grids on a terminal), True, False, or a callable taking the fraction done.
        """
    def workspace_bounds(
        self,
        n_steer: typing.Any,
        n_rear: typing.Any,
        n_front: typing.Any,
        n_roll: typing.Any = 1,
        by: str = "cylinder",
        roll: typing.Any = None,
        threads: typing.Any = None,
        progress: typing.Any = None,
    ) -> WorkspaceBounds:
        """
        Axis-aligned bounds and per-axis extents of the workspace, streamed in bounded memory: a WorkspaceBounds. n_steer, n_rear, n_front, n_roll: samples of φ, θr, θf, ψ (positive integers; one sample is the neutral angle). by: 'cylinder' spreads each cylinder's length evenly across its usable stroke (the steer by the extending cylinder, symmetric in φ); 'angle' spreads each joint angle evenly across its range, ends included. roll: (lo, hi) [rad] within the roll limits, default the roll limits. threads: None for every hardware thread; results are identical bit for bit whatever the count. progress: None (a bar for large grids on a terminal), True, False, or a callable taking the fraction done.
        """
    def workspace_voxels(
        self,
        resolution: typing.SupportsFloat | typing.SupportsIndex,
        n_steer: typing.Any,
        n_rear: typing.Any,
        n_front: typing.Any,
        n_roll: typing.Any = 1,
        by: str = "cylinder",
        roll: typing.Any = None,
        threads: typing.Any = None,
        progress: typing.Any = None,
    ) -> WorkspaceVoxels:
        """
        A voxel occupancy grid of the workspace at `resolution` [m], streamed: no point is stored, so 10⁹ samples and more run in bounded memory (at most 64 MiB of voxels a thread; a finer grid raises WorkspaceTooLargeError). Returns WorkspaceVoxels with occupied_count, occupied_volume [m³], bounds, occupancy() and centers(). n_steer, n_rear, n_front, n_roll: samples of φ, θr, θf, ψ (positive integers; one sample is the neutral angle). by: 'cylinder' spreads each cylinder's length evenly across its usable stroke (the steer by the extending cylinder, symmetric in φ); 'angle' spreads each joint angle evenly across its range, ends included. roll: (lo, hi) [rad] within the roll limits, default the roll limits. threads: None for every hardware thread; results are identical bit for bit whatever the count. progress: None (a bar for large grids on a terminal), True, False, or a callable taking the fraction done.
        """
    @property
    def chain(self) -> ChainLengths:
        """
        ChainLengths (copy).
        """
    @chain.setter
    def chain(self, arg1: typing.Any) -> None: ...
    @property
    def cylinder(self) -> CylinderSpec:
        """
        CylinderSpec shared by all five cylinders (copy).
        """
    @cylinder.setter
    def cylinder(self, arg1: typing.Any) -> None: ...
    @property
    def front_pitch(self) -> FrontPitchGeometry:
        """
        FrontPitchGeometry (copy).
        """
    @front_pitch.setter
    def front_pitch(self, arg1: typing.Any) -> None: ...
    @property
    def rear_pitch(self) -> RearPitchGeometry:
        """
        RearPitchGeometry (copy).
        """
    @rear_pitch.setter
    def rear_pitch(self, arg1: typing.Any) -> None: ...
    @property
    def roll_limits(self) -> RollLimits:
        """
        RollLimits (lo, hi) of the passive roll [rad] (copy).
        """
    @roll_limits.setter
    def roll_limits(self, arg1: typing.Any) -> None: ...
    @property
    def steer(self) -> SteerGeometry:
        """
        SteerGeometry (copy).
        """
    @steer.setter
    def steer(self, arg1: typing.Any) -> None: ...

class WorkspaceTooLargeError(MemoryError):
    pass

class WorkspaceCancelled(RuntimeError):
    pass

class WorkspaceBounds:
    """
    Axis-aligned bounds of a streamed workspace [m].
    """
    def __repr__(self) -> str: ...
    @property
    def count(self) -> int:
        """
        Samples visited.
        """
    @property
    def extent(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        max − min (3,) [m].
        """
    @property
    def max(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Largest x, y, z of O5 (3,) [m].
        """
    @property
    def min(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Smallest x, y, z of O5 (3,) [m].
        """

class WorkspaceVoxels:
    """
    A voxel occupancy grid of a streamed workspace. Voxel (i, j, k) covers origin + resolution·[i, i+1) × [j, j+1) × [k, k+1) [m].
    """
    def __repr__(self) -> str: ...
    def centers(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Centres of the occupied voxels, (occupied_count, 3) float64 [m].
        """
    def occupancy(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        The occupancy as a bool array of `shape` (one byte a voxel: 8× the packed grid).
        """
    @property
    def bounds(self) -> WorkspaceBounds:
        """
        Bounds of the samples.
        """
    @property
    def occupied_count(self) -> int:
        """
        Occupied voxels.
        """
    @property
    def occupied_volume(self) -> float:
        """
        occupied_count · resolution³ [m³].
        """
    @property
    def origin(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Corner of voxel (0, 0, 0) (3,) [m].
        """
    @property
    def resolution(self) -> float:
        """
        Voxel edge [m].
        """
    @property
    def shape(self) -> typing.Annotated[list[int], "FixedSize(3)"]:
        """
        Voxels along x, y, z.
        """

class Joint:
    """
    The four joints of the chain (section 3), named after their angles.

    Members:

      theta_r : Rear pitch θr, driven by the two rear pitch cylinders.

      phi : Steer φ, driven by the two steer cylinders.

      psi : Roll ψ, passive: no cylinder.

      theta_f : Front pitch θf, driven by the front pitch cylinder.
    """

    __members__: typing.ClassVar[dict[str, Joint]]
    phi: typing.ClassVar[Joint]
    psi: typing.ClassVar[Joint]
    theta_f: typing.ClassVar[Joint]
    theta_r: typing.ClassVar[Joint]
    @typing.overload
    def __eq__(self, other: Joint) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __int__(self) -> int: ...
    @typing.overload
    def __ne__(self, other: Joint) -> bool: ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __str__(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class Mode:
    """
    The operating modes of section 2 (docs/modes.md): FLOAT (oil flows freely, every joint follows an imposed motion), LOCK (oil stopped: steer and pitches held), ACTIVE (the valves drive the cylinders). The roll is passive in all three.

    Members:

      FLOAT : "Float": the oil flows into and out of the cylinders freely.

      LOCK : "Lock": the oil movement is completely stopped.

      ACTIVE : "Active control": the valves extend and retract the cylinders.
    """

    ACTIVE: typing.ClassVar[Mode]
    FLOAT: typing.ClassVar[Mode]
    LOCK: typing.ClassVar[Mode]
    __members__: typing.ClassVar[dict[str, Mode]]
    @typing.overload
    def __eq__(self, other: Mode) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __int__(self) -> int: ...
    @typing.overload
    def __ne__(self, other: Mode) -> bool: ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __str__(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class RangeEnd:
    """
    Which end of a joint's interval.

    Members:

      lo

      hi
    """

    __members__: typing.ClassVar[dict[str, RangeEnd]]
    hi: typing.ClassVar[RangeEnd]
    lo: typing.ClassVar[RangeEnd]
    @typing.overload
    def __eq__(self, other: RangeEnd) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __int__(self) -> int: ...
    @typing.overload
    def __ne__(self, other: RangeEnd) -> bool: ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __str__(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class ModeError(RuntimeError):
    """
    An action the current operating mode forbids: command() outside ACTIVE, or a motion imposed on a hydraulic joint (theta_r, phi, theta_f) outside FLOAT. A RuntimeError; the message names the mode and the joint, and the attributes `mode` (Mode) and `joint` (Joint) hold them.
    """

class JointStop:
    """
    A joint an imposed motion drove past an end of its interval, and where it stopped: joint (Joint), end (RangeEnd), requested and reached angles [rad], and limit, the RangeLimit (cylinder and stroke end or dead centre) of that end, None for the roll stop.
    """

    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: JointStop) -> bool: ...
    def __ne__(self, arg0: JointStop) -> bool: ...
    def __repr__(self) -> str: ...
    @property
    def end(self) -> RangeEnd:
        """
        The RangeEnd (lo or hi) where it stopped.
        """
    @property
    def joint(self) -> Joint:
        """
        The Joint that was stopped.
        """
    @property
    def limit(self) -> RangeLimit | None:
        """
        RangeLimit of that end, or None for the roll stop.
        """
    @property
    def reached(self) -> float:
        """
        The end where the joint stopped [rad].
        """
    @property
    def requested(self) -> float:
        """
        The angle imposed [rad].
        """

class MotionResult:
    """
    The outcome of Articulation.command() or impose(): joints (JointAngles) and cylinder_lengths (CylinderLengths [m]) after the motion, stops (list of JointStop) and oil_volumes (OilVolumes [m³] of the motion, None unless the cylinder type has bore and rod diameters).
    """
    def __repr__(self) -> str: ...
    @property
    def cylinder_lengths(self) -> typing.Any:
        """
        CylinderLengths [m] after the motion.
        """
    @property
    def joints(self) -> JointAngles:
        """
        JointAngles after the motion (copy).
        """
    @property
    def oil_volumes(self) -> typing.Any:
        """
        OilVolumes [m³] displaced by the motion; None unless the cylinder type has bore and rod diameters.
        """
    @property
    def stops(self) -> list[JointStop]:
        """
        JointStop of each joint stopped at an end (list, maybe empty).
        """

class Articulation:
    """
    The mechanism in operation: its joint state and operating mode (section 2, docs/modes.md). Starts at the neutral position (all joint angles 0). `mode` can be read and set at any time; setting it keeps the state. The default mode is LOCK, the safe one (oil stopped). Stateful: each call holds the GIL, so a shared Articulation is never corrupted, but the motions of several threads interleave in no set order; give each thread its own Articulation (docs/threads.md).
    """
    def __init__(self, mechanism: Mechanism, mode: Mode = Mode.LOCK) -> None: ...
    def __repr__(self) -> str: ...
    def command(
        self,
        *,
        theta_r: typing.SupportsFloat | typing.SupportsIndex | None = None,
        phi: typing.SupportsFloat | typing.SupportsIndex | None = None,
        theta_f: typing.SupportsFloat | typing.SupportsIndex | None = None,
        rear_pitch: typing.SupportsFloat | typing.SupportsIndex | None = None,
        steer_right: typing.SupportsFloat | typing.SupportsIndex | None = None,
        steer_left: typing.SupportsFloat | typing.SupportsIndex | None = None,
        front_pitch: typing.SupportsFloat | typing.SupportsIndex | None = None,
    ) -> MotionResult:
        """
        Drive the cylinders with the valves (ACTIVE mode only): each actuated joint by its angle [rad] (theta_r, phi, theta_f) or by a cylinder length [m] (rear_pitch, both cylinders of the pair; steer_right, steer_left; front_pitch). Targets of one joint must agree within 1e-9 m (steer_right and steer_left together must describe one phi). Joints not named keep their angle; all targets apply or none. Returns a MotionResult. ModeError outside ACTIVE; ValueError for a target outside its joint range or stroke, a non-finite value, disagreeing targets, or no target.
        """
    def impose(
        self,
        *,
        theta_r: typing.SupportsFloat | typing.SupportsIndex | None = None,
        phi: typing.SupportsFloat | typing.SupportsIndex | None = None,
        psi: typing.SupportsFloat | typing.SupportsIndex | None = None,
        theta_f: typing.SupportsFloat | typing.SupportsIndex | None = None,
    ) -> MotionResult:
        """
        Apply a motion from outside (terrain, load) [rad]. FLOAT: every joint follows; an angle past an end of its range stops there (a stroke end, or a dead centre) and the roll at the roll limits, each reported in MotionResult.stops. LOCK and ACTIVE: only the passive roll psi follows (stopping at the roll limits likewise); a motion on theta_r, phi or theta_f raises ModeError. All or nothing; ValueError for a non-finite angle or no motion.
        """
    @property
    def cylinder_lengths(self) -> typing.Any:
        """
        The pin-to-pin lengths at the current joints, a CylinderLengths [m].
        """
    @property
    def joints(self) -> JointAngles:
        """
        The joint angles (theta_r, phi, psi, theta_f) [rad], a JointAngles (copy).
        """
    @property
    def mechanism(self) -> Mechanism:
        """
        The Mechanism (copy).
        """
    @property
    def mode(self) -> Mode:
        """
        The operating Mode; setting it keeps the state.
        """
    @mode.setter
    def mode(self, arg1: Mode) -> None: ...

class PitchPolicy:
    """
    How orientation_ik() resolves the pitch redundancy (theta_r and theta_f both pitch the front unit); docs/inverse-kinematics.md.

    Members:

      max_margin : Default: maximise the smaller stroke margin of the rear and front pitch cylinders.

      rear_only : theta_f = 0: the rear pitch joint alone pitches.

      front_only : theta_r = 0: the front pitch joint alone pitches.

      equal_split : theta_r as close to theta_f as the ranges allow.

      fixed_rear : theta_r given by the caller (theta_r=...).
    """

    __members__: typing.ClassVar[dict[str, PitchPolicy]]
    equal_split: typing.ClassVar[PitchPolicy]
    fixed_rear: typing.ClassVar[PitchPolicy]
    front_only: typing.ClassVar[PitchPolicy]
    max_margin: typing.ClassVar[PitchPolicy]
    rear_only: typing.ClassVar[PitchPolicy]
    @typing.overload
    def __eq__(self, other: PitchPolicy) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __int__(self) -> int: ...
    @typing.overload
    def __ne__(self, other: PitchPolicy) -> bool: ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __str__(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class UnreachableError(ValueError):
    """
    An IK target outside the reach of the mechanism within its joint ranges. A ValueError; the message names the argument (and element), the distance to the nearest reachable target and the ranges, and the attribute `nearest` holds the nearest reachable solution (an IKSolution of scalars, reachable False). Pass unreachable='nearest' to get that solution instead of the exception.
    """

class PlanarPose:
    """
    The rear unit's pose in the ground plane: O1 at (x, y) [m], heading [rad].
    """

    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: PlanarPose) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float]: ...
    def __init__(
        self,
        x: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        y: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        heading: typing.SupportsFloat | typing.SupportsIndex = 0.0,
    ) -> None: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    @property
    def heading(self) -> float:
        """
        The rear unit's heading from the x axis [rad].
        """
    @property
    def x(self) -> float:
        """
        O1 along x [m].
        """
    @property
    def y(self) -> float:
        """
        O1 along y [m].
        """

class PinDimension:
    """
    The twelve pin dimensions of the three linkages, in the order of their geometry fields.

    Members:

      steer_ab

      steer_cd

      steer_ge

      steer_gf

      rear_pitch_ab

      rear_pitch_af

      rear_pitch_bc

      rear_pitch_cd

      rear_pitch_de

      front_pitch_ab

      front_pitch_bc

      front_pitch_ad
    """

    __members__: typing.ClassVar[dict[str, PinDimension]]
    front_pitch_ab: typing.ClassVar[PinDimension]
    front_pitch_ad: typing.ClassVar[PinDimension]
    front_pitch_bc: typing.ClassVar[PinDimension]
    rear_pitch_ab: typing.ClassVar[PinDimension]
    rear_pitch_af: typing.ClassVar[PinDimension]
    rear_pitch_bc: typing.ClassVar[PinDimension]
    rear_pitch_cd: typing.ClassVar[PinDimension]
    rear_pitch_de: typing.ClassVar[PinDimension]
    steer_ab: typing.ClassVar[PinDimension]
    steer_cd: typing.ClassVar[PinDimension]
    steer_ge: typing.ClassVar[PinDimension]
    steer_gf: typing.ClassVar[PinDimension]
    @typing.overload
    def __eq__(self, other: PinDimension) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __int__(self) -> int: ...
    @typing.overload
    def __ne__(self, other: PinDimension) -> bool: ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __str__(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class Distribution:
    """
    How a pin dimension deviates from its nominal value d.

    Members:

      uniform : Uniform on [d − tolerance, d + tolerance]: σ = tolerance/√3.

      normal : Normal about d, σ = tolerance/3 (±tolerance holds 99.73 % of parts).
    """

    __members__: typing.ClassVar[dict[str, Distribution]]
    normal: typing.ClassVar[Distribution]
    uniform: typing.ClassVar[Distribution]
    @typing.overload
    def __eq__(self, other: Distribution) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __int__(self) -> int: ...
    @typing.overload
    def __ne__(self, other: Distribution) -> bool: ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __str__(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class SampleStatus:
    """
    Why a Monte Carlo design has no range for a joint.

    Members:

      valid : The joint has a range.

      nonpositive_dimension : A perturbed dimension of the joint's linkage is ≤ 0 (normal draws only).

      neutral_outside_stroke : A cylinder of the joint has its neutral length l(0) outside the open stroke.

      neutral_dead_centre : A cylinder of the joint has ks = 0.
    """

    __members__: typing.ClassVar[dict[str, SampleStatus]]
    neutral_dead_centre: typing.ClassVar[SampleStatus]
    neutral_outside_stroke: typing.ClassVar[SampleStatus]
    nonpositive_dimension: typing.ClassVar[SampleStatus]
    valid: typing.ClassVar[SampleStatus]
    @typing.overload
    def __eq__(self, other: SampleStatus) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __int__(self) -> int: ...
    @typing.overload
    def __ne__(self, other: SampleStatus) -> bool: ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    def __str__(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

def T_0_1(rear_pose: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    ⁰T₁ = Trans(x1, y1, z1) Rot(z, φ1) Rot(y, θ1) Rot(x, ψ1), eq. (1). `rear_pose` is a RearPose or (x1, y1, z1, psi1, theta1, phi1). Returns a 4×4 float64 array.
    """

def T_1_2(
    l1: typing.SupportsFloat | typing.SupportsIndex, theta_r: typing.SupportsFloat | typing.SupportsIndex
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    ¹T₂ = Trans(l1, 0, 0) Rot(y, θr), eq. (2); 4×4.
    """

def T_2_3(
    l2: typing.SupportsFloat | typing.SupportsIndex, phi: typing.SupportsFloat | typing.SupportsIndex
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    ²T₃ = Trans(l2, 0, 0) Rot(z, φ), eq. (3); 4×4.
    """

def T_3_4(
    l3: typing.SupportsFloat | typing.SupportsIndex, psi: typing.SupportsFloat | typing.SupportsIndex
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    ³T₄ = Trans(l3, 0, 0) Rot(x, ψ), eq. (4); 4×4.
    """

def T_4_5(
    l4: typing.SupportsFloat | typing.SupportsIndex, theta_f: typing.SupportsFloat | typing.SupportsIndex
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    ⁴T₅ = Rot(y, θf) Trans(l4, 0, 0), eq. (5); 4×4.
    """

def _simd_backend() -> str:
    """
    The sin/cos path of the batch kernels (Mechanism.forward, front_center, point_in_rear, point_in_world): 'avx512' or 'avx2' (vectorised FDLIBM kernels, chosen at run time from the CPU) or 'scalar' (libm). The environment variable ASMKIN_SIMD, read once at the first batch call, can choose a narrower one. docs/performance.md.
    """

def cylinder_count(cylinder: Cylinder) -> int:
    """
    How many identical cylinders of this kind act side by side: 2 for rear_pitch (section 2), else 1.
    """

def cylinder_force(spec: CylinderSpec, cap_pressure: typing.Any, rod_pressure: typing.Any) -> typing.Any:
    """
    The axial force of one cylinder [N], > 0 pushing: cap_pressure·π/4·D² − rod_pressure·π/4·(D² − d²), gauge pressures [Pa] (arrays, broadcast). Not in the paper. ValueError if `spec` has no diameters.
    """

def cylinder_speed(
    mechanism: Mechanism, cylinder: Cylinder, angle: typing.Any, joint_rate: typing.Any, check_limits: bool = True
) -> typing.Any:
    """
    The speed [m/s] (> 0 extending) of `cylinder` when its joint, at `angle` [rad], turns at joint_rate [rad/s]: dl/dt = (dl/dθ)·dθ/dt, dl/dθ the CylinderLinkage moment arm. Not in the paper. Numeric arguments are scalars or arrays that broadcast together (integer and float dtypes are promoted to float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments). check_limits: if True (default), ValueError for an angle outside the joint range; an error names the element (angle[3]).
    """

def cylinders_of(joint: Joint) -> list[Cylinder]:
    """
    The Cylinders that drive a Joint (a list; empty for the passive roll psi).
    """

def displaced_volume(spec: CylinderSpec, delta_length: typing.Any) -> typing.Any:
    """
    The oil one cylinder of type `spec` displaces when its length changes by delta_length [m] (any shape, elementwise): an OilVolume(cap, rod) [m³], each float64 of that shape, signed > 0 into the chamber: cap = π/4·D²·Δl, rod = −π/4·(D² − d²)·Δl. Linear, so a speed [m/s] gives the flows [m³/s]. Not in the paper. ValueError if `spec` has no diameters.
    """

def forward(
    chain: ChainLengths, joints: JointAngles, rear_pose: typing.Any = None
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    ⁰T₅ of one configuration, eq. (6); 4×4.
    """

def frames(
    chain: ChainLengths, joints: JointAngles, rear_pose: typing.Any = None
) -> numpy.typing.NDArray[numpy.float64]:
    """
    ⁰T₁ … ⁰T₅ of one configuration, eq. (6), as a (5, 4, 4) float64 array. No joint limits apply: use Mechanism.frames for broadcasting and range checks.
    """

def front_center(
    chain: ChainLengths, joints: JointAngles
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    O5, the centre of the front unit, in the rear frame 1 (3,) [m].
    """

def joint_limits(mechanism: Mechanism, joint: Joint) -> tuple[float, float]:
    """
    (lo, hi) [rad] of a joint: its joint range (theta_r, phi, theta_f) or the roll limits (psi).
    """

def joint_of(cylinder: Cylinder) -> Joint:
    """
    The Joint a Cylinder drives.
    """

def joint_range(cylinders: typing.Any, spec: CylinderSpec) -> JointRange:
    """
    The range of a joint driven by `cylinders`, a sequence of (Cylinder, CylinderLinkage) pairs of type `spec` (section 5): walking out from θ = 0 on each side, the first angle at which a cylinder reaches a stroke limit or a dead centre. ValueError if a neutral length is not strictly inside the stroke.
    """

def joint_rate(
    mechanism: Mechanism, cylinder: Cylinder, angle: typing.Any, cylinder_speed: typing.Any, check_limits: bool = True
) -> typing.Any:
    """
    The joint rate [rad/s] that a speed cylinder_speed [m/s] of `cylinder` gives at `angle` [rad]: dθ/dt = (dl/dt)/(dl/dθ). ValueError at a dead centre (|dl/dθ| ≤ 1e-12 m/rad). Not in the paper. Numeric arguments are scalars or arrays that broadcast together (integer and float dtypes are promoted to float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments). check_limits: if True (default), ValueError for an angle outside the joint range; an error names the element (angle[3]).
    """

def joint_torque(
    mechanism: Mechanism, cylinder: Cylinder, angle: typing.Any, force: typing.Any, check_limits: bool = True
) -> typing.Any:
    """
    The torque about the joint [N·m] (> 0 towards +θ) when each cylinder of kind `cylinder` pushes with `force` [N] (< 0 pulls): by virtual work τ = n·F·dl/dθ, n = cylinder_count(cylinder) (2 for the rear pitch pair). Not in the paper. Numeric arguments are scalars or arrays that broadcast together (integer and float dtypes are promoted to float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments). check_limits: if True (default), ValueError for an angle outside the joint range; an error names the element (angle[3]).
    """

def monte_carlo_ranges(
    mechanism: Mechanism,
    tolerances: typing.Any,
    distribution: typing.Any = "uniform",
    samples: typing.Any = 10000,
    seed: typing.Any = 0,
    threads: typing.Any = None,
) -> typing.Any:
    """
    Monte Carlo tolerance analysis: the joint ranges (section 5) of `samples` designs whose pin dimensions deviate from those of `mechanism` (chain, cylinder type and roll limits kept). tolerances [m]: one number for every dimension, a mapping {'steer.ab': 1e-4, ...} (others exact), or 12 numbers in the order of PIN_DIMENSION_NAMES; each 0 ≤ tolerance < its dimension. distribution: 'uniform' (on ±tolerance) or 'normal' (σ = tolerance/3), for all or as a mapping / 12 values. samples: 1 to 10**7. seed: 0 to 2**64 - 1; the result is the same bit for bit for a seed whatever `threads` (None: every hardware thread). Returns an asmkin.design.ToleranceResult; designs without a range for a joint (neutral outside the stroke, a dimension ≤ 0) are kept, with NaN ends and their status.
    """

def orientation_from_ypr(yaw: typing.Any, pitch: typing.Any, roll: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Rz(yaw) Ry(pitch) Rx(roll): float64 array (..., 3, 3), the angles [rad] broadcast together. The yaw-pitch-roll convention of eq. (1); pitch > 0 turns the nose down, as theta_r and theta_f do.
    """

def perturbed_pin_dimensions(
    nominal: typing.Any,
    tolerances: typing.Any,
    distribution: typing.Any = "uniform",
    seed: typing.Any = 0,
    sample: typing.Any = 0,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    The pin dimensions (12,) [m] of Monte Carlo sample `sample` drawn about `nominal` (12,): uniform on ±tolerance (abs(d - nominal) <= tolerance holds as computed), or normal with σ = tolerance/3. A function of (seed, sample) alone (SplitMix64 at a position given by the sample and the dimension), so monte_carlo_ranges row i equals this for sample=i.
    """

def pin_dimensions(mechanism: Mechanism) -> numpy.typing.NDArray[numpy.float64]:
    """
    The twelve pin dimensions (12,) float64 [m] in the order of PIN_DIMENSION_NAMES: steer ab, cd, ge, gf; rear_pitch ab, af, bc, cd, de; front_pitch ab, bc, ad.
    """

def point_in_rear(
    chain: ChainLengths, joints: JointAngles, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    A point of the front unit given in frame 5, in the rear frame 1: ¹T₅ p (3,) [m].
    """

def point_in_world(
    chain: ChainLengths,
    joints: JointAngles,
    point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"],
    rear_pose: typing.Any = None,
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    A point of the front unit given in frame 5, in the world frame 0: ⁰T₅ p (3,) [m].
    """

def pressure_torque(
    mechanism: Mechanism,
    joint: Joint,
    angle: typing.Any,
    pressure: typing.Any,
    direction: typing.Any = 1,
    check_limits: bool = True,
) -> typing.Any:
    """
    The torque [N·m] when the valves drive `joint` towards +θ (direction = +1) or −θ (−1) with gauge supply pressure `pressure` ≥ 0 [Pa], the return at 0: a cylinder that lengthens in that direction has the pressure on its cap side (F = p·π/4·D²), one that shortens on its rod side (F = −p·π/4·(D² − d²)); τ = Σ n·F·dl/dθ has the sign of `direction`. For phi both steer cylinders add up; for theta_r the pair counts twice. Not in the paper. ValueError for psi, a cylinder type without diameters, a negative pressure or a direction other than ±1. Numeric arguments are scalars or arrays that broadcast together (integer and float dtypes are promoted to float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments). check_limits: if True (default), ValueError for an angle outside the joint range; an error names the element (angle[3]).
    """

def range_sensitivity(mechanism: Mechanism) -> typing.Any:
    """
    ∂(range end)/∂(pin dimension) [rad/m] of every range end, in closed form (implicit differentiation of the limiting cylinder's l(θ_end)² = L², with the coefficients of eqs. (11), (12) corrected, (22), (25); docs/design.md). Returns an asmkin.design.RangeSensitivity: values (3, 2, 12), joints steer, rear_pitch, front_pitch × ends lo, hi × PIN_DIMENSION_NAMES. ValueError where an end is not differentiable (a stroke limit at a dead centre).
    """

def rot(
    axis: typing.Any, angle: typing.SupportsFloat | typing.SupportsIndex
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    Rot(axis, θ): 4×4 float64 homogeneous rotation by `angle` [rad] about 'x', 'y' or 'z' (section 3).
    """

def steer_torque(
    mechanism: Mechanism, phi: typing.Any, force_right: typing.Any, force_left: typing.Any, check_limits: bool = True
) -> typing.Any:
    """
    The steer torque [N·m] of both steer cylinders at phi [rad]: F_right·dl_BC/dφ + F_left·dl_AD/dφ, forces [N] > 0 pushing. BC lengthens as AD shortens, so a left turn (> 0) has the right cylinder pushing and the left one pulling. Not in the paper. Numeric arguments are scalars or arrays that broadcast together (integer and float dtypes are promoted to float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments). check_limits: if True (default), ValueError for an angle outside the joint range; an error names the element (angle[3]).
    """

def trans(
    x: typing.SupportsFloat | typing.SupportsIndex,
    y: typing.SupportsFloat | typing.SupportsIndex,
    z: typing.SupportsFloat | typing.SupportsIndex,
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    Trans(x, y, z): 4×4 float64 homogeneous translation [m] (section 3).
    """

def with_pin_dimensions(mechanism: Mechanism, dimensions: typing.Any) -> Mechanism:
    """
    A copy of `mechanism` with the twelve pin dimensions (12,) [m] replaced; chain, cylinder and roll limits kept. ValueError as the Mechanism constructor (a dimension not positive, a neutral length outside a stroke).
    """

PIN_DIMENSION_NAMES: tuple = (
    "steer.ab",
    "steer.cd",
    "steer.ge",
    "steer.gf",
    "rear_pitch.ab",
    "rear_pitch.af",
    "rear_pitch.bc",
    "rear_pitch.cd",
    "rear_pitch.de",
    "front_pitch.ab",
    "front_pitch.bc",
    "front_pitch.ad",
)
__version__: str = "0.1.0"

class paper:
    """
    The paper's closed forms (14)-(17), (23)-(24), (27) and (11)-(13): `printed` exactly as printed, THE PAPER'S TEXT, and `corrected` as derived from the paper's own geometry (docs/errata.md). The library's model does not use them.
    """
    class printed:
        """
        The closed forms exactly as printed in the paper, errors included (docs/errata.md). For the printed eq. (23) delta_ef is read as the printed left side uses it (a shortening).
        """
        @staticmethod
        def eq11_bc_squared(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (11): l_BC'^2 [m^2] at steer angle phi [rad]. Elementwise over phi (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq12_ad_squared(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (12): l_AD'^2 [m^2] at steer angle phi [rad]. Elementwise over phi (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq13_neutral_squared(g: SteerGeometry) -> float:
            """
            Eq. (13): l_AD^2 = l_BC^2 at phi = 0 [m^2].
            """
        @staticmethod
        def eq14_lhs(g: SteerGeometry, delta_bc: typing.Any) -> typing.Any:
            """
            Eq. (14), left side, for the elongation delta_bc = l_BC' - l_BC [m]. Elementwise over delta_bc (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq14_rhs(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (14), right side [m^2]. Elementwise over phi (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq15_beta1(g: SteerGeometry) -> float:
            """
            Eq. (15): beta_1 [rad].
            """
        @staticmethod
        def eq16_lhs(g: SteerGeometry, delta_ad: typing.Any) -> typing.Any:
            """
            Eq. (16), left side, for the shortening delta_ad = l_AD - l_AD' [m]. Elementwise over delta_ad (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq16_rhs(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (16), right side [m^2]. Elementwise over phi (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq17_beta2(g: SteerGeometry) -> float:
            """
            Eq. (17): beta_2 [rad].
            """
        @staticmethod
        def eq23_lhs(g: RearPitchGeometry, delta_ef: typing.Any) -> typing.Any:
            """
            Eq. (23), left side [m^2]. Elementwise over delta_ef (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq23_rhs(g: RearPitchGeometry, theta_r: typing.Any) -> typing.Any:
            """
            Eq. (23), right side [m^2]. Elementwise over theta_r (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq24_alpha1(g: RearPitchGeometry) -> float:
            """
            Eq. (24): alpha_1 [rad].
            """
        @staticmethod
        def eq27_lhs(g: FrontPitchGeometry, delta_cd: typing.Any) -> typing.Any:
            """
            Eq. (27), left side, for the elongation delta_cd = l_C'D - l_CD [m]. Elementwise over delta_cd (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq27_rhs(g: FrontPitchGeometry, theta_f: typing.Any) -> typing.Any:
            """
            Eq. (27), right side [m^2]. Elementwise over theta_f (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """

    class corrected:
        """
        The closed forms corrected against the paper's geometric equations (docs/errata.md, E1-E7). delta_ef is the elongation l_EF' - l_EF.
        """
        @staticmethod
        def eq11_bc_squared(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (11): l_BC'^2 [m^2] at steer angle phi [rad]. Elementwise over phi (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq12_ad_squared(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (12): l_AD'^2 [m^2] at steer angle phi [rad]. Elementwise over phi (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq13_neutral_squared(g: SteerGeometry) -> float:
            """
            Eq. (13): l_AD^2 = l_BC^2 at phi = 0 [m^2].
            """
        @staticmethod
        def eq14_lhs(g: SteerGeometry, delta_bc: typing.Any) -> typing.Any:
            """
            Eq. (14), left side, for the elongation delta_bc = l_BC' - l_BC [m]. Elementwise over delta_bc (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq14_rhs(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (14), right side [m^2]. Elementwise over phi (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq15_beta1(g: SteerGeometry) -> float:
            """
            Eq. (15): beta_1 [rad].
            """
        @staticmethod
        def eq16_lhs(g: SteerGeometry, delta_ad: typing.Any) -> typing.Any:
            """
            Eq. (16), left side, for the shortening delta_ad = l_AD - l_AD' [m]. Elementwise over delta_ad (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq16_rhs(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (16), right side [m^2]. Elementwise over phi (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq17_beta2(g: SteerGeometry) -> float:
            """
            Eq. (17): beta_2 [rad].
            """
        @staticmethod
        def eq23_lhs(g: RearPitchGeometry, delta_ef: typing.Any) -> typing.Any:
            """
            Eq. (23), left side [m^2]. Elementwise over delta_ef (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq23_rhs(g: RearPitchGeometry, theta_r: typing.Any) -> typing.Any:
            """
            Eq. (23), right side [m^2]. Elementwise over theta_r (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq24_alpha1(g: RearPitchGeometry) -> float:
            """
            Eq. (24): alpha_1 [rad].
            """
        @staticmethod
        def eq27_alpha2(g: FrontPitchGeometry) -> float:
            """
            alpha_2 of eq. (27), left undefined by the paper: atan(l_BC / l_AB) [rad].
            """
        @staticmethod
        def eq27_lhs(g: FrontPitchGeometry, delta_cd: typing.Any) -> typing.Any:
            """
            Eq. (27), left side, for the elongation delta_cd = l_C'D - l_CD [m]. Elementwise over delta_cd (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
        @staticmethod
        def eq27_rhs(g: FrontPitchGeometry, theta_f: typing.Any) -> typing.Any:
            """
            Eq. (27), right side [m^2]. Elementwise over theta_f (any shape): float64 of its shape, a NumPy scalar for a scalar.
            """
