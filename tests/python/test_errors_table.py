"""The `## Python` table of docs/errors.md, row by row.

Every row `| P-n | entry points | bad input | outcome |` has a case registered under its id here, and every
case has a row. The outcome column is `raises <Type>: "<fragment>"` or `converted: <what happens>`:

- a `raises` case returns the calls to make (zero-argument callables, one per entry point and bad value
  the row names); each must raise <Type> with <fragment> in its message. `named(pattern, ...)` adds a
  check of the message for that call alone (the element, the argument);
- a `converted` case asserts the conversion itself, against an independent computation.

The cases of a section are one `register({...})` table. A family of rows (one validator met through
several entry points) is one generator, parameterised by entry point and bad value, that reads what it can
from its row: the entry points of its entry-point column (`entry_points`, methods bound to `INSTANCES`),
the arguments and their declared types from their signatures (`signature`), the valid value of every other
argument (`good`), the range of an integer from its fragment. `each_entry_point` sets each named argument
of each entry point to each bad value; on it are built `non_finite` (NaN, ±inf, as a scalar and as an
element), `not_real` (dtypes that are not real numbers), `integers` (just and far outside the range) and
`not_integers` (a float, a bool, a str); `value_types` sets each field of the classes the row names, at
construction and by assignment. P-12 and P-29 run over the declared types: every parameter an entry point
bound from C++ declares, every enum parameter of the row's entry points.

A completeness test introspects the public API and requires every entry point in the entry-point column
of some row.
"""

import builtins
import contextlib
import inspect
import io
import json
import math
import re
import tempfile
import warnings
from pathlib import Path

import asmkin
import numpy as np
import oracles
import pytest
from asmkin import (
    Articulation,
    Axis,
    ChainLengths,
    Cylinder,
    CylinderLinkage,
    CylinderSpec,
    FrontPitchGeometry,
    Joint,
    JointAngles,
    LimitKind,
    Mechanism,
    Mode,
    PlanarPose,
    RangeLimit,
    RearPitchGeometry,
    RearPose,
    RollLimits,
    SteerGeometry,
    cli,
    design,
    design_file,
    paper,
    plotting,
    reproduce,
    transmission_plot,
    widgets,
)

TABLE = Path(__file__).resolve().parents[2] / "docs" / "errors.md"
RAISES = re.compile(r'^raises (\w+): "(.+)"$')

M = oracles.local_mechanism()
SPEC_D = CylinderSpec(0.150, 0.053, 0.040, 0.020)  # with bore and rod diameters
MD = M.replace(cylinder=SPEC_D)
# A position target inside the reach: where O5 sits at joint angles well inside the ranges.
REACHABLE = tuple(M.front_center(0.1, 0.1, 0.1, 0.1))
NON_FINITE = (math.nan, math.inf, -math.inf)
POSITIVE_BAD = (0.0, -0.1, math.nan, math.inf)  # refused where a value must be positive and finite
ANGLES = ("theta_r", "phi", "psi", "theta_f")
POSE = ("x1", "y1", "z1", "psi1", "theta1", "phi1")
Z = 0.0


def _cells(line):
    # A cell may hold `\|`; split on the other bars.
    return [c.replace("\\|", "|").strip() for c in re.split(r"(?<!\\)\|", line.strip())[1:-1]]


def table_rows():
    """{id: (entry points, bad input, outcome)} of the Python section."""
    text = TABLE.read_text(encoding="utf-8")
    section = text.split("## Python", 1)[1].split("\n## ", 1)[0]
    rows = {}
    for line in section.splitlines():
        if line.startswith("| P-"):
            cells = _cells(line)
            assert len(cells) == 4, f"docs/errors.md: a Python row needs 4 cells: {line}"
            assert cells[0] not in rows, f"docs/errors.md: {cells[0]} appears twice"
            rows[cells[0]] = tuple(cells[1:])
    return rows


ROWS = table_rows()
CASES = {}


def case(row_id):
    """Register the function decorated as the case of a row. A raises case returns its calls."""

    def register(f):
        assert row_id not in CASES, f"{row_id} registered twice"
        CASES[row_id] = f
        return f

    return register


def register(cases):
    """Register the cases of a section: {row id: a function returning the calls}."""
    for row_id, calls in cases.items():
        case(row_id)(calls)


def fragment(row_id):
    """The message fragment of a raises row."""
    return RAISES.match(ROWS[row_id][2]).group(2)


def named(pattern, f, *args, **kwargs):
    """A call that must fail with a message matching `pattern` (besides the row's type and fragment)."""

    def call():
        try:
            f(*args, **kwargs)
        except Exception as e:
            assert re.search(pattern, str(e)), f"{pattern!r} not in {str(e)!r}"
            raise

    call.label = f"{getattr(f, '__qualname__', f)}{args}{kwargs}"
    return call


def call(f, *args, **kwargs):
    return named("", f, *args, **kwargs)


def replaced(values, k, v):
    """A list of `values` with the one at `k` replaced by `v`."""
    out = list(values)
    out[k] = v
    return out


def each(f, good, bad, names, message=r"^{name} = ", **kwargs):
    """A call of `f` per argument in `names` and value in `bad`: the `good` arguments with that one replaced.

    `names` maps a position in `good`, or a keyword, to the argument's name in messages (a sequence names the
    positions in order); the message must match `message`, given the name, the value and its type's name.
    """
    out = []
    for key, name in names.items() if isinstance(names, dict) else enumerate(names):
        for v in bad:
            args, kw = (replaced(good, key, v), kwargs) if isinstance(key, int) else (good, {**kwargs, key: v})
            pattern = message.format(name=re.escape(name), value=v, type=type(v).__name__)
            out.append(named(pattern, f, *args, **kw))
    return out


def value_types(row_id, bad, prefixed=True, fields=None):
    """For each class the row names (`Class`, `Class.replace`), its fields (`fields`, else every float the
    constructor takes) set to each bad value, at construction (the other arguments `good`) and by replace().
    The message names Class.field, or (prefixed False) the field after a prefix of its own.
    """
    classes = {getattr(asmkin, name.partition(".")[0]) for name in re.findall(r"`([^`]+)`", ROWS[row_id][0])}
    out = []
    for cls in sorted(classes, key=lambda c: c.__name__):
        names = fields or [p for p, (t, _) in signature(cls).items() if t.startswith("typing.SupportsFloat")]
        assert names, cls
        prefix = f"{cls.__name__}." if prefixed else ""
        out += each(cls, (), bad, {f: prefix + f for f in names}, "{name} = ", **good(cls))
        out += each(INSTANCES[cls].replace, (), bad, {f: prefix + f for f in names}, "{name} = ")
    return out


def signature(f):
    """{parameter: (declared type, whether it has a default)} of a function; of a bound one from the signature
    line pybind11 writes into its docstring."""
    f = f.__init__ if isinstance(f, type) else f
    with contextlib.suppress(ValueError, TypeError):
        return {n: (str(p.annotation), p.default is not p.empty) for n, p in inspect.signature(f).parameters.items()}
    lines = f.__doc__.splitlines()
    # Overloaded (Mechanism: the typed constructor, then the catch-all that names a bad argument): the first.
    line = next(ln[3:] for ln in lines if ln.startswith("1. ")) if "Overloaded function." in lines[:2] else lines[0]
    out = {}
    # A parameter starts with `name: ` (annotations and defaults hold commas too).
    for part in re.split(r",(?: \*,)? (?=\w+: )", line[line.index("(") + 1 : line.rindex(") ->")]):
        name, _, rest = part.partition(": ")
        declared, _, default = rest.partition(" = ")
        out[name] = (declared, bool(default))
    out.pop("self", None)
    return out


def params(f):
    """The parameter names of a function."""
    return list(signature(f))


def resolve(name, instance=None):
    """The entry point a dotted name names in asmkin and its modules; a method bound to `instance` if it is of the
    method's class, else to the INSTANCES of that class."""
    owner = obj = asmkin
    for part in name.split("."):
        owner, obj = obj, getattr(obj, part)
    if isinstance(owner, type) and callable(obj) and not isinstance(obj, type):
        bound = instance if isinstance(instance, owner) else INSTANCES.get(owner)
        obj = obj if bound is None else getattr(bound, part)
    return obj


def entry_points(row_id, instance=None):
    """What the row's entry-point column names (`resolve`); "the batch methods" are BATCH, "the broadcasting
    calls" those of P-38."""
    cell = ROWS[row_id][0]
    out = [*BATCH] if "the batch methods" in cell else []
    out += entry_points("P-38") if "the broadcasting calls" in cell else []
    return out + [resolve(name, instance) for name in re.findall(r"`([^`]+)`", cell)]


T5, PHI5 = np.linspace(0.0, 1.0, 5), np.full(5, 0.1)
NOMINAL = design.pin_dimensions(M)
# A valid value of each required argument, by function and name, by name, or by declared type (else Z).
GOOD = {
    "point": (0.1, 0.0, 0.0),
    "target": REACHABLE,
    "resolution": 0.05,
    "n_steer": 2,
    "n_rear": 2,
    "n_front": 2,
    "articulated_path.t": T5,
    "articulated_path.phi": PHI5,
    "nominal": NOMINAL,
    "tolerances": 1e-4,
    "axis": "x",
    **dict.fromkeys(("l1", "l2", "l3", "l4"), 0.5),
    "mechanism": MD,
    "asmkin._core.Mechanism": MD,
    "asmkin._core.CylinderSpec": SPEC_D,
    "asmkin._core.Joint": Joint.front_pitch,
    "typing.SupportsInt | typing.SupportsIndex": 0,
}
# The arguments a valid call needs, of a function that requires none.
VALID = {"orientation_ik": {"pitch": 0.1}}
STEER_RIGHT, FRONT_PITCH = M.linkage(Cylinder.steer_right), M.linkage(Cylinder.front_pitch)
# A value of each class, what its methods are bound to and its constructor's arguments are taken from.
INSTANCES = {
    Mechanism: M,
    ChainLengths: M.chain,
    SteerGeometry: M.steer,
    RearPitchGeometry: M.rear_pitch,
    FrontPitchGeometry: M.front_pitch,
    CylinderSpec: SPEC_D,
    CylinderLinkage: STEER_RIGHT,
    RollLimits: M.roll_limits,
    asmkin.JointRange: M.joint_ranges().steer,
    JointAngles: JointAngles(),
    RearPose: RearPose(),
    PlanarPose: PlanarPose(),
    RangeLimit: RangeLimit(Cylinder.steer_right, LimitKind.min_length),
    Articulation: Articulation(MD, Mode.active),
    asmkin.Workspace: M.workspace(2, 2, 2),
}
ACTIVE = INSTANCES[Articulation]


def enum_of(declared):
    """The asmkin enum a declared type names, or None."""
    cls = getattr(asmkin, declared.removeprefix("asmkin._core."), None) if declared.startswith("asmkin.") else None
    return cls if hasattr(cls, "__members__") else None


def typed_value(declared):
    """A value of a declared asmkin class (its INSTANCES) or enum (its first value); else Z."""
    enum = enum_of(declared)
    if enum:
        return next(iter(enum.__members__.values()))
    return INSTANCES.get(getattr(asmkin, declared.removeprefix("asmkin._core."), None), Z)


def required(f):
    """{parameter: declared type} of the parameters a call of `f` needs: those without a default, and the joint
    angles of a call that takes them or q= (each None by default, one of the two forms being required)."""
    sig = signature(f)
    return {p: t for p, (t, default) in sig.items() if not default or ("q" in sig and p in ANGLES)}


def good(f):
    """Valid keyword arguments for the required parameters of `f`: a constructor's from its class's INSTANCES,
    else by function and name, by name or by declared type (GOOD, then `typed_value`)."""
    declared = required(f)
    if f in INSTANCES:
        return {p: getattr(INSTANCES[f], p) for p in declared}
    name = getattr(f, "__name__", "")
    return {p: GOOD.get(f"{name}.{p}", GOOD.get(p, GOOD.get(t, typed_value(t)))) for p, t in declared.items()}


def array_arguments(f):
    """The required parameters of `f` not of an asmkin type: its numbers and arrays."""
    return [p for p, declared in required(f).items() if not declared.startswith("asmkin")]


def each_entry_point(row_id, keys, bad, message, instance=None, **fixed):
    """`each` on every entry point of the row: each of its parameters among `keys` (None: every required one not
    of an asmkin type), set to each bad value, the others valid (`good`, then `fixed`)."""
    out, taken = [], set()
    for f in entry_points(row_id, instance):
        valid = {**good(f), **VALID.get(getattr(f, "__name__", ""), {}), **fixed}
        names = array_arguments(f) if keys is None else [n for n in keys if n in signature(f)]
        out += each(f, (), bad, {n: n for n in names}, message, **valid)
        taken |= set(names)
    assert taken >= set(keys or ()), f"{row_id}: no entry point takes {set(keys) - taken}"
    return out


def non_finite(row_id, keys=None, elements=False, fill=0.1, instance=None, **fixed):
    """`each_entry_point` with NaN, ±inf, and (`elements`) each as element [1] after `fill`: refused, naming the
    argument, the element and the value."""
    forms = [("", lambda v: v)] + [(r"\[1\]", lambda v: np.array([fill, v]))] * elements
    return [
        c
        for v in NON_FINITE
        for index, form in forms
        for c in each_entry_point(
            row_id, keys, [form(v)], rf"^{{name}}{index} = {v}: must be finite", instance, **fixed
        )
    ]


def elements(row_id, key, names, bad=NON_FINITE):
    """Each element of the vector argument `key` of the row's entry points set to each bad value (the others 0),
    refused, named as `names` (one per element) name it."""
    return [
        c
        for k, name in enumerate(names)
        for v in bad
        for c in each_entry_point(row_id, [key], [replaced([0.0] * len(names), k, v)], rf"^{re.escape(name)} = {v}")
    ]


POINT = [f"point[{k}]" for k in range(3)]
REAR_POSE = [f"rear_pose.{field}" for field in POSE]


def not_real(row_id, bad, keys=None, instance=None):
    """`each_entry_point` with values that are not real numbers, refused as such."""
    return each_entry_point(row_id, keys, bad, "^{name}: expected real numbers", instance)


def boom(message):
    """A callback that raises ZeroDivisionError(message), whatever it is given."""

    def f(*args):
        raise ZeroDivisionError(message)

    return f


def integer_range(lo, hi):
    """Integers outside [lo, hi]: either neighbour, -1 and 0 where outside, 10**12 and 10**30 beyond hi."""
    return sorted({v for v in (lo - 1, -1, 0, hi + 1, 10**12, 10**30) if not lo <= v <= hi})


def integers(row_id, *keys, ranges=(), **fixed):
    """Each integer argument `keys` of the row's entry points (in the range its fragment gives), and each of
    `ranges` ((key, lo, hi), named with its range), just outside and far outside its range."""
    out = []
    if keys:
        lo, hi = map(int, re.search(r"(\d+)\D*? to (\d+)", fragment(row_id)).groups())
        out += each_entry_point(row_id, keys, integer_range(lo, hi), "^{name} = {value}: ", **fixed)
    for key, lo, hi in ranges:
        message = rf"^{{name}} = {{value}}: must be an integer from {lo} to {hi}$"
        out += each_entry_point(row_id, [key], integer_range(lo, hi), message, **fixed)
    return out


NOT_INTEGER = (2.0, True, "2", np.float64(2))  # refused where an integer is expected: a float, a bool, a str


def not_integers(row_id, *keys, bad=NOT_INTEGER, **fixed):
    """Each argument `keys` of the row's entry points a float, a bool, a str (or `bad`): named with the type."""
    return each_entry_point(row_id, keys, bad, "^{name}: expected an int(eger)?, got {type}", **fixed)


# The batch methods of Mechanism that take the four joint angles, and those of them with out= and threads=.
BATCH = entry_points("P-35")[:6]
OUT_BATCH = [(f, f(**good(f)).shape) for f in entry_points("P-46")]


def with_angles(f, *q):
    """Valid arguments of a batch method `f`, with the joint angles `q`."""
    return {**good(f), **dict(zip(ANGLES, q))}


# ---- transforms and chain --------------------------------------------------------------------------


