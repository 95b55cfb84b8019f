"""
Kinematics of a 4-DOF articulated steering mechanism (C++ core).

Import it as `asmkin`, which re-exports it; docs/architecture.md shows the layers.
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
    "ActuatedAngles",
    "Articulation",
    "AsmkinUnitWarning",
    "Axis",
    "ChainLengths",
    "Cylinder",
    "CylinderLengths",
    "CylinderLinkage",
    "CylinderPins",
    "CylinderSpec",
    "Distribution",
    "FrontPitchGeometry",
    "IKJoints",
    "IKSolution",
    "Joint",
    "JointAngles",
    "JointRange",
    "JointRanges",
    "JointStop",
    "LimitKind",
    "Mechanism",
    "MinTurningRadius",
    "Mode",
    "ModeError",
    "MotionResult",
    "NoseRise",
    "OilVolume",
    "OilVolumes",
    "PinDimension",
    "PinLayout",
    "PitchPolicy",
    "PlanarPose",
    "RangeEnd",
    "RangeLimit",
    "RearPitchGeometry",
    "RearPose",
    "RollLimits",
    "SampleStatus",
    "SteerGeometry",
    "TurningRadius",
    "UnreachableError",
    "VehiclePath",
    "Workspace",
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
    "get_num_threads",
    "joint_limits",
    "joint_of",
    "joint_range",
    "joint_rate",
    "joint_torque",
    "orientation_from_ypr",
    "paper",
    "perturbed_pin_dimensions",
    "pin_dimensions",
    "point_in_rear",
    "point_in_world",
    "pressure_torque",
    "rot",
    "set_num_threads",
    "steer_torque",
    "trans",
    "with_pin_dimensions",
]

class AsmkinUnitWarning(UserWarning):
    """
    A value that looks like millimetres where asmkin takes metres (a dimension above 10 m); a UserWarning, so warnings.filterwarnings can silence it or make it an error.
    """

class CylinderLengths(typing.NamedTuple):
    """
    Pin-to-pin cylinder lengths [m], each float64 of the broadcast input shape.
    """

    steer_right: numpy.ndarray
    """BC, right steer cylinder (y < 0), eq. (11)"""
    steer_left: numpy.ndarray
    """AD, left steer cylinder (y > 0), eq. (12) corrected"""
    rear_pitch: numpy.ndarray
    """EF, the rear pitch pair, eq. (22)"""
    front_pitch: numpy.ndarray
    """CD, front pitch cylinder, eq. (25)"""

class ActuatedAngles(typing.NamedTuple):
    """
    Actuated joint angles [rad] from cylinder lengths; None where no length was given.
    """

    theta_r: numpy.ndarray | None
    """rear pitch"""
    phi: numpy.ndarray | None
    """steer"""
    theta_f: numpy.ndarray | None
    """front pitch"""

class IKJoints(typing.NamedTuple):
    """
    The four joint angles of an IK solution [rad], in the argument order of ``Mechanism.forward``.
    """

    theta_r: numpy.ndarray
    """rear pitch"""
    phi: numpy.ndarray
    """steer (yaw)"""
    psi: numpy.ndarray
    """roll"""
    theta_f: numpy.ndarray
    """front pitch"""

class IKSolution(typing.NamedTuple):
    """
    An inverse-kinematics result (C++ ``IKSolution``), each field of the broadcast target shape.
    """

    joints: IKJoints
    """within the joint ranges and roll limits [rad]"""
    lengths: CylinderLengths
    """pin-to-pin cylinder lengths at the joints [m]"""
    stroke_margin: CylinderLengths
    """per cylinder min(l - l_min, l_max - l) [m]"""
    residual: numpy.ndarray
    """distance from the target: rotation angle [rad] or ‖O5 − target‖ [m]"""
    reachable: numpy.ndarray
    """bool, residual <= tolerance"""

class TurningRadius(typing.NamedTuple):
    """
    Signed steady turning radii [m]: positive for a left turn (phi > 0), inf for phi = 0.
    """

    rear: numpy.ndarray
    """of O1's path, (a cos phi + b) / sin phi"""
    front: numpy.ndarray
    """of O5's path, (a + b cos phi) / sin phi"""

class MinTurningRadius(typing.NamedTuple):
    """
    The tightest turns, at the ends of the steer range.
    """

    phi_left: float
    """steer range hi [rad]"""
    left: TurningRadius
    """radii at phi_left [m] (positive)"""
    phi_right: float
    """steer range lo [rad]"""
    right: TurningRadius
    """radii at phi_right [m] (negative)"""

class VehiclePath(typing.NamedTuple):
    """
    Both units' paths for a steering profile (planar kinematic model, no track slip).
    """

    t: numpy.ndarray
    """(n,) sample times [s]"""
    phi: numpy.ndarray
    """(n,) steer angles [rad]"""
    rear: numpy.ndarray
    """(n, 3) rows (x, y, heading) of O1 [m, m, rad]"""
    front: numpy.ndarray
    """(n, 3) rows (x, y, heading) of O5 [m, m, rad]"""
    offtracking: numpy.ndarray
    """(n,) signed distance of O1 from O5's path [m], + to its right; NaN: no foot"""

class NoseRise(typing.NamedTuple):
    """
    The front unit's nose as the front pitch cylinder strokes, the other joints held.
    """

    front_pitch: numpy.ndarray
    """(n,) cylinder lengths [m], increasing"""
    theta_f: numpy.ndarray
    """(n,) front pitch at those lengths [rad]"""
    nose: numpy.ndarray
    """(n, 3) the nose point in the rear frame [m]; nose[:, 2] is its height"""
    dz_dl: numpy.ndarray
    """(n,) nose height slope over the length [m/m]; > 0: extending raises the nose"""

class OilVolume(typing.NamedTuple):
    """
    Oil into the two chambers of one cylinder [m³], signed: > 0 flows in, < 0 flows out.

    For an elongation Δl: ``cap = π/4·D²·Δl`` and ``rod = −π/4·(D² − d²)·Δl``. Each field is float64 of the
    call's broadcast shape (a NumPy scalar for a scalar call).
    """

    cap: numpy.ndarray
    """cap side (full bore)"""
    rod: numpy.ndarray
    """rod side (annulus)"""
    @property
    def net(self) -> typing.Any:
        """
        cap + rod: what the circuit supplies to the cylinder (> 0) or takes back (< 0), π/4·d²·Δl.
        """

class OilVolumes(typing.NamedTuple):
    """
    The oil a motion displaces, per cylinder, for the pair of rear pitch cylinders, and in total.
    """

    steer_right: OilVolume
    """BC"""
    steer_left: OilVolume
    """AD"""
    rear_pitch: OilVolume
    """ONE of the two identical rear pitch cylinders"""
    rear_pitch_total: OilVolume
    """both rear pitch cylinders"""
    front_pitch: OilVolume
    """CD"""
    total: OilVolume
    """all five cylinders"""

class CylinderPins(typing.NamedTuple):
    """
    One cylinder's two pins (C++ ``CylinderPins``), each fixed in a frame of the chain (1 ... 5, section 3) at a point of that frame [m].
    """

    fixed_letter: str
    """the paper's letter of the pin on the body before the joint"""
    fixed_frame: int
    """the frame that pin is fixed in, 1 ... 5"""
    fixed_pin: numpy.ndarray
    """(3,) float64, its point in that frame [m]"""
    moving_letter: str
    """the paper's letter of the pin on the body the joint turns"""
    moving_frame: int
    """the frame that pin is fixed in, 1 ... 5"""
    moving_pin: numpy.ndarray
    """(3,) float64, its point in that frame [m]"""

class PinLayout(typing.NamedTuple):
    """
    The pins of the five cylinders on the bodies of the chain (C++ ``PinLayout``, ``pins.hpp``).
    """

    steer_right: CylinderPins
    """BC, eq. (11): B in frame 2, C in frame 3"""
    steer_left: CylinderPins
    """AD, eq. (12) corrected: A in frame 2, D in frame 3"""
    rear_pitch_right: CylinderPins
    """EF at y = -w, eq. (22): E in frame 1, F in frame 2"""
    rear_pitch_left: CylinderPins
    """EF at y = +w, eq. (22)"""
    front_pitch: CylinderPins
    """CD, eq. (25): C in frame 4, D in frame 5"""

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
    Pose of the rear unit in the world, (x1, y1, z1, psi1, theta1, phi1) of section 3.

    The position of O1 and the roll ψ1, pitch θ1 and yaw φ1 of the rear unit, the inputs of eq. (1).
    Iterable as the six values, in that order.

    Parameters
    ----------
    x1, y1, z1 : float, default 0.0
        Position of O1 along x0, y0, z0 [m].
    psi1 : float, default 0.0
        Roll ψ1 about x [rad].
    theta1 : float, default 0.0
        Pitch θ1 about y [rad].
    phi1 : float, default 0.0
        Yaw φ1 about z [rad].

    Raises
    ------
    ValueError
        If a component is not finite.
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: RearPose) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float, float, float, float]: ...
    def __hash__(self) -> int: ...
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
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def replace(self, **kwargs) -> RearPose:
        """
        A copy with the given fields replaced, validated like a new RearPose.

        RearPose is immutable: assigning a field raises AttributeError; write p = p.replace(...) instead.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: x1=, y1=, z1=, psi1=, theta1=, phi1= each as the constructor takes it.

        Returns
        -------
        RearPose
            The new value; this one is unchanged.

        Raises
        ------
        TypeError
            For a name that is not a field (the message lists them), or a value of the wrong type (the message names the field).
        ValueError
            For a value the constructor refuses, as RearPose() does.
        """
    @property
    def phi1(self) -> float:
        """
        Yaw φ1 about z [rad].
        """
    @property
    def psi1(self) -> float:
        """
        Roll ψ1 about x [rad].
        """
    @property
    def theta1(self) -> float:
        """
        Pitch θ1 about y [rad].
        """
    @property
    def x1(self) -> float:
        """
        Position of O1 along x0 [m].
        """
    @property
    def y1(self) -> float:
        """
        Position of O1 along y0 [m].
        """
    @property
    def z1(self) -> float:
        """
        Position of O1 along z0 [m].
        """

class ChainLengths:
    """
    Link lengths l1 … l4 of the chain (section 3, eqs. (2)–(5)).

    Parameters
    ----------
    l1 : float
        O1 to the rear pitch axis; 2·l1 is the rear unit's length [m].
    l2 : float
        Rear pitch axis to steer axis [m].
    l3 : float
        Steer axis to front pitch axis [m].
    l4 : float
        Front pitch axis to O5; 2·l4 is the front unit's length [m].

    Raises
    ------
    ValueError
        If a length is not finite and positive.

    Warns
    -----
    AsmkinUnitWarning
        If a length is above 10 m: millimetres passed for metres?
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: ChainLengths) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float, float]: ...
    def __hash__(self) -> int: ...
    def __init__(
        self,
        l1: typing.SupportsFloat | typing.SupportsIndex,
        l2: typing.SupportsFloat | typing.SupportsIndex,
        l3: typing.SupportsFloat | typing.SupportsIndex,
        l4: typing.SupportsFloat | typing.SupportsIndex,
    ) -> None: ...
    def __ne__(self, arg0: ChainLengths) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def replace(self, **kwargs) -> ChainLengths:
        """
        A copy with the given fields replaced, validated like a new ChainLengths.

        ChainLengths is immutable: assigning a field raises AttributeError; write c = c.replace(...) instead.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: l1=, l2=, l3=, l4= each as the constructor takes it.

        Returns
        -------
        ChainLengths
            The new value; this one is unchanged.

        Raises
        ------
        TypeError
            For a name that is not a field (the message lists them), or a value of the wrong type (the message names the field).
        ValueError
            For a value the constructor refuses, as ChainLengths() does.
        """
    @property
    def l1(self) -> float:
        """
        O1 to the rear pitch axis; 2·l1 is the rear unit's length [m].
        """
    @property
    def l2(self) -> float:
        """
        Rear pitch axis to steer axis [m].
        """
    @property
    def l3(self) -> float:
        """
        Steer axis to front pitch axis [m].
        """
    @property
    def l4(self) -> float:
        """
        Front pitch axis to O5; 2·l4 is the front unit's length [m].
        """

class JointAngles:
    """
    The four joint angles (theta_r, phi, psi, theta_f) of the chain (section 3).

    No joint range applies here: a Mechanism checks the ranges.

    Parameters
    ----------
    theta_r : float, default 0.0
        θr, rear pitch about y [rad]; > 0 turns the front down.
    phi : float, default 0.0
        φ, steer about z [rad]; > 0 turns the front unit left.
    psi : float, default 0.0
        ψ, passive roll about x [rad].
    theta_f : float, default 0.0
        θf, front pitch about y [rad].

    Raises
    ------
    ValueError
        If an angle is not finite.
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: JointAngles) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float, float]: ...
    def __hash__(self) -> int: ...
    def __init__(
        self,
        theta_r: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        phi: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        psi: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        theta_f: typing.SupportsFloat | typing.SupportsIndex = 0.0,
    ) -> None: ...
    def __ne__(self, arg0: JointAngles) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def replace(self, **kwargs) -> JointAngles:
        """
        A copy with the given fields replaced, validated like a new JointAngles.

        JointAngles is immutable: assigning a field raises AttributeError; write q = q.replace(...) instead.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: theta_r=, phi=, psi=, theta_f= each as the constructor takes it.

        Returns
        -------
        JointAngles
            The new value; this one is unchanged.

        Raises
        ------
        TypeError
            For a name that is not a field (the message lists them), or a value of the wrong type (the message names the field).
        ValueError
            For a value the constructor refuses, as JointAngles() does.
        """
    @property
    def phi(self) -> float:
        """
        φ, steer about z [rad]; > 0 turns the front unit left.
        """
    @property
    def psi(self) -> float:
        """
        ψ, passive roll about x [rad].
        """
    @property
    def theta_f(self) -> float:
        """
        θf, front pitch about y [rad].
        """
    @property
    def theta_r(self) -> float:
        """
        θr, rear pitch about y [rad]; > 0 turns the front down.
        """

