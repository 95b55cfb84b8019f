"""asmkin.design_file: a Mechanism to JSON and back, and from TOML. The file's tables are checked against the
value types themselves (their pickled state, which lists every field in the constructor's order), and the
round trip against the reference design, a synthesised design and one with every optional field."""

import json
import math
import pickle
import sys
from pathlib import Path

import asmkin
import oracles
import pytest
from asmkin import ChainLengths, CylinderSpec, Mechanism, design_file

REFERENCE = Mechanism.reference()
WITH_DIAMETERS = REFERENCE.replace(cylinder=CylinderSpec(0.150, 0.053, 0.040, 0.020))


@pytest.fixture(scope="module")
def task():
    return oracles.task_synthesis().mechanism


#: The Mechanism's constructor arguments, in order (its docstring), whose values its pickled state holds.
MECHANISM_ARGS = ("chain", "steer", "rear_pitch", "front_pitch", "cylinder", "roll_limits")


def test_the_tables_are_the_constructor_arguments_and_fields():
    """Each table holds its type's fields in the order of the pickled state (that of the constructor), and a
    type built from the table by keyword is the value itself: no field is missing or misnamed."""
    d = design_file.to_dict(WITH_DIAMETERS)
    assert list(d) == ["format", *MECHANISM_ARGS]
    state = WITH_DIAMETERS.__getstate__()
    assert Mechanism(**dict(zip(MECHANISM_ARGS, state))) == WITH_DIAMETERS
    for name, value in zip(MECHANISM_ARGS, state):
        assert value == getattr(WITH_DIAMETERS, name)
        table = d[name]
        assert list(table.values()) == list(value.__getstate__()), name
        assert type(value)(**table) == value
    assert d["format"] == design_file.FORMAT == "asmkin.Mechanism/1"


def test_the_reference_design_as_json_by_hand():
    """The file of the reference design is its repr's numbers (docs/reference-design.md), written as JSON."""
    d = json.loads(design_file.to_json(REFERENCE))
    assert d == {
        "format": "asmkin.Mechanism/1",
        "chain": {"l1": 0.75, "l2": 0.2, "l3": 0.25, "l4": 0.75},
        "steer": {"ab": 0.127, "cd": 0.197, "ge": 0.159, "gf": 0.014},
        "rear_pitch": {"ab": 0.192, "af": 0.074, "bc": 0.02, "cd": 0.108, "de": 0.036},
        "front_pitch": {"ab": 0.056, "bc": 0.015, "ad": 0.184},
        "cylinder": {"retracted_length": 0.15, "stroke": 0.053},
        "roll_limits": {"lo": -0.5, "hi": 0.5},
    }


@pytest.mark.parametrize("which", ["reference", "diameters", "no roll stops", "task"])
def test_round_trip(which, task, tmp_path):
    m = {
        "reference": REFERENCE,
        "diameters": WITH_DIAMETERS,
        "no roll stops": Mechanism(*REFERENCE.__getstate__()[:5]),  # RollLimits(-pi, pi)
        "task": task,
    }[which]
    text = design_file.to_json(m)
    assert design_file.from_json(text) == m
    assert design_file.from_json(text.encode()) == m
    path = tmp_path / "design.json"
    assert design_file.to_json(m, path) == text and path.read_text() == text
    assert design_file.load(path) == m and design_file.load(str(path)) == m
    # bit for bit, not only equal: every float survives (Mechanism compares exactly, but say it)
    again = design_file.load(path)
    for a, b in zip(again.__getstate__(), m.__getstate__()):
        assert [x if x is None else x.hex() for x in a.__getstate__()] == [
            x if x is None else x.hex() for x in b.__getstate__()
        ]


def test_the_task_design_is_the_synthesised_one(task):
    assert task.cylinder == CylinderSpec(*oracles.TASK_CYLINDER)
    assert design_file.to_dict(task)["cylinder"] == {"retracted_length": 0.2, "stroke": 0.08}


def toml_of(d):
    """A TOML document of the tables of `d`, written by hand (Python has no TOML writer)."""
    lines = []
    for name, table in d.items():
        if isinstance(table, dict):
            lines += [f"[{name}]", *(f"{k} = {v!r}" for k, v in table.items()), ""]
    return "\n".join(lines)


@pytest.mark.skipif(sys.version_info < (3, 11), reason="tomllib is Python 3.11+")
def test_toml(tmp_path, task):
    for m in (REFERENCE, WITH_DIAMETERS, task):
        path = tmp_path / "design.toml"
        path.write_text(toml_of(design_file.to_dict(m)))
        assert design_file.load(path) == m
    path.write_text("[chain]\nl1 = \n")
    with pytest.raises(ValueError, match=r"design.toml: Invalid value \(at line 2"):
        design_file.load(path)


