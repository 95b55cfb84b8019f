"""Every public Python name is documented; the batch calls say what shapes they take and in which units.

The public names are those of public_api.py's `public_api` (the names the site's Python API documents):
asmkin and its public submodules, what each exports, and the public members of each class. A NamedTuple field is documented by its `#:` comment, a module constant by the `#:` comment above
it; enum members are listed in their enum's docstring by pybind11.
"""

import ast
import re
from pathlib import Path

import asmkin
import pytest

ROOT = Path(__file__).resolve().parents[2]

import public_api as gen  # noqa: E402

API = gen.public_api()

# A shape: "(..., 3)", "(n,)", "(N, 12)", "(5, 4, 4)", "4×4", or the words that say it follows the input.
SHAPE = re.compile(r"\(\.\.\.|\((?:n|N|k|\d+),|\d+×\d+|shape|broadcast|elementwise", re.I)
# A unit in brackets: [m], [rad], [m²], [N·m], [m/rad], [Pa], [m³/s], [m^2] ...
UNIT = re.compile(r"\[[^\]]*\b(?:m|rad|N|Pa|s)(?:\b|[²³^/·])[^\]]*\]")


def _constant_comments(module) -> set:
    """Names assigned at the top level of `module` with a `#:` comment just above or on the line."""
    try:
        source = Path(module.__file__).read_text(encoding="utf-8").splitlines()
    except (OSError, TypeError):
        return set()
    names = set()
    for i, line in enumerate(source):
        m = re.match(r"^([A-Za-z]\w*)\s*(?::[^=]*)?=", line)
        if m and ("#:" in line or (i and source[i - 1].lstrip().startswith("#:"))):
            names.add(m.group(1))
    return names


def test_the_walk_covers_the_package():
    names = {item.qualname for item in API}
    # one of each kind, so that a broken walk cannot pass for a documented API
    for expected in (
        "asmkin.Mechanism.forward",
        "asmkin.Mechanism.chain",
        "asmkin.CylinderLengths.steer_left",
        "asmkin.design.synthesize",
        "asmkin.plotting.fig09_rear_pitch",
        "asmkin.Workspace.to_ply",
        "asmkin.paper.corrected.eq12_ad_squared",
        "asmkin.transmission_plot.transmission_data",
    ):
        assert expected in names
    assert len(API) > 400


@pytest.mark.parametrize(
    "item", [i for i in API if i.kind not in ("enum member", "attribute")], ids=lambda i: i.qualname
)
def test_every_public_name_has_a_docstring(item):
    assert item.doc.strip(), f"{item.qualname} ({item.kind}) has no docstring"


def test_every_module_constant_has_a_comment():
    missing = []
    for module in gen.public_modules():
        if not hasattr(module, "__file__") or not module.__file__.endswith(".py"):
            continue
        commented = _constant_comments(module)
        for item in API:
            owner, _, name = item.qualname.rpartition(".")
            if item.kind == "attribute" and owner == module.__name__ and getattr(module, name) is item.obj:
                defined_here = re.search(rf"^{name}\s*(?::[^=]*)?=", Path(module.__file__).read_text(), re.M)
                if defined_here and name not in commented:
                    missing.append(item.qualname)
    assert missing == []


def _batch_callables() -> set:
    """Functions and methods of the stub with a parameter typed exactly numpy.typing.ArrayLike (or that
    or None): the ones that take arrays and broadcast. Keyed as in the stub: "Mechanism.forward",
    "paper.corrected.eq14_lhs", "joint_torque"."""
    tree = ast.parse(Path(asmkin.__file__).with_name("_core.pyi").read_text(encoding="utf-8"))
    found = set()

    def walk(body, prefix):
        for node in body:
            if isinstance(node, ast.ClassDef):
                walk(node.body, prefix + node.name + ".")
            elif isinstance(node, ast.FunctionDef):
                args = node.args.args + node.args.kwonlyargs
                types = {ast.unparse(a.annotation) for a in args if a.annotation is not None}
                if types & {"numpy.typing.ArrayLike", "numpy.typing.ArrayLike | None"}:
                    found.add(prefix + node.name)

    walk(tree.body, "")
    return found


BATCH = _batch_callables()


def _batch_items():
    items = []
    for item in API:
        if item.kind not in ("function", "method"):
            continue
        parts = item.qualname.split(".")
        keys = {".".join(parts[-2:]), parts[-1], ".".join(parts[1:])}
        if item.kind == "function" and not item.qualname.startswith("asmkin.paper."):
            keys = {parts[-1]}
        if keys & BATCH:
            items.append(item)
    return items


def test_the_batch_calls_are_found():
    names = {i.qualname for i in _batch_items()}
    assert {
        "asmkin.Mechanism.forward",
        "asmkin.CylinderLinkage.length",
        "asmkin.joint_torque",
        "asmkin.paper.printed.eq14_lhs",
    } <= names
    assert len(names) >= 40


@pytest.mark.parametrize("item", _batch_items(), ids=lambda i: i.qualname)
def test_batch_calls_state_shapes_and_units(item):
    assert SHAPE.search(item.doc), f"{item.qualname}: the docstring names no shape: {item.doc[:200]!r}"
    assert UNIT.search(item.doc), f"{item.qualname}: the docstring names no unit: {item.doc[:200]!r}"


def test_the_patterns_reject_a_bare_docstring():
    assert not SHAPE.search("The length.") and not UNIT.search("The length.")
    assert SHAPE.search("float64 array (..., 4, 4)") and UNIT.search("angles [rad]") and UNIT.search("[m²]")