class CylinderSpec:
    """
    A cylinder type: its pin-to-pin length range and, optionally, its diameters.

    The pin-to-pin length runs from retracted_length to retracted_length + stroke (section 5: mounting distance
    150 mm, stroke 53 mm; CylinderSpec.paper()). The bore and rod diameters are not in the paper; the oil volumes
    and pressure torques need them (docs/modes.md).

    Parameters
    ----------
    retracted_length : float
        Pin-to-pin length fully retracted, the mounting distance [m]; positive.
    stroke : float
        Extension from retracted to extended [m]; positive.
    bore_diameter : float or None, optional
        Piston (bore) diameter D [m], or None.
    rod_diameter : float or None, optional
        Piston rod diameter d < D [m], or None.

    Raises
    ------
    ValueError
        If a length or diameter is not finite and positive, only one diameter is given, a diameter is not less
        than retracted_length (a value in mm?), or rod ≥ bore.

    Warns
    -----
    AsmkinUnitWarning
        If retracted_length or stroke is above 10 m: millimetres passed for metres?
    """
    @staticmethod
    def paper() -> CylinderSpec:
        """
        The paper's cylinder type (section 5).

        Returns
        -------
        CylinderSpec
            0.150 m retracted, 0.053 m stroke, no diameters.
        """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: CylinderSpec) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float | None, float | None]: ...
    def __hash__(self) -> int: ...
    def __init__(
        self,
        retracted_length: typing.SupportsFloat | typing.SupportsIndex,
        stroke: typing.SupportsFloat | typing.SupportsIndex,
        bore_diameter: typing.SupportsFloat | typing.SupportsIndex | None = None,
        rod_diameter: typing.SupportsFloat | typing.SupportsIndex | None = None,
    ) -> None: ...
    def __ne__(self, arg0: CylinderSpec) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def contains(self, length: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        Whether a pin-to-pin length lies within the stroke: min_length ≤ length ≤ max_length.

        Parameters
        ----------
        length : float
            A pin-to-pin length [m].

        Returns
        -------
        bool
            True if min_length ≤ length ≤ max_length.
        """
    def has_areas(self) -> bool:
        """
        Whether the type has its diameters, which piston_area and annulus_area need.

        Returns
        -------
        bool
            True if bore_diameter and rod_diameter are given.
        """
    def replace(self, **kwargs) -> CylinderSpec:
        """
        A copy with the given fields replaced, validated like a new CylinderSpec.

        CylinderSpec is immutable: assigning a field raises AttributeError; write s = s.replace(...) instead.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: retracted_length=, stroke=, bore_diameter=, rod_diameter= each as the constructor takes it.

        Returns
        -------
        CylinderSpec
            The new value; this one is unchanged.

        Raises
        ------
        TypeError
            For a name that is not a field (the message lists them), or a value of the wrong type (the message names the field).
        ValueError
            For a value the constructor refuses, as CylinderSpec() does.
        """
    @property
    def annulus_area(self) -> float:
        """
        π/4·(D² − d²) [m²], where the rod-side pressure acts; ValueError without diameters.
        """
    @property
    def bore_diameter(self) -> float | None:
        """
        Piston (bore) diameter D [m], or None; not in the paper.
        """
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
    @property
    def rod_diameter(self) -> float | None:
        """
        Piston rod diameter d < D [m], or None; not in the paper.
        """
    @property
    def stroke(self) -> float:
        """
        Extension from retracted to extended [m].
        """

class CylinderLinkage:
    """
    A cylinder pinned across one revolute joint: l(θ)² = k0 + kc·cos θ + ks·sin θ.

    The common form of eqs. (11), (12), (22) and (25). The methods taking θ or a length take scalars or
    float arrays of any shape and work elementwise; an error names the element (theta[3]).

    Parameters
    ----------
    k0 : float
        Constant term [m²].
    kc : float
        cos θ coefficient [m²].
    ks : float
        sin θ coefficient [m²].
    """
    @staticmethod
    def from_pins(
        fixed_pin: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"],
        moving_pin: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"],
    ) -> CylinderLinkage:
        """
        The linkage of two pins in the plane of the joint, the joint axis at the origin.

        Parameters
        ----------
        fixed_pin : array_like of float, shape (2,)
            The pin on the body that does not turn [m].
        moving_pin : array_like of float, shape (2,)
            The pin on the turning body at θ = 0 [m]; it turns counter-clockwise by θ.

        Returns
        -------
        CylinderLinkage
            The linkage with l(θ) the distance between the pins.
        """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: CylinderLinkage) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float]: ...
    def __hash__(self) -> int: ...
    def __init__(
        self,
        k0: typing.SupportsFloat | typing.SupportsIndex,
        kc: typing.SupportsFloat | typing.SupportsIndex,
        ks: typing.SupportsFloat | typing.SupportsIndex,
    ) -> None: ...
    def __ne__(self, arg0: CylinderLinkage) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def angle(self, length: typing.Any) -> typing.Any:
        """
        The joint angle of a length: the closed-form inverse of l(θ) on the neutral branch, elementwise.

        Parameters
        ----------
        length : array_like of float, any shape
            Pin-to-pin length l [m].

        Returns
        -------
        numpy.ndarray of float64, shape of `length`, or numpy.float64 for a scalar
            θ on the neutral branch() [rad].

        Raises
        ------
        ValueError
            If a length lies outside [min_length(), max_length()]; the message names the element.
        """
    def branch(self) -> tuple[float, float]:
        """
        The neutral branch: the interval between the dead centres that holds θ = 0, on which l(θ) is monotone.

        Returns
        -------
        tuple of (float, float)
            (lo, hi) [rad], lo < 0 < hi, hi − lo = π.
        """
    def direction(self) -> int:
        """
        Whether l grows or shrinks with θ through 0.

        Returns
        -------
        int
            +1 if l grows with θ through 0, else −1.
        """
    def length(self, theta: typing.Any) -> typing.Any:
        """
        Pin-to-pin length l(θ), elementwise.

        Parameters
        ----------
        theta : array_like of float, any shape
            Joint angle θ [rad].

        Returns
        -------
        numpy.ndarray of float64, shape of `theta`, or numpy.float64 for a scalar
            l(θ) [m].
        """
    def length_squared(self, theta: typing.Any) -> typing.Any:
        """
        Squared length l(θ)² = k0 + kc cos θ + ks sin θ, elementwise.

        Parameters
        ----------
        theta : array_like of float, any shape
            Joint angle θ [rad].

        Returns
        -------
        numpy.ndarray of float64, shape of `theta`, or numpy.float64 for a scalar
            l(θ)² [m²].
        """
    def max_length(self) -> float:
        """
        The greatest length √(k0 + R), R = √(kc² + ks²), at the max-length dead centre.

        Returns
        -------
        float
            √(k0 + R) [m].
        """
    def max_length_angle(self) -> float:
        """
        The dead centre of greatest length (dl/dθ = 0).

        Returns
        -------
        float
            Its angle [rad].
        """
    def min_length(self) -> float:
        """
        The least length √(k0 − R), R = √(kc² + ks²), at the min-length dead centre.

        Returns
        -------
        float
            √(k0 − R) [m].
        """
    def min_length_angle(self) -> float:
        """
        The dead centre of least length (dl/dθ = 0).

        Returns
        -------
        float
            Its angle [rad].
        """
    def moment_arm(self, theta: typing.Any) -> typing.Any:
        """
        Moment arm dl/dθ = (ks cos θ − kc sin θ) / (2 l), elementwise.

        Parameters
        ----------
        theta : array_like of float, any shape
            Joint angle θ [rad].

        Returns
        -------
        numpy.ndarray of float64, shape of `theta`, or numpy.float64 for a scalar
            dl/dθ [m/rad].
        """
    def neutral_length(self) -> float:
        """
        The length at the neutral position, l(0).

        Returns
        -------
        float
            l(0) [m].
        """
    def replace(self, **kwargs) -> CylinderLinkage:
        """
        A copy with the given fields replaced, validated like a new CylinderLinkage.

        CylinderLinkage is immutable: assigning a field raises AttributeError; write L = L.replace(...) instead.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: k0=, kc=, ks= each as the constructor takes it.

        Returns
        -------
        CylinderLinkage
            The new value; this one is unchanged.

        Raises
        ------
        TypeError
            For a name that is not a field (the message lists them), or a value of the wrong type (the message names the field).
        ValueError
            For a value the constructor refuses, as CylinderLinkage() does.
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
    Steer trapezoid of Fig. 4(b), eqs. (7)–(13).

    The pins A, B are on one body, C, D on the other, which turns by φ about the steer axis G. Cylinder BC is
    the right one (y < 0), AD the left one (y > 0).

    Parameters
    ----------
    ab : float
        l_AB, between the pins A and B [m].
    cd : float
        l_CD, between the pins C and D [m].
    ge : float
        l_GE, steer axis G to the line CD [m].
    gf : float
        l_GF, steer axis G to the line AB [m].

    Raises
    ------
    ValueError
        If a length is not finite and positive.

    Warns
    -----
    AsmkinUnitWarning
        If a length is above 10 m: millimetres passed for metres?
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: SteerGeometry) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float, float]: ...
    def __hash__(self) -> int: ...
    def __init__(
        self,
        ab: typing.SupportsFloat | typing.SupportsIndex,
        cd: typing.SupportsFloat | typing.SupportsIndex,
        ge: typing.SupportsFloat | typing.SupportsIndex,
        gf: typing.SupportsFloat | typing.SupportsIndex,
    ) -> None: ...
    def __ne__(self, arg0: SteerGeometry) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def left_linkage(self) -> CylinderLinkage:
        """
        The linkage of cylinder AD (left, y > 0), eq. (12) corrected (docs/errata.md, E1).

        Returns
        -------
        CylinderLinkage
            l_AD'(φ).
        """
    def replace(self, **kwargs) -> SteerGeometry:
        """
        A copy with the given fields replaced, validated like a new SteerGeometry.

        SteerGeometry is immutable: assigning a field raises AttributeError; write g = g.replace(...) instead.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: ab=, cd=, ge=, gf= each as the constructor takes it.

        Returns
        -------
        SteerGeometry
            The new value; this one is unchanged.

        Raises
        ------
        TypeError
            For a name that is not a field (the message lists them), or a value of the wrong type (the message names the field).
        ValueError
            For a value the constructor refuses, as SteerGeometry() does.
        """
    def right_linkage(self) -> CylinderLinkage:
        """
        The linkage of cylinder BC (right, y < 0), eq. (11).

        Returns
        -------
        CylinderLinkage
            l_BC'(φ).
        """
    @property
    def ab(self) -> float:
        """
        l_AB, between the pins A and B [m].
        """
    @property
    def cd(self) -> float:
        """
        l_CD, between the pins C and D [m].
        """
    @property
    def ge(self) -> float:
        """
        l_GE, steer axis G to the line CD [m].
        """
    @property
    def gf(self) -> float:
        """
        l_GF, steer axis G to the line AB [m].
        """

class RearPitchGeometry:
    """
    Rear pitch mechanism of Fig. 6, eqs. (18)–(22): pitch axis at B, moving pin F, fixed pin E.

    Parameters
    ----------
    ab : float
        l_AB, A to the pitch axis B along AC [m].
    af : float
        l_AF, line AC to the moving pin F [m].
    bc : float
        l_BC, B to C along AC [m].
    cd : float
        l_CD, line AC to D [m].
    de : float
        l_DE, D to the fixed pin E [m].

    Raises
    ------
    ValueError
        If a length is not finite and positive.

    Warns
    -----
    AsmkinUnitWarning
        If a length is above 10 m: millimetres passed for metres?
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: RearPitchGeometry) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float, float, float]: ...
    def __hash__(self) -> int: ...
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
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def linkage(self) -> CylinderLinkage:
        """
        The linkage of the rear pitch cylinder EF, eq. (22).

        Returns
        -------
        CylinderLinkage
            l_EF'(θr).
        """
    def replace(self, **kwargs) -> RearPitchGeometry:
        """
        A copy with the given fields replaced, validated like a new RearPitchGeometry.

        RearPitchGeometry is immutable: assigning a field raises AttributeError; write g = g.replace(...) instead.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: ab=, af=, bc=, cd=, de= each as the constructor takes it.

        Returns
        -------
        RearPitchGeometry
            The new value; this one is unchanged.

        Raises
        ------
        TypeError
            For a name that is not a field (the message lists them), or a value of the wrong type (the message names the field).
        ValueError
            For a value the constructor refuses, as RearPitchGeometry() does.
        """
    @property
    def ab(self) -> float:
        """
        l_AB, A to the pitch axis B along AC [m].
        """
    @property
    def af(self) -> float:
        """
        l_AF, line AC to the moving pin F [m].
        """
    @property
    def bc(self) -> float:
        """
        l_BC, B to C along AC [m].
        """
    @property
    def cd(self) -> float:
        """
        l_CD, line AC to D [m].
        """
    @property
    def de(self) -> float:
        """
        l_DE, D to the fixed pin E [m].
        """

class FrontPitchGeometry:
    """
    Front pitch mechanism of Fig. 7, eqs. (25)–(26): pitch axis at A, moving pin D, fixed pin C.

    Parameters
    ----------
    ab : float
        l_AB, pitch axis A to B [m].
    bc : float
        l_BC, B to the fixed pin C [m].
    ad : float
        l_AD, pitch axis A to the moving pin D [m].

    Raises
    ------
    ValueError
        If a length is not finite and positive.

    Warns
    -----
    AsmkinUnitWarning
        If a length is above 10 m: millimetres passed for metres?
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: FrontPitchGeometry) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float]: ...
    def __hash__(self) -> int: ...
    def __init__(
        self,
        ab: typing.SupportsFloat | typing.SupportsIndex,
        bc: typing.SupportsFloat | typing.SupportsIndex,
        ad: typing.SupportsFloat | typing.SupportsIndex,
    ) -> None: ...
    def __ne__(self, arg0: FrontPitchGeometry) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def linkage(self) -> CylinderLinkage:
        """
        The linkage of the front pitch cylinder CD, eq. (25).

        Returns
        -------
        CylinderLinkage
            l_C'D(θf).
        """
    def replace(self, **kwargs) -> FrontPitchGeometry:
        """
        A copy with the given fields replaced, validated like a new FrontPitchGeometry.

        FrontPitchGeometry is immutable: assigning a field raises AttributeError; write g = g.replace(...) instead.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: ab=, bc=, ad= each as the constructor takes it.

        Returns
        -------
        FrontPitchGeometry
            The new value; this one is unchanged.

        Raises
        ------
        TypeError
            For a name that is not a field (the message lists them), or a value of the wrong type (the message names the field).
        ValueError
            For a value the constructor refuses, as FrontPitchGeometry() does.
        """
    @property
    def ab(self) -> float:
        """
        l_AB, pitch axis A to B [m].
        """
    @property
    def ad(self) -> float:
        """
        l_AD, pitch axis A to the moving pin D [m].
        """
    @property
    def bc(self) -> float:
        """
        l_BC, B to the fixed pin C [m].
        """

