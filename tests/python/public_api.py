"""The public Python names of asmkin, walked from the installed package: each public module, the names it
exports (its `__all__`, or what it defines), and the public members of each class among them, with their
docstrings. tests/python/test_docstrings.py checks that each is documented.
"""

import inspect
import re
import types
from collections.abc import Iterator
from dataclasses import dataclass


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


def _docstring(obj: object) -> str:
    """The docstring without pybind11's signature lines (and its 'Overloaded function.' header)."""
    doc = inspect.getdoc(obj) or ""
    lines = [ln for ln in doc.splitlines() if not re.match(r"^(\d+\. )?\w+\(.*\)( -> .*)?$", ln.strip())]
    return "\n".join(ln for ln in lines if ln.strip() != "Overloaded function.").strip()
