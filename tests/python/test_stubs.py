"""The hand-maintained stub asmkin/_core.pyi against the compiled module.

pybind11-stubgen wrote the first version; it was then edited (NumPy inputs as ArrayLike, result types,
the paper submodule as nested classes), so it is not compared with a fresh generation. Instead:

* every public name of the module (functions, classes, attributes, the paper functions) is in the stub,
  and the stub has no name the module lacks;
* every class has the same public members (methods, properties, enum members) in both;
* every function and method has the same parameters: names, order, keyword-only marker and which have
  defaults, read from pybind11's signature line (the first line of each docstring; overloads each have
  one) and from the stub's AST.

The stub ships in the wheel next to py.typed; mypy checks it (scripts/test.sh).
"""

import ast
import re
import types
from pathlib import Path

import asmkin
import pytest
from asmkin import _core

STUB = Path(asmkin.__file__).with_name("_core.pyi")

Param = tuple[str, str, bool]  # (name, kind: "pos" | "kw" | "var_kw", has a default)


def _split_top(text: str) -> list[str]:
    """Splits `text` at the commas outside brackets and quotes."""
    parts, depth, current, quote = [], 0, [], ""
    for ch in text:
        if quote:
            quote = "" if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "([{<":
            depth += 1
        elif ch in ")]}>":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append("".join(current).strip())
            current = []
            continue
        current.append(ch)
    if "".join(current).strip():
        parts.append("".join(current).strip())
    return parts


def _params_from_signature(params: str) -> list[Param]:
    """pybind11's 'self: X, a: float, b: object = None, *, out: object = None' as a list of Param."""
    out: list[Param] = []
    kind = "pos"
    for p in _split_top(params):
        if p == "*":
            kind = "kw"
            continue
        if p == "/":
            continue
        if p.startswith("**"):
            out.append((p[2:].split(":")[0].strip(), "var_kw", False))
            continue
        name = re.match(r"\*?(\w+)", p).group(1)  # type: ignore[union-attr]
        if name == "self":
            continue
        out.append((name, kind, "=" in p))
    return out


def runtime_signatures(obj: object, name: str) -> list[list[Param]]:
    """The parameter lists of a pybind11 function or method, one per overload, from its docstring."""
    doc = getattr(obj, "__doc__", None) or ""
    sigs = []
    for line in doc.splitlines():
        m = re.match(rf"^(?:\d+\. )?{re.escape(name)}\((.*)\) -> .*$", line.strip())
        if m:
            sigs.append(_params_from_signature(m.group(1)))
    return sigs


def _stub_params(fn: ast.FunctionDef) -> list[Param]:
    a = fn.args
    positional = a.posonlyargs + a.args
    defaults = [False] * (len(positional) - len(a.defaults)) + [True] * len(a.defaults)
    out: list[Param] = [(arg.arg, "pos", d) for arg, d in zip(positional, defaults) if arg.arg != "self"]
    out += [(arg.arg, "kw", d is not None) for arg, d in zip(a.kwonlyargs, a.kw_defaults)]
    if a.kwarg:
        out.append((a.kwarg.arg, "var_kw", False))
    return out


def _decorators(fn: ast.FunctionDef) -> list[str]:
    return [ast.unparse(d) for d in fn.decorator_list]


class StubClass:
    """The members of one class of the stub: methods (with each overload's parameters), properties,
    class variables (enum members) and nested classes."""

    def __init__(self, body: list[ast.stmt]):
        self.methods: dict[str, list[list[Param]]] = {}
        self.properties: set = set()
        self.variables: set = set()
        self.classes: dict[str, StubClass] = {}
        for node in body:
            if isinstance(node, ast.FunctionDef):
                decorators = _decorators(node)
                if "property" in decorators or any(d.endswith(".setter") for d in decorators):
                    self.properties.add(node.name)
                else:
                    self.methods.setdefault(node.name, []).append(_stub_params(node))
            elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
                self.variables.add(node.target.id)
            elif isinstance(node, ast.Assign):
                self.variables.update(t.id for t in node.targets if isinstance(t, ast.Name))
            elif isinstance(node, ast.ClassDef):
                self.classes[node.name] = StubClass(node.body)

    def names(self) -> set:
        return set(self.methods) | self.properties | self.variables | set(self.classes)


@pytest.fixture(scope="module")
def stub() -> StubClass:
    return StubClass(ast.parse(STUB.read_text(encoding="utf-8")).body)


def _public(names) -> set:
    return {n for n in names if not n.startswith("_")}


