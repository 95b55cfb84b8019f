"""Every public class of the package, found by walking its modules (so that a new class without pickling
or without immutability fails here): each pickles and round-trips equal and of the same type, and its
value types refuse every field assignment with the replace() spelling, so that nothing silently changes a
copy (issue 11). Also: Mechanism's own constructor errors and its default roll limits."""

import dataclasses
import importlib
import inspect
import math
import pickle
import types

import asmkin
import numpy as np
import oracles
import pytest
from asmkin import Cylinder, CylinderSpec, LimitKind, Mechanism, Mode, RollLimits, design

MODULES = (
    "asmkin",
    "asmkin.kinematics",
    "asmkin.modes",
    "asmkin.design",
    "asmkin.design_file",
    "asmkin.workspace",
    "asmkin.pins",
    "asmkin.paper",
    "asmkin.plotting",
    "asmkin.reproduce",
    "asmkin.transmission_plot",
    "asmkin.widgets",
)
# Classes that are not values: live objects whose state is not a value (a widget, a machine in operation).
NOT_VALUES = {"Explorer", "Articulation"}

M = oracles.local_mechanism()
MD = M.replace(cylinder=CylinderSpec(0.150, 0.053, 0.040, 0.020))
MOTION = asmkin.cylinder_motion(MD, np.linspace(0.0, 1.0, 4), phi=lambda t: 0.1 * t)


def public_classes():
    """{name: class} of every public class of the package's modules (enums and exceptions included), and of
    every class the compiled module asmkin._core binds under a public name, exported or not."""
    found = {}
    for module in MODULES:
        mod = importlib.import_module(module)
        for name in getattr(mod, "__all__", []):
            value = getattr(mod, name)
            if isinstance(value, type) and value.__module__.startswith("asmkin") and name not in NOT_VALUES:
                found[name] = value
    for name, value in vars(asmkin._core).items():
        if isinstance(value, type) and not name.startswith("_") and name not in NOT_VALUES:
            assert found.setdefault(name, value) is value, name
    return found