class Cylinder:
    """
    The cylinders: two steer (BC right, AD left), rear pitch (a pair), front pitch; taken by name too ("rear_pitch").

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
    @typing.overload
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    @typing.overload
    def __init__(self, name: str) -> None: ...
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
    The cylinder and the kind of limit that end a joint range (section 5).

    Parameters
    ----------
    cylinder : Cylinder
        The Cylinder that ends the range.
    kind : LimitKind
        A stroke end or a dead centre.

    Raises
    ------
    ValueError
        If `cylinder` or `kind` is an integer outside the enumerators.
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: RangeLimit) -> bool: ...
    def __getstate__(self) -> tuple[Cylinder, LimitKind]: ...
    def __hash__(self) -> int: ...
    def __init__(self, cylinder: Cylinder | str, kind: LimitKind) -> None: ...
    def __ne__(self, arg0: RangeLimit) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def replace(self, **kwargs) -> RangeLimit:
        """
        A copy with the given fields replaced, validated like a new RangeLimit.

        RangeLimit is immutable: assigning a field raises AttributeError; write l = l.replace(...) instead.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: cylinder=, kind= each as the constructor takes it.

        Returns
        -------
        RangeLimit
            The new value; this one is unchanged.

        Raises
        ------
        TypeError
            For a name that is not a field (the message lists them), or a value of the wrong type (the message names the field).
        ValueError
            For a value the constructor refuses, as RangeLimit() does.
        """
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
    A joint range [lo, hi] ∋ 0 [rad] and what limits each end (section 5).

    Indexable and iterable as (lo, hi). Mechanism.joint_ranges() makes them.
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: JointRange) -> bool: ...
    def __getitem__(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> float: ...
    def __getstate__(self) -> tuple: ...
    def __hash__(self) -> int: ...
    def __iter__(self) -> collections.abc.Iterator: ...
    def __len__(self) -> int: ...
    def __ne__(self, arg0: JointRange) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def contains(self, angle: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        Whether an angle lies in the range.

        Parameters
        ----------
        angle : float
            A joint angle [rad].

        Returns
        -------
        bool
            True if lo ≤ angle ≤ hi.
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

    Mechanism.joint_ranges() makes them; the roll ψ has RollLimits instead.
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: JointRanges) -> bool: ...
    def __getstate__(self) -> tuple[tuple, tuple, tuple]: ...
    def __hash__(self) -> int: ...
    def __ne__(self, arg0: JointRanges) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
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
    Stops of the passive roll ψ, lo ≤ 0 ≤ hi; indexable and iterable as (lo, hi).

    Parameters
    ----------
    lo : float
        Lower roll stop [rad], ≤ 0.
    hi : float
        Upper roll stop [rad], ≥ 0.

    Raises
    ------
    ValueError
        If a stop is not finite, lo > 0 or hi < 0.
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: RollLimits) -> bool: ...
    def __getitem__(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> float: ...
    def __getstate__(self) -> tuple[float, float]: ...
    def __hash__(self) -> int: ...
    def __init__(
        self, lo: typing.SupportsFloat | typing.SupportsIndex, hi: typing.SupportsFloat | typing.SupportsIndex
    ) -> None: ...
    def __iter__(self) -> collections.abc.Iterator: ...
    def __len__(self) -> int: ...
    def __ne__(self, arg0: RollLimits) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def replace(self, **kwargs) -> RollLimits:
        """
        A copy with the given fields replaced, validated like a new RollLimits.

        RollLimits is immutable: assigning a field raises AttributeError; write r = r.replace(...) instead.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: lo=, hi= each as the constructor takes it.

        Returns
        -------
        RollLimits
            The new value; this one is unchanged.

        Raises
        ------
        TypeError
            For a name that is not a field (the message lists them), or a value of the wrong type (the message names the field).
        ValueError
            For a value the constructor refuses, as RollLimits() does.
        """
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
    The articulated steering mechanism: chain, cylinder linkages, cylinder type and roll stops.

    The chain is that of section 3, the steer and pitch cylinder linkages those of section 4; one cylinder type
    serves all five cylinders. The neutral position must lie inside every stroke. A Mechanism and its fields are
    immutable values (hashable, picklable): assigning a field raises AttributeError; write
    m = m.replace(steer=m.steer.replace(ab=0.2)) instead. Mechanism.reference() is the reference design
    (docs/reference-design.md).

    Threads: one Mechanism may serve calls from any number of threads at once (the batch calls release the GIL;
    results are those of serial calls, bit for bit); being immutable, it never changes under them
    (docs/threads.md).

    Parameters
    ----------
    chain : ChainLengths
        The link lengths l1 … l4 (section 3).
    steer : SteerGeometry
        The steer trapezoid (Fig. 4(b)).
    rear_pitch : RearPitchGeometry
        The rear pitch mechanism (Fig. 6).
    front_pitch : FrontPitchGeometry
        The front pitch mechanism (Fig. 7).
    cylinder : CylinderSpec
        The cylinder type of all five cylinders.
    roll_limits : RollLimits or sequence of 2 float, default RollLimits(-π, π)
        The roll stops (lo, hi) [rad]. The paper gives none, so the default is no stops: the full turn the
        geometry allows, over which the workspace then samples ψ (docs/workspace.md). Give the real stops of a
        built machine.

    Raises
    ------
    TypeError
        If an argument is missing, unknown or given twice, or is not of its type; the message names it
        ("Mechanism: missing argument 'steer' (a SteerGeometry)", "steer: expected a SteerGeometry, got dict").
    ValueError
        If the neutral position lies outside a stroke, or `roll_limits` is not (lo, hi) with lo ≤ 0 ≤ hi.
    """
    @staticmethod
    def reference() -> Mechanism:
        """
        The reference design (docs/reference-design.md), which reproduces the paper's ranges (section 5).

        Returns
        -------
        Mechanism
            A new Mechanism of the reference design.
        """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: Mechanism) -> bool: ...
    def __getstate__(
        self,
    ) -> tuple[ChainLengths, SteerGeometry, RearPitchGeometry, FrontPitchGeometry, CylinderSpec, RollLimits]: ...
    def __hash__(self) -> int: ...
    def __init__(
        self,
        chain: ChainLengths,
        steer: SteerGeometry,
        rear_pitch: RearPitchGeometry,
        front_pitch: FrontPitchGeometry,
        cylinder: CylinderSpec,
        roll_limits: typing.Any = ...,
    ) -> None: ...
    def __ne__(self, arg0: Mechanism) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def articulated_path(
        self,
        t: typing.Any,
        phi: typing.Any,
        speed: typing.Any = 1.0,
        *,
        start: typing.Any = ...,
        substeps: typing.Any = 10,
        limits: typing.Any = "raise",
    ) -> typing.Any:
        """
        Paths of both units for a steering profile (planar kinematic model, no track slip).

        O1 moves at `speed` along the rear heading χ, χ' = (v sin φ − b φ') / (a cos φ + b),
        O5 = O1 + a e(χ) + b e(χ + φ), a = l1 + l2, b = l3 + l4. Not in the paper; docs/vehicle.md.

        Parameters
        ----------
        t : array_like of float, shape (n,)
            Strictly increasing times [s], n ≥ 2.
        phi : array_like of float, shape (n,), or callable
            Steer angles [rad], or a callable called once with the array t (returning (n,) or a scalar); linear
            between samples.
        speed : float or array_like of float, shape (n,), default 1.0
            The speed of O1 [m/s], linear between samples.
        start : PlanarPose or sequence of 3 float, default PlanarPose()
            (x, y, heading) of O1 at t[0] [m, m, rad].
        substeps : int, default 10
            RK4 steps per interval, 1 … 10000.
        limits : {'raise', 'ignore'}, default 'raise'
            A steer angle outside the steer range: 'raise', a ValueError naming the sample; 'ignore', integrated
            anyway (abs(phi) < π/2 still). 'nan' raises ValueError: the integration would carry one masked sample's
            NaN into every later pose.

        Returns
        -------
        VehiclePath
            (t, phi, rear (n, 3), front (n, 3), offtracking (n,)): rows (x, y, heading) of O1 and O5 [m, m, rad],
            and the signed distance of O1 from the path O5 has traced [m], positive to the right of it, NaN where O1
            has no foot on it yet.

        Raises
        ------
        ValueError
            With limits='raise', for phi outside the steer range; for arrays of the wrong shape, times not strictly
            increasing, non-finite values, substeps outside 1 … 10000, or `limits` not 'raise' or 'ignore'.
        TypeError
            For substeps not an integer; for `limits` not a str.
        """
    def cylinder_lengths(
        self,
        theta_r: typing.Any = None,
        phi: typing.Any = None,
        theta_f: typing.Any = None,
        *,
        q: typing.Any = None,
        limits: typing.Any = "raise",
    ) -> typing.Any:
        """
        Pin-to-pin cylinder lengths at (θr, φ, θf).

        Parameters
        ----------
        theta_r, phi, theta_f : array_like of float, broadcast together
            Rear pitch θr, steer φ and front pitch θf [rad], scalars or arrays that broadcast together (integer and
            float dtypes are promoted to float64). Give all three, or `q`.
        q : array_like of float, shape (..., 4), optional, keyword-only
            The joints (theta_r, phi, psi, theta_f) [rad] as one array, instead of the separate angles; the same
            bits as passing its columns.
            The roll ψ has no cylinder: q[..., 2] is ignored (not even checked).
        limits : {'raise', 'nan', 'ignore'}, default 'raise'
            What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
            value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
            sampling grids); 'ignore', the geometry evaluated at any finite angle.
            With 'nan', each length is NaN where its own joint (φ for the steer, θr, θf) is outside.

        Returns
        -------
        CylinderLengths
            steer_right (BC, eq. (11)), steer_left (AD, eq. (12) corrected, docs/errata.md), rear_pitch (EF,
            eq. (22)) and front_pitch (CD, eq. (25)) [m], each float64 of the broadcast shape (a NumPy scalar for
            scalar angles).

        Raises
        ------
        ValueError
            With limits='raise', for an angle outside its joint range, or not finite (with 'ignore': not finite);
            for shapes that do not broadcast, `q` not of shape (..., 4), or `limits` not 'raise', 'nan' or 'ignore'.
            A batch names the element (phi[17]).
        TypeError
            For an input of bool, complex, object or string dtype; for both `q` and an angle, or neither; for
            `limits` not a str.
        """
    def forward(
        self,
        theta_r: typing.Any = None,
        phi: typing.Any = None,
        psi: typing.Any = None,
        theta_f: typing.Any = None,
        rear_pose: typing.Any = None,
        *,
        q: typing.Any = None,
        limits: typing.Any = "raise",
        out: typing.Any = None,
        threads: typing.Any = None,
    ) -> typing.Any:
        """
        ⁰T₅, eq. (6): the front unit in the world, for every broadcast configuration.

        Parameters
        ----------
        theta_r, phi, psi, theta_f : array_like of float, broadcast together
            Joint angles θr, φ, ψ, θf [rad]: scalars or arrays that broadcast together by NumPy's rules (integer and
            float dtypes are promoted to float64). Give all four, or `q`.
        rear_pose : array_like of float, shape (..., 6), or RearPose, optional
            The rear unit's pose (x1, y1, z1, psi1, theta1, phi1) [m, m, m, rad, rad, rad] of eq. (1), broadcast with
            the angles; zeros if None.
        q : array_like of float, shape (..., 4), optional, keyword-only
            The joints (theta_r, phi, psi, theta_f) [rad] as one array, instead of the separate angles; the same
            bits as passing its columns.
        limits : {'raise', 'nan', 'ignore'}, default 'raise'
            What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
            value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
            sampling grids); 'ignore', the geometry evaluated at any finite angle.
        out : numpy.ndarray of float64, optional
            None (a new array), or an existing C-contiguous, writeable float64 numpy.ndarray of exactly the result
            shape, which is filled and returned (it may be one of the inputs).
        threads : int, optional
            None (the default thread count for batches of 32768 configurations or more, one below) or a count
            from 1 to 1024; the result is the same bit for bit whatever the count (docs/threads.md).

        Returns
        -------
        numpy.ndarray of float64, shape (..., 4, 4)
            ⁰T₅ (all NaN where limits='nan' masks) for each configuration (... is the broadcast shape); `out` if given.

        Raises
        ------
        ValueError
            With limits='raise', for an angle outside its joint range or the roll limits, or not finite (with
            'ignore': not finite); for a non-finite rear pose or point (whatever `limits`), shapes that do not
            broadcast, `q` not of shape (..., 4), or `limits` not 'raise', 'nan' or 'ignore'. A batch names the
            element (phi[17]). For `threads` outside 1 … 1024.
            Also for `out` of the wrong shape or layout (not C-contiguous, read-only, not aligned).
        TypeError
            For an input of bool, complex, object or string dtype; for `out` not an ndarray or not float64; for
            `threads` not None or an integer; for both `q` and an angle, or neither; for `limits` not a str.
        """
    def frames(
        self,
        theta_r: typing.Any = None,
        phi: typing.Any = None,
        psi: typing.Any = None,
        theta_f: typing.Any = None,
        rear_pose: typing.Any = None,
        *,
        q: typing.Any = None,
        limits: typing.Any = "raise",
    ) -> numpy.typing.NDArray[numpy.float64]:
        """
        ⁰T₁ … ⁰T₅, eq. (6): every frame of the chain, for every broadcast configuration.

        Parameters
        ----------
        theta_r, phi, psi, theta_f : array_like of float, broadcast together
            Joint angles θr, φ, ψ, θf [rad]: scalars or arrays that broadcast together by NumPy's rules (integer and
            float dtypes are promoted to float64). Give all four, or `q`.
        rear_pose : array_like of float, shape (..., 6), or RearPose, optional
            The rear unit's pose (x1, y1, z1, psi1, theta1, phi1) [m, m, m, rad, rad, rad] of eq. (1), broadcast with
            the angles; zeros if None.
        q : array_like of float, shape (..., 4), optional, keyword-only
            The joints (theta_r, phi, psi, theta_f) [rad] as one array, instead of the separate angles; the same
            bits as passing its columns.
        limits : {'raise', 'nan', 'ignore'}, default 'raise'
            What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
            value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
            sampling grids); 'ignore', the geometry evaluated at any finite angle.

        Returns
        -------
        numpy.ndarray of float64, shape (..., 5, 4, 4)
            ⁰T₁, ⁰T₂, ⁰T₃, ⁰T₄, ⁰T₅ for each configuration (... is the broadcast shape); all five NaN where
            limits='nan' masks.

        Raises
        ------
        ValueError
            With limits='raise', for an angle outside its joint range or the roll limits, or not finite (with
            'ignore': not finite); for a non-finite rear pose or point (whatever `limits`), shapes that do not
            broadcast, `q` not of shape (..., 4), or `limits` not 'raise', 'nan' or 'ignore'. A batch names the
            element (phi[17]).
        TypeError
            For an input of bool, complex, object or string dtype; for both `q` and an angle, or neither; for
            `limits` not a str.
        """
    def front_center(
        self,
        theta_r: typing.Any = None,
        phi: typing.Any = None,
        psi: typing.Any = None,
        theta_f: typing.Any = None,
        *,
        q: typing.Any = None,
        limits: typing.Any = "raise",
        out: typing.Any = None,
        threads: typing.Any = None,
    ) -> typing.Any:
        """
        O5, the front unit's centre, in the rear frame 1 (eqs. (2)–(5)).

        Parameters
        ----------
        theta_r, phi, psi, theta_f : array_like of float, broadcast together
            Joint angles θr, φ, ψ, θf [rad]: scalars or arrays that broadcast together by NumPy's rules (integer and
            float dtypes are promoted to float64). Give all four, or `q`.
        q : array_like of float, shape (..., 4), optional, keyword-only
            The joints (theta_r, phi, psi, theta_f) [rad] as one array, instead of the separate angles; the same
            bits as passing its columns.
        limits : {'raise', 'nan', 'ignore'}, default 'raise'
            What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
            value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
            sampling grids); 'ignore', the geometry evaluated at any finite angle.
        out : numpy.ndarray of float64, optional
            None (a new array), or an existing C-contiguous, writeable float64 numpy.ndarray of exactly the result
            shape, which is filled and returned (it may be one of the inputs).
        threads : int, optional
            None (the default thread count for batches of 32768 configurations or more, one below) or a count
            from 1 to 1024; the result is the same bit for bit whatever the count (docs/threads.md).

        Returns
        -------
        numpy.ndarray of float64, shape (..., 3)
            O5 [m] (NaN where limits='nan' masks) for each configuration (... is the broadcast shape); `out` if given.

        Raises
        ------
        ValueError
            With limits='raise', for an angle outside its joint range or the roll limits, or not finite (with
            'ignore': not finite); for a non-finite rear pose or point (whatever `limits`), shapes that do not
            broadcast, `q` not of shape (..., 4), or `limits` not 'raise', 'nan' or 'ignore'. A batch names the
            element (phi[17]). For `threads` outside 1 … 1024.
            Also for `out` of the wrong shape or layout (not C-contiguous, read-only, not aligned).
        TypeError
            For an input of bool, complex, object or string dtype; for `out` not an ndarray or not float64; for
            `threads` not None or an integer; for both `q` and an angle, or neither; for `limits` not a str.
        """
    def jacobian(
        self,
        theta_r: typing.Any = None,
        phi: typing.Any = None,
        psi: typing.Any = None,
        theta_f: typing.Any = None,
        *,
        q: typing.Any = None,
        wrt: typing.Any = "angles",
        limits: typing.Any = "raise",
        out: typing.Any = None,
        threads: typing.Any = None,
    ) -> typing.Any:
        """
        The geometric Jacobian of the front unit in the rear frame 1, analytic from eqs. (2)–(6) (docs/jacobian.md).

        Rows: the velocity (vx, vy, vz) of O5 and the angular velocity (ωx, ωy, ωz) of frame 5, both in frame 1
        (the frame of `front_center`, and of `forward` with the zero rear pose). Columns, in joint order: θr, φ,
        ψ, θf. Column i is [z_i × (O5 − o_i); z_i], with z_i the joint's axis and o_i a point on it, from the frames
        of eq. (6). With wrt='lengths' the actuated columns are divided by the moment arm dl/dθ of their linkage
        (`CylinderLinkage.moment_arm`): θr per metre of the rear pitch cylinder EF (eq. (22)), φ per metre of the
        steer cylinder BC (eq. (11); AD moves with it, push-pull), θf per metre of the front pitch cylinder CD
        (eq. (25)); ψ, passive, stays per radian.

        Parameters
        ----------
        theta_r, phi, psi, theta_f : array_like of float, broadcast together
            Joint angles θr, φ, ψ, θf [rad]: scalars or arrays that broadcast together by NumPy's rules (integer and
            float dtypes are promoted to float64). Give all four, or `q`.
        q : array_like of float, shape (..., 4), optional, keyword-only
            The joints (theta_r, phi, psi, theta_f) [rad] as one array, instead of the separate angles; the same
            bits as passing its columns.
        wrt : {'angles', 'lengths'}, default 'angles'
            The columns' variables: the joint angles [rad], or the cylinder lengths EF, BC, CD [m] and ψ [rad].
        limits : {'raise', 'nan', 'ignore'}, default 'raise'
            What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
            value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
            sampling grids); 'ignore', the geometry evaluated at any finite angle.
        out : numpy.ndarray of float64, optional
            None (a new array), or an existing C-contiguous, writeable float64 numpy.ndarray of exactly the result
            shape, which is filled and returned (it may be one of the inputs).
        threads : int, optional
            None (the default thread count for batches of 32768 configurations or more, one below) or a count
            from 1 to 1024; the result is the same bit for bit whatever the count (docs/threads.md).

        Returns
        -------
        numpy.ndarray of float64, shape (..., 6, 4)
            The Jacobian for each configuration (... is the broadcast shape); `out` if given. Units: rows 0–2 in m
            and rows 3–5 in rad per radian (wrt='angles') or per metre (wrt='lengths', ψ's column per radian). All
            NaN where limits='nan' masks.

        Raises
        ------
        ValueError
            With limits='raise', for an angle outside its joint range or the roll limits, or not finite (with
            'ignore': not finite); for a non-finite rear pose or point (whatever `limits`), shapes that do not
            broadcast, `q` not of shape (..., 4), or `limits` not 'raise', 'nan' or 'ignore'. A batch names the
            element (phi[17]). With wrt='lengths', for a configuration at a dead centre of a linkage
            (dl/dθ within 1e-12 m/rad of 0; only reachable with limits='ignore'). For `wrt` not 'angles' or 'lengths'. For `threads` outside 1 … 1024.
            Also for `out` of the wrong shape or layout (not C-contiguous, read-only, not aligned).
        TypeError
            For an input of bool, complex, object or string dtype; for `out` not an ndarray or not float64; for
            `threads` not None or an integer; for both `q` and an angle, or neither; for `limits` not a str.
            Also for `wrt` not a str.
        """
    def joint_angles(
        self,
        steer_right: typing.Any = None,
        steer_left: typing.Any = None,
        rear_pitch: typing.Any = None,
        front_pitch: typing.Any = None,
        *,
        limits: typing.Any = "raise",
    ) -> typing.Any:
        """
        Joint angles from pin-to-pin cylinder lengths: the closed-form inverse on the neutral branch.

        The inverse of eqs. (11), (12), (22), (25). Both steer lengths may be given; they must describe one φ.

        Parameters
        ----------
        steer_right, steer_left : array_like of float, optional
            Lengths of the steer cylinders BC and AD [m]; broadcast together when both are given.
        rear_pitch : array_like of float, optional
            Length of the rear pitch cylinders EF [m], any shape.
        front_pitch : array_like of float, optional
            Length of the front pitch cylinder CD [m], any shape.
        limits : {'raise', 'nan', 'ignore'}, default 'raise'
            What a length outside the stroke, or one that maps outside the joint range, gets: 'raise', a ValueError
            naming it, its value and the stroke or range; 'nan', NaN (as a NaN length does); 'ignore', the angle on
            the linkage's neutral branch wherever the linkage reaches the length (between its lengths at its two
            dead centres), whatever the stroke and the joint range, and ValueError for a length it cannot reach.

        Returns
        -------
        ActuatedAngles
            (theta_r, phi, theta_f) [rad], each float64 of the shape of its length (the two steer lengths broadcast
            together), None where no length was given.

        Raises
        ------
        ValueError
            With limits='raise', for a length outside the stroke or one that maps outside the joint range, or not
            finite; with 'ignore', for a length the linkage cannot reach, or not finite; for steer lengths that
            describe two φ; for `limits` not 'raise', 'nan' or 'ignore'.
        TypeError
            For `limits` not a str.
        """
    def joint_ranges(self) -> JointRanges:
        """
        Ranges of φ, θr, θf (section 5).

        Each is the interval around 0 in which every cylinder of the joint is within its stroke and its relation
        monotone, with what limits each end.

        Returns
        -------
        JointRanges
            The steer, rear_pitch and front_pitch JointRange.
        """
    def linkage(self, cylinder: Cylinder | str) -> CylinderLinkage:
        """
        The CylinderLinkage of one cylinder (eqs. (11), (12), (22), (25)).

        Parameters
        ----------
        cylinder : Cylinder
            The cylinder.

        Returns
        -------
        CylinderLinkage
            Its length l(θ) as a function of its joint's angle.
        """
    def min_turning_radius(self) -> typing.Any:
        """
        The tightest turns, at the ends of the steer range (docs/vehicle.md).

        Returns
        -------
        MinTurningRadius
            (phi_left, left, phi_right, right): phi_left = steer range hi and phi_right = lo [rad], left and right
            their TurningRadius [m] (see turning_radius).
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
        The front unit's nose as the front pitch cylinder strokes (active control mode, section 2; docs/vehicle.md).

        With the library's conventions dz_dl > 0: retracting the cylinder lowers the nose (docs/errata.md).

        Parameters
        ----------
        samples : int, default 101
            Cylinder lengths sampled across the range of theta_f, 2 … 1000000.
        nose : array_like of float, shape (3,), optional
            A point of the front unit in frame 5 [m]; default (l4, 0, 0), the front end of its centre line.
        theta_r, phi, psi : float, default 0.0
            The other joints, held [rad].

        Returns
        -------
        NoseRise
            (front_pitch, theta_f, nose, dz_dl): front_pitch (samples,) cylinder lengths [m] increasing across the
            range of theta_f, theta_f (samples,) [rad] (inverse of eq. (25)), nose (samples, 3) the point in the rear
            frame [m] (nose[:, 2] its height), dz_dl (samples,) slope of the height over the length [m/m].

        Raises
        ------
        ValueError
            For samples outside 2 … 1000000, `nose` not of shape (3,), or held joints outside their ranges.
        TypeError
            For samples not an integer.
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
        threads: typing.Any = None,
    ) -> typing.Any:
        """
        Orientation IK: joints with ¹R₅ = Ry(theta_r) Rz(phi) Rx(psi) Ry(theta_f) equal to the target.

        The rotation of eqs. (2)–(5), within the joint ranges. Give either R or yaw/pitch/roll. Not in the paper;
        docs/inverse-kinematics.md.

        Parameters
        ----------
        R : array_like of float, shape (..., 3, 3), optional
            Rotation matrices of the front unit relative to the rear: finite, max abs(RᵀR − I) ≤ 1e-6, det > 0.
        yaw, pitch, roll : array_like of float, optional
            The target as angles [rad] (Rz Ry Rx as in eq. (1); missing ones are 0), broadcast together.
        policy : PitchPolicy or str, optional
            A PitchPolicy or its name; default 'max_margin' (or 'fixed_rear' when theta_r is given).
        theta_r : array_like of float, optional
            The rear pitch [rad] of policy 'fixed_rear', which broadcasts with the targets.
        unreachable : {'raise', 'nearest'}, default 'raise'
            'raise' (UnreachableError, whose .nearest is the nearest reachable solution) or 'nearest' (return it,
            reachable False).
        tolerance : float, default 1e-9
            The largest residual [rad] that counts as reached.
        threads : int, optional
            None (the default thread count, at most one per 512 targets) or a count from 1 to 1024; the targets are
            solved in parallel with the GIL released, and the result is the same bit for bit whatever the count
            (docs/threads.md).

        Returns
        -------
        IKSolution
            (joints, lengths, stroke_margin, residual, reachable), arrays of the broadcast shape (NumPy scalars for
            one target): joints an IKJoints(theta_r, phi, psi, theta_f) [rad] within the joint ranges and roll
            limits (so ``m.forward(*sol.joints)`` evaluates them), lengths the pin-to-pin CylinderLengths [m]
            (eqs. (11), (12), (22), (25)), stroke_margin per cylinder min(l - l_min, l_max - l) [m], residual the
            distance from the target, reachable (bool) residual <= tolerance.
            Here residual is the rotation angle between ¹R₅(joints) and the target [rad].

        Raises
        ------
        UnreachableError
            A ValueError, for a target out of reach with unreachable='raise'.
        ValueError
            For R and yaw/pitch/roll both given, R not a rotation or of the wrong shape, a non-finite angle,
            theta_r without policy 'fixed_rear' (or 'fixed_rear' without theta_r), or an unknown policy or
            `unreachable`.
        TypeError
            For neither R nor yaw/pitch/roll given, or a policy that is neither a PitchPolicy nor a str.
        """
    def pin_layout(self) -> typing.Any:
        """
        Where the cylinder pins sit on the bodies of the chain (C++ ``pin_layout``, ``pins.hpp``).

        Each pin is fixed in one frame of the chain (1 the rear unit, 2 the yaw and pitch block, 3 the rear roll
        block, 4 the front roll block, 5 the front unit; section 3) at a point of that frame: the pins of Figs.
        4(b), 6 and 7 (eqs. (11), (12), (22), (25)) placed on the chain of eqs. (2)-(5). The paper gives no
        offsets out of the figures' planes; chosen (``docs/drawing.md``): the steer pins at z = 0, the front pitch
        cylinder at y = 0, the rear pitch pair at y = ±ab/2 of the steer. ``asmkin.mechanism_pins`` and the URDF
        and MJCF place these points.

        Returns
        -------
        PinLayout
            (steer_right, steer_left, rear_pitch_right, rear_pitch_left, front_pitch), each a CylinderPins
            (fixed_letter, fixed_frame, fixed_pin, moving_letter, moving_frame, moving_pin): the frame numbers
            (int) and the points, float64 of shape (3,) [m].
        """
    def point_in_rear(
        self,
        point: typing.Any,
        theta_r: typing.Any = None,
        phi: typing.Any = None,
        psi: typing.Any = None,
        theta_f: typing.Any = None,
        *,
        q: typing.Any = None,
        limits: typing.Any = "raise",
        out: typing.Any = None,
        threads: typing.Any = None,
    ) -> typing.Any:
        """
        A point of the front unit given in frame 5 (e.g. its nose), in the rear frame 1: ¹T₅ p (eqs. (2)–(5)).

        Parameters
        ----------
        point : array_like of float, shape (..., 3)
            The point p in frame 5 [m], broadcast with the angles.
        theta_r, phi, psi, theta_f : array_like of float, broadcast together
            Joint angles θr, φ, ψ, θf [rad]: scalars or arrays that broadcast together by NumPy's rules (integer and
            float dtypes are promoted to float64). Give all four, or `q`.
        q : array_like of float, shape (..., 4), optional, keyword-only
            The joints (theta_r, phi, psi, theta_f) [rad] as one array, instead of the separate angles; the same
            bits as passing its columns.
        limits : {'raise', 'nan', 'ignore'}, default 'raise'
            What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
            value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
            sampling grids); 'ignore', the geometry evaluated at any finite angle.
        out : numpy.ndarray of float64, optional
            None (a new array), or an existing C-contiguous, writeable float64 numpy.ndarray of exactly the result
            shape, which is filled and returned (it may be one of the inputs).
        threads : int, optional
            None (the default thread count for batches of 32768 configurations or more, one below) or a count
            from 1 to 1024; the result is the same bit for bit whatever the count (docs/threads.md).

        Returns
        -------
        numpy.ndarray of float64, shape (..., 3)
            ¹T₅ p [m] (NaN where limits='nan' masks) for each configuration (... is the broadcast shape); `out` if given.

        Raises
        ------
        ValueError
            With limits='raise', for an angle outside its joint range or the roll limits, or not finite (with
            'ignore': not finite); for a non-finite rear pose or point (whatever `limits`), shapes that do not
            broadcast, `q` not of shape (..., 4), or `limits` not 'raise', 'nan' or 'ignore'. A batch names the
            element (phi[17]). For `threads` outside 1 … 1024.
            Also for `out` of the wrong shape or layout (not C-contiguous, read-only, not aligned).
        TypeError
            For an input of bool, complex, object or string dtype; for `out` not an ndarray or not float64; for
            `threads` not None or an integer; for both `q` and an angle, or neither; for `limits` not a str.
        """
    def point_in_world(
        self,
        point: typing.Any,
        theta_r: typing.Any = None,
        phi: typing.Any = None,
        psi: typing.Any = None,
        theta_f: typing.Any = None,
        rear_pose: typing.Any = None,
        *,
        q: typing.Any = None,
        limits: typing.Any = "raise",
        out: typing.Any = None,
        threads: typing.Any = None,
    ) -> typing.Any:
        """
        A point of the front unit given in frame 5, in the world frame 0: ⁰T₅ p (eq. (6)).

        With no rear pose, the world is the rear frame.

        Parameters
        ----------
        point : array_like of float, shape (..., 3)
            The point p in frame 5 [m], broadcast with the angles.
        theta_r, phi, psi, theta_f : array_like of float, broadcast together
            Joint angles θr, φ, ψ, θf [rad]: scalars or arrays that broadcast together by NumPy's rules (integer and
            float dtypes are promoted to float64). Give all four, or `q`.
        rear_pose : array_like of float, shape (..., 6), or RearPose, optional
            The rear unit's pose (x1, y1, z1, psi1, theta1, phi1) [m, m, m, rad, rad, rad] of eq. (1), broadcast with
            the angles; zeros if None.
        q : array_like of float, shape (..., 4), optional, keyword-only
            The joints (theta_r, phi, psi, theta_f) [rad] as one array, instead of the separate angles; the same
            bits as passing its columns.
        limits : {'raise', 'nan', 'ignore'}, default 'raise'
            What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
            value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
            sampling grids); 'ignore', the geometry evaluated at any finite angle.
        out : numpy.ndarray of float64, optional
            None (a new array), or an existing C-contiguous, writeable float64 numpy.ndarray of exactly the result
            shape, which is filled and returned (it may be one of the inputs).
        threads : int, optional
            None (the default thread count for batches of 32768 configurations or more, one below) or a count
            from 1 to 1024; the result is the same bit for bit whatever the count (docs/threads.md).

        Returns
        -------
        numpy.ndarray of float64, shape (..., 3)
            ⁰T₅ p [m] (NaN where limits='nan' masks) for each configuration (... is the broadcast shape); `out` if given.

        Raises
        ------
        ValueError
            With limits='raise', for an angle outside its joint range or the roll limits, or not finite (with
            'ignore': not finite); for a non-finite rear pose or point (whatever `limits`), shapes that do not
            broadcast, `q` not of shape (..., 4), or `limits` not 'raise', 'nan' or 'ignore'. A batch names the
            element (phi[17]). For `threads` outside 1 … 1024.
            Also for `out` of the wrong shape or layout (not C-contiguous, read-only, not aligned).
        TypeError
            For an input of bool, complex, object or string dtype; for `out` not an ndarray or not float64; for
            `threads` not None or an integer; for both `q` and an angle, or neither; for `limits` not a str.
        """
    def position_ik(
        self,
        target: typing.Any,
        *,
        unreachable: str = "raise",
        tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09,
        threads: typing.Any = None,
    ) -> typing.Any:
        """
        Position IK: joints that put O5 (front_center) at a target in the rear frame, within the joint ranges.

        Of the one-parameter family of solutions, the one nearest the neutral position (smallest
        theta_r² + phi² + psi² + theta_f²). Not in the paper; docs/inverse-kinematics.md.

        Parameters
        ----------
        target : array_like of float, shape (..., 3)
            Targets for O5 in the rear frame 1 [m].
        unreachable : {'raise', 'nearest'}, default 'raise'
            'raise' (UnreachableError with .nearest, the least-squares point) or 'nearest' (return it, reachable
            False).
        tolerance : float, default 1e-9
            The largest residual [m] that counts as reached.
        threads : int, optional
            None (the default thread count, at most one per 512 targets) or a count from 1 to 1024; the targets are
            solved in parallel with the GIL released, and the result is the same bit for bit whatever the count
            (docs/threads.md).

        Returns
        -------
        IKSolution
            (joints, lengths, stroke_margin, residual, reachable), arrays of the broadcast shape (NumPy scalars for
            one target): joints an IKJoints(theta_r, phi, psi, theta_f) [rad] within the joint ranges and roll
            limits (so ``m.forward(*sol.joints)`` evaluates them), lengths the pin-to-pin CylinderLengths [m]
            (eqs. (11), (12), (22), (25)), stroke_margin per cylinder min(l - l_min, l_max - l) [m], residual the
            distance from the target, reachable (bool) residual <= tolerance.
            Here residual is the distance between O5(joints) and the target [m].

        Raises
        ------
        UnreachableError
            A ValueError, for a target out of reach with unreachable='raise'.
        ValueError
            For a target not of shape (..., 3) or not finite (the message names the element), or an unknown
            `unreachable` or a bad tolerance.
        """
    def replace(self, **kwargs) -> Mechanism:
        """
        A copy with the given fields replaced, validated like a new Mechanism.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: chain=, steer=, rear_pitch=, front_pitch=, cylinder=, roll_limits=, each
            of the type of that field (roll_limits also as (lo, hi)).

        Returns
        -------
        Mechanism
            The new Mechanism; this one is unchanged.

        Raises
        ------
        TypeError
            For another keyword, or a value of the wrong type.
        ValueError
            If the new design is invalid, as for Mechanism().
        """
    def to_mjcf(self, path: typing.Any = None, *, free: bool = False) -> str:
        """
        The mechanism as MJCF (MuJoCo): the chain of ``to_urdf``, with the five cylinders as tendons.

        The hinge joints ``theta_r``, ``phi``, ``psi``, ``theta_f`` have the ranges of ``to_urdf``; by default the
        rear unit is fixed and ``qpos`` is (θr, φ, ψ, θf). Sites: every pin (named as in ``to_urdf``) and
        ``O1`` ... ``O5``. Each cylinder is a spatial tendon from pin to pin, ``steer_right``, ``steer_left``,
        ``rear_pitch_right``, ``rear_pitch_left``, ``front_pitch``, whose length is ``cylinder_lengths`` (eqs.
        (11), (12), (22), (25)), limited to the stroke, with a position actuator of the same name (ctrlrange the
        stroke: a control is a cylinder length, the ACTIVE mode). Chosen, as the paper gives none
        (``docs/formats.md``): kp = 1e7 N/m and kv = 1e6 N·s/m, the geoms' mass at 1000 kg/m³, no contacts.

        Parameters
        ----------
        path : str, os.PathLike or None, default None
            If given, the file to write the text to (UTF-8, replaced if it exists).
        free : bool, default False
            If True, the rear unit gets a free joint ``rear_unit_free`` (``qpos`` 7 + 4: position, quaternion,
            then the four joints), for simulation.

        Returns
        -------
        str
            The MJCF text.

        Raises
        ------
        TypeError
            `path` not a str, os.PathLike or None.
        OSError
            The file cannot be written (FileNotFoundError, PermissionError, ...); the message names `path`.
        """
    def to_urdf(self, path: typing.Any = None) -> str:
        """
        The mechanism as URDF (ROS, RViz, Pinocchio): the open chain of eqs. (2)-(5) and the pins as frames.

        The root link ``rear_unit`` is frame 1 at O1; the revolute joints ``theta_r``, ``phi``, ``psi``,
        ``theta_f`` have the axes and offsets of eqs. (2)-(5), so that each link's frame is that of
        ``frames``; eq. (5) translates after it rotates, so the ``theta_f`` joint turns the link
        ``front_unit_pitch`` and a fixed joint gives the last link, ``front_unit``, frame 5 at O5. Limits:
        ``joint_ranges()`` and ``roll_limits``; ``effort`` and ``velocity``, which URDF requires and the paper does
        not give, are 0 (not given). Each cylinder pin of ``pin_layout()`` is a fixed link named after the
        cylinder and its letter (``steer_right_B`` ...). URDF holds no closed loops: the cylinders are not in it.
        Box, cylinder and sphere visuals, no inertias (``docs/formats.md``). Numbers print so that they read back
        as the same doubles.

        Parameters
        ----------
        path : str, os.PathLike or None, default None
            If given, the file to write the text to (UTF-8, replaced if it exists).

        Returns
        -------
        str
            The URDF text.

        Raises
        ------
        TypeError
            `path` not a str, os.PathLike or None.
        OSError
            The file cannot be written (FileNotFoundError, PermissionError, ...); the message names `path`.
        """
    def turning_radius(self, phi: typing.Any, *, limits: typing.Any = "raise") -> typing.Any:
        """
        Steady turning radii at a steer angle: R_rear = (a cos φ + b) / sin φ, R_front = (a + b cos φ) / sin φ.

        The signed radii of the paths of O1 and O5, with a = l1 + l2 and b = l3 + l4 (planar model, no track slip;
        not in the paper, docs/vehicle.md).

        Parameters
        ----------
        phi : array_like of float, any shape
            The steer angle φ [rad].
        limits : {'raise', 'nan', 'ignore'}, default 'raise'
            What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
            value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
            sampling grids); 'ignore', the geometry evaluated at any finite angle.

        Returns
        -------
        TurningRadius
            (rear, front) [m], each float64 of the shape of `phi` (NumPy scalars for a scalar): positive for a left
            turn (phi > 0), negative for a right turn, inf for phi = 0; both NaN where limits='nan' masks.

        Raises
        ------
        ValueError
            With limits='raise', for phi outside the steer range or not finite; with 'ignore', for abs(phi) ≥ π/2
            or phi not finite; for `limits` not 'raise', 'nan' or 'ignore'. A batch names the element (phi[3]).
        TypeError
            For `limits` not a str.
        """
    def within_limits(
        self,
        theta_r: typing.Any = None,
        phi: typing.Any = None,
        psi: typing.Any = None,
        theta_f: typing.Any = None,
        *,
        q: typing.Any = None,
    ) -> typing.Any:
        """
        Whether each configuration lies within the joint ranges and the roll limits (section 5).

        The mask that limits='nan' applies: False where an angle is outside its range or not finite.

        Parameters
        ----------
        theta_r, phi, psi, theta_f : array_like of float, broadcast together
            Joint angles θr, φ, ψ, θf [rad]: scalars or arrays that broadcast together by NumPy's rules (integer and
            float dtypes are promoted to float64). Give all four, or `q`.
        q : array_like of float, shape (..., 4), optional, keyword-only
            The joints (theta_r, phi, psi, theta_f) [rad] as one array, instead of the separate angles; the same
            bits as passing its columns.

        Returns
        -------
        numpy.ndarray of bool, broadcast shape, or ``numpy.bool_`` for scalar angles
            True where lo ≤ angle ≤ hi for every joint (ψ: the roll limits).

        Raises
        ------
        ValueError
            For shapes that do not broadcast, or `q` not of shape (..., 4).
        TypeError
            For an input of bool, complex, object or string dtype; for both `q` and an angle, or neither.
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
    ) -> Workspace:
        """
        The workspace of the front unit relative to the rear unit on a grid (section 5, Fig. 11).

        Every point is stored: a grid that would not fit in memory raises WorkspaceTooLargeError before anything is
        allocated; use workspace_voxels or workspace_bounds for large grids (docs/workspace.md).

        Parameters
        ----------
        n_steer, n_rear, n_front : int
            Samples of φ, θr, θf: integers from 1 to 2²⁴ = 16777216 (one sample is the neutral angle).
        n_roll : int, default 1
            Samples of ψ, likewise.
        by : {'cylinder', 'angle'}, default 'cylinder'
            'cylinder' spreads each cylinder's length evenly across its usable stroke (the steer by the extending
            cylinder, symmetric in φ); 'angle' spreads each joint angle evenly across its range, ends included.
        roll : sequence of 2 float, optional
            (lo, hi) [rad] within the roll limits; default the roll limits.
        threads : int, optional
            None for the default thread count (docs/threads.md), or a count from 1 to 1024; results are identical bit for bit whatever
            the count (docs/threads.md).
        out : numpy.ndarray of float64, shape (N, 3), optional
            A writeable C-contiguous float64 (N, 3) array for the points, N = n_rear·n_steer·n_roll·n_front.
        joints : bool, default True
            Whether to return the joint angles of each point.
        poses : bool, default False
            Whether to return ¹T₅ of each point.
        progress : bool or callable, optional
            None: a ``tqdm.auto`` bar (a widget in Jupyter, text on standard error elsewhere) for grids of at least
            5·10⁷ samples when standard error is a terminal or a Jupyter kernel runs the code; True: that bar always;
            False: none; or a callable taking the fraction done (returning False cancels). Ctrl-C cancels too.

        Returns
        -------
        asmkin.Workspace
            points (N, 3) float64 [m] (O5 in the rear frame), joints (N, 4) (theta_r, phi, psi, theta_f) [rad] if
            joints=True, poses (N, 4, 4) ¹T₅ if poses=True, and shape (n_rear, n_steer, n_roll, n_front), the C-order
            layout of the N points.

        Raises
        ------
        WorkspaceTooLargeError
            A MemoryError, if the grid would not fit in memory.
        TypeError
            For a count or `threads` that is not an integer (bool included).
        ValueError
            For a count or `threads` out of range, `by` not 'cylinder' or 'angle', or `roll` not (lo, hi) within the
            roll limits.
        WorkspaceCancelled
            If `progress` returned False (a RuntimeError); Ctrl-C raises KeyboardInterrupt.
        TypeError, ValueError
            For `out` not an ndarray or not float64 (TypeError), or of the wrong shape or layout (ValueError).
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
        Axis-aligned bounds and per-axis extents of the workspace, streamed in bounded memory (section 5, Fig. 11).

        No point is stored (docs/workspace.md).

        Parameters
        ----------
        n_steer, n_rear, n_front : int
            Samples of φ, θr, θf: integers from 1 to 2²⁴ = 16777216 (one sample is the neutral angle).
        n_roll : int, default 1
            Samples of ψ, likewise.
        by : {'cylinder', 'angle'}, default 'cylinder'
            'cylinder' spreads each cylinder's length evenly across its usable stroke (the steer by the extending
            cylinder, symmetric in φ); 'angle' spreads each joint angle evenly across its range, ends included.
        roll : sequence of 2 float, optional
            (lo, hi) [rad] within the roll limits; default the roll limits.
        threads : int, optional
            None for the default thread count (docs/threads.md), or a count from 1 to 1024; results are identical bit for bit whatever
            the count (docs/threads.md).
        progress : bool or callable, optional
            None: a ``tqdm.auto`` bar (a widget in Jupyter, text on standard error elsewhere) for grids of at least
            5·10⁷ samples when standard error is a terminal or a Jupyter kernel runs the code; True: that bar always;
            False: none; or a callable taking the fraction done (returning False cancels). Ctrl-C cancels too.

        Returns
        -------
        WorkspaceBounds
            min, max and extent of O5 in the rear frame (3,) [m], and the count of samples.

        Raises
        ------
        TypeError
            For a count or `threads` that is not an integer (bool included).
        ValueError
            For a count or `threads` out of range, `by` not 'cylinder' or 'angle', or `roll` not (lo, hi) within the
            roll limits.
        WorkspaceCancelled
            If `progress` returned False (a RuntimeError); Ctrl-C raises KeyboardInterrupt.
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
        A voxel occupancy grid of the workspace, streamed (section 5, Fig. 11).

        No point is stored, so 10⁹ samples and more run in bounded memory, at most 64 MiB of voxels a thread
        (docs/workspace.md).

        Parameters
        ----------
        resolution : float
            The voxel edge [m].
        n_steer, n_rear, n_front : int
            Samples of φ, θr, θf: integers from 1 to 2²⁴ = 16777216 (one sample is the neutral angle).
        n_roll : int, default 1
            Samples of ψ, likewise.
        by : {'cylinder', 'angle'}, default 'cylinder'
            'cylinder' spreads each cylinder's length evenly across its usable stroke (the steer by the extending
            cylinder, symmetric in φ); 'angle' spreads each joint angle evenly across its range, ends included.
        roll : sequence of 2 float, optional
            (lo, hi) [rad] within the roll limits; default the roll limits.
        threads : int, optional
            None for the default thread count (docs/threads.md), or a count from 1 to 1024; results are identical bit for bit whatever
            the count (docs/threads.md).
        progress : bool or callable, optional
            None: a ``tqdm.auto`` bar (a widget in Jupyter, text on standard error elsewhere) for grids of at least
            5·10⁷ samples when standard error is a terminal or a Jupyter kernel runs the code; True: that bar always;
            False: none; or a callable taking the fraction done (returning False cancels). Ctrl-C cancels too.

        Returns
        -------
        WorkspaceVoxels
            With occupied_count, occupied_volume [m³], bounds, occupancy() and centers().

        Raises
        ------
        WorkspaceTooLargeError
            A MemoryError, if the voxel grid at this resolution would take more than 64 MiB a thread.
        TypeError
            For a count or `threads` that is not an integer (bool included).
        ValueError
            For a count or `threads` out of range, `by` not 'cylinder' or 'angle', or `roll` not (lo, hi) within the
            roll limits.
        WorkspaceCancelled
            If `progress` returned False (a RuntimeError); Ctrl-C raises KeyboardInterrupt.
        """
    @property
    def chain(self) -> ChainLengths:
        """
        ChainLengths (immutable).
        """
    @property
    def cylinder(self) -> CylinderSpec:
        """
        CylinderSpec shared by all five cylinders (immutable).
        """
    @property
    def front_pitch(self) -> FrontPitchGeometry:
        """
        FrontPitchGeometry (immutable).
        """
    @property
    def rear_pitch(self) -> RearPitchGeometry:
        """
        RearPitchGeometry (immutable).
        """
    @property
    def roll_limits(self) -> RollLimits:
        """
        RollLimits (lo, hi) of the passive roll [rad] (immutable).
        """
    @property
    def steer(self) -> SteerGeometry:
        """
        SteerGeometry (immutable).
        """