# Where a float, int, bool, enum or asmkin class is declared: a str, None, a list, an array, an object of another
# class (and an int where an enum or class is declared).
# The enums that take their names as str (P-352), by declared type.
NAMED_ENUMS = {f"asmkin._core.{e.__name__}": e for e in (Cylinder, Joint, Mode)}
DECLARED = re.compile(r"typing\.Supports(Float|Int) \| typing\.SupportsIndex|bool|asmkin\._core\.\w+")
NOT_DECLARED = ("x", None, [0.1], np.zeros(2), object())


def accepts(f, *args):
    """Whether pybind11 converts these arguments of `f` (the call may still refuse their values)."""
    try:
        f(*args)
    except TypeError as e:
        return "incompatible" not in str(e)
    except Exception:
        return True
    return True


@case("P-12")
def _():
    # pybind11 checks the declared types before the call: each declared parameter of each entry point bound from
    # C++, given a value of another type, the others valid (required ones by position, as some have no name).
    out = []
    for name in sorted(public_api() - {"asmkin reproduce"}):
        f = resolve(name)
        if type(getattr(f, "__func__", f)).__name__ not in ("builtin_function_or_method", "pybind11_type"):
            continue  # a property (P-9 to P-33) or a Python function, which checks its own arguments
        if f is Mechanism:
            continue  # its own messages name the argument (P-275 to P-277)
        args = list(good(f).values())
        for k, (p, (declared, default)) in enumerate(signature(f).items()):
            if DECLARED.fullmatch(declared):
                assert accepts(f, *args), f"{name}: the valid arguments {args} do not convert"
                bad = NOT_DECLARED + (1,) * declared.startswith("asmkin")
                if NAMED_ENUMS.get(declared):
                    bad = tuple(b for b in bad if not isinstance(b, str))  # a name (P-353)
                out += each(f, args, bad, {p if default else k: p}, "")
    return [
        *out,
        call(ChainLengths, 0.1, 0.2, 0.3),
        call(asmkin.point_in_rear, M.chain, JointAngles(), (0.0, 0.0)),
        call(CylinderLinkage.from_pins, (1.0, 0.0, 0.0), (1.0, 0.0)),
        call(setattr, ACTIVE, "mode", 5),
        call(ACTIVE.command, phi="0.1"),
        call(ACTIVE.command, phi=np.array([0.1, 0.2])),
        call(ACTIVE.impose, psi="x"),
        call(design.pin_dimensions, "m"),
        call(design.range_sensitivity, 3),
        call(design.with_pin_dimensions, "m", np.ones(12)),
    ]


register(
    {
        "P-1": lambda: non_finite("P-1", ["angle"]),
        "P-2": lambda: [named(r"^axis = 'w'", asmkin.rot, "w", 0.1), named(r"^axis = 5", asmkin.rot, Axis(5), 0.1)],
        "P-3": lambda: non_finite("P-3"),
        "P-4": lambda: non_finite("P-4", ANGLES),
        "P-5": lambda: each_entry_point("P-5", ("l1", "l2", "l3", "l4"), POSITIVE_BAD, "^{name} = {value:g}: "),
        "P-6": lambda: each_entry_point("P-6", ["rear_pose"], ((1.0, 2.0), np.zeros(7), np.zeros((2, 6))), ""),
        "P-7": lambda: elements("P-7", "rear_pose", REAR_POSE, [math.nan]),
        "P-8": lambda: each_entry_point(
            "P-8", ["rear_pose"], [*(np.zeros(6, d) for d in (bool, complex, object)), "abcdef"], ""
        ),
        "P-9": lambda: value_types("P-9", NON_FINITE, prefixed=False),
        "P-10": lambda: value_types("P-10", POSITIVE_BAD),
        "P-11": lambda: value_types("P-11", NON_FINITE, prefixed=False),
        "P-13": lambda: elements("P-13", "point", POINT),
    }
)


# ---- cylinder type and linkages --------------------------------------------------------------------


@case("P-18")
def _():
    # NaN lies in no interval: contains() is False, like `lo <= nan <= hi` in Python.
    spec, r = M.cylinder, M.joint_ranges().steer
    assert spec.contains(math.nan) is False and r.contains(math.nan) is False
    assert spec.contains(spec.min_length) and r.contains(r.hi)  # the ends are inside, so False above is the NaN


@case("P-29")
def _():
    # pybind11 enums take any int; each entry point checks the value before using it: each enum parameter of
    # the row's entry points given an enum made from 9.
    out = [
        named(rf"^{p}\b", f, **{**good(f), p: enum(9)})
        for f in entry_points("P-29")
        if not isinstance(f, property)
        for p, (declared, _) in signature(f).items()
        for enum in [enum_of(declared)]
        if enum
    ]
    return [
        *out,
        call(setattr, Articulation(M), "mode", Mode(9)),
        call(M.orientation_ik, pitch=0.1, policy=asmkin.PitchPolicy(9)),
        call(design.joint_range, [(Cylinder(7), M.linkage(Cylinder.steer_right))], M.cylinder),
    ]


register(
    {
        "P-16": lambda: [
            call(CylinderSpec, 0.15, 0.05, 0.02, 0.03),
            call(CylinderSpec, 0.15, 0.05, 0.02, 0.02),
            call(CylinderSpec(0.15, 0.05, 0.04, 0.02).replace, bore_diameter=0.01),
        ],
        "P-20": lambda: [
            named(r"^k0 = -1: must be at least sqrt\(kc\^2 \+ ks\^2\) = 1", CylinderLinkage, -1.0, 0.0, 1.0),
            call(CylinderLinkage, 1.0, 2.0, 0.5),
        ],
        "P-21": lambda: [
            call(CylinderLinkage, 1.0, 0.5, 0.0),
            call(CylinderLinkage.from_pins, (0.1, 0.0), (0.1, 0.0)),
            call(CylinderLinkage.from_pins, (0.1, 0.0), (0.2, 0.0)),
        ],
        "P-14": lambda: (
            value_types("P-14", POSITIVE_BAD, fields=["retracted_length", "stroke"])
            + [named(r"CylinderSpec\.bore_diameter = ", CylinderSpec, 0.15, 0.05, v, 0.01) for v in POSITIVE_BAD]
        ),
        "P-15": lambda: [
            call(CylinderSpec, 0.15, 0.05, 0.04),
            call(CylinderSpec, 0.15, 0.05, None, 0.02),
            call(CylinderSpec(0.15, 0.05, 0.04, 0.02).replace, rod_diameter=None),
            call(CylinderSpec(0.15, 0.05).replace, bore_diameter=0.04),
        ],
        "P-17": lambda: [
            call(getattr, CylinderSpec(0.15, 0.05), "piston_area"),
            call(getattr, CylinderSpec(0.15, 0.05), "annulus_area"),
            call(asmkin.displaced_volume, CylinderSpec(0.15, 0.05), 0.01),
            call(asmkin.cylinder_force, CylinderSpec(0.15, 0.05), 1e5, 0.0),
            call(asmkin.pressure_torque, M, Joint.steer, 0.0, 1e5),
            call(transmission_plot.transmission_data, M, pressure=1e5),
        ],
        "P-19": lambda: [
            *non_finite("P-19", ("k0", "kc", "ks")),
            named(r"fixed_pin", CylinderLinkage.from_pins, (math.nan, 0.0), (0.0, 0.1)),
            named(r"moving_pin", CylinderLinkage.from_pins, (0.1, 0.0), (0.0, math.inf)),
        ],
        # Each method's argument, as a scalar and as element [1] (0.17: an angle and a length inside the stroke).
        "P-22": lambda: non_finite("P-22", elements=True, fill=0.17, instance=STEER_RIGHT),
        "P-23": lambda: not_real(
            "P-23", (np.array([True]), np.array([1j]), np.array([0.1], dtype=object), "0.1", None), instance=FRONT_PITCH
        ),
        "P-24": lambda: [
            named(r"^length = 10:", STEER_RIGHT.angle, 10.0),
            named(r"^length\[1\] = ", STEER_RIGHT.angle, np.array([0.17, STEER_RIGHT.min_length() / 2])),
            call(STEER_RIGHT.angle, STEER_RIGHT.max_length() * (1 + 1e-9)),
            call(STEER_RIGHT.angle, 1e300),
        ],
        "P-25": lambda: [
            named(r"^length = -0\.1", STEER_RIGHT.angle, -0.1),
            named(r"^length\[0\] = -1", STEER_RIGHT.angle, np.array([-1.0, 0.17])),
        ],
        "P-26": lambda: value_types("P-26", POSITIVE_BAD),
        "P-27": lambda: [
            call(RollLimits, *b)
            for b in ((0.1, 0.5), (-0.5, -0.1), (-4.0, 0.5), (-0.5, 4.0), (math.nan, 0.5), (-0.5, math.inf))
        ],
        "P-28": lambda: (
            [call(M.joint_ranges().steer.__getitem__, i) for i in (2, -3, 10**6)]
            + [call(M.roll_limits.__getitem__, i) for i in (2, -3)]
        ),
    }
)


# ---- Mechanism -------------------------------------------------------------------------------------


parts = oracles.local_parts
RANGES = M.joint_ranges()
RAGGED = [[0.0], [0.0, 0.1]]  # a nested list NumPy cannot read as an array
NOT_BOOL = (None, "no", 0, 1.0)
# Refused where real numbers are expected: a bool, bool, complex, object, str, datetime and timedelta dtypes, None.
NOT_REAL = (
    True,
    np.array([True]),
    1j,
    np.array([0.0], dtype=object),
    "0.1",
    None,
    np.array(["2020-01-01"], "datetime64[D]"),
    np.array([1], "timedelta64[s]"),
)
# Steer lengths inside the stroke and the steer range: of phi = 0.1 (right) and -0.1 (left), both of 0.05.
RIGHT_01, LEFT_01 = M.cylinder_lengths(Z, 0.1, Z).steer_right, M.cylinder_lengths(Z, -0.1, Z).steer_left
SAME_005 = M.cylinder_lengths(Z, 0.05, Z)


def strided(shape):
    """A view of `shape` whose last axis has stride 2."""
    return np.zeros((*shape[:-1], 2 * shape[-1]))[..., ::2]


def readonly(shape):
    a = np.zeros(shape)
    a.setflags(write=False)
    return a


def mechanism_field(field, bad, pattern=""):
    """The Mechanism field `field` set to each bad value: at construction and by replace."""
    return [
        c
        for v in bad
        for c in (named(pattern, Mechanism, **parts(**{field: v})), named(pattern, M.replace, **{field: v}))
    ]


# rear: E = (0.13, 0.04), F = (-0.08, 0.06): |EF(0)| = sqrt(0.21^2 + 0.02^2) = 0.2110 > 0.203
BAD_REAR = RearPitchGeometry(0.08, 0.06, 0.15, 0.04, 0.02)
# front: |CD(0)| = sqrt(0.1^2 + 0.05^2) = 0.1118 < 0.150; steer: |BC(0)| = sqrt(0.12^2 + 0.02^2) < 0.150
BAD_FRONT, BAD_STEER = FrontPitchGeometry(0.1, 0.1, 0.05), SteerGeometry(0.1, 0.06, 0.06, 0.06)
# Cylinders whose neutral steer lengths lie outside their strokes.
with warnings.catch_warnings():  # 1e300 m is no millimetre mistake here (P-349)
    warnings.simplefilter("ignore", asmkin.AsmkinUnitWarning)
    BAD_CYLINDERS = (CylinderSpec(1.0, 0.01), CylinderSpec(1e300, 1e300), CylinderSpec(0.01, 0.01))


@case("P-37")
def _():
    # limits="ignore": any finite angle, evaluated as the chain of eqs. (2)-(6) evaluates it.
    q = (1e300, -3.5, 7.0, 1e10)
    T = M.forward(*q, limits="ignore")
    np.testing.assert_allclose(T, oracles.paper_frames(oracles.LOCAL_CHAIN, q)[-1], atol=1e-12)
    np.testing.assert_allclose(M.front_center(*q, limits="ignore"), T[:3, 3], atol=1e-12)
    L = M.cylinder_lengths(3.0, 1.0, -2.0, limits="ignore")
    np.testing.assert_allclose(L.front_pitch, oracles.front_length(oracles.LOCAL_FRONT, -2.0), rtol=1e-12)


@case("P-38")
def _():
    # Each two neighbouring array arguments of each entry point of (2,) and (3,) (points (2, 3) and (3, 3)).
    out = []
    for f in entry_points("P-38"):
        names = array_arguments(f)
        for a, b in zip(names, names[1:]):
            x, y = ((np.zeros((n, 3)) if p == "point" else np.zeros(n)) for p, n in ((a, 2), (b, 3)))
            out.append(named(re.escape(f"{a} {x.shape}, {b} {y.shape}"), f, **{**good(f), a: x, b: y}))
    return [
        *out,
        named(r"rear_pose \(2, 6\)", M.forward, np.zeros(3), Z, Z, Z, rear_pose=np.zeros((2, 6))),
        call(M.joint_angles, steer_right=np.full(2, 0.17), steer_left=np.full(3, 0.17)),
        call(M.orientation_ik, pitch=np.zeros(2), yaw=np.zeros(3)),
        call(M.orientation_ik, pitch=np.zeros(2), theta_r=np.zeros(3)),
    ]


def leaves(result):
    """The arrays of a result, through its (named) tuples."""
    if isinstance(result, tuple):
        return [x for r in result for x in leaves(r)]
    return [] if result is None else [result]


@case("P-39")
def _():
    # Each entry point with its first array argument empty: each array of the result empty, of the broadcast
    # shape (0, then the shape for one value), float64 (a flag bool).
    for f in entry_points("P-39"):
        for name in array_arguments(f)[:1]:
            empty = np.zeros((0, 3)) if name in ("point", "target") else np.array([])
            one, none = leaves(f(**good(f))), leaves(f(**{**good(f), name: empty}))
            assert len(none) == len(one) > 0, f
            for a, b in zip(one, none):
                assert isinstance(b, np.ndarray) and b.shape == (0, *np.shape(a)), (f, name, b)
                assert b.dtype == (bool if np.asarray(a).dtype == bool else np.float64), (f, name, b.dtype)
    for result in (M.joint_angles(rear_pitch=np.array([])).theta_r, M.orientation_ik(np.zeros((0, 3, 3))).residual):
        assert isinstance(result, np.ndarray) and result.dtype == np.float64 and result.shape == (0,)


@case("P-40")
def _():
    # Integer, unsigned, float16, float32 and big-endian inputs give exactly the result of their float64 values.
    for dtype in (np.int8, np.int64, np.uint16, np.float16, np.float32, ">f8", np.longdouble):
        raw = (
            np.array([0, 1, 0], dtype=dtype)
            if np.dtype(dtype).kind in "iu"
            else np.array([0.0, 0.1, -0.1], dtype=dtype)
        )
        as64 = raw.astype(np.float64)
        for f in entry_points("P-40"):
            last = array_arguments(f)[-1]  # the last joint angle, or the linkage's angle
            unchecked = {"limits": "ignore"} if "limits" in signature(f) else {}
            np.testing.assert_array_equal(
                f(**{**good(f), last: raw}, **unchecked), f(**{**good(f), last: as64}, **unchecked)
            )
    big = np.array([2**64 - 1], dtype=np.uint64)  # the nearest double, 2^64
    np.testing.assert_array_equal(
        M.forward(big, Z, Z, Z, limits="ignore"), M.forward(np.array([2.0**64]), Z, Z, Z, limits="ignore")
    )
    np.testing.assert_array_equal(M.forward(np.float32(0.1), Z, Z, Z), M.forward(float(np.float32(0.1)), Z, Z, Z))