def _instances():
    """One instance of each public class, built by the library's own calls where it makes them."""
    from asmkin import plotting, transmission_plot
    from asmkin.paper import PAPER_RANGES

    art = asmkin.Articulation(MD, Mode.float)
    motion = art.impose(theta_r=3.0, phi=0.1)  # driven past its range: one JointStop
    mc = design.monte_carlo_ranges(M, 1e-4, samples=8, seed=3, threads=1)
    dims = np.stack([design.pin_dimensions(M)] * 3)
    dims[1, 0] = -1.0
    synthesis = design.synthesize(CylinderSpec.paper())
    try:
        M.position_ik((9.0, 9.0, 9.0))
    except asmkin.UnreachableError as e:
        unreachable = e
    try:
        asmkin.Articulation(M, Mode.lock).command(phi=0.1)
    except asmkin.ModeError as e:
        mode_error = e
    try:
        design.synthesize_steer(CylinderSpec.paper(), 0.42, phi_min=0.43)
    except design.DesignInfeasibleError as e:
        infeasible = e
    return {
        "ActuatedAngles": M.joint_angles(rear_pitch=0.17),
        "ChainLengths": M.chain,
        "CylinderLengths": M.cylinder_lengths(0.1, 0.1, 0.1),
        "CylinderLinkage": M.linkage(Cylinder.front_pitch),
        "CylinderSpec": MD.cylinder,
        "FrontPitchGeometry": M.front_pitch,
        "JointAngles": asmkin.JointAngles(0.1, 0.2, 0.3, 0.4),
        "JointRange": M.joint_ranges().steer,
        "JointRanges": M.joint_ranges(),
        "Mechanism": M,
        "RangeLimit": asmkin.RangeLimit(Cylinder.steer_left, LimitKind.dead_centre),
        "RearPitchGeometry": M.rear_pitch,
        "RearPose": asmkin.RearPose(1.0, 2.0, 3.0, 0.1, 0.2, 0.3),
        "RollLimits": M.roll_limits,
        "SteerGeometry": M.steer,
        "Workspace": M.workspace(3, 3, 3, n_roll=2),
        "WorkspaceBounds": M.workspace_bounds(3, 3, 3, n_roll=2),
        "WorkspaceVoxels": M.workspace_voxels(0.05, 3, 3, 3, n_roll=2),
        "WorkspaceCancelled": asmkin.WorkspaceCancelled("cancelled"),
        "AsmkinUnitWarning": asmkin.AsmkinUnitWarning("did you pass mm?"),
        "CylinderMotion": MOTION,
        "CylinderValues": MOTION.speeds,
        "CylinderFlows": asmkin.cylinder_flows(MD, MOTION),
        "WorkspaceTooLargeError": asmkin.WorkspaceTooLargeError("too large"),
        "IKJoints": M.orientation_ik(pitch=0.1).joints,
        "IKSolution": M.position_ik(tuple(M.front_center(0.1, 0.1, 0.1, 0.1))),
        "MinTurningRadius": M.min_turning_radius(),
        "NoseRise": M.nose_rise(5),
        "PlanarPose": asmkin.PlanarPose(1.0, 2.0, 0.5),
        "TurningRadius": M.turning_radius(0.1),
        "UnreachableError": unreachable,
        "VehiclePath": M.articulated_path([0.0, 1.0], [0.1, 0.1]),
        "JointStop": motion.stops[0],
        "ModeError": mode_error,
        "MotionResult": motion,
        "OilVolume": asmkin.displaced_volume(MD.cylinder, 0.01),
        "OilVolumes": motion.oil_volumes,
        "FrontPitchPins": asmkin.linkage_pins(M, Cylinder.front_pitch, 0.1),
        "RearPitchPins": asmkin.linkage_pins(M, Cylinder.rear_pitch, 0.1),
        "SteerPins": asmkin.linkage_pins(M, Cylinder.steer_right, 0.1),
        "MechanismPins": asmkin.mechanism_pins(M, 0.1, 0.1, 0.1, 0.1),
        "CylinderPins": M.pin_layout().front_pitch,
        "PinLayout": M.pin_layout(),
        "DesignInfeasibleError": infeasible,
        "LinkageDesign": synthesis.steer,
        "RangeSamples": mc.steer,
        "RangeSensitivity": design.range_sensitivity(M),
        "Synthesis": synthesis,
        "SynthesisSettings": design.SynthesisSettings(),
        "ToleranceResult": mc,
        "Contributions": mc.contributions(),
        "Contribution": mc.contributions().ranking("front_pitch", "width")[0],
        "BatchRanges": design.batch_ranges(dims, M, invalid="nan"),
        "PaperRange": PAPER_RANGES[0],
        "Fig08Data": plotting.fig08_data(M, n=5),
        "Fig11Data": plotting.fig11_data(M, n_steer=3, n_rear=3, n_front=3, n_roll=2),
        "PitchCurve": plotting.fig09_data(M, n=5),
        "TransmissionCurve": transmission_plot.transmission_data(MD, pressure=1e7, samples=5).steer,
        "TransmissionData": transmission_plot.transmission_data(MD, pressure=1e7, samples=5),
    }


@pytest.fixture(scope="module")
def instances():
    return _instances()


def test_every_public_class_has_an_instance_here(instances):
    # Enums are built from their members below; every other class needs an instance to be checked.
    classes = {n: c for n, c in public_classes().items() if not hasattr(c, "__members__")}
    assert sorted(set(classes) - set(instances)) == [], "a public class without an instance in _instances()"
    for name, value in instances.items():
        assert type(value) is classes[name], name