class WorkspaceTooLargeError(MemoryError):
    """
    A workspace that would not fit in memory, refused before anything is allocated (docs/workspace.md).

    A MemoryError. Mechanism.workspace raises it for points beyond the machine's memory (use workspace_voxels or
    workspace_bounds, fewer samples, or an out= array), workspace_voxels for more than 64 MiB of voxels a thread.
    """

class WorkspaceCancelled(RuntimeError):
    """
    A workspace call cancelled by its `progress` callable returning False (docs/workspace.md).

    A RuntimeError. Ctrl-C raises KeyboardInterrupt instead.
    """

class Workspace:
    """
    Front-unit centres O5 in the rear frame over a joint grid (section 5, Fig. 11), from ``Mechanism.workspace``.

    Parameters
    ----------
    points : numpy.ndarray, shape (N, 3)
        float64 [m], O5 in the rear frame 1 (eq. (6) with the rear unit at the origin).
    joints : numpy.ndarray or None, shape (N, 4)
        float64 [rad], columns theta_r, phi, psi, theta_f; None if not requested.
    poses : numpy.ndarray or None, shape (N, 4, 4)
        float64, the poses ¹T₅; None if not requested.
    shape : sequence of 4 int
        (n_rear, n_steer, n_roll, n_front): ``points.reshape(*shape, 3)`` is the grid.
    axes : dict
        The sample values of each joint [rad], keys theta_r, phi, psi, theta_f.
    """

    __hash__: typing.ClassVar[None] = None
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: Workspace) -> bool: ...
    def __getstate__(self) -> tuple[typing.Any, typing.Any, typing.Any, typing.Any, typing.Any]: ...
    def __init__(
        self, points: typing.Any, joints: typing.Any, poses: typing.Any, shape: typing.Any, axes: typing.Any
    ) -> None: ...
    def __len__(self) -> int: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def to_csv(self, path: typing.Any) -> typing.Any:
        """
        Write the points as CSV.

        Columns x, y, z [m] and, if present, the joints [rad], one row per point, with a header line.

        Parameters
        ----------
        path : str or os.PathLike
            The file to write (replaced if it exists).

        Returns
        -------
        pathlib.Path
            The path written.
        """
    def to_npz(self, path: typing.Any) -> typing.Any:
        """
        Write the workspace as a compressed NumPy archive.

        Members points, joints and poses (where present), shape and one ``axis_<name>`` per joint.

        Parameters
        ----------
        path : str or os.PathLike
            The file to write (replaced if it exists).

        Returns
        -------
        pathlib.Path
            The path written.
        """
    def to_ply(self, path: typing.Any) -> typing.Any:
        """
        Write a binary little-endian PLY point cloud (ParaView, MeshLab).

        float x, y, z [m] and, if present, the joints [rad] as float vertex properties. float32 keeps it readable
        everywhere; it rounds positions to about 0.1 µm at these sizes.

        Parameters
        ----------
        path : str or os.PathLike
            The file to write (replaced if it exists).

        Returns
        -------
        pathlib.Path
            The path written.
        """
    @property
    def axes(self) -> typing.Any:
        """
        The sample values of each joint [rad], keys theta_r, phi, psi, theta_f.
        """
    @property
    def joints(self) -> typing.Any:
        """
        (N, 4) float64 [rad], columns theta_r, phi, psi, theta_f; None if not requested.
        """
    @property
    def points(self) -> typing.Any:
        """
        (N, 3) float64 [m], O5 in the rear frame 1.
        """
    @property
    def poses(self) -> typing.Any:
        """
        (N, 4, 4) float64, the poses ¹T₅; None if not requested.
        """
    @property
    def shape(self) -> typing.Any:
        """
        (n_rear, n_steer, n_roll, n_front): ``points.reshape(*shape, 3)`` is the grid.
        """

