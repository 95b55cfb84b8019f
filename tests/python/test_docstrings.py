"""Every public callable is documented in numpydoc, from its one source: the binding or the Python module.

For each public function, method and constructor of `asmkin._core`, and each public function of the package's
Python modules: a one-line summary, a Parameters section that lists exactly the parameters of the
signature (pybind11's signature line, `self` left out), each with a type, a Returns section unless it returns
None, and reStructuredText that docutils parses without a warning (the Sphinx build runs with -W). A class's
constructor is documented in the class docstring, as numpydoc has it. Fields, properties and enum values
keep a one-line docstring.
"""

import inspect
import io
import re
import types
import warnings

import asmkin
import asmkin._core as core
import docutils.core
import docutils.nodes
import docutils.parsers.rst.roles
import docutils.utils
import pytest
from numpydoc.docscrape import NumpyDocString

# The package's Python modules, other than the compiled one.
PYTHON_MODULES = (
    "asmkin.design",
    "asmkin.design_file",
    "asmkin.kinematics",
    "asmkin.modes",
    "asmkin.paper",
    "asmkin.pins",
    "asmkin.plotting",
    "asmkin.reproduce",
    "asmkin.transmission_plot",
    "asmkin.widgets",
    "asmkin.workspace",
    "asmkin.cli",
)

# A shape: "(..., 3)", "(n,)", "any shape", "broadcast" ...; a unit in brackets: [m], [rad], [m²], [N·m] ...
SHAPE = re.compile(r"\(\.\.\.|\((?:n|N|k|\d+),|shape|broadcast|elementwise", re.I)
UNIT = re.compile(r"\[[^\]]*\b(?:m|rad|N|Pa|s)(?:\b|[²³^/·])[^\]]*\]")


def _core_modules():
    return [core, core.paper, core.paper.printed, core.paper.corrected]


def _public(namespace):
    return sorted((name, obj) for name, obj in vars(namespace).items() if not name.startswith("_"))


def _is_enum(cls) -> bool:
    return hasattr(cls, "__members__")


def _has_constructor(cls) -> bool:
    """A pybind11 class with a bound py::init has an __init__ whose docstring is its signature."""
    return (cls.__init__.__doc__ or "").startswith("__init__(")


def _core_classes():
    return [
        (f"{module.__name__}.{name}", obj)
        for module in _core_modules()
        for name, obj in _public(module)
        if isinstance(obj, type)
    ]


def _core_callables():
    """(qualified name, docstring with the signature line, the class docstring for a constructor or None)."""
    found = []
    for module in _core_modules():
        for name, obj in _public(module):
            if isinstance(obj, types.BuiltinFunctionType):
                found.append((f"{module.__name__}.{name}", obj.__doc__, None))
    for qualname, cls in _core_classes():
        if issubclass(cls, BaseException) or _is_enum(cls) or _is_result(cls):
            continue
        if _has_constructor(cls):
            found.append((qualname, cls.__init__.__doc__, cls.__doc__))
        for name, member in _public(cls):
            if isinstance(member, property):
                continue
            found.append((f"{qualname}.{name}", getattr(cls, name).__doc__, None))
    return found


def _is_result(cls) -> bool:
    """A result named tuple (python/src/results.cpp): its methods are collections.namedtuple's own."""
    return issubclass(cls, tuple) and hasattr(cls, "_fields")


def _core_one_liners():
    """(qualified name, docstring) of the properties and fields of the classes of `asmkin._core`, the fields
    of the result named tuples included."""
    return [
        (f"{qualname}.{name}", member.__doc__)
        for qualname, cls in _core_classes()
        if not _is_enum(cls)  # pybind11's own `value` and `name`
        for name, member in _public(cls)
        if isinstance(member, property) or (_is_result(cls) and name in cls._fields)
    ]


def _split_top_level(text: str) -> list:
    """`text` split at the commas outside brackets and quotes."""
    parts, depth, quote, start = [], 0, "", 0
    for i, c in enumerate(text):
        if quote:
            quote = "" if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c in "([{<":
            depth += 1
        elif c in ")]}>" and not (c == ">" and text[i - 1] == "-"):
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts if p.strip()]


def parse_signature(line: str):
    """The parameter names (self and the bare * left out) and the return annotation of a pybind11 signature
    line such as "f(self: X, a: object, *, b: int = 1) -> object"."""
    open_at = line.index("(")
    depth = 0
    for close_at in range(open_at, len(line)):
        depth += {"(": 1, ")": -1}.get(line[close_at], 0)
        if depth == 0:
            break
    names = []
    for part in _split_top_level(line[open_at + 1 : close_at]):
        name = re.match(r"\**\w*", part).group(0)
        if name not in ("self", "*", "", "/"):
            names.append(name)
    returns = line[close_at + 1 :].partition("->")[2].strip()
    return names, returns


