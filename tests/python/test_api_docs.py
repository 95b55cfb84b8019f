"""docs/api-python.md and docs/api-cpp.md are what scripts/gen_api_docs.py generates now.

The Python reference is rendered from the installed package (docstrings, the stub _core.pyi, inline
annotations), the C++ reference from the header comments. After changing either, run
`python scripts/gen_api_docs.py` and commit the result.
"""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import gen_api_docs as gen  # noqa: E402

HINT = "not current: run `python scripts/gen_api_docs.py` and commit docs/api-*.md"


def test_the_python_reference_is_current():
    assert (ROOT / "docs" / "api-python.md").read_text(encoding="utf-8") == gen.python_reference(), HINT


def test_the_cpp_reference_is_current():
    assert (ROOT / "docs" / "api-cpp.md").read_text(encoding="utf-8") == gen.cpp_reference(), HINT


def test_the_references_cover_every_public_name():
    python = (ROOT / "docs" / "api-python.md").read_text(encoding="utf-8")
    for item in gen.public_api():
        name = item.qualname.rsplit(".", 1)[-1]
        assert f"`{item.qualname}`" in python or f"**`{name}" in python, item.qualname
    cpp = (ROOT / "docs" / "api-cpp.md").read_text(encoding="utf-8")
    for header in gen.headers():
        assert f"`asmkin/{header.path.name}`" in cpp
        for d in header.declarations:
            assert f"`{d.text}`" in cpp or gen._COMPARISON.search(d.text), d.text