@pytest.mark.parametrize("name", sorted(public_classes()))
def test_pickles_and_round_trips_equal(name, instances):
    cls = public_classes()[name]
    values = list(cls.__members__.values()) if hasattr(cls, "__members__") else [instances[name]]
    for x in values:
        y = pickle.loads(pickle.dumps(x))
        assert type(y) is type(x)
        if isinstance(x, BaseException):
            assert y.args == x.args and str(y) == str(x)
            assert all(_equal(getattr(y, a), getattr(x, a)) for a in vars(x))  # the attributes set on it
        else:
            assert _equal(y, x)
            if not isinstance(x, tuple):  # named tuples holding arrays have tuple equality, which NumPy's == breaks
                assert y == x
                assert (y != x) is False  # __ne__ agrees


def _equal(a, b):
    """Equal in type and value, arrays (of one dtype) and the fields of named tuples and dataclasses element by
    element, NaN equal to NaN."""
    if type(a) is not type(b):
        return False
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and np.array_equal(a, b, equal_nan=a.dtype.kind in "fc")
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(_equal(u, v) for u, v in zip(a, b))
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_equal(a[k], b[k]) for k in a)
    if dataclasses.is_dataclass(a):
        return all(_equal(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a) if f.compare)
    if isinstance(a, float) and math.isnan(a):
        return math.isnan(b)
    return a == b


# ---- immutability ---------------------------------------------------------------------------------------


def _fields(x):
    """The data fields of a value: its properties (C++ classes), dataclass fields or named-tuple fields."""
    if dataclasses.is_dataclass(x):
        return [f.name for f in dataclasses.fields(x)]
    if isinstance(x, tuple) and hasattr(x, "_fields"):
        return list(x._fields)
    if isinstance(x, BaseException):
        return []
    # Properties, and the public slots of the Python result classes.
    kinds = (property, types.MemberDescriptorType)
    return [n for n, v in inspect.getmembers(type(x)) if isinstance(v, kinds) and not n.startswith("_")]


@pytest.mark.parametrize("name", sorted(n for n, c in public_classes().items() if not hasattr(c, "__members__")))
def test_no_field_assignment_silently_changes_a_copy(name, instances):
    # Every field of every value: assigning it raises (AttributeError for the classes, which name the
    # replace() spelling where they have one; named tuples and frozen dataclasses raise their own), and the
    # value is unchanged. BatchRanges and ToleranceResult hold arrays, which are results to read.
    x = instances[name]
    before = pickle.loads(pickle.dumps(x))
    for field in _fields(x):
        with pytest.raises((AttributeError, dataclasses.FrozenInstanceError)) as raised:
            setattr(x, field, getattr(x, field))
        replaceable = hasattr(type(x), "replace") and callable(type(x).replace) and not dataclasses.is_dataclass(x)
        computed = f"{name}.{field} is computed from the fields" in str(raised.value)  # min_length, say
        if replaceable and not computed:
            assert ".replace(" in str(raised.value), (name, field, str(raised.value))
    assert isinstance(x, BaseException) or _equal(x, before)


VALUE_TYPES = [
    "ChainLengths",
    "CylinderSpec",
    "SteerGeometry",
    "RearPitchGeometry",
    "FrontPitchGeometry",
    "RollLimits",
    "RearPose",
    "PlanarPose",
    "JointAngles",
    "RangeLimit",
    "CylinderLinkage",
    "Mechanism",
]


@pytest.mark.parametrize("name", VALUE_TYPES)
def test_value_types_are_hashable_consistently_with_equality(name, instances):
    x = instances[name]
    y = pickle.loads(pickle.dumps(x))
    assert hash(x) == hash(y) and {x: 1}[y] == 1
    if hasattr(x, "replace") and name not in ("RangeLimit", "Mechanism"):
        field = _fields_in_order(x)[0]
        other = x.replace(**{field: getattr(x, field) * 1.5 if getattr(x, field) else -0.1})  # a valid value
        assert other != x and len({x, y, other}) == 2


@pytest.mark.parametrize("name", [n for n in VALUE_TYPES if n != "Mechanism"])
def test_replace_names_an_unknown_field_and_lists_the_fields(name, instances):
    x = instances[name]
    with pytest.raises(
        TypeError, match=r"unexpected keyword argument 'nope'; the fields are " + ", ".join(_fields_in_order(x))
    ):
        x.replace(nope=1)