def split_pybind11(doc: str):
    """(signature line, the documentation below it)."""
    signature, _, body = doc.partition("\n")
    return signature, body


# The Python-domain roles Sphinx adds (``:func:`synthesize` ``); plain docutils knows none of them.
for _role in ("attr", "class", "data", "exc", "func", "meth", "mod", "obj"):
    docutils.parsers.rst.roles.register_generic_role(_role, docutils.nodes.literal)


def rst_problems(text: str) -> str:
    """What docutils reports (level warning and above) while parsing `text` as reStructuredText."""
    stream = io.StringIO()
    try:
        docutils.core.publish_doctree(
            text, settings_overrides={"report_level": 2, "halt_level": 5, "warning_stream": stream}
        )
    except docutils.utils.SystemMessage as e:  # pragma: no cover - halt_level 5 never halts
        return str(e)
    return stream.getvalue()


def numpydoc_problems(body: str, names: list, returns: str) -> list:
    """The ways `body` falls short of numpydoc for a callable with parameters `names` returning `returns`."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        doc = NumpyDocString(body)
    problems = [f"numpydoc: {w.message}" for w in caught]
    summary = doc["Summary"]
    if len(summary) != 1 or not summary[0].strip():
        problems.append(f"the summary is not one line: {summary!r}")
    documented = [n.strip().replace("\\", "") for p in doc["Parameters"] for n in p.name.split(",")]
    if documented != names:
        problems.append(f"Parameters {documented} are not the signature's {names}")
    problems += [
        f"parameter {p.name!r} has no type"
        for p in doc["Parameters"]
        if not p.type.strip() and not p.name.lstrip("\\").startswith("*")  # *args, **kwargs need none
    ]
    problems += [f"parameter {p.name!r} has no description" for p in doc["Parameters"] if not "".join(p.desc)]
    if returns not in ("None", "") and not doc["Returns"]:
        problems.append(f"no Returns section, though it returns {returns}")
    if returns == "None" and doc["Returns"]:
        problems.append("a Returns section, though it returns None")
    if any(p.type.startswith("array_like") for p in doc["Parameters"]):
        if not SHAPE.search(body):
            problems.append("takes arrays but states no shape or broadcasting")
        if not UNIT.search(body):
            problems.append("takes arrays but states no unit")
    rst = rst_problems(body)
    if rst:
        problems.append(f"reStructuredText: {rst}")
    return problems


CALLABLES = _core_callables()


def test_the_walk_covers_the_module():
    names = {name for name, _, _ in CALLABLES}
    # one of each kind, so that a broken walk cannot pass for a documented module
    for expected in (
        "asmkin._core.rot",  # a function
        "asmkin._core.Mechanism",  # a constructor
        "asmkin._core.Mechanism.forward",  # a method
        "asmkin._core.Mechanism.orientation_ik",  # a method added by bind_kinematics
        "asmkin._core.CylinderSpec.paper",  # a static method
        "asmkin._core.paper.corrected.eq27_alpha2",  # a function of a submodule
    ):
        assert expected in names
    assert len(CALLABLES) > 100
    assert "asmkin._core.Cylinder" not in names  # enums and exceptions have no documented constructor
    assert len(_core_one_liners()) > 50
    assert {"asmkin._core.JointRange", "asmkin._core.ModeError", "asmkin._core.paper"} <= {
        name for name, _ in _other_docstrings()
    }


@pytest.mark.parametrize(("qualname", "signed", "class_doc"), CALLABLES, ids=[c[0] for c in CALLABLES])
def test_core_callables_are_numpydoc(qualname, signed, class_doc):
    signature, body = split_pybind11(signed)
    assert "Overloaded function" not in (signed or ""), f"{qualname}: document each overload"
    names, returns = parse_signature(signature)
    if class_doc is not None:  # a constructor, documented in the class docstring, which has no Returns
        body, returns = class_doc, "None"
    assert numpydoc_problems(body, names, returns) == [], qualname


@pytest.mark.parametrize(("qualname", "doc"), _core_one_liners(), ids=[c[0] for c in _core_one_liners()])
def test_fields_and_properties_have_one_line(qualname, doc):
    assert doc and doc.strip() and "\n" not in doc.strip(), f"{qualname}: {doc!r}"
    assert rst_problems(doc) == ""


def _other_docstrings():
    """The docstrings of the modules of `asmkin._core`, and of its classes that have no constructor to document
    (enums, exceptions, result types)."""
    found = [(module.__name__, module.__doc__) for module in _core_modules()]
    found += [
        (q, cls.__doc__)
        for q, cls in _core_classes()
        if _is_enum(cls) or issubclass(cls, BaseException) or not _has_constructor(cls)
    ]
    return found


@pytest.mark.parametrize(("qualname", "doc"), _other_docstrings(), ids=[c[0] for c in _other_docstrings()])
def test_modules_and_classes_without_constructor_are_documented(qualname, doc):
    assert doc and doc.strip(), qualname
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        summary = NumpyDocString(doc)["Summary"]
    assert [str(w.message) for w in caught] == [], qualname
    assert len(summary) == 1 and summary[0].strip(), f"{qualname}: the summary is not one line: {summary!r}"
    assert rst_problems(doc) == "", qualname


def _python_functions():
    import importlib

    found = []
    for module_name in PYTHON_MODULES:
        module = importlib.import_module(module_name)
        for name, obj in _public(module):
            if inspect.isfunction(obj) and obj.__module__ == module_name:
                found.append((f"{module_name}.{name}", obj))
    return found


PYTHON_FUNCTIONS = _python_functions()


@pytest.mark.parametrize(("qualname", "function"), PYTHON_FUNCTIONS, ids=[f[0] for f in PYTHON_FUNCTIONS])
def test_python_functions(qualname, function):
    doc = inspect.getdoc(function)
    assert doc and doc.strip(), f"{qualname} has no docstring"
    signature = inspect.signature(function)
    names = [
        ("**" if p.kind is p.VAR_KEYWORD else "*" if p.kind is p.VAR_POSITIONAL else "") + p.name
        for p in signature.parameters.values()
    ]
    annotation = signature.return_annotation
    returns = "None" if annotation in (None, "None") else "" if annotation is inspect.Signature.empty else "value"
    assert numpydoc_problems(doc, names, returns) == [], qualname


def _python_classes():
    """(qualified name, docstring) of the public classes of the Python modules and their public methods."""
    import importlib

    found = []
    for module_name in PYTHON_MODULES:
        for name, cls in _public(importlib.import_module(module_name)):
            if not (isinstance(cls, type) and cls.__module__ == module_name):
                continue
            found.append((f"{module_name}.{name}", cls.__doc__))
            for member_name, member in _public(cls):
                if inspect.isfunction(member) or isinstance(member, property):
                    found.append((f"{module_name}.{name}.{member_name}", member.__doc__))
    return found


@pytest.mark.parametrize(("qualname", "doc"), _python_classes(), ids=[c[0] for c in _python_classes()])
def test_python_classes_and_methods_have_a_docstring(qualname, doc):
    assert doc and doc.strip(), f"{qualname} has no docstring"


def _constant_comments(source: list) -> set:
    """Names assigned at the top level of a module's source lines with a `#:` comment just above or on the line."""
    names = set()
    for i, line in enumerate(source):
        m = re.match(r"^([A-Za-z]\w*)\s*(?::[^=]*)?=", line)
        if m and ("#:" in line or (i and source[i - 1].lstrip().startswith("#:"))):
            names.add(m.group(1))
    return names


