"""Writes the API references docs/api-python.md (from the docstrings of the installed package) and
docs/api-cpp.md (from the comments of cpp/include/asmkin/*.hpp).

    python scripts/gen_api_docs.py           # rewrite both files
    python scripts/gen_api_docs.py --check   # exit 1 if either file is not current

tests/python/test_api_docs.py runs the check; tests/python/test_docstrings.py uses `public_api` and
`parse_header` from here.

The header parser is deliberately simple, for the layout of this project's headers (one declaration
starts a line; `//` comments; braces balanced per declaration):

* It walks the lines keeping a stack of scopes opened by `{`: namespace (`namespace detail` is skipped),
  class or struct (with the current access; `struct` starts public, `class` private), enum, or other
  (function bodies, initialisers, which are skipped).
* A *declaration* is the first line of a statement at namespace scope, in a public section of a class, or
  an enumerator of a multi-line enum. A statement continues on the next line until a line ends in `;`,
  `{`, `}` or `,` (or, for `template <...>`, until the declaration it introduces ends).
* A declaration is *documented* when the lines just above it are a `//` comment, when its first line
  ends with a trailing `//` comment, or when it directly follows a documented declaration of the same
  scope with no blank line in between (a comment documents the block of declarations below it, as in
  `frames()` / `forward()` of mechanism.hpp). Comparison operators (`operator==`, `operator!=`) are
  exempt: their meaning is fixed.
"""

import argparse
import inspect
import re
import sys
import types
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional

ROOT = Path(__file__).resolve().parent.parent
HEADERS = ROOT / "cpp" / "include" / "asmkin"
PYTHON_DOC = ROOT / "docs" / "api-python.md"
CPP_DOC = ROOT / "docs" / "api-cpp.md"


# ---- C++ headers ---------------------------------------------------------------------------------------


@dataclass
class Declaration:
    """One public declaration of a header: where it is, its text and the comment that documents it."""

    line: int  #: 1-based line of its first line
    scope: str  #: enclosing class or enum ("" at namespace scope)
    text: str  #: the declaration, its lines joined, without trailing comments or an inline body
    comment: list[str] = field(default_factory=list)  #: the comment lines that document it ([] if none)
    documented: bool = False  #: False: a gap the header test reports


@dataclass
class Header:
    """A parsed header: its leading file comment and its public declarations in order."""

    path: Path
    summary: list[str]
    declarations: list[Declaration]


_OPEN_SCOPE = re.compile(r"^(?:template\s*<[^>]*>\s*)?(namespace|struct|class|enum(?:\s+class)?)\b\s*([A-Za-z_]\w*)?")
_COMPARISON = re.compile(r"\boperator\s*(==|!=)")


def _comment_text(line: str) -> str:
    """The text of a `//` comment line, its indentation after the one space kept (formulas)."""
    text = line.strip()[2:].rstrip()
    return text[1:] if text.startswith(" ") else text


def _split_comment(line: str) -> tuple[str, str]:
    """(code, comment) of one line; the headers have no `//` inside string literals."""
    code, sep, comment = line.partition("//")
    return code.rstrip(), comment.strip() if sep else ""


def _strip_body(text: str) -> str:
    """`int f() const { return x; }` -> `int f() const;`: the declaration without an inline body."""
    if text.lstrip().startswith("enum") and text.rstrip().endswith(";"):  # a one-line enum: all of it
        return re.sub(r"\s+", " ", text).strip()
    if text.rstrip().endswith("{"):  # a class, struct or enum opening its body: its head
        return re.sub(r"\s+", " ", text.rstrip()[:-1]).strip()
    depth, out = 0, []
    text = text.replace("{}", "\0")  # an empty brace initialiser (`= {}`) is part of the declaration
    for ch in text:
        if ch == "{":
            depth += 1
            if depth == 1:
                continue
        elif ch == "}":
            depth -= 1
            if depth == 0:
                continue
        if depth == 0:
            out.append(ch)
    result = re.sub(r"\s+", " ", "".join(out).replace("\0", "{}")).strip()
    return result if result.endswith(";") else result.rstrip(";").rstrip() + ";"


