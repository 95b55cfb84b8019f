"""`python -m asmkin reproduce --out DIR`: the printed table, ranges.md and ranges.csv, checked against
the paper's numbers (section 5) and against the reference design's computed ranges; Figs. 8-11 and the
drawings of the mechanism and its linkages written as valid PNG and SVG, the sweep as a GIF; without
matplotlib, the table alone and how to get the figures."""

import csv
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import asmkin
import oracles
import pytest
from oracles import PAPER_PITCH

NUMBER = r"[-+]?\d+\.\d+"


TABLES = ["ranges.csv", "ranges.md"]
STEMS = (
    "fig08_steer",
    "fig09_rear_pitch",
    "fig10_front_pitch",
    "fig11_workspace",
    "mechanism_neutral",
    "mechanism_vehicle",
    "mechanism_steer_ends",
    "mechanism_rear_pitch_ends",
    "mechanism_front_pitch_ends",
    "linkage_steer_right",
    "linkage_steer_left",
    "linkage_rear_pitch",
    "linkage_front_pitch",
)
FIGURES = [f"{stem}.{ext}" for stem in STEMS for ext in ("png", "svg")]
SWEEP = "sweep.gif"
ENV = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1", "MPLBACKEND": "Agg"}
#: Runs the CLI with matplotlib made unimportable, as on an install without the [plot] extra.
WITHOUT_MATPLOTLIB = (
    "import sys; sys.modules['matplotlib'] = None; from asmkin.cli import main; sys.exit(main(sys.argv[1:]))"
)


def run(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "asmkin", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,  # a hang guard, not a speed target (speed lives in bench/)
        env=ENV,
    )


@pytest.fixture(scope="module")
def reproduced(tmp_path_factory):
    cwd = tmp_path_factory.mktemp("cwd")
    out = cwd / "nested" / "out"  # does not exist yet
    return run("reproduce", "--out", str(out), cwd=cwd), out


def wrote(stdout):
    return [Path(line.split(" ", 1)[1]) for line in stdout.splitlines() if line.startswith("wrote ")]


def table_lines(text):
    return [line for line in text.splitlines() if line.startswith("|")]


def parse_table(lines):
    cells = [[c.strip() for c in line.strip().strip("|").split("|")] for line in lines]
    header, sep, rows = cells[0], cells[1], cells[2:]
    assert all(re.fullmatch(r"-+", s) for s in sep), sep
    return header, [dict(zip(header, r)) for r in rows]


def pair(text):
    found = re.findall(NUMBER, text)
    assert len(found) == 2, text
    return float(found[0]), float(found[1])


def test_exit_status_and_output(reproduced):
    proc, out = reproduced
    assert proc.returncode == 0, proc.stderr
    assert "Joint ranges" in proc.stdout
    paths = wrote(proc.stdout)
    assert [p.name for p in paths] == ["ranges.md", "ranges.csv", *FIGURES, SWEEP]
    for p in paths:
        assert p.resolve().parent == out.resolve() and p.is_file()
    assert sorted(p.name for p in out.iterdir()) == sorted([*TABLES, *FIGURES, SWEEP])