def test_every_module_constant_has_a_comment():
    import importlib
    from pathlib import Path

    missing = []
    for module_name in PYTHON_MODULES:
        module = importlib.import_module(module_name)
        source = Path(module.__file__).read_text(encoding="utf-8")
        commented = _constant_comments(source.splitlines())
        for name, value in _public(module):
            if inspect.ismodule(value) or callable(value) or name in commented:
                continue
            if re.search(rf"^{name}\s*(?::[^=]*)?=", source, re.M):  # defined here, not imported
                missing.append(f"{module_name}.{name}")
    assert missing == []


def test_every_python_module_is_checked():
    import pkgutil

    public = {f"asmkin.{m.name}" for m in pkgutil.iter_modules(asmkin.__path__) if not m.name.startswith("_")}
    assert public == set(PYTHON_MODULES)
    assert len(PYTHON_FUNCTIONS) > 20


def test_the_checks_reject_what_they_should():
    body = "Summary.\n\nParameters\n----------\nx : float\n    The x [m].\n\nReturns\n-------\nfloat\n    A value.\n"
    assert numpydoc_problems(body, ["x"], "float") == []
    assert numpydoc_problems(body, ["x", "y"], "float")  # a parameter left out
    assert numpydoc_problems(body.split("\nReturns")[0], ["x"], "float")  # no Returns
    assert numpydoc_problems("Two lines\nof summary.\n" + body[8:], ["x"], "float")
    assert numpydoc_problems(body.replace("x : float", "x"), ["x"], "float")  # no type
    assert numpydoc_problems(body.replace("----------", "-------"), ["x"], "float")  # a bad underline
    assert rst_problems("The |x| of it.")  # an undefined substitution
    assert parse_signature("f(self: A, a: typing.Annotated[X, '[4, 4]'], *, b: P = P(x=0, y=1)) -> object") == (
        ["a", "b"],
        "object",
    )
    assert parse_signature("g(**kwargs) -> None") == (["**kwargs"], "None")
    assert asmkin.rot is core.rot  # the package re-exports what is checked here