def parse_header(path: Path) -> Header:
    """The public declarations of `path` (see the module docstring for the rules)."""
    lines = path.read_text(encoding="utf-8").splitlines()
    summary: list[str] = []
    i = 0
    while i < len(lines) and (lines[i].startswith("#pragma") or not lines[i].strip()):
        i += 1
    while i < len(lines) and lines[i].startswith("//"):
        summary.append(_comment_text(lines[i]))
        i += 1

    # scope: (kind, name, public) with kind in namespace / skip / class / enum / other
    stack: list[tuple[str, str, bool]] = []
    declarations: list[Declaration] = []
    comment: list[str] = []  # the comment block just above the current line
    group_documented = False  # the previous declaration of this block was documented
    current: Optional[Declaration] = None  # a declaration whose statement continues
    continuing = False

    def visible() -> bool:
        if not stack:
            return False
        kind, _, public = stack[-1]
        return kind == "namespace" or kind == "enum" or (kind == "class" and public)

    for number, raw in enumerate(lines, start=1):
        stripped = raw.strip()
        if not stripped:
            comment, group_documented = [], False
            continue
        if stripped.startswith("//"):
            if not continuing:
                comment.append(_comment_text(stripped))
            continue
        if stripped.startswith("#"):
            comment, group_documented = [], False
            continue
        code, trailing = _split_comment(stripped)
        if re.fullmatch(r"(public|private|protected)\s*:", code):
            kind, name, _ = stack[-1]
            stack[-1] = (kind, name, code.startswith("public"))
            comment, group_documented = [], False
            continue

        starts = not continuing or (stack and stack[-1][0] == "enum")
        if starts and visible() and not code.startswith("}") and not code.startswith("namespace"):
            scope = stack[-1][1] if stack[-1][0] in ("class", "enum") else ""
            documented = bool(comment) or bool(trailing) or group_documented or bool(_COMPARISON.search(code))
            current = Declaration(number, scope, code, list(comment), documented)
            if trailing and not comment:
                current.comment = [trailing]
            declarations.append(current)
            group_documented = documented
        elif continuing and current is not None and visible():
            current.text += " " + code
        comment = []

        opens, closes = code.count("{"), code.count("}")
        if opens > closes:
            m = _OPEN_SCOPE.match(code)
            if m and m.group(1) == "namespace":
                skip = (m.group(2) or "") == "detail" or (stack and stack[-1][0] == "skip")
                stack.append(("skip" if skip else "namespace", m.group(2) or "", True))
            elif m and not (stack and stack[-1][0] in ("other", "skip")) and "(" not in code.split("{")[0]:
                kind = "enum" if m.group(1).startswith("enum") else "class"
                stack.append((kind, m.group(2) or "", m.group(1) != "class"))
            else:
                stack.append(("other", "", False))
            group_documented = False
        for _ in range(closes - opens):
            stack.pop()

        in_enum = bool(stack) and stack[-1][0] == "enum"
        ends = code.endswith((";", "{", "}")) or (code.endswith(",") and in_enum) or in_enum
        continuing = not ends and not code.endswith(":")
        if not continuing and current is not None:
            enumerator = bool(stack) and stack[-1][0] == "enum" and current.scope == stack[-1][1]
            current.text = current.text.rstrip(",").strip() if enumerator else _strip_body(current.text)
            current = None
    return Header(path, summary, declarations)


def _comment_markdown(lines: list[str]) -> list[str]:
    """Comment lines as Markdown: lines joined into paragraphs, an empty comment line between paragraphs,
    a line starting with "- " or "* " a list item, an indented line (a formula) kept as it is."""
    out: list[str] = []
    paragraph: list[str] = []

    def flush() -> None:
        if paragraph:
            out.append(" ".join(paragraph))
            paragraph.clear()

    for raw in lines:
        line = raw.strip()
        if not line:
            flush()
            if out and out[-1]:
                out.append("")
        elif line.startswith(("- ", "* ")) or raw.startswith("  "):
            flush()
            out.append(("    " + line) if raw.startswith("  ") and not line.startswith(("- ", "* ")) else line)
        elif out and out[-1].startswith(("- ", "* ")) and not paragraph:
            out[-1] += " " + line  # continuation of a list item
        else:
            paragraph.append(line)
    flush()
    return out


