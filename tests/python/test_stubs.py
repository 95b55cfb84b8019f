"""The stub asmkin/_core.pyi is what scripts/gen_stub.py generates from the installed module, and ships.

mypy checks the stub and its users (pyproject.toml [tool.mypy], scripts/lint.sh).
"""

import difflib
import subprocess
import sys
from pathlib import Path

import asmkin

ROOT = Path(__file__).resolve().parents[2]
SOURCE = ROOT / "python" / "asmkin" / "_core.pyi"


def test_the_stub_is_current(tmp_path):
    subprocess.run([sys.executable, str(ROOT / "scripts" / "gen_stub.py"), "-o", str(tmp_path)], check=True)
    fresh = (tmp_path / "_core.pyi").read_text(encoding="utf-8").splitlines(keepends=True)
    committed = SOURCE.read_text(encoding="utf-8").splitlines(keepends=True)
    diff = "".join(difflib.unified_diff(committed, fresh, "python/asmkin/_core.pyi (committed)", "generated"))
    assert diff == "", f"the stub is not current: run `python scripts/gen_stub.py` and commit it\n{diff}"


def test_stub_and_py_typed_ship_with_the_package():
    package = Path(asmkin.__file__).parent
    installed = package / "_core.pyi"
    assert installed.is_file() and (package / "py.typed").is_file(), f"missing in {package}"
    assert installed.read_bytes() == SOURCE.read_bytes(), "the installed stub is stale: reinstall the package"


def test_replace_takes_the_field_keywords():
    # an unknown keyword is refused: row P-34 of the errors table
    m = asmkin.Mechanism.reference()
    for name in ["chain", "steer", "rear_pitch", "front_pitch", "cylinder", "roll_limits"]:
        assert m.replace(**{name: getattr(m, name)}) == m