def png_size(data):
    """(width, height) from a PNG's IHDR chunk, after checking the signature and the chunk order."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    length, kind = struct.unpack(">I4s", data[8:16])
    assert kind == b"IHDR" and length == 13
    width, height = struct.unpack(">II", data[16:24])
    assert data[-12:] == b"\x00\x00\x00\x00IEND\xaeB`\x82"
    return width, height


@pytest.mark.parametrize("name", [f for f in FIGURES if f.endswith(".png")])
def test_figures_are_valid_png(reproduced, name):
    _, out = reproduced
    width, height = png_size((out / name).read_bytes())
    assert width >= 1000 and height >= 800  # 200 dpi
    image = pytest.importorskip("matplotlib.image").imread(out / name)  # decodes the whole image
    assert image.shape[:2] == (height, width)
    assert image[..., :3].std() > 0.05  # not blank


@pytest.mark.parametrize("name", [f for f in FIGURES if f.endswith(".svg")])
def test_figures_are_valid_svg(reproduced, name):
    _, out = reproduced
    root = ET.parse(out / name).getroot()
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    assert float(root.get("width").rstrip("pt")) > 300 and float(root.get("height").rstrip("pt")) > 300
    assert len(list(root.iter("{http://www.w3.org/2000/svg}path"))) > 50  # vector lines and text
    if name.startswith("fig11"):  # the workspace points are embedded as one raster image per panel
        assert len(list(root.iter("{http://www.w3.org/2000/svg}image"))) >= 4


def test_sweep_gif_is_a_looping_animation_of_the_sweep_path(reproduced):
    """3·17 - 2 = 49 frames (sweep_path, n = 17), looping; the frames differ (the mechanism moves)."""
    from PIL import Image, ImageChops

    _, out = reproduced
    with Image.open(out / SWEEP) as gif:
        assert gif.format == "GIF" and gif.n_frames == 49 and gif.info.get("loop") == 0
        gif.seek(0)
        first = gif.convert("RGB")
        gif.seek(12)  # the steer at its lower range end (row 12 of its 17: s = 3π/2)
        assert ImageChops.difference(first, gif.convert("RGB")).getbbox() is not None


def test_without_matplotlib_writes_the_table_and_says_how(tmp_path):
    out = tmp_path / "out"
    proc = subprocess.run(
        [sys.executable, "-c", WITHOUT_MATPLOTLIB, "reproduce", "--out", str(out)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=600,  # a hang guard, not a speed target (speed lives in bench/)
        env=ENV,
    )
    assert proc.returncode == 0, proc.stderr
    assert len(table_lines(proc.stdout)) == 5
    assert [p.name for p in wrote(proc.stdout)] == ["ranges.md", "ranges.csv"]
    assert sorted(p.name for p in out.iterdir()) == TABLES
    assert 'pip install "asmkin[plot]"' in proc.stdout and "matplotlib" in proc.stdout


def test_plotting_without_matplotlib_names_the_extra(tmp_path):
    code = "import sys; sys.modules['matplotlib'] = None\nimport asmkin.plotting"
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert proc.returncode != 0 and 'pip install "asmkin[plot]"' in proc.stderr


def test_no_figures_writes_the_table_only(tmp_path):
    proc = run("reproduce", "--out", str(tmp_path / "out"), "--no-figures", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == TABLES


def test_printed_table_against_the_paper(reproduced):
    proc, _ = reproduced
    header, rows = parse_table(table_lines(proc.stdout))
    assert len(header) == 6 and len(rows) == 3
    joints = [r["joint"].split()[0] for r in rows]
    assert joints == ["steer", "rear_pitch", "front_pitch"]
    by_joint = dict(zip(joints, rows))
    assert "0.40" in by_joint["steer"]["paper [rad]"]
    # pitch: the paper's numbers printed, and the error column computed - paper (the computed column is the
    # reference's ranges, test_printed_table_matches_the_reference_ranges; those against the paper and what
    # limits them: tests/cpp/test_mechanism.cpp and test_reference_design.py)
    for joint, (plo, phi) in PAPER_PITCH.items():
        row = by_joint[joint]
        assert pair(row["paper [rad]"]) == pytest.approx((plo, phi), abs=1e-12)
        clo, chi = pair(row["computed [rad]"])
        assert pair(row["computed - paper [rad]"]) == pytest.approx((clo - plo, chi - phi), abs=1.5e-4)


def test_printed_table_matches_the_reference_ranges(reproduced):
    proc, _ = reproduced
    _, rows = parse_table(table_lines(proc.stdout))
    ranges = asmkin.Mechanism.reference().joint_ranges()
    for row in rows:
        joint = row["joint"].split()[0]
        r = getattr(ranges, joint)
        assert pair(row["computed [rad]"]) == pytest.approx((r.lo, r.hi), abs=5.1e-5)
        assert row["lo limited by"] == f"{r.lo_limit.cylinder.name} {r.lo_limit.kind.name}"
        assert row["hi limited by"] == f"{r.hi_limit.cylinder.name} {r.hi_limit.kind.name}"


def test_ranges_md_is_the_printed_table(reproduced):
    proc, out = reproduced
    md = (out / "ranges.md").read_text()
    assert md.strip().splitlines() == table_lines(proc.stdout)


def test_ranges_csv_has_the_table_cells(reproduced):
    proc, out = reproduced
    header, rows = parse_table(table_lines(proc.stdout))
    with (out / "ranges.csv").open(newline="") as f:
        reader = csv.DictReader(f)
        assert reader.fieldnames == header
        csv_rows = list(reader)
    assert csv_rows == rows


def test_without_out_writes_nothing(tmp_path):
    proc = run("reproduce", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert len(table_lines(proc.stdout)) == 5
    assert "wrote" not in proc.stdout
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("args", [(), ("bogus",), ("reproduce", "--bogus")])
def test_bad_usage_exits_2(tmp_path, args):
    proc = run(*args, cwd=tmp_path)
    assert proc.returncode == 2
    assert "usage" in proc.stderr.lower()


def test_console_script(tmp_path):
    exe = shutil.which("asmkin", path=str(Path(sys.executable).parent))
    if exe is None:
        pytest.skip("the asmkin console script is not installed next to this interpreter")
    proc = subprocess.run([exe, "reproduce"], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert table_lines(proc.stdout) == table_lines(run("reproduce", cwd=tmp_path).stdout)


# ------------------------------------------------------------------- --design FILE: the user's own design

#: The issue-13 task's design as synthesise() chose it (tests/python/oracles.task_synthesis), written out:
#: the file a user gets from asmkin.design_file.to_json(syn.mechanism).
TASK_DESIGN = {
    "chain": {"l1": 0.75, "l2": 0.2, "l3": 0.25, "l4": 0.75},
    "steer": {"ab": 0.177, "cd": 0.293, "ge": 0.208, "gf": 0.025},
    "rear_pitch": {"ab": 0.073, "af": 0.128, "bc": 0.164, "cd": 0.239, "de": 0.02},
    "front_pitch": {"ab": 0.237, "bc": 0.023, "ad": 0.081},
    "cylinder": {"retracted_length": 0.2, "stroke": 0.08},
    "roll_limits": {"lo": -0.5, "hi": 0.5},
}


def task_mechanism():
    d = TASK_DESIGN
    return asmkin.Mechanism(
        asmkin.ChainLengths(**d["chain"]),
        asmkin.SteerGeometry(**d["steer"]),
        asmkin.RearPitchGeometry(**d["rear_pitch"]),
        asmkin.FrontPitchGeometry(**d["front_pitch"]),
        asmkin.CylinderSpec(**d["cylinder"]),
        asmkin.RollLimits(**d["roll_limits"]),
    )


@pytest.fixture(scope="module")
def own_design(tmp_path_factory):
    cwd = tmp_path_factory.mktemp("own")
    (cwd / "mine.json").write_text(json.dumps(TASK_DESIGN))
    return run("reproduce", "--design", "mine.json", "--out", "out", cwd=cwd), cwd / "out"


def test_design_file_writes_its_table_and_figures(own_design):
    proc, out = own_design
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("Joint ranges of the design in mine.json:\n")
    assert [p.name for p in wrote(proc.stdout)] == ["ranges.md", "ranges.csv", *FIGURES, SWEEP]
    assert sorted(p.name for p in out.iterdir()) == sorted([*TABLES, *FIGURES, SWEEP])
    # the table of that design, without the paper's columns
    header, rows = parse_table(table_lines(proc.stdout))
    assert header == ["joint", "computed [rad]", "lo limited by", "hi limited by"]
    ranges = task_mechanism().joint_ranges()
    assert task_mechanism() == oracles.task_synthesis().mechanism
    for row in rows:
        r = getattr(ranges, row["joint"].split()[0])
        assert pair(row["computed [rad]"]) == pytest.approx((r.lo, r.hi), abs=5.1e-5)
        assert row["lo limited by"] == f"{r.lo_limit.cylinder.name} {r.lo_limit.kind.name}"
    assert (out / "ranges.md").read_text().strip().splitlines() == table_lines(proc.stdout)


def test_design_file_figures_are_of_that_design(own_design):
    """Fig. 8 of the design shows its own range ends (the SVG keeps each text as a comment) and none of the
    paper's values, which the reference design's figures show."""
    _, out = own_design
    r = task_mechanism().joint_ranges()
    for stem, joint in (
        ("fig08_steer", "steer"),
        ("fig09_rear_pitch", "rear_pitch"),
        ("fig10_front_pitch", "front_pitch"),
    ):
        svg = (out / f"{stem}.svg").read_text()
        assert "paper" not in svg
        end = getattr(r, joint).hi
        assert f"{end:+.4f} rad" in svg


@pytest.mark.skipif(sys.version_info < (3, 11), reason="tomllib is Python 3.11+")
def test_design_file_in_toml(tmp_path):
    lines = []
    for name, table in TASK_DESIGN.items():
        lines += [f"[{name}]", *(f"{k} = {v!r}" for k, v in table.items()), ""]
    (tmp_path / "mine.toml").write_text("\n".join(lines))
    proc = run("reproduce", "--design", "mine.toml", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert table_lines(proc.stdout)[0] == "| joint | computed [rad] | lo limited by | hi limited by |"
    (tmp_path / "ref.json").write_text(asmkin.design_file.to_json(asmkin.Mechanism.reference()))
    ref = run("reproduce", "--design", "ref.json", cwd=tmp_path)  # the reference by value: the paper's table
    assert table_lines(ref.stdout) == table_lines(run("reproduce", cwd=tmp_path).stdout)


@pytest.mark.parametrize(
    "content, name, reason",
    [
        (None, "none.json", "No such file or directory"),
        (
            {**TASK_DESIGN, "steer": {**TASK_DESIGN["steer"], "abb": 0.1}},
            "bad.json",
            r"steer\.abb: unknown key \(did you mean 'ab'\?\)",
        ),
        ("{", "broken.json", "Expecting property name"),
        ({}, "mine.yaml", r"expected a \.json or \.toml file"),
    ],
)
def test_a_bad_design_file_exits_2_with_one_line(tmp_path, content, name, reason):
    if content is not None:
        (tmp_path / name).write_text(content if isinstance(content, str) else json.dumps(content))
    proc = run("reproduce", "--design", name, "--out", "out", cwd=tmp_path)
    assert proc.returncode == 2
    assert re.fullmatch(rf"asmkin reproduce: --design {re.escape(name)}: .*{reason}.*\n", proc.stderr), proc.stderr
    assert "Traceback" not in proc.stderr and proc.stdout == ""
    assert not (tmp_path / "out").exists()