def headers() -> list[Header]:
    """Every public header, cpp/include/asmkin/*.hpp (detail/ is internal), by name."""
    return [parse_header(p) for p in sorted(HEADERS.glob("*.hpp"))]


def cpp_reference() -> str:
    """docs/api-cpp.md: per header, its summary and each declaration under its comment."""
    out = [
        "# C++ API reference",
        "",
        "Generated by `scripts/gen_api_docs.py` from the comments of `cpp/include/asmkin/*.hpp`; do not edit",
        "(tests/python/test_api_docs.py checks that it is current). Include `asmkin/asmkin.hpp` for all of it.",
        "SI units: metres and radians. Errors: `std::invalid_argument` for bad arguments and geometry,",
        "`std::domain_error` for values outside a range or stroke; the full table is [errors.md](errors.md).",
        "The Python names are the same ([api-python.md](api-python.md)).",
        "",
    ]
    for h in headers():
        out += [f"## `asmkin/{h.path.name}`", "", *_comment_markdown(h.summary), ""]
        for d in h.declarations:
            if _COMPARISON.search(d.text):
                continue  # == and != compare every field
            indent = "    " if d.scope else "  "
            out.append(f"  - `{d.text}`" if d.scope else f"- `{d.text}`")
            out += [indent + ln if ln else "" for ln in _comment_markdown(d.comment)]
        out.append("")
    return "\n".join(out).rstrip() + "\n"


# ---- Python --------------------------------------------------------------------------------------------


@dataclass
class PublicName:
    """One public Python name: its dotted path, the object, and its kind."""

    qualname: str  #: e.g. "asmkin.Mechanism.forward"
    obj: object
    kind: str  #: module, class, function, method, property, field, enum member, attribute
    doc: str = ""  #: its docstring, or for a NamedTuple field its `#:` comment


def _is_namedtuple(cls: type) -> bool:
    return issubclass(cls, tuple) and hasattr(cls, "_fields")


def _field_comments(cls: type) -> dict[str, str]:
    """The `#:` comments of a NamedTuple's fields (`name: type  #: comment`), from its source."""
    try:
        source = inspect.getsource(cls)
    except (OSError, TypeError):
        return {}
    return {m.group(1): m.group(2).strip() for m in re.finditer(r"^\s+(\w+): [^#\n]*#: ?(.*)$", source, re.M)}


def _members(cls: type) -> Iterator[tuple[str, object, str, str]]:
    """(name, object, kind, doc) of the public members a class defines itself, in definition order, and
    __init__ where the class defines one (a pybind11 constructor or a Python __init__)."""
    fields = _field_comments(cls) if _is_namedtuple(cls) else {}
    enum_members = set(getattr(cls, "__members__", {}) or {})
    for name, value in vars(cls).items():
        if name.startswith("_") and name != "__init__":
            continue
        if name == "__init__" and (_is_namedtuple(cls) or not _docstring(value)):
            continue  # generated (NamedTuple, dataclass) or "No constructor defined"
        if name in enum_members:
            yield name, value, "enum member", ""
        elif enum_members and name in ("name", "value"):
            continue  # pybind11's enum machinery
        elif name in fields or (_is_namedtuple(cls) and name in cls._fields):  # type: ignore[attr-defined]
            yield name, value, "field", fields.get(name, "")
        elif isinstance(value, property) or type(value).__name__ == "property":
            yield name, value, "property", _docstring(value)
        elif isinstance(value, (staticmethod, classmethod)):
            yield name, value.__func__, "method", _docstring(value.__func__)
        elif callable(value) and not isinstance(value, type):
            yield name, value, "method", _docstring(value)
        elif not callable(value) and not name.startswith("_"):
            yield name, value, "attribute", ""