@case("P-43")
def _():
    # Strided, reversed, Fortran-ordered and broadcast views read as their contiguous copies.
    base = np.linspace(-0.2, 0.2, 24).reshape(4, 6)
    views = (base[:, ::2], base[::-1, 1::2], np.asfortranarray(base[:, :3]), np.broadcast_to(base[0, :3], (4, 3)))
    for v in views:
        c = np.ascontiguousarray(v)
        for f in BATCH:
            np.testing.assert_array_equal(f(**with_angles(f, v, v, v * 0.5, v)), f(**with_angles(f, c, c, c * 0.5, c)))
        np.testing.assert_array_equal(M.point_in_rear(v, Z, Z, Z, Z), M.point_in_rear(c, Z, Z, Z, Z))
        np.testing.assert_array_equal(M.cylinder_lengths(v, v, v), M.cylinder_lengths(c, c, c))
        np.testing.assert_array_equal(
            M.linkage(Cylinder.front_pitch).moment_arm(v), M.linkage(Cylinder.front_pitch).moment_arm(c)
        )
    R = asmkin.orientation_from_ypr(0.1, 0.2, 0.05)
    big = np.zeros((6, 6))
    big[::2, ::2] = R
    np.testing.assert_array_equal(M.orientation_ik(big[::2, ::2]).residual, M.orientation_ik(R).residual)
    np.testing.assert_array_equal(M.orientation_ik(np.asfortranarray(R)).joints, M.orientation_ik(R).joints)


@case("P-53")
def _():
    q = np.linspace(-0.1, 0.1, 7)
    for f, _ in OUT_BATCH:
        kwargs = with_angles(f, q, q, q, q)
        np.testing.assert_array_equal(f(**kwargs, threads=np.int64(2)), f(**kwargs, threads=2))
        np.testing.assert_array_equal(f(**kwargs, threads=np.uint8(1)), f(**kwargs, threads=1))


@case("P-55")
def _():
    # numpy.str_ is a str: limits=np.str_("ignore") is limits="ignore".
    np.testing.assert_array_equal(
        M.forward(3.0, Z, Z, Z, limits=np.str_("ignore")), M.forward(3.0, Z, Z, Z, limits="ignore")
    )


@case("P-57")
def _():
    # limits='nan': NaN exactly where the length is outside the stroke, the inverse elsewhere.
    s = M.cylinder
    lengths = np.array([s.min_length - 1e-6, 0.17, s.max_length + 1.0, math.inf])
    r = M.joint_angles(rear_pitch=lengths, limits="nan").theta_r
    assert np.isnan(r[[0, 2, 3]]).all()
    assert r[1] == M.linkage(Cylinder.rear_pitch).angle(0.17)


def q_args(f, **kwargs):
    """Valid keyword arguments of a call of the joints or q (`good`, and the Mechanism of a pins function), then
    `kwargs`."""
    return {**good(f), **({"m": M} if "m" in signature(f) else {}), **kwargs}


def without_angles(f, *keep, **kwargs):
    """`q_args` of `f` without the joint angles but `keep`."""
    return {k: v for k, v in q_args(f, **kwargs).items() if k not in ANGLES or k in keep}


@case("P-304")
def _():
    # q (N, 4) and (2, 3, 4) give the bits of its columns, with each policy; ψ of the 3-joint calls ignored.
    rng = np.random.default_rng(3)
    lo = [RANGES.rear_pitch.lo, RANGES.steer.lo, M.roll_limits.lo, RANGES.front_pitch.lo]
    hi = [RANGES.rear_pitch.hi, RANGES.steer.hi, M.roll_limits.hi, RANGES.front_pitch.hi]
    inside = rng.uniform(lo, hi, (60, 4))
    outside = inside * np.where(rng.random((60, 4)) < 0.2, 3.0, 1.0)
    for f in [*entry_points("P-304")]:
        takes_psi = "psi" in signature(f)
        for limits, q in (("raise", inside), ("nan", outside), ("ignore", outside)):
            for given in (q, q[:6].reshape(2, 3, 4)):
                shaped = given.copy()
                if not takes_psi:
                    shaped[..., 2] = math.nan
                cols = {n: shaped[..., k] for k, n in enumerate(ANGLES) if n in signature(f)}
                policy = {"limits": limits} if "limits" in signature(f) else {}
                a = leaves(f(**without_angles(f, q=shaped, **policy)))
                b = leaves(f(**without_angles(f, *cols, **cols, **policy)))
                assert len(a) == len(b) > 0, f
                for x, y in zip(a, b):
                    assert np.shape(x) == np.shape(y) and np.array_equal(x, y, equal_nan=True), (f, limits)


@case("P-306")
def _():
    q = np.array(
        [
            [0.0, 0.01, 0.0, 0.02],
            [0.0, 5.0, 0.0, 0.0],
            [math.nan, 0, 0, 0],
            [0, 0, math.inf, 0],
            [0, 0, 0.9, 0],
            [0.01, 0.0, 0.02, -0.01],
        ]
    )
    outside = np.array([False, True, True, True, True, False])
    assert np.array_equal(M.within_limits(q=q), ~outside)
    for f in [*BATCH, asmkin.mechanism_pins]:
        masked = leaves(f(**without_angles(f, q=q, limits="nan")))
        inside = leaves(f(**without_angles(f, q=q[~outside])))
        for x, y in zip(masked, inside):
            assert np.isnan(np.asarray(x)[outside]).all(), f
            assert np.array_equal(np.asarray(x)[~outside], y), f


@case("P-307")
def _():
    tf = np.array([0.0, 2.0, math.nan, math.inf])
    L = M.cylinder_lengths(0.01, 0.02, tf, limits="nan")
    assert np.array_equal(np.isnan(L.front_pitch), [False, True, True, True])
    assert not np.isnan([L.steer_right, L.steer_left, L.rear_pitch]).any()
    margins = asmkin.stroke_margins(M, 0.01, 0.02, tf, limits="nan")
    assert np.array_equal(np.isnan(margins.front_pitch), [False, True, True, True])
    assert not np.isnan(margins.rear_pitch).any()
    pins = asmkin.linkage_pins(M, Cylinder.front_pitch, tf, limits="nan")
    assert np.array_equal(np.isnan(pins.a).all(axis=-1), [False, True, True, True])


@case("P-308")
def _():
    phi = np.array([0.1, 5.0, math.nan])
    expect = [False, True, True]
    assert np.array_equal(np.isnan(M.turning_radius(phi, limits="nan").rear), expect)
    for f, args in (
        (asmkin.cylinder_speed, (MD, Cylinder.steer_right, phi, 0.1)),
        (asmkin.joint_rate, (MD, Cylinder.steer_right, phi, 0.1)),
        (asmkin.joint_torque, (MD, Cylinder.steer_right, phi, 10.0)),
        (asmkin.steer_torque, (MD, phi, 10.0, -10.0)),
        (asmkin.pressure_torque, (MD, Joint.steer, phi, 1e5, 1)),
    ):
        out = f(*args, limits="nan")
        assert np.array_equal(np.isnan(out), expect), f
        assert out[0] == f(*(a[0] if a is phi else a for a in args)), f


@case("P-310")
def _():
    L, spec = M.linkage(Cylinder.front_pitch), M.cylinder
    length = 0.5 * (spec.max_length + L.max_length())
    assert spec.max_length < length < L.max_length()
    theta = M.joint_angles(front_pitch=length, limits="ignore").theta_f
    assert L.length(theta) == pytest.approx(length, abs=1e-12)


register(
    {
        "P-300": lambda: [
            named(r"^give either q or the angles, not both: got q and ", f, **q_args(f, q=np.zeros(4)))
            for f in entry_points("P-300")
        ],
        "P-301": lambda: [
            c
            for f in entry_points("P-301")
            for c in (
                named(r"^missing joint angles ", f, **without_angles(f)),
                named(r"^missing joint angles (psi, )?theta_f: ", f, **without_angles(f, "theta_r", "phi")),
            )
        ],
        "P-302": lambda: [
            named(
                r"^q: expected shape \(\.\.\., 4\) of \(theta_r, phi, psi, theta_f\), got \(" + g,
                f,
                **without_angles(f, q=q),
            )
            for f in entry_points("P-302")
            for q, g in ((np.zeros(3), r"3,\)"), (np.zeros((2, 5)), r"2, 5\)"), (0.0, r"\)"))
        ],
        "P-303": lambda: [
            named(r"^q: expected real numbers", f, **without_angles(f, q=np.zeros(4, dtype=d)))
            for f in entry_points("P-303")
            for d in (bool, complex, "U1")
        ],
        "P-305": lambda: [
            named(r"^limits: expected a str, 'raise', 'nan' or 'ignore', got " + type(v).__name__, f, **kw, limits=v)
            for f, kw in LIMITS_CALLS()
            for v in (None, True, 0, 1.0)
        ],
        "P-309": lambda: [call(M.articulated_path, T5, PHI5, limits="nan")],
        "P-311": lambda: [
            call(M.joint_angles, front_pitch=M.linkage(Cylinder.front_pitch).max_length() + 0.1, limits="ignore"),
            named(r"^rear_pitch\[1\] = ", M.joint_angles, rear_pitch=[0.17, 5.0], limits="ignore"),
        ],
        "P-312": lambda: [
            named(r"^point\[0\] = nan", M.point_in_rear, (math.nan, 0.0, 0.0), q=[0, 5.0, 0, 0], limits="nan"),
            named(
                r"^rear_pose\.x1 = inf", M.forward, q=[0, 5.0, 0, 0], rear_pose=[math.inf, 0, 0, 0, 0, 0], limits="nan"
            ),
        ],
        "P-313": lambda: [call(M.jacobian, q=[0, 0, 0, 0], wrt=w) for w in ("length", "Angles", "")],
        "P-314": lambda: [call(M.jacobian, q=[0, 0, 0, 0], wrt=w) for w in (None, 1)],
        "P-315": lambda: [
            named(
                r"^phi = ",
                M.jacobian,
                q=[0, M.linkage(Cylinder.steer_right).branch()[1], 0, 0],
                wrt="lengths",
                limits="ignore",
            )
        ],
    }
)


def LIMITS_CALLS():
    """Each entry point of P-58 with valid arguments (a length for joint_angles)."""
    out = []
    for f in entry_points("P-58"):
        kw = q_args(f)
        if getattr(f, "__name__", "") == "joint_angles":
            kw = {"rear_pitch": 0.17}
        if f is asmkin.linkage_pins:
            kw = {"m": M, "cylinder": Cylinder.front_pitch}
        if f is asmkin.cylinder_motion:
            kw = {"mechanism": M, "t": [0.0, 1.0, 2.0]}
        out.append((f, kw))
    return out


register(
    {
        "P-30": lambda: [
            *mechanism_field("rear_pitch", [BAD_REAR], "of rear_pitch"),
            *mechanism_field("front_pitch", [BAD_FRONT], "of front_pitch"),
            *mechanism_field("steer", [BAD_STEER], "of steer_"),
            *mechanism_field("cylinder", BAD_CYLINDERS, "of steer_"),
        ],
        "P-31": lambda: [
            *mechanism_field("roll_limits", [(0.1, 0.5), (math.nan, 0.1), (1.0, 2.0)], r"RollLimits\.lo"),
            *mechanism_field("roll_limits", [(-0.1, 5.0)], r"RollLimits\.hi"),
        ],
        "P-33": lambda: [
            named(r"^chain: expected ChainLengths, got int", M.replace, chain=1),
            named(r"^steer: expected SteerGeometry, got RearPitchGeometry", M.replace, steer=M.rear_pitch),
            *(call(M.replace, **{k: v}) for k, v in (("chain", "x"), ("cylinder", 0.15), ("rear_pitch", None))),
        ],
        # Each joint angle of each method (those its signature names), as a scalar and as element [1].
        "P-35": lambda: [
            c for limits in ("raise", "ignore") for c in non_finite("P-35", ANGLES, True, 0.0, limits=limits)
        ],
        # Each joint angle just or far outside its range, on each method that takes it.
        "P-36": lambda: [
            *(
                c
                for name, v in zip(ANGLES, (RANGES.rear_pitch.hi + 1e-9, 5.0, 0.45, RANGES.front_pitch.lo - 0.2))
                for c in each_entry_point("P-36", [name], [v], "^{name} = ")
            ),
            named(
                r"^theta_f\[3\] = .*front pitch range",
                M.forward,
                Z,
                Z,
                Z,
                np.array([0, 0, 0, RANGES.front_pitch.lo - 0.2]),
            ),
            named(r"^psi = 0\.45: outside the roll limits \[-0\.5, 0\.4\]", M.forward, Z, Z, 0.45, Z),
            named(r"^phi = 5: outside the steer range", M.cylinder_lengths, Z, 5.0, Z),
            named(r"^theta_r = -2:", M.cylinder_lengths, -2.0, Z, Z),
        ],
        "P-41": lambda: [
            *not_real("P-41", NOT_REAL, ("point",)),
            # None for a joint angle means "not given" (P-301).
            *not_real("P-41", [v for v in NOT_REAL if v is not None], ANGLES),
            named(r"^point:", M.point_in_rear, np.zeros(3, complex), Z, Z, Z, Z),
            named(r"^theta_f:", M.cylinder_lengths, Z, Z, 1j),
            named(r"^rear_pose:", M.forward, Z, Z, Z, Z, rear_pose=np.zeros(6, bool)),
            named(r"^front_pitch:", M.joint_angles, front_pitch=True),
            named(r"^yaw:", asmkin.orientation_from_ypr, 1j, 0, 0),
            named(r"^target:", M.position_ik, np.ones(3, bool)),
            named(r"^R:", M.orientation_ik, np.eye(3, dtype=complex)),
            named(r"^phi:", M.turning_radius, 1j),
            named(r"^delta_length:", asmkin.displaced_volume, SPEC_D, 1j),
            named(r"^angle:", asmkin.joint_torque, M, Cylinder.front_pitch, "0", 1.0),
            named(r"^dimensions:", design.with_pin_dimensions, M, np.ones(12, bool)),
            named(r"^nominal:", design.perturbed_pin_dimensions, np.ones(12, complex), 0.0),
            named(r"^phi:", paper.printed.eq14_rhs, M.steer, 1j),
            named(r"^delta_cd:", paper.corrected.eq27_lhs, M.front_pitch, "x"),
            named(r"^roll:", M.workspace, 3, 3, 3, roll=(0.1j, 0.2)),
            named(r"^nose:", M.nose_rise, 5, nose=np.ones(3, bool)),
            named(r"^t:", M.articulated_path, np.ones(3, complex), np.zeros(3)),
            named(r"^rear_pose:", asmkin.T_0_1, np.zeros(6, complex)),
        ],
        "P-42": lambda: each_entry_point("P-42", None, [RAGGED], "^{name}: cannot be read"),
        "P-44": lambda: [
            *(
                named(r"^point: expected shape \(\.\.\., 3\)", f, p, Z, Z, Z, Z)
                for f in (M.point_in_rear, M.point_in_world)
                for p in ((0.0, 0.0), 0.0, np.zeros((2, 4)))
            ),
            *(
                named(r"^rear_pose: expected shape \(\.\.\., 6\)", f, **good(f), rear_pose=(0.0, 0.0, 0.0))
                for f in BATCH
                if "rear_pose" in signature(f)
            ),
            named(r"^target: expected shape", M.position_ik, (0.0, 0.0)),
        ],
        "P-48": lambda: [
            *(call(f, **good(f), out=strided(core)) for f, core in OUT_BATCH),
            *(
                call(f, **good(f), out=np.zeros(core, order="F") if len(core) > 1 else strided(core)[::-1])
                for f, core in OUT_BATCH
            ),
        ],
        "P-49": lambda: [call(f, **good(f), out=readonly(core)) for f, core in OUT_BATCH],
        "P-54": lambda: each_entry_point("P-54", ("joints", "poses"), NOT_BOOL, ""),
        "P-56": lambda: [
            *(
                named(rf"^{n} = 1: outside the stroke \[0\.15, 0\.203\] m", M.joint_angles, **{n: 1.0})
                for n in ("steer_right", "steer_left", "rear_pitch", "front_pitch")
            ),
            named(r"^rear_pitch\[1\] = 0\.1:", M.joint_angles, rear_pitch=np.array([0.17, 0.1])),
            call(M.joint_angles, front_pitch=M.cylinder.max_length + 1e-9),
        ],
        # Both lengths inside the stroke and the steer range, but of phi = 0.1 and phi = -0.1.
        "P-60": lambda: [
            call(M.joint_angles, steer_right=RIGHT_01, steer_left=LEFT_01),
            named(
                r"\[1\]",
                M.joint_angles,
                steer_right=np.array([SAME_005.steer_right, RIGHT_01]),
                steer_left=np.array([SAME_005.steer_left, LEFT_01]),
            ),
        ],
        "P-32": lambda: mechanism_field("roll_limits", [(0.1, 0.2, 0.3), [0.1], np.zeros((2, 2))]),
        "P-34": lambda: [call(M.replace, foo=1), call(M.replace, chain=M.chain, Steer=M.steer)],
        "P-45": lambda: [
            *elements("P-45", "point", POINT),
            *elements("P-45", "rear_pose", REAR_POSE),
            named(r"^point\[1\]\[1\] = nan", M.point_in_rear, np.array([[0.0, 0, 0], [0, math.nan, 0]]), Z, Z, Z, Z),
            named(
                r"^rear_pose\[1\]\.z1 = inf", M.forward, Z, Z, Z, Z, rear_pose=[[0.0] * 6, [0, 0, math.inf, 0, 0, 0]]
            ),
        ],
        "P-46": lambda: [
            named(r"wrong shape; expected .* shape " + re.escape(str((2, *core))), f, **arrays, out=o)
            for f, core in OUT_BATCH
            for arrays in [with_angles(f, np.zeros(2), Z, Z, Z)]
            for o in (np.zeros(5), np.zeros((3, *core)), np.zeros(core))
        ],
        "P-47": lambda: [
            named(r"dtype " + str(np.dtype(d)), f, **good(f), out=np.zeros(core, dtype=d))
            for f, core in OUT_BATCH
            for d in (np.float32, np.int64, np.complex128)
        ],
        "P-50": lambda: [
            named(r"got " + type(o).__name__, f, **good(f), out=o)
            for f, core in OUT_BATCH
            for o in ([[0.0] * 4] * 4, 0.0, "out")
        ],
        "P-51": lambda: integers("P-51", "threads"),
        "P-52": lambda: not_integers("P-52", "threads"),
        "P-58": lambda: [
            named(rf"^limits = '{v}': must be 'raise', 'nan' or 'ignore'$", f, **kw, limits=v)
            for f, kw in LIMITS_CALLS()
            for v in ("clip", "NaN", "", "Raise")
        ],
        "P-59": lambda: [
            *non_finite("P-59", ("steer_right", "steer_left", "rear_pitch", "front_pitch"), elements=True, fill=0.17),
            named(
                r"^steer_left\[1\] = nan",
                M.joint_angles,
                steer_right=np.full(2, 0.1711724276862369),
                steer_left=np.array([0.1711724276862369, math.nan]),
            ),
        ],
    }
)