def _runtime_members(cls: type) -> dict[str, object]:
    """Public members a pybind11 class defines, plus __init__ (whose parameters the stub must match)."""
    members = {n: v for n, v in vars(cls).items() if not n.startswith("_")}
    init = vars(cls).get("__init__")
    if init is not None and runtime_signatures(init, "__init__"):  # none: "No constructor defined"
        members["__init__"] = init
    return members


def _runtime_classes():
    return [(n, v) for n, v in vars(_core).items() if not n.startswith("_") and isinstance(v, type)]


def test_stub_and_py_typed_ship_with_the_package():
    package = Path(asmkin.__file__).parent
    assert STUB.is_file() and (package / "py.typed").is_file(), f"missing in {package}"
    source = Path(__file__).resolve().parents[2] / "python" / "asmkin" / "_core.pyi"
    assert STUB.read_bytes() == source.read_bytes(), "the installed stub is stale: reinstall the package"


def test_the_stub_has_exactly_the_module_names(stub):
    runtime = _public(vars(_core)) - {"__version__"}
    stubbed = _public(stub.names())
    assert runtime - stubbed == set(), "names of asmkin._core missing from _core.pyi"
    assert stubbed - runtime == set(), "names in _core.pyi that asmkin._core lacks"
    assert "__version__" in stub.variables and "__all__" in stub.variables


def test_the_paper_namespaces_match(stub):
    for part in ("printed", "corrected"):
        module = getattr(_core.paper, part)
        stubbed = stub.classes["paper"].classes[part]
        assert _public(vars(module)) == set(stubbed.methods), part
        for name in stubbed.methods:
            assert runtime_signatures(getattr(module, name), name) == stubbed.methods[name], f"paper.{part}.{name}"


@pytest.mark.parametrize("name,cls", _runtime_classes(), ids=[n for n, _ in _runtime_classes()])
def test_class_members_match(stub, name, cls):
    stubbed = stub.classes[name]
    runtime = _runtime_members(cls)
    enum_members = set(getattr(cls, "__members__", {}))
    stub_names = _public(stubbed.names()) | ({"__init__"} & set(stubbed.methods))
    if "__init__" not in runtime:  # inherited (exceptions): the stub may leave it out
        stub_names.discard("__init__")
    assert set(runtime) - stub_names == set(), f"{name}: members missing from the stub"
    assert stub_names - set(runtime) == set(), f"{name}: stub members the class lacks"
    for member, value in runtime.items():
        if member in enum_members:
            assert member in stubbed.variables, f"{name}.{member} should be a ClassVar"
        elif isinstance(value, property) or type(value).__name__ == "property":
            assert member in stubbed.properties, f"{name}.{member} should be a property"
        elif isinstance(value, (types.BuiltinFunctionType, types.FunctionType)) or callable(value):
            if isinstance(value, type):
                continue
            assert member in stubbed.methods, f"{name}.{member} should be a method"
            sigs = runtime_signatures(getattr(cls, member), member)
            if sigs == [[("kwargs", "var_kw", False)]]:  # spelled out in the stub: checked below
                assert all(kind == "kw" and default for _, kind, default in stubbed.methods[member][0]), member
            elif sigs:  # pybind11 functions; plain Python callables have none to compare
                assert stubbed.methods[member] == sigs, f"{name}.{member}: parameters differ from the binding"


def test_replace_takes_exactly_the_stub_keywords(stub):
    # Mechanism.replace(**kwargs) at run time; the stub lists the keywords it accepts.
    m = asmkin.Mechanism.reference()
    keywords = [name for name, _, _ in stub.classes["Mechanism"].methods["replace"][0]]
    assert keywords == ["chain", "steer", "rear_pitch", "front_pitch", "cylinder", "roll_limits"]
    for name in keywords:
        assert m.replace(**{name: getattr(m, name)}) == m
    with pytest.raises(TypeError, match="unexpected keyword argument 'chains'"):
        m.replace(chains=m.chain)


def test_function_parameters_match(stub):
    checked = 0
    for name, value in vars(_core).items():
        if name.startswith("_") or isinstance(value, (type, types.ModuleType)) or not callable(value):
            continue
        assert stub.methods[name] == runtime_signatures(value, name), f"{name}: parameters differ from the binding"
        checked += 1
    assert checked >= 30


def test_the_signature_reader_sees_a_difference():
    # The comparison above must be able to fail: a keyword-only marker and a default change the result.
    assert _params_from_signature("self: M, a: float, b: object = None, *, out: object = None") == [
        ("a", "pos", False),
        ("b", "pos", True),
        ("out", "kw", True),
    ]
    tree = ast.parse("def f(a: float, b: object = None, out: object = None) -> None: ...").body[0]
    assert isinstance(tree, ast.FunctionDef)
    assert _stub_params(tree) != [("a", "pos", False), ("b", "pos", True), ("out", "kw", True)]