class WorkspaceBounds:
    """
    Axis-aligned bounds of a streamed workspace [m] (section 5, Fig. 11).

    Mechanism.workspace_bounds() makes them; docs/workspace.md.
    """

    __hash__: typing.ClassVar[None] = None
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: WorkspaceBounds) -> bool: ...
    def __getstate__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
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
    A voxel occupancy grid of a streamed workspace (section 5, Fig. 11).

    Voxel (i, j, k) covers origin + resolution·[i, i+1) × [j, j+1) × [k, k+1) [m]. Mechanism.workspace_voxels()
    makes them; docs/workspace.md.
    """

    __hash__: typing.ClassVar[None] = None
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: WorkspaceVoxels) -> bool: ...
    def __getstate__(
        self,
    ) -> tuple[
        float,
        typing.Annotated[list[float], "FixedSize(3)"],
        typing.Annotated[list[int], "FixedSize(3)"],
        list[int],
        tuple,
    ]: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def centers(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Centres of the occupied voxels.

        Returns
        -------
        numpy.ndarray of float64, shape (occupied_count, 3)
            The centre of each occupied voxel [m], in C order of (i, j, k).
        """
    def occupancy(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        The occupancy as a bool array, one byte a voxel (8× the packed grid).

        Returns
        -------
        numpy.ndarray of bool, shape `shape`
            True where a voxel holds a sample.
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
    The four joints of the chain (section 3), named as JointRanges and Cylinder name them; taken by name too ("steer").

    Members:

      rear_pitch : Rear pitch θr, driven by the two rear pitch cylinders.

      steer : Steer φ, driven by the two steer cylinders.

      roll : Roll ψ, passive: no cylinder.

      front_pitch : Front pitch θf, driven by the front pitch cylinder.
    """

    __members__: typing.ClassVar[dict[str, Joint]]
    front_pitch: typing.ClassVar[Joint]
    rear_pitch: typing.ClassVar[Joint]
    roll: typing.ClassVar[Joint]
    steer: typing.ClassVar[Joint]
    @typing.overload
    def __eq__(self, other: Joint) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    @typing.overload
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    @typing.overload
    def __init__(self, name: str) -> None: ...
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
    The operating modes of section 2 (docs/modes.md); taken by name too ("active").

    float (oil flows freely, every joint follows an imposed motion), lock (oil stopped: steer and pitches held),
    active (the valves drive the cylinders). The roll is passive in all three.


    Members:

      float : "Float": the oil flows into and out of the cylinders freely.

      lock : "Lock": the oil movement is completely stopped.

      active : "Active control": the valves extend and retract the cylinders.
    """

    __members__: typing.ClassVar[dict[str, Mode]]
    active: typing.ClassVar[Mode]
    float: typing.ClassVar[Mode]
    lock: typing.ClassVar[Mode]
    @typing.overload
    def __eq__(self, other: Mode) -> bool: ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool: ...
    def __getstate__(self) -> int: ...
    def __hash__(self) -> int: ...
    def __index__(self) -> int: ...
    @typing.overload
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None: ...
    @typing.overload
    def __init__(self, name: str) -> None: ...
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
    An action the current operating mode forbids (section 2, docs/modes.md).

    command() outside active, or a motion imposed on a hydraulic joint (theta_r, phi, theta_f) outside float.
    A RuntimeError; the message names the mode and the joint.

    Attributes
    ----------
    mode : Mode
        The operating mode that forbids the action.
    joint : Joint
        The joint concerned.
    """

class JointStop:
    """
    A joint an imposed motion drove past an end of its interval, and where it stopped.

    joint (Joint), end (RangeEnd), requested and reached angles [rad], and limit, the RangeLimit (cylinder and
    stroke end or dead centre) of that end, None for the roll stop. MotionResult.stops holds them.
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: JointStop) -> bool: ...
    def __getstate__(self) -> tuple[Joint, RangeEnd, float, float, RangeLimit | None]: ...
    def __hash__(self) -> int: ...
    def __ne__(self, arg0: JointStop) -> bool: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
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
    The outcome of Articulation.command() or impose().

    joints (JointAngles) and cylinder_lengths (CylinderLengths [m]) after the motion, stops (list of JointStop)
    and oil_volumes (OilVolumes [m³] of the motion, None unless the cylinder type has bore and rod diameters).
    """

    __hash__: typing.ClassVar[None] = None
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: MotionResult) -> bool: ...
    def __getstate__(self) -> tuple[JointAngles, tuple[float, float, float, float], list[JointStop], typing.Any]: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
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
    The mechanism in operation: its joint state and operating mode (section 2, docs/modes.md).

    Starts at the neutral position (all joint angles 0). `mode` can be read and set at any time; setting it
    keeps the state.

    Stateful: each call holds the GIL, so a shared Articulation is never corrupted, but the motions of several
    threads interleave in no set order; give each thread its own Articulation (docs/threads.md).

    Parameters
    ----------
    mechanism : Mechanism
        The mechanism (copied).
    mode : Mode, default Mode.lock
        The operating mode; lock is the safe one (oil stopped).
    """
    def __init__(self, mechanism: Mechanism, mode: Mode | str = Mode.lock) -> None: ...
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
        Drive the cylinders with the valves (active mode only).

        Each actuated joint is driven by its angle or by a cylinder length. Targets of one joint must agree within
        1e-9 m (steer_right and steer_left together must describe one phi). Joints not named keep their angle; all
        targets apply or none. docs/modes.md.

        Parameters
        ----------
        theta_r, phi, theta_f : float, optional
            Target joint angles [rad].
        rear_pitch : float, optional
            Target length of the rear pitch cylinders, both cylinders of the pair [m].
        steer_right, steer_left : float, optional
            Target lengths of the steer cylinders BC and AD [m].
        front_pitch : float, optional
            Target length of the front pitch cylinder CD [m].

        Returns
        -------
        MotionResult
            The joints and cylinder lengths after the motion, and its oil volumes.

        Raises
        ------
        ModeError
            Outside active.
        ValueError
            For a target outside its joint range or stroke, a non-finite value, disagreeing targets, or no target.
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
        Apply a motion from outside (terrain, load).

        float: every joint follows; an angle past an end of its range stops there (a stroke end, or a dead centre)
        and the roll at the roll limits, each reported in MotionResult.stops. lock and active: only the passive roll
        psi follows (stopping at the roll limits likewise). All or nothing. docs/modes.md.

        Parameters
        ----------
        theta_r, phi, psi, theta_f : float, optional
            Imposed joint angles [rad]; joints not named keep their angle.

        Returns
        -------
        MotionResult
            The joints and cylinder lengths after the motion, the stops, and its oil volumes.

        Raises
        ------
        ModeError
            For a motion on theta_r, phi or theta_f in lock or active.
        ValueError
            For a non-finite angle or no motion.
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
    def mode(self, arg1: Mode | str) -> None: ...