def test_optional_keys():
    d = design_file.to_dict(REFERENCE)
    del d["format"], d["roll_limits"]
    m = design_file.from_dict(d)
    assert m.roll_limits == asmkin.RollLimits(-math.pi, math.pi) and m.replace(roll_limits=(-0.5, 0.5)) == REFERENCE
    d["chain"]["l1"] = 1  # an integer is a number
    assert design_file.from_dict(d).chain == ChainLengths(1.0, 0.2, 0.25, 0.75)


@pytest.mark.parametrize(
    "change, error, match",
    [
        (
            lambda d: d["steer"].update(abb=0.1),
            ValueError,
            r"^steer\.abb: unknown key \(did you mean 'ab'\?\); the keys of steer are ab, cd, ge, gf$",
        ),
        (
            lambda d: d.update(front_pich={}),
            ValueError,
            r"^front_pich: unknown key \(did you mean 'front_pitch'\?\); the keys are format, chain",
        ),
        (
            lambda d: d["cylinder"].update(bore=0.04),
            ValueError,
            r"^cylinder\.bore: unknown key \(did you mean 'bore_diameter'\?\)",
        ),
        (
            lambda d: d["chain"].update(zz=1.0),
            ValueError,
            r"^chain\.zz: unknown key; the keys of chain are l1, l2, l3, l4$",
        ),
        (lambda d: d["steer"].pop("gf"), ValueError, r"^steer\.gf: missing; SteerGeometry needs ab, cd, ge, gf$"),
        (
            lambda d: d.pop("cylinder"),
            ValueError,
            r"^cylinder: missing; a design needs chain, steer, rear_pitch, front_pitch, cylinder$",
        ),
        (lambda d: d["steer"].update(ab="0.127"), TypeError, r"^steer\.ab: expected a number, got str '0\.127'$"),
        (lambda d: d["steer"].update(ab=True), TypeError, r"^steer\.ab: expected a number, got bool"),
        (lambda d: d["steer"].update(ab=None), TypeError, r"^steer\.ab: expected a number, got NoneType"),
        (
            lambda d: d.update(chain=[0.75, 0.2, 0.25, 0.75]),
            TypeError,
            r"^chain: expected a table of l1, l2, l3, l4 \(ChainLengths\), got list$",
        ),
        (
            lambda d: d["steer"].update(ab=-0.1),
            ValueError,
            r"^steer: SteerGeometry\.ab = -0\.1: must be positive and finite$",
        ),
        (
            lambda d: d["cylinder"].update(bore_diameter=0.04),
            ValueError,
            r"^cylinder: .*give both diameters or neither",
        ),
        (
            lambda d: d["cylinder"].update(retracted_length=0.3),
            ValueError,
            r"neutral length of steer_right = .* must lie strictly inside the stroke",
        ),
        (
            lambda d: d.update(format="asmkin.Mechanism/2"),
            ValueError,
            r"^format = 'asmkin\.Mechanism/2': expected 'asmkin\.Mechanism/1'",
        ),
    ],
)
def test_errors_name_the_key(change, error, match, tmp_path):
    d = design_file.to_dict(REFERENCE)
    change(d)
    with pytest.raises(error, match=match):
        design_file.from_dict(d)
    path = tmp_path / "d.json"
    path.write_text(json.dumps(d))
    with pytest.raises(error, match=str(path).replace(".", r"\.") + ": " + match.lstrip("^")):
        design_file.load(path)


def test_other_bad_documents(tmp_path):
    with pytest.raises(TypeError, match=r"^design: expected a table \(a JSON object\)"):
        design_file.from_json("[1, 2]")
    with pytest.raises(json.JSONDecodeError, match=r"line 1 column 11"):
        design_file.from_json('{"chain": ')
    with pytest.raises(TypeError, match=r"^text: expected the JSON text as a str \(to read a file: load\), got dict"):
        design_file.from_json({})
    with pytest.raises(TypeError, match=r"^mechanism: expected an asmkin\.Mechanism, got dict"):
        design_file.to_json({})
    path = tmp_path / "d.yaml"
    path.write_text("{}")
    with pytest.raises(ValueError, match=r"d\.yaml: expected a \.json or \.toml file, got suffix '\.yaml'$"):
        design_file.load(path)
    with pytest.raises(FileNotFoundError):
        design_file.load(tmp_path / "none.json")


def test_the_module_imports_only_core():
    """_core imports nothing above it; design_file sits on _core alone (its suggestion helper included)."""
    import ast

    tree = ast.parse(Path(design_file.__file__).read_text())
    relative = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.level == 1}
    assert relative == {"_core"}


def test_a_mechanism_still_pickles_as_before():
    # the file is another form, not a replacement: pickling is unchanged
    assert pickle.loads(pickle.dumps(REFERENCE)) == REFERENCE