def _fields_in_order(x):
    """The constructor's arguments, in order (the signature pybind11 writes into the docstring)."""
    line = type(x).__init__.__doc__.splitlines()[0]
    params = line[line.index("(") + 1 : line.rindex(")")].split(",")[1:]  # after self
    return [p.split(":")[0].strip() for p in params]


def test_geometry_assignment_shows_the_mechanism_spelling():
    with pytest.raises(
        AttributeError,
        match=r"^SteerGeometry is immutable: use g = g\.replace\(ab=0\.2\), or on a "
        r"Mechanism m = m\.replace\(steer=m\.steer\.replace\(ab=0\.2\)\)$",
    ):
        M.steer.ab = 0.2
    with pytest.raises(
        AttributeError,
        match=r"^RollLimits is immutable: use r = r\.replace\(lo=-0\.1\), or on a "
        r"Mechanism m = m\.replace\(roll_limits=m\.roll_limits\.replace\(lo=-0\.1\)\)$",
    ):
        M.roll_limits.lo = -0.1
    with pytest.raises(AttributeError, match=r"^SteerGeometry has no field 'xy'; its fields are ab, cd, ge, gf"):
        M.steer.xy = 1.0
    with pytest.raises(
        AttributeError,
        match=r"^CylinderSpec\.max_length is computed from the fields, which are "
        r"retracted_length, stroke, bore_diameter, rod_diameter, and CylinderSpec is immutable$",
    ):
        M.cylinder.max_length = 0.3
    with pytest.raises(AttributeError, match=r"^JointRange is immutable: a result of the library"):
        M.joint_ranges().steer.lo = 0.0


# ---- Mechanism(...): errors and the default roll limits ---------------------------------------------------

parts = oracles.local_parts


@pytest.mark.parametrize(
    "missing, kind",
    [
        ("chain", "ChainLengths"),
        ("steer", "SteerGeometry"),
        ("rear_pitch", "RearPitchGeometry"),
        ("front_pitch", "FrontPitchGeometry"),
        ("cylinder", "CylinderSpec"),
    ],
)
def test_mechanism_names_a_missing_argument(missing, kind):
    p = parts()
    del p[missing]
    with pytest.raises(TypeError, match=rf"^Mechanism: missing argument '{missing}' \(a {kind}\)$"):
        Mechanism(**p)


def test_mechanism_names_a_wrongly_typed_argument():
    with pytest.raises(TypeError, match=r"^steer: expected a SteerGeometry, got dict$"):
        Mechanism(**parts(steer={"ab": 0.1}))
    with pytest.raises(TypeError, match=r"^cylinder: expected a CylinderSpec, got float$"):
        Mechanism(*parts(cylinder=0.15).values())  # by position too
    with pytest.raises(TypeError, match=r"^Mechanism: unexpected argument 'roll'"):
        Mechanism(**parts(), roll=(0, 1))
    with pytest.raises(TypeError, match=r"^Mechanism: argument 'chain' given twice"):
        Mechanism(M.chain, **parts())
    with pytest.raises(TypeError, match=r"^Mechanism: takes at most 6 arguments"):
        Mechanism(*parts().values(), None)


def test_roll_limits_default_to_no_stops():
    # The paper gives no roll stops: the default is the full turn, -pi to pi, which RollLimits allows.
    p = parts()
    del p["roll_limits"]
    m = Mechanism(**p)
    assert m.roll_limits == RollLimits(-math.pi, math.pi)
    assert m == M.replace(roll_limits=(-math.pi, math.pi))
    # The workspace spreads psi over the roll limits, ends included (docs/workspace.md): here -pi, 0, pi.
    assert np.array_equal(np.unique(m.workspace(2, 2, 2, n_roll=3).joints[:, 2]), [-math.pi, 0.0, math.pi])