class PitchPolicy:
    """
    How orientation_ik() resolves the pitch redundancy (theta_r and theta_f both pitch the front unit).

    docs/inverse-kinematics.md.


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
    An IK target outside the reach of the mechanism within its joint ranges (docs/inverse-kinematics.md).

    A ValueError; the message names the argument (and element), the distance to the nearest reachable target and
    the ranges. Pass unreachable='nearest' to get that solution instead of the exception.

    Attributes
    ----------
    nearest : IKSolution
        The nearest reachable solution, an IKSolution of scalars, reachable False.
    """

class PlanarPose:
    """
    The rear unit's pose in the ground plane (docs/vehicle.md).

    Parameters
    ----------
    x, y : float, default 0.0
        O1 along x and y [m].
    heading : float, default 0.0
        The rear unit's heading from the x axis [rad].

    Raises
    ------
    ValueError
        If a component is not finite.
    """
    def __delattr__(self, name: str) -> None: ...
    def __eq__(self, arg0: PlanarPose) -> bool: ...
    def __getstate__(self) -> tuple[float, float, float]: ...
    def __hash__(self) -> int: ...
    def __init__(
        self,
        x: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        y: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        heading: typing.SupportsFloat | typing.SupportsIndex = 0.0,
    ) -> None: ...
    def __repr__(self) -> str: ...
    def __setattr__(self, name: str, value: typing.Any) -> None: ...
    def __setstate__(self, arg0: tuple) -> None: ...
    def replace(self, **kwargs) -> PlanarPose:
        """
        A copy with the given fields replaced, validated like a new PlanarPose.

        PlanarPose is immutable: assigning a field raises AttributeError; write p = p.replace(...) instead.

        Parameters
        ----------
        \\*\\*kwargs
            The fields to replace, by name: x=, y=, heading= each as the constructor takes it.

        Returns
        -------
        PlanarPose
            The new value; this one is unchanged.

        Raises
        ------
        TypeError
            For a name that is not a field (the message lists them), or a value of the wrong type (the message names the field).
        ValueError
            For a value the constructor refuses, as PlanarPose() does.
        """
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
    ⁰T₁ = Trans(x1, y1, z1) Rot(z, φ1) Rot(y, θ1) Rot(x, ψ1), eq. (1): the rear unit in the world.

    Parameters
    ----------
    rear_pose : RearPose or sequence of 6 float or None
        The pose (x1, y1, z1, psi1, theta1, phi1) [m, m, m, rad, rad, rad]; None is the zero pose.

    Returns
    -------
    numpy.ndarray of float64, shape (4, 4)
        The homogeneous transform ⁰T₁.

    Raises
    ------
    ValueError
        If `rear_pose` is neither a RearPose nor 6 values, or a component is not finite.
    """

def T_1_2(
    l1: typing.SupportsFloat | typing.SupportsIndex, theta_r: typing.SupportsFloat | typing.SupportsIndex
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    ¹T₂ = Trans(l1, 0, 0) Rot(y, θr), eq. (2).

    Parameters
    ----------
    l1 : float
        The link length l1 [m].
    theta_r : float
        Rear pitch θr [rad].

    Returns
    -------
    numpy.ndarray of float64, shape (4, 4)
        The homogeneous transform ¹T₂.
    """

