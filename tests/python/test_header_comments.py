"""The rule that every public C++ declaration has a comment is Doxygen's (docs/Doxyfile: WARN_IF_UNDOCUMENTED,
WARN_AS_ERROR), run on the real headers by the docs build (scripts/docs.sh). Here: that the filter which
reads the headers' `//` comments for Doxygen (docs/doxygen_filter.py) keeps their rules, and that Doxygen
with that configuration does report a gap.
"""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parents[2] / "docs"
sys.path.insert(0, str(DOCS))
from doxygen_filter import filtered  # noqa: E402

EXAMPLE = """#pragma once
// An example.
namespace asmkin {
// Documented.
struct A {
    double x;  // trailing, continued
               // on the line below
    double y;

    double z;
    bool operator==(const A& o) const { return x == o.x; }
};
// f and g.
double f(double a,
         double b);
double g();

double h();
namespace detail {
double internal();
}  // namespace detail
}  // namespace asmkin
"""


def test_the_filter_keeps_the_lines_and_reads_the_comments():
    out = filtered(EXAMPLE.splitlines())
    assert len(out) == len(EXAMPLE.splitlines())  # Doxygen's warnings point at the header's own lines
    assert out[0] == "/// \\file" and out[1] == "/// An example."
    assert out[5] == "    double x;  ///< trailing, continued"
    assert out[6] == "               ///< on the line below"
    assert out[7] == "    double y;  ///< trailing, continued on the line below"  # follows x in its block
    assert out[9] == "    double z;"
    assert out[14] == "         double b);" and out[15] == "double g();  ///< f and g."
    assert out[17] == "double h();"
    assert out[20] == "}  // namespace detail"


@pytest.mark.skipif(shutil.which("doxygen") is None, reason="Doxygen (Debian's doxygen) is not installed")
def test_doxygen_reports_each_undocumented_declaration(tmp_path):
    (tmp_path / "example.hpp").write_text(EXAMPLE, encoding="utf-8")
    config = (DOCS / "Doxyfile").read_text(encoding="utf-8")
    config += f"INPUT = {tmp_path}\nEXCLUDE =\nOUTPUT_DIRECTORY = {tmp_path / 'out'}\n"
    run = subprocess.run(["doxygen", "-"], input=config, cwd=DOCS, capture_output=True, text=True)
    assert run.returncode != 0
    gaps = sorted(line.split(": error: ")[1] for line in run.stderr.splitlines() if ": error: " in line)
    assert gaps == [
        "Member h() (function) of namespace asmkin is not documented.",
        "Member z (variable) of struct asmkin::A is not documented.",
    ]