# ---- inverse kinematics and vehicle level ----------------------------------------------------------


@case("P-73")
def _():
    # unreachable='nearest': the nearest reachable solution, marked reachable False; it lies within the ranges.
    sol = M.position_ik((10.0, 0.0, 0.0), unreachable="nearest")
    assert not sol.reachable
    reach = sum(oracles.LOCAL_CHAIN)  # fully stretched along x: l1 + l2 + l3 + l4
    np.testing.assert_allclose(M.front_center(*sol.joints), [reach, 0.0, 0.0], atol=1e-9)
    assert sol.residual == pytest.approx(10.0 - reach, abs=1e-9)
    sol = M.orientation_ik(pitch=3.0, unreachable="nearest")
    assert not sol.reachable and sol.residual > 1.0


@case("P-83")
def _():
    # numpy integers count as integers, and give what the same int gives.
    a = M.articulated_path(T5, PHI5, substeps=np.int32(4))
    np.testing.assert_array_equal(a.rear, M.articulated_path(T5, PHI5, substeps=4).rear)
    np.testing.assert_array_equal(M.nose_rise(np.int64(7)).nose, M.nose_rise(7).nose)


register(
    {
        # A callable that raises: its own exception, unchanged.
        "P-84": lambda: [call(M.articulated_path, T5, boom("division by zero in the steering profile"))],
        "P-61": lambda: [
            *non_finite("P-61", ("yaw", "pitch", "roll"), elements=True),
            named(r"^R\[0, 0\] = nan", M.orientation_ik, np.full((3, 3), math.nan)),
            named(r"^R\[0, 0\] = inf", M.orientation_ik, np.diag([math.inf, 1.0, 1.0])),
        ],
        "P-62": lambda: [
            call(M.orientation_ik, np.eye(4)),
            call(M.orientation_ik, np.eye(3)[:2]),
            call(M.orientation_ik, 1.0),
        ],
        "P-63": lambda: [
            call(M.orientation_ik, 2 * np.eye(3)),
            call(M.orientation_ik, np.zeros((3, 3))),
            call(M.orientation_ik, np.ones((2, 3, 3))),
        ],
        "P-64": lambda: [call(M.orientation_ik, np.diag([1.0, 1.0, -1.0])), call(M.orientation_ik, -np.eye(3))],
        "P-65": lambda: [call(M.orientation_ik), call(M.orientation_ik, policy="rear_only")],
        "P-66": lambda: [call(M.orientation_ik, np.eye(3), yaw=0.1), call(M.orientation_ik, np.eye(3), roll=0.0)],
        "P-67": lambda: each_entry_point("P-67", ["policy"], ("foo", "MAX_MARGIN", ""), "^{name} = '{value}'"),
        "P-68": lambda: each_entry_point("P-68", ["policy"], (3, 1.5, Mode.float), "^{name}: expected"),
        "P-69": lambda: [
            named(r"needs theta_r", M.orientation_ik, pitch=0.1, policy="fixed_rear"),
            named(r"only with policy 'fixed_rear'", M.orientation_ik, pitch=0.1, policy="rear_only", theta_r=0.0),
            named(r"^theta_r = nan", M.orientation_ik, pitch=0.1, theta_r=math.nan),
            named(r"^theta_r = 3: outside the rear pitch range", M.orientation_ik, pitch=0.1, theta_r=3.0),
        ],
        "P-70": lambda: each_entry_point("P-70", ["tolerance"], (0.0, -1.0, 0.2, math.nan, math.inf), "{name} = "),
        "P-71": lambda: each_entry_point("P-71", ["unreachable"], ("x", "ignore"), "^{name} = '{value}'"),
        "P-72": lambda: [
            named(r"^yaw/pitch/roll", M.orientation_ik, pitch=3.0),
            named(r"^yaw/pitch/roll\[1\]", M.orientation_ik, yaw=np.array([0.0, 1.5])),
            named(r"^target = \(10, 0, 0\) m", M.position_ik, (10.0, 0.0, 0.0)),
            named(r"^target\[1\]", M.position_ik, [list(REACHABLE), [0.0, 0.0, 5.0]]),
        ],
        "P-74": lambda: [
            named(r"^target\[0\] = nan", M.position_ik, (math.nan, 0.0, 0.0)),
            named(r"^target\[1\]", M.position_ik, np.array([list(REACHABLE), [0.0, math.inf, 0]])),
            call(M.position_ik, (math.inf, 0.0, 0.0), unreachable="nearest"),
        ],
        "P-75": lambda: [
            *non_finite("P-75", elements=True),
            named(r"^phi = inf", M.turning_radius, math.inf, limits="ignore"),
        ],
        "P-76": lambda: [
            named(r"^phi = 1: outside the steer range", M.turning_radius, 1.0),
            named(r"^phi\[1\] = 1:", M.turning_radius, np.array([0.1, 1.0])),
        ],
        "P-77": lambda: [
            named(r"^phi = 2:", M.turning_radius, 2.0, limits="ignore"),
            named(r"^phi\[1\] = -1\.6", M.turning_radius, np.array([0.1, -1.6]), limits="ignore"),
            named(r"^phi\[0\] = 1\.6", M.articulated_path, np.linspace(0, 1, 5), np.full(5, 1.6), limits="ignore"),
        ],
        "P-78": lambda: [
            named(r"^t\[2\] = 1: must be greater than t\[1\] = 2", M.articulated_path, [0.0, 2.0, 1.0], PHI5[:3]),
            named(r"^t\[2\] = 1: must be greater", M.articulated_path, [0.0, 1.0, 1.0], PHI5[:3]),
            named(r"^t\[1\] = nan", M.articulated_path, [0.0, math.nan, 1.0], PHI5[:3]),
            named(r"^t\[1\] = inf", M.articulated_path, [0.0, math.inf], PHI5[:2]),
        ],
        "P-79": lambda: [
            named(r"^t: expected a 1-D array, got shape \(2, 2\)", M.articulated_path, np.zeros((2, 2)), PHI5),
            named(r"^t: expected a 1-D array, got shape \(\)", M.articulated_path, 1.0, PHI5),
            named(r"^phi: expected a 1-D array", M.articulated_path, T5, 0.1),
            named(r"^speed: expected a 1-D array", M.articulated_path, T5, PHI5, np.ones((5, 1))),
            named(
                r"^start: expected a PlanarPose or \(x, y, heading\)", M.articulated_path, T5, PHI5, start=(0.0, 0.0)
            ),
        ],
        "P-154": lambda: [
            named(r"^t: 1 samples given, need at least 2", M.articulated_path, [0.0], PHI5[:1]),
            named(r"^t: 0 samples", M.articulated_path, [], []),
            named(r"^phi: 3 samples, need one per time \(5\)", M.articulated_path, T5, np.zeros(3)),
            named(r"^speed: 3 values, need 1 or one per time \(5\)", M.articulated_path, T5, PHI5, np.ones(3)),
        ],
        "P-155": lambda: [
            call(M.articulated_path, T5, lambda t: np.zeros(3)),
            call(M.articulated_path, T5, lambda t: np.zeros((5, 2))),
        ],
        "P-80": lambda: [
            named(r"^phi\[0\] = nan", M.articulated_path, T5, np.full(5, math.nan)),
            named(r"^phi\[0\] = nan", M.articulated_path, T5, lambda t: np.full(5, math.nan)),
            named(r"^phi\[0\] = 1: outside the steer range", M.articulated_path, T5, np.full(5, 1.0)),
            named(r"^speed = nan", M.articulated_path, T5, PHI5, math.nan),
            named(r"^start\.x = nan", M.articulated_path, T5, PHI5, start=(math.nan, 0.0, 0.0)),
            named(r"^PlanarPose\.y = inf", PlanarPose, 0.0, math.inf),
            named(r"^PlanarPose\.heading = nan", PlanarPose, heading=math.nan),
        ],
        "P-81": lambda: [
            *integers("P-81", ranges=[("substeps", 1, 10000)]),
            named(
                r"^substeps = 20 with 10000000 samples",
                M.articulated_path,
                np.linspace(0, 1, 10**7),
                np.zeros(10**7),
                substeps=20,
            ),
        ],
        "P-82": lambda: not_integers("P-82", "substeps", "samples", bad=(*NOT_INTEGER, None)),
        "P-85": lambda: integers("P-85", "samples"),
        "P-86": lambda: [
            named(r"^nose: expected a point \(3,\)", M.nose_rise, 5, nose=(0.0, 0.0)),
            named(r"^nose: expected a point \(3,\)", M.nose_rise, 5, nose=np.zeros((2, 3))),
        ],
        "P-156": lambda: [
            *non_finite("P-156", ("theta_r", "phi", "psi"), samples=5),
            named(r"^nose\[0\] = nan", M.nose_rise, 5, nose=(math.nan, 0.0, 0.0)),
        ],
        "P-157": lambda: [
            named(r"^theta_r = 3: outside the rear pitch range", M.nose_rise, 5, theta_r=3.0),
            named(r"^phi = 1:", M.nose_rise, 5, phi=1.0),
            named(r"^psi = 3: outside the roll limits", M.nose_rise, 5, psi=3.0),
        ],
    }
)


# ---- workspace -------------------------------------------------------------------------------------


@case("P-89")
def _():
    w = M.workspace(np.int64(3), np.uint8(2), np.int16(2))
    assert w.shape == (2, 3, 1, 2)
    np.testing.assert_array_equal(w.points, M.workspace(3, 2, 2).points)


register(
    {
        "P-98": lambda: [named(r"is read-only", M.workspace, 2, 2, 2, out=readonly((8, 3)))],
        "P-103": lambda: each_entry_point(
            "P-103", None, [Path(tempfile.gettempdir()) / "asmkin-no-such-dir" / "w"], ""
        ),
        "P-104": lambda: each_entry_point("P-104", None, (5, None, 1.5), ""),
        "P-240": lambda: each_entry_point("P-240", ["path"], (5, b"m.urdf", 1.5), ""),
        "P-241": lambda: each_entry_point(
            "P-241", ["path"], [Path(tempfile.gettempdir()) / "asmkin-no-such-dir" / "m"], ""
        ),
        "P-242": lambda: each_entry_point("P-242", ["path"], [Path(tempfile.gettempdir())], ""),
        "P-88": lambda: [
            *not_integers("P-88", "n_steer", "n_rear", "n_front", "n_roll", bad=(*NOT_INTEGER, None)),
            *not_integers("P-88", "threads"),
        ],
        # Checked before anything is allocated; the message gives the true size, even past 2^64 bytes.
        "P-90": lambda: [
            named(r"would need 56 GB", M.workspace, 1000, 1000, 1000),
            named(r"would need 5\.6e\+10 GB", M.workspace, 10**6, 10**6, 10**6),
            named(r"would need", M.workspace, 2**24, 2**24, 2**24, n_roll=2**24),
            named(r"would need", plotting.fig11_data, n_steer=10**6, n_rear=10**6, n_front=10),
            named(r"resolution = 1e-09 m needs", M.workspace_voxels, 1e-9, 3, 3, 3),
            named(r"resolution = 5e-324 m needs inf voxels", M.workspace_voxels, 5e-324, 3, 3, 3),
        ],
        "P-91": lambda: [
            call(M.workspace_bounds, 10**7, 10**7, 10**7),
            call(M.workspace_voxels, 0.01, 2**24, 2**24, 2**24),
        ],
        "P-92": lambda: each_entry_point("P-92", ["resolution"], POSITIVE_BAD, "^{name} = {value:g}: "),
        "P-93": lambda: each_entry_point("P-93", ["by"], ("x", "Cylinder", ""), "^by = '{value}'"),
        "P-94": lambda: each_entry_point("P-94", ["roll"], ((-3.0, 0.1), (0.1, -0.1), (-0.1, 3.0)), "", n_roll=2),
        "P-158": lambda: [
            *each_entry_point("P-158", ["roll"], [(math.nan, 0.1)], r"^roll\[0\] = nan", n_roll=2),
            *each_entry_point("P-158", ["roll"], [(-0.1, math.inf)], r"^roll\[1\] = inf", n_roll=2),
        ],
        "P-95": lambda: each_entry_point("P-95", ["roll"], ((0.1,), (0.1, 0.2, 0.3), 0.1), ""),
        "P-87": lambda: integers("P-87", "n_steer", "n_rear", "n_front", "n_roll"),
        "P-96": lambda: integers("P-96", "threads"),
        "P-97": lambda: (
            [
                named(r"wrong shape; expected .* shape \(8, 3\)", M.workspace, 2, 2, 2, out=np.zeros(s))
                for s in ((5, 3), (8,), (8, 4))
            ]
            + [
                named(r"is not C-contiguous", M.workspace, 2, 2, 2, out=np.zeros((8, 6))[:, ::2]),
                named(r"is not C-contiguous", M.workspace, 2, 2, 2, out=np.zeros((3, 8)).T),
            ]
        ),
        "P-99": lambda: [
            named(r"dtype float32", M.workspace, 2, 2, 2, out=np.zeros((8, 3), np.float32)),
            named(r"got list", M.workspace, 2, 2, 2, out=[[0.0] * 3] * 8),
        ],
        "P-100": lambda: each_entry_point("P-100", ["progress"], ("x", 1, 0.5), "got {type}"),
        "P-101": lambda: each_entry_point("P-101", ["progress"], [lambda fraction: False], ""),
        "P-102": lambda: each_entry_point(
            "P-102", ["progress"], [boom("division by zero in the progress callback")], ""
        ),
    }
)


# ---- modes and transmission ------------------------------------------------------------------------


@case("P-110")
def _():
    # float: an angle past a range end stops there and is reported; finite but huge angles too.
    r = M.joint_ranges()
    for value, end in ((1e300, r.steer.hi), (-1e300, r.steer.lo)):
        a = Articulation(M, Mode.float)
        res = a.impose(phi=value)
        assert a.joints.phi == end and res.joints.phi == end
        (stop,) = res.stops
        assert stop.joint == Joint.steer and stop.requested == value and stop.reached == end
    a = Articulation(M, Mode.lock)
    assert a.impose(psi=5.0).joints.psi == M.roll_limits.hi