def T_2_3(
    l2: typing.SupportsFloat | typing.SupportsIndex, phi: typing.SupportsFloat | typing.SupportsIndex
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    ²T₃ = Trans(l2, 0, 0) Rot(z, φ), eq. (3).

    Parameters
    ----------
    l2 : float
        The link length l2 [m].
    phi : float
        Steer φ [rad].

    Returns
    -------
    numpy.ndarray of float64, shape (4, 4)
        The homogeneous transform ²T₃.
    """

def T_3_4(
    l3: typing.SupportsFloat | typing.SupportsIndex, psi: typing.SupportsFloat | typing.SupportsIndex
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    ³T₄ = Trans(l3, 0, 0) Rot(x, ψ), eq. (4).

    Parameters
    ----------
    l3 : float
        The link length l3 [m].
    psi : float
        Roll ψ [rad].

    Returns
    -------
    numpy.ndarray of float64, shape (4, 4)
        The homogeneous transform ³T₄.
    """

def T_4_5(
    l4: typing.SupportsFloat | typing.SupportsIndex, theta_f: typing.SupportsFloat | typing.SupportsIndex
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    ⁴T₅ = Rot(y, θf) Trans(l4, 0, 0), eq. (5).

    Parameters
    ----------
    l4 : float
        The link length l4 [m].
    theta_f : float
        Front pitch θf [rad].

    Returns
    -------
    numpy.ndarray of float64, shape (4, 4)
        The homogeneous transform ⁴T₅.
    """

def _batch_ranges(
    base: Mechanism, dimensions: typing.Any, invalid: str, threads: typing.Any
) -> tuple[tuple, tuple, tuple]:
    """
    Private kernel of asmkin.design.batch_ranges: (lo, hi, lo_limit, hi_limit, status) of steer, rear_pitch and front_pitch for the designs `dimensions` (N, 12) [m].
    """

def _did_you_mean(name: typing.Any, options: collections.abc.Sequence[str]) -> str:
    """
    " (did you mean 'front_pitch'?)" for the option nearest `name`: one equal but for case, else the closest by difflib's ratio (at least 0.6), else the one option that `name` begins (bore for bore_diameter); "" when none is near or `name` is not a str. The one suggestion of every message on a mistyped keyword, key or name.
    """

def _integer(value: typing.Any, name: str, lo: int, hi: int) -> int:
    """
    value (an int or NumPy integer; not bool, not float) as an int in [lo, hi]; TypeError or ValueError naming `name` otherwise.
    """

def _joint_angles(
    theta_r: typing.Any = None,
    phi: typing.Any = None,
    psi: typing.Any = None,
    theta_f: typing.Any = None,
    *,
    q: typing.Any = None,
    neutral: bool = False,
) -> tuple[typing.Any, typing.Any, typing.Any, typing.Any]:
    """
    The joint angles (theta_r, phi, psi, theta_f) of a call from its separate angles or from q (..., 4).

    The one splitter of the bindings (joint_arguments in python/src/arrays.cpp), for the Python layers that
    take the joints (pins.mechanism_pins).

    Parameters
    ----------
    theta_r, phi, psi, theta_f : array_like of float or None
        The separate angles [rad].
    q : array_like of float, shape (..., 4), optional
        The four angles as one array, instead.
    neutral : bool, default False
        If True, a missing angle is 0; if False, it is an error.

    Returns
    -------
    tuple of 4 array_like
        The angles; q's columns (views) when q is given.

    Raises
    ------
    TypeError
        For both `q` and an angle, a missing angle (not `neutral`), `q` of a non-real dtype.
    ValueError
        For `q` not of shape (..., 4).
    """

def _linkage_angles(k: typing.Any, length: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Private: the angle [rad] on the neutral branch at which each linkage k (..., 3) has `length` (...) [m]; NaN where it does not reach it.
    """

def _linkage_branches(k: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Private: (..., 2) neutral branch (lo, hi) [rad] between the dead centres of each linkage k (..., 3); NaN where k is not a linkage.
    """

def _linkage_coefficients(cylinder: Cylinder | str, dims: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Private: (..., 3) coefficients (k0, kc, ks) [m^2] of `cylinder` of the geometries `dims` (..., fields) [m] (eqs. (11), (12) corrected, (22), (25)); NaN rows where a geometry has no linkage.
    """

def _linkage_lengths(k: typing.Any, theta: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Private: l(theta) [m] of the linkages k (..., 3) broadcast against theta (...) [rad]; NaN where refused.
    """

def _linkage_moment_arms(k: typing.Any, theta: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Private: dl/dtheta [m/rad] of the linkages k (..., 3) broadcast against theta (...) [rad]; NaN where refused.
    """

def _monte_carlo_ranges(
    mechanism: Mechanism,
    tolerances: typing.Any,
    distribution: typing.Any,
    samples: typing.Any,
    seed: typing.Any,
    threads: typing.Any,
) -> tuple[
    numpy.typing.NDArray[numpy.float64],
    tuple,
    numpy.typing.NDArray[numpy.float64],
    int,
    numpy.typing.NDArray[numpy.float64],
    tuple,
    tuple,
    tuple,
]:
    """
    Private kernel of asmkin.design.monte_carlo_ranges: (tolerances (12,), distribution (12 names), sigma (12,), seed, dimensions (N, 12), then (lo, hi, lo_limit, hi_limit, status) of steer, rear_pitch and front_pitch).
    """

def _range_sensitivity(mechanism: Mechanism) -> numpy.typing.NDArray[numpy.float64]:
    """
    Private kernel of asmkin.design.range_sensitivity: the (3, 2, 12) values [rad/m].
    """

def _simd_backend() -> str:
    """
    The sin/cos path of the batch kernels (Mechanism.forward, front_center, point_in_rear, point_in_world).

    The environment variable ASMKIN_SIMD, read once at the first batch call, can choose a narrower one
    (docs/performance.md).

    Returns
    -------
    str
        'avx512' or 'avx2' (vectorised FDLIBM kernels, chosen at run time from the CPU) or 'scalar' (libm).
    """

def cylinder_count(cylinder: Cylinder | str) -> int:
    """
    How many identical cylinders of this kind act side by side (section 2).

    Parameters
    ----------
    cylinder : Cylinder
        The cylinder kind.

    Returns
    -------
    int
        2 for rear_pitch, else 1.
    """

def cylinder_force(spec: CylinderSpec, cap_pressure: typing.Any, rod_pressure: typing.Any) -> typing.Any:
    """
    The axial force of one cylinder: cap_pressure·π/4·D² − rod_pressure·π/4·(D² − d²).

    The pressures are scalars or arrays that broadcast together. Not in the paper; docs/modes.md.

    Parameters
    ----------
    spec : CylinderSpec
        The cylinder type, with its bore and rod diameters D, d.
    cap_pressure, rod_pressure : array_like of float, broadcast together
        Gauge pressures in the cap and rod chambers [Pa].

    Returns
    -------
    numpy.ndarray of float64, broadcast shape, or numpy.float64 for scalars
        The force [N], > 0 pushing.

    Raises
    ------
    ValueError
        If `spec` has no diameters, or for a non-finite value or shapes that do not broadcast.
    """

def cylinder_speed(
    mechanism: Mechanism,
    cylinder: Cylinder | str,
    angle: typing.Any,
    joint_rate: typing.Any,
    *,
    limits: typing.Any = "raise",
) -> typing.Any:
    """
    The speed of a cylinder when its joint turns: dl/dt = (dl/dθ)·dθ/dt, dl/dθ the CylinderLinkage moment arm.

    Numeric arguments are scalars or arrays that broadcast together by NumPy's rules (integer and float dtypes
    are promoted to float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments).
    Not in the paper; docs/modes.md.

    Parameters
    ----------
    mechanism : Mechanism
        The mechanism.
    cylinder : Cylinder
        The cylinder.
    angle : array_like of float
        Its joint's angle θ [rad].
    joint_rate : array_like of float
        The joint rate dθ/dt [rad/s].
    limits : {'raise', 'nan', 'ignore'}, default 'raise'
        What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
        value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
        sampling grids); 'ignore', the geometry evaluated at any finite angle.

    Returns
    -------
    numpy.ndarray of float64, broadcast shape, or numpy.float64 for scalars
        The cylinder speed dl/dt [m/s], > 0 extending.

    Raises
    ------
    ValueError
        With limits='raise', for an angle outside the joint range or not finite (with 'ignore': not finite);
        for another non-finite value, shapes that do not broadcast, or `limits` not 'raise', 'nan' or
        'ignore'. An error names the element (angle[3]). With 'nan' a masked result is NaN.
    """

def cylinders_of(joint: Joint | str) -> list[Cylinder]:
    """
    The Cylinders that drive a Joint.

    Parameters
    ----------
    joint : Joint
        The joint.

    Returns
    -------
    list of Cylinder
        Empty for the passive roll psi.
    """

def displaced_volume(spec: CylinderSpec, delta_length: typing.Any) -> typing.Any:
    """
    The oil one cylinder displaces when its length changes: cap = π/4·D²·Δl, rod = −π/4·(D² − d²)·Δl.

    Linear, so a speed [m/s] gives the flows [m³/s]. Not in the paper; docs/modes.md.

    Parameters
    ----------
    spec : CylinderSpec
        The cylinder type, with its bore and rod diameters D, d.
    delta_length : array_like of float, any shape
        The change of length Δl [m], elementwise.

    Returns
    -------
    OilVolume
        (cap, rod) [m³], each float64 of the shape of `delta_length` (a NumPy scalar for a scalar), signed > 0
        into the chamber.

    Raises
    ------
    ValueError
        If `spec` has no diameters, or for a non-finite value (the message names the element).
    """

def forward(
    chain: ChainLengths, joints: JointAngles, rear_pose: typing.Any = None
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    ⁰T₅ of one configuration, eq. (6): the front unit in the world.

    No joint limits apply: use Mechanism.forward for broadcasting and range checks.

    Parameters
    ----------
    chain : ChainLengths
        The link lengths l1 … l4.
    joints : JointAngles
        The joint angles θr, φ, ψ, θf.
    rear_pose : RearPose or sequence of 6 float or None, optional
        The rear unit's pose (x1, y1, z1, psi1, theta1, phi1) [m, rad] of eq. (1); None is the zero pose.

    Returns
    -------
    numpy.ndarray of float64, shape (4, 4)
        The homogeneous transform ⁰T₅ = ⁰T₁ ¹T₂ ²T₃ ³T₄ ⁴T₅.
    """

def frames(
    chain: ChainLengths, joints: JointAngles, rear_pose: typing.Any = None
) -> numpy.typing.NDArray[numpy.float64]:
    """
    ⁰T₁ … ⁰T₅ of one configuration, eq. (6).

    No joint limits apply: use Mechanism.frames for broadcasting and range checks.

    Parameters
    ----------
    chain : ChainLengths
        The link lengths l1 … l4.
    joints : JointAngles
        The joint angles θr, φ, ψ, θf.
    rear_pose : RearPose or sequence of 6 float or None, optional
        The rear unit's pose (x1, y1, z1, psi1, theta1, phi1) [m, rad] of eq. (1); None is the zero pose.

    Returns
    -------
    numpy.ndarray of float64, shape (5, 4, 4)
        The frames ⁰T₁, ⁰T₂, ⁰T₃, ⁰T₄, ⁰T₅, in that order.
    """

def front_center(
    chain: ChainLengths, joints: JointAngles
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    O5, the centre of the front unit, in the rear frame 1 (eqs. (2)–(5)).

    Parameters
    ----------
    chain : ChainLengths
        The link lengths l1 … l4.
    joints : JointAngles
        The joint angles θr, φ, ψ, θf.

    Returns
    -------
    numpy.ndarray of float64, shape (3,)
        O5 in frame 1 [m].
    """

def get_num_threads() -> int:
    """
    The thread count a call given threads=None runs on now: the count of set_num_threads if set, else ASMKIN_NUM_THREADS (read once) if set, else the CPUs of the affinity mask capped by the cgroup CPU quota.

    Returns
    -------
    int
        At least 1.

    Raises
    ------
    ValueError
        ASMKIN_NUM_THREADS is not an integer 0 to 1024 (and set_num_threads is not set).
    """

def joint_limits(mechanism: Mechanism, joint: Joint | str) -> tuple[float, float]:
    """
    The interval of a joint: its joint range (theta_r, phi, theta_f) or the roll limits (psi).

    Parameters
    ----------
    mechanism : Mechanism
        The mechanism.
    joint : Joint
        The joint.

    Returns
    -------
    tuple of (float, float)
        (lo, hi) [rad].
    """

def joint_of(cylinder: Cylinder | str) -> Joint:
    """
    The Joint a Cylinder drives.

    Parameters
    ----------
    cylinder : Cylinder
        The cylinder.

    Returns
    -------
    Joint
        theta_r for rear_pitch, phi for the steer cylinders, theta_f for front_pitch.
    """

def joint_range(cylinders: typing.Any, spec: CylinderSpec) -> JointRange:
    """
    The range of a joint driven by some cylinders (section 5).

    Walking out from θ = 0 on each side, the first angle at which a cylinder reaches a stroke limit or a dead
    centre of its l(θ)² = k0 + kc cos θ + ks sin θ (eqs. (11), (12), (22), (25)).

    Parameters
    ----------
    cylinders : sequence of (Cylinder, CylinderLinkage)
        The joint's cylinders, each with its linkage; at least one.
    spec : CylinderSpec
        The type of every cylinder (stroke limits [m]).

    Returns
    -------
    JointRange
        The range (lo, hi) [rad] and the RangeLimit (cylinder, kind) ending each side.

    Raises
    ------
    TypeError
        `cylinders` not a sequence of (Cylinder, CylinderLinkage) pairs; `spec` not a CylinderSpec.
    ValueError
        No cylinders; a neutral length not strictly inside the stroke.
    """

def joint_rate(
    mechanism: Mechanism,
    cylinder: Cylinder | str,
    angle: typing.Any,
    cylinder_speed: typing.Any,
    *,
    limits: typing.Any = "raise",
) -> typing.Any:
    """
    The joint rate that a cylinder speed gives: dθ/dt = (dl/dt)/(dl/dθ).

    Numeric arguments are scalars or arrays that broadcast together by NumPy's rules (integer and float dtypes
    are promoted to float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments).
    Not in the paper; docs/modes.md.

    Parameters
    ----------
    mechanism : Mechanism
        The mechanism.
    cylinder : Cylinder
        The cylinder.
    angle : array_like of float
        Its joint's angle θ [rad].
    cylinder_speed : array_like of float
        The cylinder speed dl/dt [m/s], > 0 extending.
    limits : {'raise', 'nan', 'ignore'}, default 'raise'
        What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
        value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
        sampling grids); 'ignore', the geometry evaluated at any finite angle.

    Returns
    -------
    numpy.ndarray of float64, broadcast shape, or numpy.float64 for scalars
        The joint rate dθ/dt [rad/s].

    Raises
    ------
    ValueError
        With limits='raise', for an angle outside the joint range or not finite (with 'ignore': not finite);
        for another non-finite value, shapes that do not broadcast, or `limits` not 'raise', 'nan' or
        'ignore'. An error names the element (angle[3]). With 'nan' a masked result is NaN.
        Also at a dead centre (abs(dl/dθ) ≤ 1e-12 m/rad).
    """

def joint_torque(
    mechanism: Mechanism,
    cylinder: Cylinder | str,
    angle: typing.Any,
    force: typing.Any,
    *,
    limits: typing.Any = "raise",
) -> typing.Any:
    """
    The torque about the joint when each cylinder of a kind pushes with a force, by virtual work: τ = n·F·dl/dθ.

    n = cylinder_count(cylinder) (2 for the rear pitch pair).

    Numeric arguments are scalars or arrays that broadcast together by NumPy's rules (integer and float dtypes
    are promoted to float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments).
    Not in the paper; docs/modes.md.

    Parameters
    ----------
    mechanism : Mechanism
        The mechanism.
    cylinder : Cylinder
        The cylinder kind.
    angle : array_like of float
        Its joint's angle θ [rad].
    force : array_like of float
        The force F of each cylinder [N], > 0 pushing, < 0 pulling.
    limits : {'raise', 'nan', 'ignore'}, default 'raise'
        What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
        value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
        sampling grids); 'ignore', the geometry evaluated at any finite angle.

    Returns
    -------
    numpy.ndarray of float64, broadcast shape, or numpy.float64 for scalars
        The torque τ [N·m], > 0 towards +θ.

    Raises
    ------
    ValueError
        With limits='raise', for an angle outside the joint range or not finite (with 'ignore': not finite);
        for another non-finite value, shapes that do not broadcast, or `limits` not 'raise', 'nan' or
        'ignore'. An error names the element (angle[3]). With 'nan' a masked result is NaN.
    """

def orientation_from_ypr(yaw: typing.Any, pitch: typing.Any, roll: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Rz(yaw) Ry(pitch) Rx(roll): rotation matrices from yaw, pitch and roll.

    The yaw-pitch-roll convention of eq. (1); pitch > 0 turns the nose down, as theta_r and theta_f do.

    Parameters
    ----------
    yaw, pitch, roll : array_like of float, broadcast together
        The angles [rad], scalars or arrays that broadcast together.

    Returns
    -------
    numpy.ndarray of float64, shape (..., 3, 3)
        One rotation matrix for each element of the broadcast shape ....

    Raises
    ------
    ValueError
        For a non-finite angle (the message names the element) or shapes that do not broadcast.
    """

def perturbed_pin_dimensions(
    nominal: numpy.typing.ArrayLike,
    tolerances: typing.Any,
    distribution: typing.Any = "uniform",
    seed: typing.Any = 0,
    sample: typing.Any = 0,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    The pin dimensions of one Monte Carlo sample.

    A function of (seed, sample) alone (SplitMix64 at a position given by the sample and the dimension), so
    row i of ``monte_carlo_ranges(...).dimensions`` equals this for ``sample=i``.

    Parameters
    ----------
    nominal : array_like
        (12,) nominal pin dimensions [m] in the order of PIN_DIMENSION_NAMES, each positive and finite.
    tolerances : float, mapping or array_like (12,)
        Tolerance of each dimension [m]: one number for all, a mapping ``{"steer.ab": 1e-4, ...}`` (others
        exact), or 12 numbers; each 0 <= tolerance < its dimension.
    distribution : {"uniform", "normal"}, Distribution, mapping or sequence of 12, default "uniform"
        Uniform on ±tolerance (``abs(d - nominal) <= tolerance`` holds as computed), or normal with
        σ = tolerance/3; for all dimensions, as a mapping (others uniform) or as 12 values.
    seed : int, default 0
        0 to 2**64 - 1.
    sample : int, default 0
        The sample's index, 0 to 2**64 - 1.

    Returns
    -------
    numpy.ndarray
        (12,) float64 perturbed dimensions [m].

    Raises
    ------
    TypeError
        `seed` or `sample` not an integer; a tolerance not a number, a key not a dimension; a distribution of
        the wrong type.
    ValueError
        `nominal` not (12,) or a dimension not positive; a tolerance NaN, negative, infinite or not less than
        its dimension; tolerances or distribution of the wrong shape or an unknown name; `seed` or `sample` out
        of range.
    """

def pin_dimensions(mechanism: Mechanism) -> numpy.typing.NDArray[numpy.float64]:
    """
    The twelve pin dimensions of a design as one vector.

    Parameters
    ----------
    mechanism : Mechanism
        The design.

    Returns
    -------
    numpy.ndarray
        (12,) float64 [m] in the order of PIN_DIMENSION_NAMES: steer ab, cd, ge, gf (Fig. 4(b)); rear_pitch
        ab, af, bc, cd, de (Fig. 6); front_pitch ab, bc, ad (Fig. 7).

    Raises
    ------
    TypeError
        `mechanism` is not a Mechanism ("incompatible function arguments").
    """

def point_in_rear(
    chain: ChainLengths, joints: JointAngles, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    A point of the front unit given in frame 5, in the rear frame 1: ¹T₅ p (eqs. (2)–(6)).

    Parameters
    ----------
    chain : ChainLengths
        The link lengths l1 … l4.
    joints : JointAngles
        The joint angles θr, φ, ψ, θf.
    point : array_like of float, shape (3,)
        The point p in frame 5 [m].

    Returns
    -------
    numpy.ndarray of float64, shape (3,)
        ¹T₅ p in frame 1 [m].
    """

def point_in_world(
    chain: ChainLengths,
    joints: JointAngles,
    point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"],
    rear_pose: typing.Any = None,
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    A point of the front unit given in frame 5, in the world frame 0: ⁰T₅ p (eq. (6)).

    Parameters
    ----------
    chain : ChainLengths
        The link lengths l1 … l4.
    joints : JointAngles
        The joint angles θr, φ, ψ, θf.
    point : array_like of float, shape (3,)
        The point p in frame 5 [m].
    rear_pose : RearPose or sequence of 6 float or None, optional
        The rear unit's pose (x1, y1, z1, psi1, theta1, phi1) [m, rad] of eq. (1); None is the zero pose.

    Returns
    -------
    numpy.ndarray of float64, shape (3,)
        ⁰T₅ p in frame 0 [m].
    """

def pressure_torque(
    mechanism: Mechanism,
    joint: Joint | str,
    angle: typing.Any,
    pressure: typing.Any,
    direction: typing.Any = 1,
    *,
    limits: typing.Any = "raise",
) -> typing.Any:
    """
    The torque when the valves drive a joint with a supply pressure, the return at 0: τ = Σ n·F·dl/dθ.

    A cylinder that lengthens in that direction has the pressure on its cap side (F = p·π/4·D²), one that
    shortens on its rod side (F = −p·π/4·(D² − d²)); τ has the sign of `direction`. For phi both steer cylinders
    add up; for theta_r the pair counts twice.

    Numeric arguments are scalars or arrays that broadcast together by NumPy's rules (integer and float dtypes
    are promoted to float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments).
    Not in the paper; docs/modes.md.

    Parameters
    ----------
    mechanism : Mechanism
        The mechanism.
    joint : Joint
        The joint: theta_r, phi or theta_f.
    angle : array_like of float
        The joint's angle θ [rad].
    pressure : array_like of float
        The gauge supply pressure p ≥ 0 [Pa].
    direction : array_like of float, default 1
        +1 to drive towards +θ, −1 towards −θ.
    limits : {'raise', 'nan', 'ignore'}, default 'raise'
        What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
        value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
        sampling grids); 'ignore', the geometry evaluated at any finite angle.

    Returns
    -------
    numpy.ndarray of float64, broadcast shape, or numpy.float64 for scalars
        The torque τ [N·m].

    Raises
    ------
    ValueError
        With limits='raise', for an angle outside the joint range or not finite (with 'ignore': not finite);
        for another non-finite value, shapes that do not broadcast, or `limits` not 'raise', 'nan' or
        'ignore'. An error names the element (angle[3]). With 'nan' a masked result is NaN.
        Also for psi, a cylinder type without diameters, a negative pressure or a direction other than ±1.
    """

def rot(
    axis: typing.Any, angle: typing.SupportsFloat | typing.SupportsIndex
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    Rot(axis, θ): the homogeneous rotation by `angle` about one axis (section 3).

    Parameters
    ----------
    axis : {'x', 'y', 'z'} or Axis
        The axis of rotation.
    angle : float
        The angle θ [rad].

    Returns
    -------
    numpy.ndarray of float64, shape (4, 4)
        The homogeneous transform Rot(axis, θ).

    Raises
    ------
    ValueError
        If `axis` is not 'x', 'y', 'z' or an asmkin.Axis.
    """

def set_num_threads(n: typing.Any) -> None:
    """
    Set the thread count of the calls given threads=None (the batch kernels, the workspace calls, design.monte_carlo_ranges), for the whole process.

    Parameters
    ----------
    n : int
        0 to 1024; 0 returns to ASMKIN_NUM_THREADS or the automatic count (the CPUs of the affinity mask, capped by the cgroup CPU quota).

    Raises
    ------
    TypeError
        n is not an int.
    ValueError
        n is outside 0 to 1024.

    See docs/threads.md; results do not depend on the thread count.
    """

def steer_torque(
    mechanism: Mechanism,
    phi: typing.Any,
    force_right: typing.Any,
    force_left: typing.Any,
    *,
    limits: typing.Any = "raise",
) -> typing.Any:
    """
    The steer torque of both steer cylinders: F_right·dl_BC/dφ + F_left·dl_AD/dφ.

    BC lengthens as AD shortens, so a left turn (> 0) has the right cylinder pushing and the left one pulling.

    Numeric arguments are scalars or arrays that broadcast together by NumPy's rules (integer and float dtypes
    are promoted to float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments).
    Not in the paper; docs/modes.md.

    Parameters
    ----------
    mechanism : Mechanism
        The mechanism.
    phi : array_like of float
        The steer angle φ [rad].
    force_right, force_left : array_like of float
        The forces of the cylinders BC and AD [N], > 0 pushing.
    limits : {'raise', 'nan', 'ignore'}, default 'raise'
        What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
        value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
        sampling grids); 'ignore', the geometry evaluated at any finite angle.

    Returns
    -------
    numpy.ndarray of float64, broadcast shape, or numpy.float64 for scalars
        The steer torque [N·m], > 0 towards +φ.

    Raises
    ------
    ValueError
        With limits='raise', for an angle outside the joint range or not finite (with 'ignore': not finite);
        for another non-finite value, shapes that do not broadcast, or `limits` not 'raise', 'nan' or
        'ignore'. An error names the element (angle[3]). With 'nan' a masked result is NaN.
    """

def trans(
    x: typing.SupportsFloat | typing.SupportsIndex,
    y: typing.SupportsFloat | typing.SupportsIndex,
    z: typing.SupportsFloat | typing.SupportsIndex,
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    Trans(x, y, z): the homogeneous translation by (x, y, z) (section 3).

    Parameters
    ----------
    x, y, z : float
        The translation along each axis [m].

    Returns
    -------
    numpy.ndarray of float64, shape (4, 4)
        The homogeneous transform Trans(x, y, z).
    """

def with_pin_dimensions(mechanism: Mechanism, dimensions: numpy.typing.ArrayLike) -> Mechanism:
    """
    A copy of a design with its twelve pin dimensions replaced.

    Parameters
    ----------
    mechanism : Mechanism
        The design; its chain, cylinder type and roll limits are kept.
    dimensions : array_like
        (12,) pin dimensions [m] in the order of PIN_DIMENSION_NAMES (integer or floating dtype).

    Returns
    -------
    Mechanism
        The new design.

    Raises
    ------
    TypeError
        `mechanism` not a Mechanism; `dimensions` of a bool, complex, object or string dtype.
    ValueError
        `dimensions` not of shape (12,); as the Mechanism constructor: a dimension not positive and finite, a
        neutral length outside a stroke.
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
_docs: dict = {
    "limits": "limits : {'raise', 'nan', 'ignore'}, default 'raise'\n    What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its\n    value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for\n    sampling grids); 'ignore', the geometry evaluated at any finite angle.\n",
    "q": "q : array_like of float, shape (..., 4), optional, keyword-only\n    The joints (theta_r, phi, psi, theta_f) [rad] as one array, instead of the separate angles; the same\n    bits as passing its columns.\n",
}

class paper:
    """
    The paper's closed forms (11)–(13), (14)–(17), (23)–(24) and (27), printed and corrected.

    `printed` holds them exactly as printed, THE PAPER'S TEXT, and `corrected` as derived from the paper's own
    geometry (docs/errata.md). The library's model does not use them: it computes every length from the
    geometric equations (7)–(10), (18)–(22), (25). Each function takes the geometry and a scalar or array angle
    or Δ, elementwise.
    """
    class printed:
        """
        The closed forms exactly as printed in the paper, errors included (docs/errata.md).

        For the printed eq. (23) delta_ef is read as the printed left side uses it (a shortening).
        """
        @staticmethod
        def eq11_bc_squared(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (11): l_BC'² at steer angle φ.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            phi : array_like of float, any shape
                Steer angle φ [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
                l_BC'² [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite phi (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq12_ad_squared(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (12): l_AD'² at steer angle φ (errata E1).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            phi : array_like of float, any shape
                Steer angle φ [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
                l_AD'² [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite phi (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq13_neutral_squared(g: SteerGeometry) -> float:
            """
            Eq. (13): the neutral length squared, l_AD² = l_BC² at φ = 0.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).

            Returns
            -------
            float
                l_AD² = l_BC² [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation.
            """
        @staticmethod
        def eq14_lhs(g: SteerGeometry, delta_bc: typing.Any) -> typing.Any:
            """
            Eq. (14), left side, for the elongation delta_bc = l_BC' − l_BC (errata E2).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            delta_bc : array_like of float, any shape
                The elongation Δ = l_BC' − l_BC [m], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `delta_bc`, or numpy.float64 for a scalar
                The left side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite delta_bc (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq14_rhs(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (14), right side.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            phi : array_like of float, any shape
                Steer angle φ [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
                The right side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite phi (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq15_beta1(g: SteerGeometry) -> float:
            """
            Eq. (15): the angle β1.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).

            Returns
            -------
            float
                β1 [rad].

            Raises
            ------
            ValueError
                If `g` fails its validation.
            """
        @staticmethod
        def eq16_lhs(g: SteerGeometry, delta_ad: typing.Any) -> typing.Any:
            """
            Eq. (16), left side, for the shortening delta_ad = l_AD − l_AD' (errata E3).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            delta_ad : array_like of float, any shape
                The shortening Δ = l_AD − l_AD' [m], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `delta_ad`, or numpy.float64 for a scalar
                The left side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite delta_ad (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq16_rhs(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (16), right side.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            phi : array_like of float, any shape
                Steer angle φ [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
                The right side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite phi (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq17_beta2(g: SteerGeometry) -> float:
            """
            Eq. (17): the angle β2 (errata E4).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).

            Returns
            -------
            float
                β2 [rad].

            Raises
            ------
            ValueError
                If `g` fails its validation.
            """
        @staticmethod
        def eq23_lhs(g: RearPitchGeometry, delta_ef: typing.Any) -> typing.Any:
            """
            Eq. (23), left side (errata E5).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : RearPitchGeometry
                The rear pitch mechanism (Fig. 6).
            delta_ef : array_like of float, any shape
                Δ of l_EF [m]: a shortening as the printed left side uses it, the elongation
                l_EF' − l_EF in ``corrected``, elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `delta_ef`, or numpy.float64 for a scalar
                The left side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite delta_ef (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq23_rhs(g: RearPitchGeometry, theta_r: typing.Any) -> typing.Any:
            """
            Eq. (23), right side (errata E5).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : RearPitchGeometry
                The rear pitch mechanism (Fig. 6).
            theta_r : array_like of float, any shape
                Rear pitch θr [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `theta_r`, or numpy.float64 for a scalar
                The right side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite theta_r (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq24_alpha1(g: RearPitchGeometry) -> float:
            """
            Eq. (24): the angle α1.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : RearPitchGeometry
                The rear pitch mechanism (Fig. 6).

            Returns
            -------
            float
                α1 [rad].

            Raises
            ------
            ValueError
                If `g` fails its validation.
            """
        @staticmethod
        def eq27_lhs(g: FrontPitchGeometry, delta_cd: typing.Any) -> typing.Any:
            """
            Eq. (27), left side, for the elongation delta_cd = l_C'D − l_CD.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : FrontPitchGeometry
                The front pitch mechanism (Fig. 7).
            delta_cd : array_like of float, any shape
                The elongation Δ = l_C'D − l_CD [m], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `delta_cd`, or numpy.float64 for a scalar
                The left side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite delta_cd (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq27_rhs(g: FrontPitchGeometry, theta_f: typing.Any) -> typing.Any:
            """
            Eq. (27), right side (errata E6, E7).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : FrontPitchGeometry
                The front pitch mechanism (Fig. 7).
            theta_f : array_like of float, any shape
                Front pitch θf [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `theta_f`, or numpy.float64 for a scalar
                The right side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite theta_f (the message names the element) or a
                value whose result overflows.
            """

    class corrected:
        """
        The closed forms corrected against the paper's geometric equations (docs/errata.md, E1–E7).

        delta_ef is the elongation l_EF' − l_EF.
        """
        @staticmethod
        def eq11_bc_squared(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (11): l_BC'² at steer angle φ.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            phi : array_like of float, any shape
                Steer angle φ [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
                l_BC'² [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite phi (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq12_ad_squared(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (12): l_AD'² at steer angle φ (errata E1).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            phi : array_like of float, any shape
                Steer angle φ [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
                l_AD'² [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite phi (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq13_neutral_squared(g: SteerGeometry) -> float:
            """
            Eq. (13): the neutral length squared, l_AD² = l_BC² at φ = 0.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).

            Returns
            -------
            float
                l_AD² = l_BC² [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation.
            """
        @staticmethod
        def eq14_lhs(g: SteerGeometry, delta_bc: typing.Any) -> typing.Any:
            """
            Eq. (14), left side, for the elongation delta_bc = l_BC' − l_BC (errata E2).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            delta_bc : array_like of float, any shape
                The elongation Δ = l_BC' − l_BC [m], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `delta_bc`, or numpy.float64 for a scalar
                The left side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite delta_bc (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq14_rhs(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (14), right side.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            phi : array_like of float, any shape
                Steer angle φ [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
                The right side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite phi (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq15_beta1(g: SteerGeometry) -> float:
            """
            Eq. (15): the angle β1.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).

            Returns
            -------
            float
                β1 [rad].

            Raises
            ------
            ValueError
                If `g` fails its validation.
            """
        @staticmethod
        def eq16_lhs(g: SteerGeometry, delta_ad: typing.Any) -> typing.Any:
            """
            Eq. (16), left side, for the shortening delta_ad = l_AD − l_AD' (errata E3).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            delta_ad : array_like of float, any shape
                The shortening Δ = l_AD − l_AD' [m], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `delta_ad`, or numpy.float64 for a scalar
                The left side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite delta_ad (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq16_rhs(g: SteerGeometry, phi: typing.Any) -> typing.Any:
            """
            Eq. (16), right side.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).
            phi : array_like of float, any shape
                Steer angle φ [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
                The right side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite phi (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq17_beta2(g: SteerGeometry) -> float:
            """
            Eq. (17): the angle β2 (errata E4).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : SteerGeometry
                The steer trapezoid (Fig. 4(b)).

            Returns
            -------
            float
                β2 [rad].

            Raises
            ------
            ValueError
                If `g` fails its validation.
            """
        @staticmethod
        def eq23_lhs(g: RearPitchGeometry, delta_ef: typing.Any) -> typing.Any:
            """
            Eq. (23), left side (errata E5).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : RearPitchGeometry
                The rear pitch mechanism (Fig. 6).
            delta_ef : array_like of float, any shape
                Δ of l_EF [m]: a shortening as the printed left side uses it, the elongation
                l_EF' − l_EF in ``corrected``, elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `delta_ef`, or numpy.float64 for a scalar
                The left side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite delta_ef (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq23_rhs(g: RearPitchGeometry, theta_r: typing.Any) -> typing.Any:
            """
            Eq. (23), right side (errata E5).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : RearPitchGeometry
                The rear pitch mechanism (Fig. 6).
            theta_r : array_like of float, any shape
                Rear pitch θr [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `theta_r`, or numpy.float64 for a scalar
                The right side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite theta_r (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq24_alpha1(g: RearPitchGeometry) -> float:
            """
            Eq. (24): the angle α1.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : RearPitchGeometry
                The rear pitch mechanism (Fig. 6).

            Returns
            -------
            float
                α1 [rad].

            Raises
            ------
            ValueError
                If `g` fails its validation.
            """
        @staticmethod
        def eq27_alpha2(g: FrontPitchGeometry) -> float:
            """
            α2 of eq. (27), left undefined by the paper: atan(l_BC / l_AB) (docs/errata.md, E7).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : FrontPitchGeometry
                The front pitch mechanism (Fig. 7).

            Returns
            -------
            float
                α2 [rad].

            Raises
            ------
            ValueError
                If `g` fails its validation.
            """
        @staticmethod
        def eq27_lhs(g: FrontPitchGeometry, delta_cd: typing.Any) -> typing.Any:
            """
            Eq. (27), left side, for the elongation delta_cd = l_C'D − l_CD.

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : FrontPitchGeometry
                The front pitch mechanism (Fig. 7).
            delta_cd : array_like of float, any shape
                The elongation Δ = l_C'D − l_CD [m], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `delta_cd`, or numpy.float64 for a scalar
                The left side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite delta_cd (the message names the element) or a
                value whose result overflows.
            """
        @staticmethod
        def eq27_rhs(g: FrontPitchGeometry, theta_f: typing.Any) -> typing.Any:
            """
            Eq. (27), right side (errata E6, E7).

            ``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

            Parameters
            ----------
            g : FrontPitchGeometry
                The front pitch mechanism (Fig. 7).
            theta_f : array_like of float, any shape
                Front pitch θf [rad], elementwise.

            Returns
            -------
            numpy.ndarray of float64, shape of `theta_f`, or numpy.float64 for a scalar
                The right side [m²].

            Raises
            ------
            ValueError
                If `g` fails its validation, or for a non-finite theta_f (the message names the element) or a
                value whose result overflows.
            """
