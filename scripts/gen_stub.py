"""Writes python/asmkin/_core.pyi, the type stub of the compiled module, from the installed module.

    python scripts/gen_stub.py            # rewrite python/asmkin/_core.pyi
    python scripts/gen_stub.py -o DIR     # write DIR/_core.pyi instead (tests/python/test_stubs.py)

pybind11-stubgen writes the stub; this script only post-processes it, so that nobody edits it by hand:

* the submodules (``paper.printed``, ``paper.corrected``) become nested classes of static functions, so
  that the stub stays the one file ``_core.pyi`` next to the extension module;
* a parameter the binding takes as a plain ``object`` (``typing.Any``) gets the type its numpydoc
  docstring gives: ``array_like`` is ``numpy.typing.ArrayLike``, ``None`` and the module's own classes
  are themselves (``RearPose or array_like, optional``); a type with any other word stays ``typing.Any``;
* the result named tuples (``collections.namedtuple`` types defined in C++, python/src/results.cpp), which
  stubgen writes as plain ``tuple`` subclasses, become ``typing.NamedTuple`` classes with their fields typed
  from the ``__annotations__`` the binding gives them, and keep their docstring and properties;
* a parameter of an enum that also takes its members' names (``Cylinder``, ``Joint``, ``Mode``: pybind11's
  implicit conversion from str, which stubgen cannot see) is typed ``Enum | str``;
* ruff formats it and sorts its imports, as ``scripts/lint.sh`` wants every Python file.
"""

import argparse
import re
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
MODULE = "asmkin._core"

_DEF = re.compile(r"^(?P<indent> *)def (?P<name>\w+)\((?P<params>.*)\)(?P<ret> -> .*)?:$")
_IMPORT = re.compile(r"^(import \S+|from \S+ import .+)$")


def _parameter_types(lines: list[str], i: int) -> dict[str, str]:
    """{name: numpydoc type} from the Parameters section of the docstring of the def on line i (stubgen
    writes the docstring on the lines below it); `a, b : float` gives both names."""
    if i + 1 >= len(lines) or lines[i + 1].strip() != '"""':
        return {}
    end = next(j for j in range(i + 2, len(lines)) if lines[j].strip() == '"""')
    doc = textwrap.dedent("\n".join(lines[i + 2 : end])).splitlines()
    types: dict[str, str] = {}
    for k in range(len(doc) - 1):
        if doc[k] == "Parameters" and set(doc[k + 1]) == {"-"}:
            for entry in doc[k + 2 :]:
                if entry and set(entry) == {"-"}:  # the underline of the next section
                    break
                names, colon, annotation = entry.partition(" : ")
                if colon and not entry.startswith(" "):
                    types |= dict.fromkeys((n.strip() for n in names.split(",")), annotation.strip())
    return types


def _numpydoc_type(text: str, classes: set) -> str:
    """The annotation for a numpydoc parameter type, or "" if one of its words is not understood."""
    parts = [p.strip() for p in re.split(r",|\bor\b", text) if p.strip() and p.strip() != "optional"]
    names = {"array_like": "numpy.typing.ArrayLike", "None": "None"} | {c: c for c in classes}
    if "array_like" not in parts or not all(p in names for p in parts):
        return ""
    return " | ".join(dict.fromkeys(names[p] for p in parts))


def _typed_parameters(text: str, classes: set) -> str:
    """Each `name: typing.Any` parameter of a def typed from its docstring's Parameters section."""
    lines = text.splitlines()
    for i, def_line in enumerate(lines):
        line = def_line
        m = _DEF.match(line)
        if not m or "typing.Any" not in m["params"]:
            continue
        for name, documented in _parameter_types(lines, i).items():
            annotation = _numpydoc_type(documented, classes)
            if annotation:
                # `optional` with a None default: None is allowed too
                none = " | None" if "None" not in annotation else ""
                line = re.sub(rf"\b{name}: typing\.Any = None", f"{name}: {annotation}{none} = None", line)
                line = re.sub(rf"\b{name}: typing\.Any\b", f"{name}: {annotation}", line)
        lines[i] = line
    return "\n".join(lines) + "\n"


def _enum_names(text: str, core: Any) -> str:
    """Each parameter typed as an enum of `core` that converts from its members' names typed `Enum | str`."""
    named = []
    for name, value in vars(core).items():
        members = getattr(value, "__members__", None)
        if isinstance(value, type) and members:
            try:
                value(next(iter(members)))
            except (TypeError, ValueError):
                continue
            named.append(name)
    if not named:
        return text
    enum = re.compile(rf"(\w+: )({'|'.join(named)})\b(?!\.| \|)")
    lines = text.splitlines()
    for i, line in enumerate(lines):
        m = _DEF.match(line)
        if m and m["name"] not in ("__eq__", "__ne__"):  # == compares with members only: "steer" != Joint.steer
            start, end = m.span("params")
            lines[i] = line[:start] + enum.sub(r"\1\2 | str", m["params"]) + line[end:]
    return "\n".join(lines) + "\n"