def _module_names(module: types.ModuleType) -> list[str]:
    """`__all__`, or the public names the module defines itself."""
    if hasattr(module, "__all__"):
        return list(module.__all__)
    return [
        n
        for n, v in vars(module).items()
        if not n.startswith("_")
        and getattr(v, "__module__", module.__name__) == module.__name__
        and not isinstance(v, types.ModuleType)
    ]


def public_modules() -> list[types.ModuleType]:
    """asmkin and its public submodules (no leading underscore), by name; asmkin.__main__ excluded."""
    import importlib
    import pkgutil

    import asmkin

    names = sorted(m.name for m in pkgutil.iter_modules(asmkin.__path__) if not m.name.startswith("_"))
    return [asmkin] + [importlib.import_module(f"asmkin.{n}") for n in names]


def public_api() -> list[PublicName]:
    """Every public name: each public module, the names it exports (its __all__, or what it defines), and
    the public members of each class among them. A name re-exported by several modules is listed once,
    under the first module that exports it (asmkin first)."""
    found: list[PublicName] = []
    seen: set = set()
    for module in public_modules():
        found.append(PublicName(module.__name__, module, "module", _docstring(module)))
        for name in _module_names(module):
            value = getattr(module, name)
            qualname = f"{module.__name__}.{name}"
            if isinstance(value, types.ModuleType):
                continue  # listed as a module of its own
            if isinstance(value, (type, types.FunctionType, types.BuiltinFunctionType)) or callable(value):
                if id(value) in seen:
                    continue
                seen.add(id(value))
            if isinstance(value, type):
                found.append(PublicName(qualname, value, "class", _docstring(value)))
                for member, obj, kind, doc in _members(value):
                    found.append(PublicName(f"{qualname}.{member}", obj, kind, doc))
            elif callable(value):
                found.append(PublicName(qualname, value, "function", _docstring(value)))
            else:
                found.append(PublicName(qualname, value, "attribute", ""))
    # asmkin.paper.printed / corrected: namespaces of the paper's closed forms, not modules of the package
    import asmkin

    for part in ("printed", "corrected"):
        namespace = getattr(asmkin.paper, part)
        found.append(PublicName(f"asmkin.paper.{part}", namespace, "namespace", _docstring(namespace)))
        for name in _module_names(namespace):
            fn = getattr(namespace, name)
            found.append(PublicName(f"asmkin.paper.{part}.{name}", fn, "function", _docstring(fn)))
    return found


def _stub_signatures() -> dict[str, list[str]]:
    """The typed signatures of asmkin/_core.pyi, "(theta: numpy.typing.ArrayLike) -> _Float64", by stub
    name ("Mechanism.forward", "joint_torque", "paper.printed.eq14_lhs"), one per overload."""
    import ast

    import asmkin

    tree = ast.parse(Path(asmkin.__file__).with_name("_core.pyi").read_text(encoding="utf-8"))
    found: dict[str, list[str]] = {}

    def walk(body: list[ast.stmt], prefix: str) -> None:
        for node in body:
            if isinstance(node, ast.ClassDef):
                walk(node.body, prefix + node.name + ".")
            elif isinstance(node, ast.FunctionDef):
                decorators = [ast.unparse(d) for d in node.decorator_list]
                if "property" in decorators or any(d.endswith(".setter") for d in decorators):
                    continue
                args = ast.unparse(node.args)
                args = re.sub(r"^self(, )?", "", args)
                returns = f" -> {ast.unparse(node.returns)}" if node.returns is not None else ""
                found.setdefault(prefix + node.name, []).append(f"({args}){returns}")

    walk(tree.body, "")
    return found


def _signatures(item: PublicName, stub: dict[str, list[str]]) -> list[str]:
    """The call signatures of a function or method: from the stub for the compiled module, else inspect."""
    parts = item.qualname.split(".")
    keys = [".".join(parts[1:])] if item.qualname.startswith("asmkin.paper.") else []
    keys += [".".join(parts[-2:]) if item.kind == "method" else parts[-1]]
    compiled = not isinstance(item.obj, types.FunctionType)  # pybind11 functions and methods
    for key in keys:
        if compiled and key in stub:
            return stub[key]
    try:
        sig = str(inspect.signature(item.obj))  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return []
    return [re.sub(r"^\(self(, )?", "(", sig)]