register(
    {
        "P-106": lambda: [
            named(r"no target given", ACTIVE.command),
            named(r"no motion given", ACTIVE.impose),
            named(r"no motion given", Articulation(M, Mode.float).impose),
        ],
        "P-108": lambda: [
            named(r"^phi = 3: outside the steer \(phi\) range", ACTIVE.command, phi=3.0),
            named(r"^theta_f = -1:", ACTIVE.command, theta_f=-1.0),
            named(r"^rear_pitch = 1: outside the stroke \[0\.15, 0\.203\] m", ACTIVE.command, rear_pitch=1.0),
            named(r"^steer_left = 0\.1:", ACTIVE.command, steer_left=0.1),
        ],
        "P-109": lambda: [
            call(ACTIVE.command, steer_right=RIGHT_01, steer_left=LEFT_01),
            call(ACTIVE.command, phi=-0.1, steer_right=RIGHT_01),
            call(ACTIVE.command, theta_f=0.1, front_pitch=float(M.cylinder_lengths(Z, Z, -0.1).front_pitch)),
        ],
        "P-113": lambda: [
            named(
                r"dead centre",
                asmkin.joint_rate,
                M,
                Cylinder.steer_right,
                STEER_RIGHT.max_length_angle(),
                1.0,
                limits="ignore",
            )
        ],
        "P-117": lambda: [
            *each_entry_point("P-117", ("pressure", "force"), POSITIVE_BAD, "^{name} = {value}: "),
            *integers("P-117", ranges=[("samples", 2, 10**6)], force=1.0),
        ],
        "P-118": lambda: [
            named(r"^pressure: expected a real number, got str", transmission_plot.transmission_data, MD, pressure="1"),
            named(
                r"^samples: expected an integer, got float",
                transmission_plot.transmission_data,
                MD,
                force=1.0,
                samples=2.0,
            ),
            *(
                named(r"^mechanism: expected an asmkin\.Mechanism, got str", f, "m", force=1.0)
                for f in (transmission_plot.transmission_data, transmission_plot.plot_transmission)
            ),
        ],
        "P-105": lambda: [
            named(r"^command\(phi=0\.1\): not allowed in lock mode", Articulation(M).command, phi=0.1),
            named(r"not allowed in float mode", Articulation(M, Mode.float).command, theta_f=0.1),
            named(r"^impose\(phi=0\.1\): not allowed in lock mode", Articulation(M).impose, phi=0.1),
            named(r"not allowed in active mode", Articulation(M, Mode.active).impose, theta_r=0.1),
        ],
        "P-112": lambda: [
            named(
                r"^angle = 3: outside the steer \(phi\) range", asmkin.cylinder_speed, M, Cylinder.steer_right, 3.0, 1.0
            ),
            named(r"^angle\[1\] = 3:", asmkin.joint_rate, M, Cylinder.steer_left, np.array([0.1, 3.0]), 1.0),
            named(r"^angle = -1:", asmkin.joint_torque, M, Cylinder.front_pitch, -1.0, 1.0),
            named(r"^phi = 3:", asmkin.steer_torque, M, 3.0, 1.0, 1.0),
            named(r"^angle = 1:", asmkin.pressure_torque, MD, Joint.rear_pitch, 1.0, 1e5),
        ],
        "P-114": lambda: [
            named(r"^joint = roll: the roll is passive", asmkin.pressure_torque, MD, Joint.roll, 0.0, 1e5),
            named(r"^joint = roll", asmkin.pressure_torque, MD, Joint.roll, np.zeros(3), 1e5),
        ],
        "P-159": lambda: [
            named(r"^pressure = -1e\+05: must be >= 0", asmkin.pressure_torque, MD, Joint.steer, 0.0, -1e5),
            named(r"^pressure\[1\] = -1:", asmkin.pressure_torque, MD, Joint.steer, 0.0, np.array([0.0, -1.0])),
        ],
        "P-115": lambda: [
            named(rf"^direction = {d}: must be \+1", asmkin.pressure_torque, MD, Joint.steer, 0.0, 1e5, v)
            for v, d in ((0, "0"), (0.5, "0.5"), (2, "2"), (-1.5, "-1.5"))
        ],
        "P-116": lambda: [
            call(transmission_plot.transmission_data, MD),
            call(transmission_plot.transmission_data, MD, pressure=1.0, force=1.0),
        ],
        # Every keyword of command and impose, named as their signatures name them.
        "P-107": lambda: (
            [
                c
                for f in (ACTIVE.command, Articulation(M, Mode.float).impose)
                for c in each(f, (), NON_FINITE, {n: n for n in params(f)}, r"^{name} = {value}")
            ]
            + [named(r"^psi = nan", ACTIVE.impose, psi=math.nan)]
        ),
        # Each numeric argument, after the mechanism, cylinder, joint or cylinder type.
        "P-111": lambda: non_finite("P-111", elements=True),
    }
)


# ---- design ----------------------------------------------------------------------------------------


@case("P-129")
def _():
    sp = PAPER_SPEC
    fs = (design.synthesize_steer, design.synthesize_rear_pitch, design.synthesize_front_pitch, design.synthesize)
    return [named(r"^cylinder: expected an asmkin\.CylinderSpec, got str", f, "x") for f in fs] + [
        named(r"^chain: expected an asmkin\.ChainLengths", design.synthesize, sp, chain=1),
        named(r"^tolerance: expected a real number, got str", design.SynthesisSettings, tolerance="a"),
        named(r"^best_effort: expected True or False, got int", design.SynthesisSettings, best_effort=1),
        named(
            r"^settings: expected an asmkin\.design\.SynthesisSettings", design.synthesize_front_pitch, sp, settings=1
        ),
        named(r"^target: expected a pair", design.synthesize_rear_pitch, sp, target="ab"),
        named(r"^steer: expected None, phi_max", design.synthesize, sp, steer="x"),
    ]


@case("P-130")
def _():
    sp = PAPER_SPEC
    s, r, fp = design.synthesize_steer, design.synthesize_rear_pitch, design.synthesize_front_pitch
    st = design.SynthesisSettings
    return [
        named(r"^phi_max = nan: must be finite", s, sp, phi_max=math.nan),
        named(r"^phi_max = -0\.1: must lie in \(0, 1\.57079632679\) rad", s, sp, phi_max=-0.1),
        named(r"^phi_max = 2\.0:", s, sp, phi_max=2.0),
        named(r"^target = \(0\.1, 0\.2\): need lo < 0 < hi", r, sp, target=(0.1, 0.2)),
        named(r"^target = \(-2\.0, 2\.0\): hi - lo = 4 rad must be less than pi", fp, sp, target=(-2.0, 2.0)),
        named(r"^target\[0\] = nan", fp, sp, target=(math.nan, 0.5)),
        named(r"^grid = 0\.0: must lie in \(0, 0\.29\] m", st, grid=0),
        named(r"^grid = nan", st, grid=math.nan),
        named(r"^grid = 1e-09 m with bounds = \(0\.01, 0\.3\) m gives 290000001 values", st, grid=1e-9),
        named(r"^bounds = \(0\.3, 0\.1\): need 0 < lo < hi", st, bounds=(0.3, 0.1)),
        named(r"^min_arm = -1\.0: must lie in \[0, inf\) m", st, min_arm=-1),
        named(r"^tolerance = 0\.0: must lie in \(0, 3\.14159265359\) rad", st, tolerance=0),
        named(r"^neutral_margin = -1\.0: must lie in \[0, inf\) m", st, neutral_margin=-1.0),
        named(r"^neutral_margin = 1\.0: .*less than half the stroke", fp, sp, settings=st(neutral_margin=1.0)),
    ]


PERTURBED, MONTE_CARLO = design.perturbed_pin_dimensions, design.monte_carlo_ranges
PAPER_SPEC = CylinderSpec.paper()
RS = design.range_sensitivity(M)
MC = MONTE_CARLO(M, 1e-4, samples=4)


register(
    {
        "P-120": lambda: [
            named(r"SteerGeometry\.ab = -0\.1", design.with_pin_dimensions, M, replaced(NOMINAL, 0, -0.1)),
            named(r"FrontPitchGeometry\.ab = nan", design.with_pin_dimensions, M, replaced(NOMINAL, 9, math.nan)),
            named(r"^nominal\[front_pitch\.ab\] = nan", PERTURBED, replaced(NOMINAL, 9, math.nan), 1e-4),
            named(r"^nominal\[steer\.ab\] = -0\.1", PERTURBED, replaced(NOMINAL, 0, -0.1), 0.0),
        ],
        "P-121": lambda: [
            named(r"^cylinders: expected a sequence", design.joint_range, "x", M.cylinder),
            named(r"^cylinders: expected a sequence", design.joint_range, 5, M.cylinder),
            named(
                r"^cylinders\[0\]: expected a \(Cylinder, CylinderLinkage\) pair",
                design.joint_range,
                [(1, 2)],
                M.cylinder,
            ),
            named(
                r"^cylinders\[1\]",
                design.joint_range,
                [(Cylinder.steer_right, STEER_RIGHT), (STEER_RIGHT, Cylinder.steer_left)],
                M.cylinder,
            ),
        ],
        "P-123": lambda: [
            c
            for t in (math.nan, -1e-4, math.inf)
            for c in (
                call(PERTURBED, NOMINAL, t),
                call(MONTE_CARLO, M, t, samples=2),
                call(PERTURBED, NOMINAL, {"rear_pitch.de": t}),
            )
        ],
        "P-125": lambda: [
            named(r"^tolerances: expected a number, a mapping", PERTURBED, NOMINAL, np.ones(3) * 1e-4),
            named(r"^tolerances: unknown pin dimension 'foo'", PERTURBED, NOMINAL, {"foo": 1e-4}),
            named(r"^tolerances: expected a number, a mapping", PERTURBED, NOMINAL, np.ones((12, 1))),
        ],
        "P-164": lambda: [
            named(r"^tolerances\[steer\.ab\]: expected a number", PERTURBED, NOMINAL, {"steer.ab": "x"}),
            named(r"^tolerances: keys must be", PERTURBED, NOMINAL, {3.5: 1e-4}),
        ],
        "P-126": lambda: [
            named(r"^distribution = 'gauss': must be 'uniform' or 'normal'", PERTURBED, NOMINAL, 1e-4, "gauss"),
            named(r"^distribution: expected 12 values", PERTURBED, NOMINAL, 1e-4, ["uniform"] * 3),
            named(r"^distribution\[steer\.cd\] = 'x'", PERTURBED, NOMINAL, 1e-4, {"steer.cd": "x"}),
        ],
        "P-165": lambda: [call(PERTURBED, NOMINAL, 1e-4, 3), call(PERTURBED, NOMINAL, 1e-4, None)],
        "P-131": lambda: [
            named(
                r"^synthesize_front_pitch: no design meets every constraint",
                design.synthesize_front_pitch,
                PAPER_SPEC,
                settings=design.SynthesisSettings(min_arm=1.0),
            ),
            named(r"^synthesize_steer: no design", design.synthesize_steer, PAPER_SPEC, phi_max=1.5),
        ],
        "P-132": lambda: [
            named(r"synthesize\(\) got an unexpected keyword argument 'foo'", design.synthesize, PAPER_SPEC, foo=1),
            call(design.synthesize_steer, PAPER_SPEC, foo=1),
            named(r"got an unexpected keyword argument 'grid'", design.synthesize_front_pitch, PAPER_SPEC, grid=0.01),
            named(r"got an unexpected keyword argument 'foo'", design.SynthesisSettings, foo=1),
        ],
        "P-136": lambda: [
            named(r"^\"joint 'x'", MC.joint, "x"),
            named(r"^\"end 'mid'", MC.steer.end, "mid"),
            named(r"^\"end 'x'", MC.rear_pitch.limit_counts, "x"),
        ],
        "P-137": lambda: [
            named(rf"^bins = {b!r}: must be an integer in \[1, 10000\]", MC.plot, bins=b) for b in (0, 10**5, 2.5, True)
        ],
        "P-171": lambda: [
            named(r"^fig: must be an empty Figure$", f, *args, fig=f(*args))
            for f, args in [
                (RS.plot, ()),
                (MC.contributions().plot, ()),
                (asmkin.plot_turning_radius, (M,)),
                (asmkin.plot_mode_stops, (M,)),
            ]
        ],
        "P-172": lambda: [
            named(r"^mechanism: expected an asmkin.Mechanism, got " + type(bad).__name__, f, bad)
            for f in entry_points("P-172")
            for bad in (None, "m")
        ],
        "P-173": lambda: integers("P-173", "samples"),
        "P-174": lambda: not_integers("P-174", "samples"),
        "P-127": lambda: integers(
            "P-127",
            ranges=[("seed", 0, 2**64 - 1), ("sample", 0, 2**64 - 1), ("samples", 1, 10**7), ("threads", 1, 1024)],
        ),
        "P-128": lambda: not_integers("P-128", "seed", "samples", "threads"),
        "P-119": lambda: (
            [call(design.with_pin_dimensions, M, np.ones(n)) for n in (5, 13)]
            + [
                call(design.with_pin_dimensions, M, np.ones((2, 12))),
                call(PERTURBED, np.ones(11), 0.0),
            ]
        ),
        "P-166": lambda: [call(design.joint_range, [], M.cylinder), call(design.joint_range, (), M.cylinder)],
        "P-122": lambda: [
            call(design.joint_range, [(Cylinder.steer_right, CylinderLinkage(1.0, 0.0, 0.1))], M.cylinder)
        ],
        "P-124": lambda: [
            named(
                r"^tolerances\[steer\.ab\] = 1: must be less than the nominal dimension 0\.1 m",
                PERTURBED,
                NOMINAL,
                1.0,
            ),
            call(MONTE_CARLO, M, {"front_pitch.ad": 10.0}, samples=2),
        ],
        "P-133": lambda: [
            named(r"^\"joint 'x': must be one of steer, rear_pitch, front_pitch", RS.__getitem__, ("x", "lo")),
            named(r"^\"end 'mid'", RS.__getitem__, ("steer", "mid")),
            named(r"^\"dimension 'foo'", RS.__getitem__, ("steer", "lo", "foo")),
        ],
        "P-160": lambda: [call(RS.__getitem__, k) for k in (1, "steer", ("steer",), ("steer", "lo", "steer.ab", 0))],
        "P-134": lambda: (
            [
                named(r"^sigma = .*: must be non-negative and finite", RS.linear_std, v)
                for v in (-1.0, math.nan, math.inf)
            ]
            + [named(r"^sigma: expected a number or 12 values", RS.linear_std, np.ones(n)) for n in (3, 13)]
        ),
        "P-161": lambda: [
            call(design.RangeSensitivity, np.ones(3), M.joint_ranges()),
            call(design.RangeSensitivity, np.ones((3, 2, 11)), None),
        ],
        "P-135": lambda: [
            named(r"^sigma: expected real numbers", RS.linear_std, v) for v in ("a", 1j, np.ones(12, bool), None)
        ],
    }
)


# ---- paper -----------------------------------------------------------------------------------------


register(
    {
        # Each function's angle or Δ, as a scalar and as element [1].
        "P-138": lambda: non_finite("P-138", elements=True, fill=0.0),
        # The functions of P-138, whose argument this row names (the others take a geometry alone: P-12).
        "P-139": lambda: not_real("P-138", (1j, np.array([True]), "0.1")),
    }
)


# ---- plotting, reproduce, command line -------------------------------------------------------------


@case("P-141")
def _():
    for f in entry_points("P-141"):
        np.testing.assert_array_equal(f(M, n=np.int64(7)).elongation, f(M, n=7).elongation)


FIG11 = plotting.fig11_data(n_steer=3, n_rear=3, n_front=3)
ANGLES_BELOW = plotting.angles_below_horizontal


@case("P-150")
def _():
    # A str path is a directory like a Path.
    out = Path(tempfile.mkdtemp()) / "tables"
    paths = reproduce.write_tables(reproduce.range_table(M), str(out))
    assert paths == [out / "ranges.md", out / "ranges.csv"] and all(p.is_file() for p in paths)