def _named_tuples(text: str, core: Any) -> str:
    """Each `class X(tuple):` block of a named tuple of `core` rewritten as a typing.NamedTuple."""
    lines = text.splitlines()
    out: list[str] = []
    i = 0
    while i < len(lines):
        m = re.match(r"^class (\w+)\(tuple\):$", lines[i])
        cls = getattr(core, m[1], None) if m else None
        if cls is None or not hasattr(cls, "_fields"):
            out.append(lines[i])
            i += 1
            continue
        end = next((j for j in range(i + 1, len(lines)) if lines[j] and not lines[j].startswith(" ")), len(lines))
        block = lines[i + 1 : end]
        doc_end = block.index('    """', 1) if block and block[0] == '    """' else -1
        out += [f"class {cls.__name__}(typing.NamedTuple):", *block[: doc_end + 1], ""]
        for field in cls._fields:
            out += [f"    {field}: {cls.__annotations__[field]}", f'    """{getattr(cls, field).__doc__}"""']
        # the properties the binding adds (OilVolume.net), as stubgen wrote them
        k = 0
        while k < len(block):
            if block[k] == "    @property":
                stop = next((j for j in range(k + 2, len(block)) if not block[j].startswith("        ")), len(block))
                out += block[k:stop]
                k = stop
            else:
                k += 1
        out.append("")
        i = end
    return "\n".join(out) + "\n"


def _as_class(name: str, package: Path, depth: int) -> tuple[list[str], list[str]]:
    """The stub of submodule `name` (package/name.pyi or package/name/__init__.pyi) as a class body of
    static functions, indented `depth` levels; and the imports it needs."""
    path = package / f"{name}.pyi" if (package / f"{name}.pyi").exists() else package / name / "__init__.pyi"
    lines = path.read_text(encoding="utf-8").splitlines()
    pad = "    " * depth
    body, imports = [f"{pad}class {name}:"], []
    i = 0
    if lines and lines[0] == '"""':  # the module docstring becomes the class docstring
        end = lines.index('"""', 1)
        body += [pad + "    " + line if line else "" for line in lines[: end + 1]]
        i = end + 1
    for line in lines[i:]:
        sub = re.match(r"^from \. import (\w+)$", line)
        if sub:
            nested, more = _as_class(sub[1], path.parent, depth + 1)
            body += nested
            imports += more
        elif _IMPORT.match(line) or line.startswith("__all__"):
            if line not in ("from __future__ import annotations", f"import {MODULE}"):
                imports.append(line)
        else:
            if line.startswith(("def ", "@")) and not body[-1].lstrip().startswith("@"):
                body.append(f"{pad}    @staticmethod")
            body.append(pad + "    " + line.replace(f"{MODULE}.", "") if line else "")
    return body, imports


def generate(out_dir: Path) -> Path:
    """Writes out_dir/_core.pyi and returns its path."""
    import asmkin._core as core

    classes = {n for n, v in vars(core).items() if isinstance(v, type) and not n.startswith("_")}
    enums = rf"({'|'.join(sorted(classes))}):{MODULE}"  # a default such as <Mode.lock: 1> is Mode.lock
    with tempfile.TemporaryDirectory() as tmp:
        stubgen = [sys.executable, "-m", "pybind11_stubgen", MODULE, "-o", tmp, "--exit-code"]
        run = subprocess.run([*stubgen, "--enum-class-locations", enums], capture_output=True, text=True)
        if run.returncode:
            sys.exit(f"pybind11-stubgen failed:\n{run.stdout}{run.stderr}")
        package = Path(tmp, *MODULE.split("."))
        single = package.with_suffix(".pyi")
        lines = (single if single.exists() else package / "__init__.pyi").read_text(encoding="utf-8").splitlines()
        main, nested, imports = [], [], []
        for line in lines:
            sub = re.match(r"^from \. import (\w+)$", line)
            if sub:
                body, more = _as_class(sub[1], package, 0)
                nested += body
                imports += more
            else:
                main.append(line)
    first_import = next(i for i, line in enumerate(main) if _IMPORT.match(line))
    extra = [line for line in dict.fromkeys(imports) if line not in main and not line.startswith("__all__")]
    text = "\n".join(main[: first_import + 1] + extra + main[first_import + 1 :] + nested)
    stub = out_dir / "_core.pyi"
    stub.write_text(_named_tuples(_enum_names(_typed_parameters(text, classes), core), core), encoding="utf-8")
    for ruff in (["check", "--fix-only", "--select", "I,F401,RUF022", "--quiet"], ["format", "--quiet"]):
        subprocess.run([sys.executable, "-m", "ruff", *ruff, str(stub)], check=True, cwd=ROOT)
    return stub


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-o", "--out-dir", type=Path, default=ROOT / "python" / "asmkin")
    print(generate(parser.parse_args().out_dir))
    return 0


if __name__ == "__main__":
    sys.exit(main())