def _docstring(obj: object) -> str:
    """The docstring without pybind11's signature lines (and its 'Overloaded function.' header)."""
    doc = inspect.getdoc(obj) or ""
    lines = [ln for ln in doc.splitlines() if not re.match(r"^(\d+\. )?\w+\(.*\)( -> .*)?$", ln.strip())]
    return "\n".join(ln for ln in lines if ln.strip() != "Overloaded function.").strip()


def _indent(text: str, prefix: str) -> list[str]:
    return [prefix + ln if ln.strip() else "" for ln in text.splitlines()]


def python_reference() -> str:
    """docs/api-python.md: per module, each exported name with its signature and docstring, and each
    class's members under it."""
    out = [
        "# Python API reference",
        "",
        "Generated by `scripts/gen_api_docs.py` from the docstrings of the installed package and the stub",
        "`asmkin/_core.pyi`; do not edit (tests/python/test_api_docs.py checks that it is current). SI units:",
        "metres and radians. Array arguments (`ArrayLike`) broadcast like NumPy; integer and float dtypes are",
        "promoted to float64. `_Float64` is `numpy.float64 | NDArray[numpy.float64]`: a NumPy scalar for scalar",
        "inputs, else an array of the broadcast shape. Bad input raises `ValueError` or `TypeError` naming the",
        "argument, its value and what is allowed; every case is in [errors.md](errors.md). The C++ names are",
        "the same ([api-cpp.md](api-cpp.md)).",
        "",
    ]
    stub = _stub_signatures()
    for item in public_api():
        name = item.qualname.rsplit(".", 1)[-1]
        if item.kind in ("module", "namespace"):
            out += [f"## `{item.qualname}`", "", *item.doc.splitlines(), ""]
        elif item.kind == "class":
            out += [f"### `{item.qualname}`", "", *item.doc.splitlines(), ""]
        elif item.kind == "function":
            out.append(f"### `{item.qualname}`")
            out.append("")
            out += [f"    {name}{sig}" for sig in _signatures(item, stub)]
            out += ["", *item.doc.splitlines(), ""]
        elif item.kind == "attribute":
            value = re.sub(r" at 0x[0-9a-f]+", "", repr(item.obj))  # no addresses: the file must be reproducible
            out += [f"- **`{name}`** = `{value if len(value) < 100 else value[:97] + '...'}`", ""]
        elif item.kind == "enum member":
            out += [f"- **`{name}`** (enum member)", ""]
        else:
            sigs = _signatures(item, stub) if item.kind == "method" else []
            head = f"`{name}{sigs[0]}`" if len(sigs) == 1 else f"`{name}`"
            out.append(f"- **{head}** ({item.kind})" + (":" if item.doc or len(sigs) > 1 else ""))
            if len(sigs) > 1:
                out += [f"  - `{name}{sig}`" for sig in sigs]
            out += _indent(item.doc, "  ")
            out.append("")
    text = "\n".join(out).replace("numpy.typing.", "").replace("numpy.", "np.")
    return re.sub(r"\n{3,}", "\n\n", text).rstrip() + "\n"


# ---- main ----------------------------------------------------------------------------------------------


def main(argv: Optional[list[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if a file is not current; write nothing")
    args = parser.parse_args(argv)
    stale = []
    targets: list[tuple[Path, Callable[[], str]]] = [(PYTHON_DOC, python_reference), (CPP_DOC, cpp_reference)]
    for path, render in targets:
        text = render()
        current = path.read_text(encoding="utf-8") if path.exists() else None
        if text != current:
            stale.append(path)
            if not args.check:
                path.write_text(text, encoding="utf-8")
    for path in stale:
        print(f"{path.relative_to(ROOT)}: {'not current' if args.check else 'written'}")
    return 1 if args.check and stale else 0


if __name__ == "__main__":
    sys.exit(main())
