"""Every examples/python/*.py runs to completion in a fresh interpreter (skipped while there is none)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES_DIR = Path(__file__).resolve().parents[2] / "examples" / "python"
EXAMPLES = sorted(EXAMPLES_DIR.glob("*.py")) if EXAMPLES_DIR.is_dir() else []


@pytest.mark.skipif(not EXAMPLES, reason=f"no examples in {EXAMPLES_DIR} yet")
@pytest.mark.parametrize("script", EXAMPLES or [None], ids=[p.name for p in EXAMPLES] or ["none"])
def test_example_runs(script, tmp_path):
    env = {**os.environ, "MPLBACKEND": "Agg", "PYTHONDONTWRITEBYTECODE": "1"}
    proc = subprocess.run(
        [sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=120, env=env
    )
    assert proc.returncode == 0, (
        f"{script.name} exited {proc.returncode}\n--- stdout\n{proc.stdout}\n--- stderr\n{proc.stderr}"
    )
    assert "Traceback" not in proc.stderr


ROOT = EXAMPLES_DIR.parents[1]


def test_readme_shows_the_pictures_that_scripts_readme_images_writes():
    """The README's images are the committed files under docs/images/, and those are what the script writes:
    its stems of plotting.FIGURES as PNG, and the sweep GIF."""
    import importlib.util
    import re

    from asmkin import plotting
    from PIL import Image

    spec = importlib.util.spec_from_file_location("readme_images", ROOT / "scripts" / "readme_images.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    assert set(script.STEMS) <= {stem for stem, _ in plotting.FIGURES}
    written = sorted([f"{stem}.png" for stem in script.STEMS] + [plotting.SWEEP_GIF])
    shown = re.findall(r"!\[[^\]]+\]\(docs/images/([^)]+)\)", (ROOT / "README.md").read_text())
    assert sorted(shown) == written
    assert sorted(p.name for p in (ROOT / "docs" / "images").iterdir()) == written
    for name in written:
        with Image.open(ROOT / "docs" / "images" / name) as image:
            assert image.format == ("GIF" if name.endswith(".gif") else "PNG") and min(image.size) >= 300


def test_readme_design_your_own_is_the_example_script():
    """The README's "Design your own" block is examples/python/design_your_own.py after its docstring, line for
    line, so that what the README shows is what test_example_runs runs."""
    import re

    section = (ROOT / "README.md").read_text().split("## Design your own\n", 1)[1].split("\n## ", 1)[0]
    (block,) = re.findall(r"```python\n(.*?)```", section, re.S)
    script = (EXAMPLES_DIR / "design_your_own.py").read_text()
    assert block == script.split('"""', 2)[2].lstrip("\n")