with tempfile.NamedTemporaryFile(delete=False) as _f:
    A_FILE = _f.name  # an empty file, where a directory is expected


def run_cli(*argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli.main(list(argv))
    return status, out.getvalue(), err.getvalue()


@case("P-151")
def _():
    # A file where the directory should be, or a directory below one: exit status 1 and one line on standard
    # error that names --out and the reason; no traceback, nothing written.
    for out in (A_FILE, str(Path(A_FILE) / "sub")):
        status, _, err = run_cli("reproduce", "--out", out, "--no-figures")
        assert status == 1
        assert err.startswith(f"asmkin reproduce: --out {out}: cannot write there: ") and err.count("\n") == 1
        assert "Traceback" not in err
    assert Path(A_FILE).read_bytes() == b""


@case("P-152")
def _():
    status, out, err = run_cli("reproduce", "--out", "")
    assert status == 2 and err == "asmkin reproduce: --out '': give a directory\n" and "wrote" not in out


register(
    {
        "P-140": lambda: integers("P-140", "n"),
        "P-143": lambda: [
            named(r"^points: expected shape \(\.\.\., 3\), got \(3, 2\)", ANGLES_BELOW, np.zeros((3, 2))),
            named(r"^points: expected shape", ANGLES_BELOW, 0.0),
            named(r"^vertex: expected shape \(3,\), got \(2,\)", ANGLES_BELOW, np.zeros((3, 3)), (0.0, 0.0)),
            named(r"^vertex: expected shape", FIG11.angles, (0.0, 0.0)),
            named(r"^vertex: expected shape", FIG11.extreme_points, (0.0,)),
            named(r"^x: expected shape \(n,\), n >= 2", plotting.chord_deviation, np.array([1.0]), np.array([1.0])),
            named(r"^x: expected shape", plotting.chord_deviation, np.array([]), np.array([])),
            named(
                r"^y: expected shape \(3,\) like x, got \(4,\)",
                plotting.chord_deviation,
                np.arange(3.0),
                np.arange(4.0),
            ),
        ],
        "P-144": lambda: [
            named(r"^points = .*: must be finite", ANGLES_BELOW, np.array([[math.nan, 0.0, 0.0]])),
            named(r"^vertex = .*: must be finite", FIG11.angles, (math.nan, 0.0, 0.0)),
            named(r"^vertex = .*: must be finite", FIG11.extreme_points, (0.0, math.inf, 0.0)),
            named(r"^y = .*: must be finite", plotting.chord_deviation, np.arange(3.0), np.array([0.0, math.nan, 1.0])),
        ],
        "P-145": lambda: [
            named(r"^points: expected real numbers, got dtype complex128", ANGLES_BELOW, np.zeros((2, 3), complex)),
            named(r"^points: expected real numbers, got dtype <U3", ANGLES_BELOW, "abc"),
            named(r"^vertex: expected real numbers", FIG11.extreme_points, "x"),
            named(r"^x: expected real numbers", plotting.chord_deviation, ["a", "b"], [1.0, 2.0]),
        ],
        "P-147": lambda: [
            call(plotting.save_figures, A_FILE, stems=["fig08_steer"]),
            call(plotting.save_sweep, A_FILE, n=5, dpi=10),
            call(reproduce.write_tables, reproduce.range_table(M), Path(A_FILE)),
        ],
        "P-167": lambda: not_integers("P-167", "n", bad=(*NOT_INTEGER, 5.5, math.nan, math.inf, None)),
        "P-169": lambda: integers("P-169", "n"),
        "P-170": lambda: not_integers("P-170", "n", bad=(*NOT_INTEGER, None)),
        "P-142": lambda: (
            [named(r"^m: expected an asmkin\.Mechanism or None, got str", f, "m") for f in entry_points("P-142")[:4]]
            + [named(r"^m: expected", plotting.save_figures, tempfile.mkdtemp(), "m", stems=["fig08_steer"])]
            + [
                named(
                    r"^m: expected an asmkin\.Mechanism or None, got str", plotting.save_sweep, tempfile.mkdtemp(), "m"
                )
            ]
        ),
        "P-162": lambda: [
            call(plotting.chord_deviation, np.zeros(3), np.arange(3.0)),
            call(plotting.chord_deviation, [1.0, 2.0, 1.0], [0.0, 1.0, 2.0]),
        ],
        "P-146": lambda: [
            named(r"^unknown figure\(s\) \['fig99'\]", plotting.save_figures, tempfile.mkdtemp(), stems=["fig99"])
        ],
        "P-148": lambda: [
            named(r"^path: expected a VehiclePath", asmkin.plot_path, "x"),
            named(r"^rise: expected a NoseRise", asmkin.plot_nose_rise, 1),
            named(r"^path: expected a VehiclePath", asmkin.plot_path, tuple(M.articulated_path(T5, PHI5))),
        ],
        "P-149": lambda: [call(reproduce.range_table, "m"), call(reproduce.range_table, None)],
        "P-163": lambda: [call(reproduce.format_markdown, [])],
        "P-153": lambda: [call(run_cli, "nope"), call(run_cli), call(run_cli, "reproduce", "--figures")],
    }
)


# ---- the user's own design: targets and the paper's values in the drawings, the design file ---------


def drawn(row_id, pattern="", **bad):
    """A call of each entry point of the row (the drawings of the targets) with the keyword arguments `bad`,
    whose message must match `pattern`."""
    out = []
    for f in entry_points(row_id):
        if f is plotting.save_figures:
            out.append(named(pattern, f, tempfile.mkdtemp(), M, stems=["fig08_steer"], **bad))
        elif f.__qualname__ == "ToleranceResult.plot":
            out.append(named(pattern, MC.plot, bins=2, **bad))
        else:
            out.append(named(pattern, f, M, n=5, **bad))
    return out


register(
    {
        "P-330": lambda: [
            *drawn(
                "P-330",
                r"^targets: unknown joint 'front_pich' \(did you mean 'front_pitch'\?\); the joints are steer, rear_pitch, front_pitch$",
                targets={"front_pich": (-0.5, 0.5)},
            ),
            *drawn("P-330", r"\(did you mean 'steer'\?\)", targets={"stear": 0.4}),
        ],
        "P-331": lambda: [
            c
            for bad in (
                {"rear_pitch": (0.1, 0.3)},
                {"front_pitch": (-0.3, -0.1)},
                {"front_pitch": (-2.0, 1.5)},
                {"rear_pitch": (math.nan, 0.3)},
                {"steer": 0.0},
                {"steer": 1.6},
            )
            for c in drawn("P-331", targets=bad)
        ],
        "P-332": lambda: [
            c
            for bad in ([(-0.4, 0.4)], "steer", 0.4, {"rear_pitch": 0.3}, {"front_pitch": (-0.4, 0.0, 0.4)})
            for c in drawn("P-332", targets=bad)
        ],
        "P-333": lambda: [c for bad in ("yes", 1, 0.0) for c in drawn("P-333", paper=bad)],
    }
)


@case("P-334")
def _():
    reference = Mechanism.reference()
    anew = Mechanism(*(getattr(reference, f) for f in ("chain", "steer", "rear_pitch", "front_pitch", "cylinder")))
    anew = anew.replace(roll_limits=reference.roll_limits)
    other = reference.replace(chain=reference.chain.replace(l4=0.8))
    assert anew is not reference and other.joint_ranges() == reference.joint_ranges()
    for f in entry_points("P-334"):
        if f is plotting.save_figures:
            continue  # its SVGs: test_plotting.test_save_figures_passes_targets_and_the_paper_choice
        for m, shown in ((anew, True), (other, False)):
            if f.__qualname__ != "ToleranceResult.plot":
                fig = f(m, n=5)
                texts = [t.get_text() for t in fig.axes[0].texts] + [
                    t.get_text() for t in fig.axes[0].get_legend().get_texts()
                ]
            else:
                fig = design.monte_carlo_ranges(m, 1e-4, samples=4, seed=1).plot(bins=2)
                texts = [t.get_text() for ax in fig.axes for t in ax.get_legend().get_texts()]
            assert any("paper" in t for t in texts) is shown, (f, m, texts)


REF_DESIGN = design_file.to_dict(Mechanism.reference())


def designs(row_id, pattern, change):
    """A call of each reading entry point of the row with the reference design's file changed by `change` (a
    function of the dict): from_dict and from_json of it, and load of it written as .json."""
    d = {k: dict(v) if isinstance(v, dict) else v for k, v in REF_DESIGN.items()}
    change(d)
    text = json.dumps(d)
    path = Path(tempfile.mkdtemp()) / "design.json"
    path.write_text(text)
    calls = {
        "from_dict": lambda: named(pattern, design_file.from_dict, json.loads(text)),
        "from_json": lambda: named(pattern, design_file.from_json, text),
        "load": lambda: named(pattern, design_file.load, path),
    }
    return [calls[f.__name__]() for f in entry_points(row_id)]


register(
    {
        "P-335": lambda: [
            *designs("P-335", r"steeer: unknown key \(did you mean 'steer'\?\)", lambda d: d.update(steeer={})),
            *designs("P-335", r"steer\.abb: unknown key \(did you mean 'ab'\?\)", lambda d: d["steer"].update(abb=0.1)),
            *designs(
                "P-335",
                r"cylinder\.bore: unknown key \(did you mean 'bore_diameter'\?\)",
                lambda d: d["cylinder"].update(bore=0.04),
            ),
        ],
        "P-336": lambda: [
            *designs("P-336", r"cylinder: missing", lambda d: d.pop("cylinder")),
            *designs(
                "P-336", r"steer\.gf: missing; SteerGeometry needs ab, cd, ge, gf", lambda d: d["steer"].pop("gf")
            ),
        ],
        "P-337": lambda: [
            *designs("P-337", r"chain: expected a table", lambda d: d.update(chain=[0.75, 0.2, 0.25, 0.75])),
            *(
                c
                for bad in ("0.127", True, None)
                for c in designs("P-337", r"steer\.ab: expected a number", lambda d, b=bad: d["steer"].update(ab=b))
            ),
            named(r"^design: expected a table", design_file.from_dict, [1]),
            named(r"^design: expected a table", design_file.from_json, "[1]"),
        ],
        "P-338": lambda: [
            *designs("P-338", r"steer: SteerGeometry\.ab = -0\.1", lambda d: d["steer"].update(ab=-0.1)),
            *designs(
                "P-338",
                r"cylinder: CylinderSpec\.rod_diameter = 0\.05",
                lambda d: d["cylinder"].update(bore_diameter=0.04, rod_diameter=0.05),
            ),
            *designs("P-338", r"strictly inside the stroke", lambda d: d["cylinder"].update(retracted_length=0.3)),
        ],
        "P-339": lambda: designs("P-339", r"'asmkin\.Mechanism/2'", lambda d: d.update(format="asmkin.Mechanism/2")),
        "P-340": lambda: [
            named(r"Expecting value: line 1 column 11", design_file.from_json, '{"chain": '),
            named(r"d\.json: Expecting", design_file.load, written("d.json", '{"chain": ')),
            named(r"d\.toml: Invalid value \(at line 2", design_file.load, written("d.toml", "[chain]\nl1 = \n")),
        ],
        "P-341": lambda: [named(r"got suffix '\.yaml'$", design_file.load, written("d.yaml", "{}"))],
        "P-342": lambda: [call(design_file.load, Path(tempfile.mkdtemp()) / "none.json")],
        "P-343": lambda: [call(f, bad) for f in entry_points("P-343") for bad in ({}, None)],
        "P-344": lambda: [call(design_file.from_json, bad) for bad in ({}, Path("d.json"))],
        "P-346": lambda: [call(reproduce.range_table, M, paper=bad) for bad in ("yes", 1)],
        "P-347": lambda: [
            named(
                r"^rate: expected shape \(3, 3, 12\), got \(3, 2, 12\)$",
                design.Contributions,
                np.zeros((3, 2, 12)),
                np.zeros(12),
                np.zeros((3, 3)),
            ),
            named(
                r"^sigma: expected shape \(12,\), got \(\)$",
                design.Contributions,
                np.zeros((3, 3, 12)),
                0.1,
                np.zeros((3, 3)),
            ),
            named(
                r"^sampled_std: expected shape \(3, 3\)",
                design.Contributions,
                np.zeros((3, 3, 12)),
                np.zeros(12),
                np.zeros(3),
            ),
        ],
        "P-348": lambda: [
            named(r"joint 'roll': must be one of steer", MC.contributions().ranking, "roll", "lo"),
            named(r"quantity 'mid': must be one of lo, hi, width", MC.contributions().ranking, "steer", "mid"),
        ],
    }
)


def written(name, text):
    """A new file `name` holding `text`, in a directory of its own."""
    path = Path(tempfile.mkdtemp()) / name
    path.write_text(text)
    return path


@case("P-345")
def _():
    d = Path(tempfile.mkdtemp())
    (d / "bad.json").write_text(json.dumps({**REF_DESIGN, "steer": {**REF_DESIGN["steer"], "abb": 0.1}}))
    for name, reason in (
        ("none.json", "No such file or directory"),
        ("bad.json", "steer.abb: unknown key (did you mean 'ab'?)"),
        ("bad.yaml", "expected a .json or .toml file"),
    ):
        status, out, err = run_cli("reproduce", "--design", str(d / name), "--out", str(d / "out"))
        assert status == 2 and out == "" and err.count("\n") == 1, (status, out, err)
        assert err.startswith(f"asmkin reproduce: --design {d / name}: ") and reason in err, err
        assert not (d / "out").exists()


# ---- pins and the drawings of the mechanism -------------------------------------------------------

PINS_CALLS = {  # each entry point with valid arguments, its angle given as `angle` (the steer's φ)
    "linkage_pins": lambda angle=0.1, m=M: asmkin.linkage_pins(m, Cylinder.steer_right, angle),
    "mechanism_pins": lambda angle=0.1, m=M: asmkin.mechanism_pins(m, phi=angle),
    "stroke_margins": lambda angle=0.1, m=M: asmkin.stroke_margins(m, 0.0, angle, 0.0),
    "plotting.draw_mechanism": lambda angle=0.1, m=M: plotting.draw_mechanism(m, phi=angle),
    "plotting.draw_linkage": lambda angle=0.1, m=M: plotting.draw_linkage(m, Cylinder.steer_right, angle),
    "plotting.animate_mechanism": lambda angle=0.1, m=M: plotting.animate_mechanism(m, [[0.0, angle, 0.0, 0.0]]),
}


def pins_calls(row_id, *args, **kwargs):
    """The row's entry points that PINS_CALLS holds, called with `args`."""
    names = re.findall(r"`([^`]+)`", ROWS[row_id][0])
    return [named("", PINS_CALLS[name], *args, **kwargs) for name in names if name in PINS_CALLS]


@case("P-207")
def _():
    m = M
    hi = m.joint_ranges().steer.hi + 0.05
    pins = asmkin.linkage_pins(m, Cylinder.steer_right, hi, limits="ignore")
    length = m.cylinder_lengths(0.0, hi, 0.0, limits="ignore").steer_right
    assert np.linalg.norm(pins.ends[1] - pins.ends[0]) == pytest.approx(length, rel=1e-12)
    p = asmkin.mechanism_pins(m, phi=hi, limits="ignore")
    assert np.linalg.norm(p.steer_right[1] - p.steer_right[0]) == pytest.approx(length, rel=1e-12)
    margins = asmkin.stroke_margins(m, 0.0, hi, 0.0, limits="ignore")
    assert min(margins.steer_right, margins.steer_left) < 0


register(
    {
        "P-200": lambda: (
            [
                *pins_calls("P-200", m="m"),
                named(r"^m: expected an asmkin\.Mechanism, got NoneType", asmkin.sweep_path, None),
                named(r"^m: expected an asmkin\.Mechanism, got str", asmkin.sweep_path, "m"),
            ]
        ),
        "P-201": lambda: (
            [
                named(r"^cylinder: expected an asmkin\.Cylinder or its name, got NoneType", f, M, None)
                for f in (asmkin.linkage_pins, plotting.draw_linkage)
            ]
            + [named(r"got int", asmkin.linkage_pins, M, 0)]
        ),
        "P-202": lambda: [
            named(r"got q and phi$", asmkin.mechanism_pins, M, phi=0.0, q=[0, 0, 0, 0]),
            named(r"got q and theta_r, theta_f$", plotting.draw_mechanism, M, 0.1, theta_f=0.0, q=[0, 0, 0, 0]),
        ],
        "P-203": lambda: [
            named(r"^q: expected shape \(\.\.\., 4\)", asmkin.mechanism_pins, M, q=np.zeros((2, 3))),
            named(r"^q: expected shape", asmkin.mechanism_pins, M, q=0.0),
            named(r"^q: expected shape \(4,\) or \(k, 4\)", plotting.draw_mechanism, M, q=np.zeros((2, 2, 4))),
            named(r"^q: expected shape", plotting.draw_mechanism, M, q=np.zeros((0, 4))),
            named(r"^q_path: expected shape \(N, 4\)", plotting.animate_mechanism, M, np.zeros(4)),
            named(r"^q_path: expected shape", plotting.animate_mechanism, M, np.zeros((0, 4))),
        ],
        "P-204": lambda: [
            named(r"^q: expected real numbers", asmkin.mechanism_pins, M, q=np.zeros(4, complex)),
            named(r"^q: expected real numbers", asmkin.mechanism_pins, M, q=np.zeros(4, bool)),
            named(r"^q: expected real numbers", plotting.draw_mechanism, M, q=["a", "b", "c", "d"]),
            named(r"^q_path: expected real numbers", plotting.animate_mechanism, M, np.zeros((1, 4), complex)),
        ],
        "P-205": lambda: (
            [
                named(rf"^(phi = {v}|q_path = .*{v}.*): must be finite", f, v)
                for v in NON_FINITE
                for f in PINS_CALLS.values()
            ]
            + [named(r"^theta_f = nan: must be finite", asmkin.mechanism_pins, M, q=[0.0, 0.0, 0.0, math.nan])]
        ),
        "P-206": lambda: (
            [named(r"^phi = 0\.6.*outside", f, 0.6) for f in PINS_CALLS.values()]
            + [
                named(r"^psi = .*outside", asmkin.mechanism_pins, M, psi=1.5),
                named(
                    r"^theta_r\[1\] = 0\.5: outside", plotting.draw_mechanism, M, q=[[0.0] * 4, [0.5, 0.0, 0.0, 0.0]]
                ),
            ]
        ),
        "P-208": lambda: [
            named(r"^phi: expected a scalar", plotting.draw_mechanism, M, phi=[0.1, 0.2]),
            named(r"^angle: expected a scalar", plotting.draw_linkage, M, Cylinder.rear_pitch, [0.1]),
        ],
        "P-209": lambda: [named(r"^alpha = ", plotting.draw_mechanism, M, alpha=v) for v in (-0.1, 1.5, "1")],
        "P-210": lambda: [
            named(r"^ax: expected 3-D axes", f, M, *args, ax=plotting.Figure().add_subplot())
            for f, args in ((plotting.draw_mechanism, ()), (plotting.animate_mechanism, (np.zeros((1, 4)),)))
        ],
        "P-211": lambda: (
            [named(rf"^n = {v}: must be an integer from 5 to 100000", asmkin.sweep_path, M, v) for v in (4, 0, 100_001)]
            + [
                named(rf"^interval = {v}: ", plotting.animate_mechanism, M, np.zeros((1, 4)), interval=v)
                for v in (0, 60_001)
            ]
            + [named(rf"^n = {v}: ", plotting.save_sweep, tempfile.mkdtemp(), M, n=v) for v in (4, 100_001)]
            + [
                named(
                    rf"^dpi = {v}: must be an integer from 10 to 1000",
                    plotting.save_sweep,
                    tempfile.mkdtemp(),
                    M,
                    dpi=v,
                )
                for v in (9, 1001)
            ]
        ),
        "P-212": lambda: (
            [named(r"^n: expected an integer", asmkin.sweep_path, M, v) for v in (5.0, True, "5")]
            + [named(r"^interval: expected an integer", plotting.animate_mechanism, M, np.zeros((1, 4)), interval=2.5)]
            + [
                named(rf"^{k}: expected an integer", plotting.save_sweep, tempfile.mkdtemp(), M, **{k: 8.0})
                for k in ("n", "dpi")
            ]
        ),
        "P-214": lambda: [
            named(r"^title: expected a str or None, got (int|bytes)$", plotting.draw_mechanism, M, title=t)
            for t in (1, b"x")
        ],
        "P-213": lambda: [
            named(rf"^view = {v!r}: ", f, M, *args, view=v)
            for f, args in (
                (plotting.draw_mechanism, ()),
                (plotting.animate_mechanism, (np.zeros((1, 4)),)),
                (widgets.explore, ()),
            )
            for v in ("Vehicle", None, 1)
        ],
    }
)


# ---- the Jupyter explorer ----------------------------------------------------------------------------


@case("P-223")
def _():
    ex = widgets.explore(M)
    ex.set(phi=5.0, theta_f=-5.0)
    hi, lo = M.joint_ranges().steer.hi, M.joint_ranges().front_pitch.lo
    assert ex.q == (0.0, hi, 0.0, lo)
    assert f"<td>{M.cylinder_lengths(0.0, hi, lo).steer_right * 1e3:.1f}</td>" in ex.table.value


register(
    {
        "P-220": lambda: [named(r"^m: expected an asmkin\.Mechanism, got str", widgets.explore, "reference")],
        "P-221": lambda: [
            named(rf"^mode = {v!r}: ", widgets.explore, M, mode=v) for v in ("float", Mode.lock, Mode.float)
        ],
        # str() of a KeyError is the repr of its message
        "P-222": lambda: [named(r"""^"'steer_right': """, widgets.explore(M).set, steer_right=0.18)],
    }
)

# ---- immutable values, Mechanism(...), design sweeps -----------------------------------------------

MOTION = Articulation(MD, Mode.float).impose(theta_r=3.0, phi=0.1)  # driven past its range: one JointStop
# A value of each result class the library makes, and the fields it reads back.
RESULT_FIELDS = [  # (value, fields): a list, as the results holding arrays are not hashable
    (M.joint_ranges().steer, ("lo", "hi", "lo_limit", "hi_limit")),
    (M.joint_ranges(), ("steer", "rear_pitch", "front_pitch")),
    (MOTION.stops[0], ("joint", "end", "requested", "reached", "limit")),
    (MOTION, ("joints", "cylinder_lengths", "stops", "oil_volumes")),
    (M.workspace_bounds(2, 2, 2), ("min", "max", "count")),
    (M.workspace_voxels(0.05, 2, 2, 2), ("resolution", "origin", "shape", "bounds")),
    (M.workspace(2, 2, 2), ("points", "joints", "poses", "shape", "axes")),
    (design.range_sensitivity(M), ("values", "ranges")),
    (design.monte_carlo_ranges(M, 1e-4, samples=4, seed=1), ("mechanism", "seed", "dimensions", "steer")),
    (design.batch_ranges(design.pin_dimensions(M)[None], M), ("base", "dimensions", "steer", "front_pitch")),
]
SWEEP = np.stack([NOMINAL] * 2)


def owner(method):
    """The class of a bound method and the constructor's arguments, which are its fields."""
    cls = type(method.__self__)
    return cls, params(cls)


@case("P-278")
def _():
    # The paper gives no roll stops: omitted, they are the full turn RollLimits allows, and nothing else changes.
    p = parts()
    del p["roll_limits"]
    m = Mechanism(**p)
    assert m.roll_limits == RollLimits(-math.pi, math.pi)
    assert m == Mechanism(**parts(roll_limits=(-math.pi, math.pi))) and m.joint_ranges() == M.joint_ranges()


@case("P-282")
def _():
    # Row 1's rear pitch pin ab negative: the rear pitch has no range there; the other joints and row 0 are
    # those of one Mechanism each (the rear pitch pins of row 1 made nominal again give its other joints).
    dims = SWEEP.copy()
    dims[1, 4] = -0.01
    r = design.batch_ranges(dims, M, invalid="nan")
    assert r.valid.tolist() == [True, False]
    assert r.status[1].tolist() == [0, int(design.SampleStatus.nonpositive_dimension), 0]
    assert math.isnan(r.lo[1, 1]) and math.isnan(r.hi[1, 1]) and r.lo_limit[1, 1] == r.hi_limit[1, 1] == -1
    ranges = M.joint_ranges()
    assert (r.lo[0, 1], r.hi[1, 0], r.lo[1, 2]) == (ranges.rear_pitch.lo, ranges.steer.hi, ranges.front_pitch.lo)


register(
    {
        "P-270": lambda: [
            *(
                named(rf"^{cls.__name__} is immutable: use \w+ = \w+\.replace\({f}=", setattr, INSTANCES[cls], f, v)
                for cls in (getattr(asmkin, n) for n in re.findall(r"`(\w+)`", ROWS["P-270"][0]))
                for f in params(cls)
                for v in (getattr(INSTANCES[cls], f),)
            ),
            named(r"m = m\.replace\(steer=m\.steer\.replace\(ab=0\.2\)\)$", setattr, M.steer, "ab", 0.2),
        ],
        "P-271": lambda: [
            named(rf"^Mechanism is immutable: use m = m\.replace\({f}=", setattr, M, f, getattr(M, f))
            for f in params(Mechanism)
        ],
        "P-272": lambda: [
            named(rf"^{type(x).__name__} is immutable", setattr, x, f, getattr(x, f))
            for x, fields in RESULT_FIELDS
            for f in fields
        ],
        "P-273": lambda: [
            named(rf"^{owner(f)[0].__name__}\.replace\(\) got .*the fields are {', '.join(owner(f)[1])}$", f, nope=1)
            for f in entry_points("P-273")
        ],
        "P-274": lambda: [
            named(rf"^{owner(f)[0].__name__}\.replace: {p}: expected .*, got str$", f, **{p: "x"})
            for f in entry_points("P-274")
            for p in owner(f)[1]
        ],
        "P-275": lambda: [
            named(
                rf"^Mechanism: missing argument '{k}' \(a ", Mechanism, **{n: v for n, v in parts().items() if n != k}
            )
            for k in params(Mechanism)[:5]
        ],
        "P-276": lambda: [
            *(
                named(rf"^{k}: expected a \w+, got {type(v).__name__}$", Mechanism, **parts(**{k: v}))
                for k in params(Mechanism)[:5]
                for v in ({"ab": 0.1}, 0.15, None)
            ),
            named(r"^steer: expected a SteerGeometry, got float$", Mechanism, *parts(steer=0.1).values()),
        ],
        "P-277": lambda: [
            named(
                r"^Mechanism: unexpected argument 'stear' \(did you mean 'steer'\?\); the arguments", Mechanism, stear=1
            ),
            named(
                r"^Mechanism: unexpected argument 'roll' \(did you mean 'roll_limits'\?\); the arguments are chain, ",
                Mechanism,
                **parts(),
                roll=1,
            ),
            named(r"^Mechanism: argument 'chain' given twice", Mechanism, M.chain, **parts()),
            named(r"^Mechanism: takes at most 6 arguments", Mechanism, *parts().values(), None),
        ],
        "P-279": lambda: [
            named(r"^dimensions: expected shape \(N, 12\).*; got shape \(", design.batch_ranges, d, M)
            for d in (SWEEP[:, :11], np.zeros((0, 12)), NOMINAL)
        ],
        "P-280": lambda: [
            named(rf"^dimensions\[1, 3\] = {v}: must be finite$", design.batch_ranges, d, M, invalid=invalid)
            for v in NON_FINITE
            for d in (np.where(np.arange(24).reshape(2, 12) == 15, v, SWEEP),)
            for invalid in ("raise", "nan")
        ],
        "P-281": lambda: [
            named(
                r"^dimensions\[1\]: .*RearPitchGeometry\.ab = -0\.01: must be positive",
                design.batch_ranges,
                np.where(np.arange(24).reshape(2, 12) == 16, -0.01, SWEEP),
                M,
            ),
            # the front pitch pin ab 5 cm longer: |CD(0)| = hypot(0.21, 0.12 - 0.06) = 0.218 m > 0.203 m, extended
            named(
                r"^dimensions\[1\]: .*stroke",
                design.batch_ranges,
                np.where(np.arange(24).reshape(2, 12) == 21, NOMINAL[9] + 0.05, SWEEP),
                M,
            ),
        ],
        "P-283": lambda: [
            named(rf"^invalid = '{v}': must be 'raise' or 'nan'$", design.batch_ranges, SWEEP, M, invalid=v)
            for v in ("skip", "NaN")
        ],
        "P-284": lambda: [
            *(
                named(r"^invalid: expected 'raise' or 'nan', got ", design.batch_ranges, SWEEP, M, invalid=v)
                for v in (None, 1)
            ),
            *(
                named(rf"^base: expected a Mechanism, got {type(b).__name__}$", design.batch_ranges, SWEEP, b)
                for b in ("m", M.steer)
            ),
            *(named(r"^threads: expected an integer", design.batch_ranges, SWEEP, M, threads=t) for t in NOT_INTEGER),
        ],
        "P-285": lambda: [
            named(rf"^threads = {t}: must be an integer from 1 to 1024$", design.batch_ranges, SWEEP, M, threads=t)
            for t in integer_range(1, 1024)
        ],
        "P-286": lambda: [
            named(r"^parts: expected at least one BatchRanges, got none$", design.BatchRanges.concatenate, []),
            named(
                r"^parts: the chunks have different bases$",
                design.BatchRanges.concatenate,
                [design.batch_ranges(SWEEP, M), design.batch_ranges(SWEEP, M.replace(roll_limits=(-0.1, 0.1)))],
            ),
        ],
        "P-287": lambda: [named(r"joint 'roll': must be one of steer", design.batch_ranges(SWEEP, M).joint, "roll")],
    }
)

# ---- the tests -------------------------------------------------------------------------------------


def exception_type(name):
    """The exception a row names: of asmkin, asmkin.design or the builtins."""
    t = next((getattr(m, name) for m in (asmkin, design, builtins) if hasattr(m, name)), None)
    assert isinstance(t, type) and issubclass(t, BaseException), f"unknown exception type {name}"
    return t


def test_every_row_has_a_case_and_every_case_a_row():
    assert ROWS, "docs/errors.md: no Python rows"
    assert sorted(set(ROWS) - set(CASES)) == [], "rows without a case"
    assert sorted(set(CASES) - set(ROWS)) == [], "cases without a row"
    edges = re.findall(r"^\| N-\d+ \|", TABLE.read_text(encoding="utf-8"), re.MULTILINE)
    print(f"docs/errors.md: {len(ROWS)} Python rows run, {len(CASES)} cases; {len(edges)} numerical-edge rows")


@pytest.mark.parametrize("row_id", sorted(ROWS, key=lambda r: int(r[2:])))
def test_row(row_id):
    _entry, _bad, outcome = ROWS[row_id]
    assert row_id in CASES, f"{row_id} has no case in {Path(__file__).name}"
    raises = RAISES.match(outcome)
    if raises:
        kind, fragment = exception_type(raises.group(1)), raises.group(2)
        calls = CASES[row_id]()
        assert calls, f"{row_id}: the case makes no call"
        for c in calls:
            with pytest.raises(kind) as info:
                c()
            assert fragment in str(info.value), (
                f"{row_id} {getattr(c, 'label', c)}: {fragment!r} not in {str(info.value)!r}"
            )
    else:
        assert outcome.startswith("converted: "), (
            f"{row_id}: outcome must be 'raises <Type>: \"...\"' or 'converted: ...'"
        )
        assert CASES[row_id]() is None, f"{row_id}: a converted case asserts, it returns nothing"


# ---- completeness ----------------------------------------------------------------------------------

# Public names that take no input a caller could get wrong, so no row is needed: the no-argument
# factories and queries, the read-only fields of results, operators and representations.
NO_INPUT = {
    "Mechanism.reference",
    "Mechanism.pin_layout",
    "Mechanism.joint_ranges",
    "Mechanism.min_turning_radius",
    "CylinderSpec.paper",
    "CylinderSpec.has_areas",
    "CylinderLinkage.branch",
    "CylinderLinkage.max_length_angle",
    "CylinderLinkage.min_length_angle",
    "CylinderLinkage.min_length",
    "CylinderLinkage.max_length",
    "CylinderLinkage.neutral_length",
    "CylinderLinkage.direction",
    "SteerGeometry.right_linkage",
    "SteerGeometry.left_linkage",
    "RearPitchGeometry.linkage",
    "FrontPitchGeometry.linkage",
    "WorkspaceVoxels.occupancy",
    "WorkspaceVoxels.centers",
    "Workspace.__len__",
    "design.Synthesis.table",
    "design.RangeSensitivity.table",
    "design.RangeSamples.status_counts",
    "design.ToleranceResult.linear_std",
    "design.ToleranceResult.summary",
    "design.ToleranceResult.contributions",
    "design.Contributions.table",
    "plotting.Fig08Data.difference",
    "plotting.PitchCurve.slope_variation",
    "plotting.PitchCurve.nonlinearity",
    "reproduce.figures_available",
    "widgets.Explorer.update",
    # No argument; its one error, a malformed ASMKIN_NUM_THREADS, is read once a process: test_num_threads.py.
    "get_num_threads",
}
# Read-only properties that raise for some values of their object (rows P-17), named in the table.
RAISING_PROPERTIES = {"CylinderSpec.piston_area", "CylinderSpec.annulus_area"}
# Result containers: built by the library from validated values (named tuples, result classes and
# exceptions); their constructors are not entry points for user input.
RESULTS = {
    "ActuatedAngles",
    "CylinderPins",
    "PinLayout",
    "CylinderLengths",
    "IKJoints",
    "IKSolution",
    "MinTurningRadius",
    "NoseRise",
    "TurningRadius",
    "VehiclePath",
    "OilVolume",
    "OilVolumes",
    "JointRanges",
    "JointRange",
    "JointStop",
    "MotionResult",
    "WorkspaceBounds",
    "WorkspaceVoxels",
    "Workspace",
    "UnreachableError",
    "ModeError",
    "WorkspaceTooLargeError",
    "WorkspaceCancelled",
    "AsmkinUnitWarning",
    "CylinderValues",
    "CylinderMotion",
    "CylinderFlows",
    "design.LinkageDesign",
    "design.Synthesis",
    "design.RangeSamples",
    "design.Contribution",
    "design.ToleranceResult",
    "design.BatchRanges",
    "design.DesignInfeasibleError",
    "plotting.Fig08Data",
    "plotting.Fig11Data",
    "plotting.PitchCurve",
    "SteerPins",
    "RearPitchPins",
    "FrontPitchPins",
    "MechanismPins",
    "reproduce.PaperRange",
    "transmission_plot.TransmissionCurve",
    "transmission_plot.TransmissionData",
    "widgets.Explorer",  # made by widgets.explore
}


def _public_members(cls):
    """The methods (and an own __getitem__) and settable properties a class defines."""
    names = []
    for name, value in vars(cls).items():
        if name.startswith("_") and name != "__getitem__":
            continue
        if isinstance(value, property):
            if value.fset is not None:
                names.append(name)
        elif callable(value) or isinstance(value, (staticmethod, classmethod)):
            names.append(name)
    return names


def _api(module, prefix, names):
    out = set()
    for name in names:
        value = getattr(module, name)
        qual = prefix + name
        if inspect.ismodule(value):
            continue
        if isinstance(value, type):
            enum = hasattr(value, "__members__") and not issubclass(value, BaseException)
            if enum:
                continue  # enums: their values are checked where an entry point takes one (P-29)
            if qual not in RESULTS:
                out.add(qual)
            out |= {f"{qual}.{member}" for member in _public_members(value)}
        elif callable(value):
            out.add(qual)
    return out


def public_api():
    api = _api(asmkin, "", [n for n in asmkin.__all__ if n not in ("design", "paper", "__version__")])
    api |= _api(design, "design.", [n for n in design.__all__ if callable(getattr(design, n))])
    api |= _api(design_file, "design_file.", design_file.__all__)
    api |= _api(asmkin.workspace, "", ["Workspace"])
    data = (
        "fig08_data",
        "fig09_data",
        "fig10_data",
        "fig11_data",
        "angles_below_horizontal",
        "chord_deviation",
        "save_figures",
        "save_sweep",
        "fig08_steer",
        "fig09_rear_pitch",
        "fig10_front_pitch",
        "draw_mechanism",
        "draw_linkage",
        "animate_mechanism",
        "Fig08Data",
        "Fig11Data",
        "PitchCurve",
    )
    api |= _api(plotting, "plotting.", data)
    api |= _api(transmission_plot, "transmission_plot.", transmission_plot.__all__)
    api |= _api(widgets, "widgets.", widgets.__all__)
    api |= _api(reproduce, "reproduce.", ["range_table", "format_markdown", "write_tables", "figures_available"])
    for ns in ("printed", "corrected"):
        api |= {f"paper.{ns}.{n}" for n in dir(getattr(paper, ns)) if n.startswith("eq")}
    api.add("asmkin reproduce")
    return api - NO_INPUT


def test_every_public_entry_point_has_a_row():
    covered = set()
    for entry, _, _ in ROWS.values():
        covered |= set(re.findall(r"`([^`]+)`", entry))
    missing = sorted(public_api() - covered)
    assert missing == [], f"public entry points without a row in docs/errors.md: {missing}"
    # The results appear where assigning their fields is refused (P-272).
    unknown = sorted(covered - public_api() - NO_INPUT - RAISING_PROPERTIES - RESULTS)
    assert unknown == [], f"entry points in docs/errors.md that are not public API names: {unknown}"


@case("P-349")
def _():
    # Each field above 10 m, at construction and through replace: accepted as given, one warning naming it.
    mm = {
        ChainLengths: ("l3", M.chain),
        SteerGeometry: ("ab", M.steer),
        RearPitchGeometry: ("de", M.rear_pitch),
        FrontPitchGeometry: ("bc", M.front_pitch),
        CylinderSpec: ("retracted_length", CylinderSpec(0.2, 0.08)),
    }
    for cls, (field, value) in mm.items():
        fields = {n: getattr(value, n) for n in params(cls)}
        big = 1000 * fields[field]
        for make in (lambda: cls(**{**fields, field: big}), lambda: value.replace(**{field: big})):
            with pytest.warns(asmkin.AsmkinUnitWarning) as record:
                made = make()
            assert getattr(made, field) == big
            (w,) = record
            assert str(w.message) == (
                f"{cls.__name__}.{field} = {repr(big).removesuffix('.0')} m is more than 10 m; asmkin uses metres: did you pass mm?"
            )
            assert w.filename == __file__  # the caller's line
    assert issubclass(asmkin.AsmkinUnitWarning, UserWarning)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert CylinderSpec(10.0, 10.0).retracted_length == 10.0  # 10 m itself is not suspect
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", category=asmkin.AsmkinUnitWarning)
        assert CylinderSpec(200, 80).stroke == 80


register(
    {
        "P-350": lambda: [
            call(CylinderSpec, 0.2, 0.08, 40, 20),
            call(CylinderSpec, 0.2, 0.08, 0.2, 0.02),
            call(CylinderSpec, 0.2, 0.08, 0.04, 20),
            call(CylinderSpec(0.2, 0.08, 0.04, 0.02).replace, bore_diameter=40, rod_diameter=20),
        ],
        "P-351": lambda: [
            named(r"^phi = 30: outside the steer range \[", M.forward, 0.0, 30.0, 0.0, 0.0),
            named(r"^theta_f = -30: outside the front pitch range", M.cylinder_lengths, 0.0, 0.0, -30.0),
            named(r"^phi = 25: outside the steer range", M.turning_radius, 25.0),
            call(asmkin.cylinder_speed, M, Cylinder.rear_pitch, 20.0, 0.1),
            call(Articulation(M, Mode.active).command, theta_r=20.0),
            named(r"^theta_r = 15: outside the rear pitch range", M.orientation_ik, yaw=0.1, theta_r=15.0),
        ],
    }
)


def test_an_angle_less_than_pi_outside_its_range_has_no_degrees_hint():
    # The hint only past π beyond the range: no radian value near a joint lies there.
    hi = M.joint_ranges().steer.hi
    for phi, hint in ((0.9, False), (hi + math.pi * 0.999, False), (hi + math.pi * 1.001, True), (-30.0, True)):
        with pytest.raises(ValueError) as info:
            M.forward(0.0, phi, 0.0, 0.0)
        assert ("(degrees? use numpy.radians)" in str(info.value)) is hint, str(info.value)


@case("P-352")
def _():
    # Every parameter declared Cylinder, Joint or Mode, of every entry point bound from C++, given an enum name:
    # the same result as the enum value. And the enums' own constructor.
    checked = 0
    for name in sorted(public_api() - {"asmkin reproduce"}):
        f = resolve(name)
        if type(getattr(f, "__func__", f)).__name__ not in ("builtin_function_or_method", "pybind11_type"):
            continue
        args = good(f)
        for p, (declared, _) in signature(f).items():
            if declared in NAMED_ENUMS and isinstance(args.get(p), NAMED_ENUMS[declared]):
                by_name = {**args, p: args[p].name}
                result, expected = f(**by_name), f(**args)
                assert type(result) is type(expected), name
                if isinstance(expected, (float, np.ndarray, tuple)):
                    np.testing.assert_equal(result, expected)
                checked += 1
    assert checked >= 8, checked
    pins = asmkin.linkage_pins(M, "front_pitch", 0.1)
    np.testing.assert_equal(pins, asmkin.linkage_pins(M, Cylinder.front_pitch, 0.1))
    assert Cylinder("rear_pitch") == Cylinder.rear_pitch and Mode("active") == Mode.active  # not singletons
    assert Joint("steer") == Joint.steer and Cylinder(2) == Cylinder.rear_pitch
    a = Articulation(M, "float")
    a.mode = "active"
    assert a.mode == Mode.active


register(
    {
        "P-353": lambda: [
            named(
                r"^Cylinder 'rear_pich': not a Cylinder; the names are steer_right, steer_left, rear_pitch, "
                r"front_pitch \(did you mean 'rear_pitch'\?\)$",
                M.linkage,
                "rear_pich",
            ),
            named(r"^Mode 'activ': .* \(did you mean 'active'\?\)$", Articulation, M, "activ"),
            named(r"^Mode 'Float': .*\(did you mean 'float'\?\)$", setattr, Articulation(M), "mode", "Float"),
            named(r"^Joint 'yaw': not a Joint; the names are rear_pitch, steer, roll, front_pitch$", Joint, "yaw"),
            named(r"\(did you mean 'steer_left'", asmkin.cylinder_speed, M, "steer_lft", 0.0, 0.1),
            call(asmkin.pressure_torque, MD, "rear_pich", 0.0, 1e5),
            named(r"^Cylinder 'BC': .*$", asmkin.linkage_pins, M, "BC"),
        ],
    }
)


def _keyword_entry_points():
    """(name, function, its keywords) of every public entry point bound from C++ that takes no **kwargs."""
    out = []
    for name in sorted(public_api() - {"asmkin reproduce"}):
        f = resolve(name)
        if isinstance(f, property):
            continue  # set by assignment, which passes no keyword
        if type(getattr(f, "__func__", f)).__name__ not in ("builtin_function_or_method", "pybind11_type"):
            continue
        if f is Mechanism:
            continue  # its own message names the argument and the nearest one (P-277)
        doc = (f.__init__ if isinstance(f, type) else f).__doc__ or ""
        if "**kwargs" in doc.split("\n\n", 1)[0]:
            continue  # names a bad keyword itself (Mechanism, replace: P-34, P-273, P-277)
        # arg0, arg1: pybind11's names of unnamed (positional) parameters, which take no keyword
        out.append((name, f, [p for p in signature(f) if p.isidentifier() and not re.fullmatch(r"arg\d+", p)]))
    return out


@case("P-354")
def _():
    # Every entry point bound from C++, by introspection (a new one without the check fails here): a keyword no
    # overload takes is named, with its call; a near miss of each keyword gets that keyword suggested.
    out = []
    entry_points_ = _keyword_entry_points()
    assert len(entry_points_) > 100, len(entry_points_)
    for name, f, keywords in entry_points_:
        call_name = name.rpartition(".")[2] if not isinstance(f, type) else f.__name__
        out.append(named(rf"{re.escape(call_name)}\(\) got an unexpected keyword argument 'zz_nope'$", f, zz_nope=1))
        for k in keywords:
            typo = k[:-1] + k[-1].upper() if k[-1].islower() else k + "x"
            out.append(named(rf"got an unexpected keyword argument '{typo}' \(did you mean '{k}'\?\)$", f, **{typo: 0}))
    return [
        *out,
        named(
            r"^Mechanism\.cylinder_lengths\(\) got an unexpected keyword argument 'theta_F' \(did you mean 'theta_f'\?\)$",
            M.cylinder_lengths,
            theta_F=0.1,
        ),
        named(r"'check_limits' \(did you mean 'limits'\?\)$", M.forward, 0.0, 0.0, 0.0, 0.0, check_limits="nan"),
        named(r"^CylinderSpec\(\) got an unexpected keyword argument 'bore'", CylinderSpec, 0.15, 0.05, bore=0.04),
    ]


def test_the_suggestion_helper():
    # One helper for keywords, keys and names: equal but for case, else difflib's closest, else a unique prefix.
    f = asmkin._core._did_you_mean
    assert f("theta_F", ["theta_r", "phi", "theta_f"]) == " (did you mean 'theta_f'?)"
    assert f("front_pich", ["steer", "rear_pitch", "front_pitch"]) == " (did you mean 'front_pitch'?)"
    assert (
        f("bore", ["retracted_length", "stroke", "bore_diameter", "rod_diameter"]) == " (did you mean 'bore_diameter'?)"
    )
    assert f("xyz", ["theta_r", "phi"]) == "" and f(3, ["a"]) == "" and f("", ["a"]) == ""
    # A TypeError raised inside a call (not by pybind11's matching) is left as it is.
    with pytest.raises(TypeError, match=r"^limits: expected a str"):
        M.forward(0.0, 0.0, 0.0, 0.0, limits=1)


def _motion(m=M, n=4):
    return asmkin.cylinder_motion(m, np.linspace(0.0, 1.0, n), phi=lambda t: 0.1 * t)


register(
    {
        "P-355": lambda: [
            named(r"^t: expected shape \(n,\) with n >= 3", asmkin.cylinder_motion, M, 1.0),
            named(r"^t: expected shape", asmkin.cylinder_motion, M, [0.0, 1.0]),
            named(r"^t: expected shape", asmkin.cylinder_motion, M, np.zeros((3, 2))),
            named(r"^t: the times must be finite and strictly increasing", asmkin.cylinder_motion, M, [0.0, 2.0, 1.0]),
            named(r"^t: the times", asmkin.cylinder_motion, M, [0.0, math.nan, 1.0]),
        ],
        "P-356": lambda: [
            named(
                r"^phi: expected shape \(3,\) of t, got \(4,\)", asmkin.cylinder_motion, M, [0, 1, 2], phi=np.zeros(4)
            ),
            call(asmkin.cylinder_motion, M, [0, 1, 2], theta_f=lambda t: np.zeros(5)),
        ],
        "P-357": lambda: [
            named(r"^mechanism: expected an asmkin\.Mechanism", asmkin.cylinder_motion, "m", [0, 1, 2]),
            named(r"^t: expected real numbers", asmkin.cylinder_motion, M, np.zeros(3, complex)),
            named(r"^theta_r: expected real numbers", asmkin.cylinder_motion, M, [0, 1, 2], theta_r=["a", "b", "c"]),
            named(r"^mechanism: expected", asmkin.cylinder_flows, None, _motion()),
            named(r"^motion: expected an asmkin\.CylinderMotion", asmkin.cylinder_flows, MD, (1, 2)),
            named(r"^motion: expected", transmission_plot.plot_cylinder_motion, None),
            named(r"^flows: expected", transmission_plot.plot_cylinder_motion, _motion(), 1.0),
        ],
        "P-358": lambda: [call(asmkin.cylinder_flows, M, _motion())],
        "P-359": lambda: [
            named(r"^phi\[2\] = 3: outside the steer range", asmkin.cylinder_motion, M, [0, 1, 2, 3], phi=[0, 0, 3, 0])
        ],
    }
)
