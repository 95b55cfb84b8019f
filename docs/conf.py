"""Sphinx configuration of the asmkin site: `sphinx-build -W docs <outdir>` (scripts/docs.sh also checks
the result in a browser). Needs `pip install ".[docs]"` and Debian's doxygen.

The chapters are the Markdown pages of docs/ (MyST); the Python API comes from the installed module's
docstrings (autodoc, numpydoc sections read by napoleon), the C++ API from the headers' comments
(Doxygen's XML read by Breathe; docs/Doxyfile makes an undocumented declaration an error); the notebooks
(docs/notebooks links to notebooks/) are executed at build time by myst-nb, which renders their figures.
"""

import os
import subprocess
from pathlib import Path

import asmkin

DOCS = Path(__file__).resolve().parent

project = "asmkin"
author = "the asmkin authors"
copyright = "the asmkin authors, MIT licence"
release = version = asmkin.__version__

extensions = ["myst_nb", "sphinx.ext.autodoc", "sphinx.ext.napoleon", "sphinx.ext.mathjax", "breathe"]
exclude_patterns = ["_build", "notebooks/.ipynb_checkpoints"]
suppress_warnings = [
    "duplicate_declaration.cpp",  # each header's section declares `namespace asmkin` again
]

myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3

autodoc_default_options = {"members": True, "undoc-members": True}
autodoc_member_order = "bysource"
napoleon_google_docstring = False
napoleon_numpy_docstring = True
# numpydoc types are prose ("numpy.ndarray, shape (N, 3)"), not cross-references: rendered as they are, the
# word "shape" is not looked up among the attributes of that name.
napoleon_use_param = False
napoleon_use_rtype = False
# An Attributes section lists the fields autodoc documents as members too: as :ivar: they are not
# described twice.
napoleon_use_ivar = True

nb_execution_mode = "force"  # the notebooks are committed without outputs
nb_execution_timeout = 300
nb_execution_raise_on_error = True
nb_merge_streams = True

breathe_default_project = "asmkin"
breathe_default_members = ("members",)

html_theme = "alabaster"
html_title = f"asmkin {release}"
html_theme_options = {"page_width": "1240px", "sidebar_width": "260px"}


def _doxygen(app) -> None:
    """Runs Doxygen into the doctree directory and points Breathe at its XML; a warning is an error."""
    out = Path(app.doctreedir) / "doxygen"
    out.mkdir(parents=True, exist_ok=True)
    run = subprocess.run(
        ["doxygen", "Doxyfile"],
        cwd=DOCS,
        env={**os.environ, "ASMKIN_DOXYGEN_OUT": str(out)},
        capture_output=True,
        text=True,
    )
    if run.returncode:
        raise RuntimeError(f"doxygen failed (docs/Doxyfile):\n{run.stdout}{run.stderr}")
    app.config.breathe_projects = {"asmkin": str(out / "xml")}


def _python_sections() -> str:
    """An automodule section for asmkin and each public submodule (a module with `__all__` shows what it
    lists, imported or not); asmkin's own section leaves out the names it re-exports from the submodules,
    whose sections show them. In eval-rst, because autodoc writes reST."""
    import importlib
    import pkgutil

    names = sorted(m.name for m in pkgutil.iter_modules(asmkin.__path__) if not m.name.startswith("_"))
    modules = [importlib.import_module(f"asmkin.{n}") for n in names]
    again = {n for m in modules for n in getattr(m, "__all__", [])} | set(names)
    options = {"asmkin": f"   :exclude-members: {', '.join(sorted(again))}\n"}
    return "\n".join(
        f"## `{name}`\n\n```{{eval-rst}}\n.. automodule:: {name}\n{options.get(name, '')}```\n"
        for name in ["asmkin"] + [m.__name__ for m in modules]
    )


def _cpp_sections() -> str:
    """A doxygenfile section for each public header."""
    headers = sorted((DOCS.parent / "cpp" / "include" / "asmkin").glob("*.hpp"))
    return "\n".join(f"## `asmkin/{h.name}`\n\n```{{doxygenfile}} {h.name}\n```\n" for h in headers)


def _add_sections(app, docname: str, source: list) -> None:
    if docname == "api/python":
        source[0] += "\n" + _python_sections()
    elif docname == "api/cpp":
        source[0] += "\n" + _cpp_sections()


def setup(app):
    app.connect("builder-inited", _doxygen)
    app.connect("source-read", _add_sections)
