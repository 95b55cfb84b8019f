"""Reproduce the paper's results: the joint-range table of section 5 and the abstract, and Figs. 8-11.

The paper reports: "the maximum steer angle is beyond 0.4 rad, the range of the rear pitch angle is
(-0.22, 0.27) rad, and the range of the front pitch angle is (-0.45, 0.5) rad". The figures are drawn by
:mod:`asmkin.plotting`, which needs matplotlib (``pip install "asmkin[plot]"``); the table does not.
"""

import csv
import importlib
from collections.abc import Sequence
from pathlib import Path
from typing import Union

from ._core import JointRange, Mechanism
from .paper import PAPER_MIN_STEER, PAPER_RANGES


def _limit(r: JointRange, end: str) -> str:
    limit = r.lo_limit if end == "lo" else r.hi_limit
    return f"{limit.cylinder.name} {limit.kind.name}"


def range_table(mechanism: Mechanism) -> list[dict[str, str]]:
    """One row per actuated joint: the paper's range, the computed one, and what limits each end."""
    if not isinstance(mechanism, Mechanism):
        raise TypeError(f"mechanism: expected an asmkin.Mechanism, got {type(mechanism).__name__}")
    ranges = mechanism.joint_ranges()
    rows = []
    for p in PAPER_RANGES:
        r = getattr(ranges, p.joint)
        if p.lo is None:
            paper = f"+/-(> {PAPER_MIN_STEER:.2f})"
            error = f"phi_max - {PAPER_MIN_STEER:.2f} = {r.hi - PAPER_MIN_STEER:+.4f}"
        else:
            paper = f"({p.lo:+.2f}, {p.hi:+.2f})"
            error = f"{r.lo - p.lo:+.4f}, {r.hi - p.hi:+.4f}"
        rows.append(
            {
                "joint": f"{p.joint} ({p.symbol})",
                "paper [rad]": paper,
                "computed [rad]": f"({r.lo:+.4f}, {r.hi:+.4f})",
                "computed - paper [rad]": error,
                "lo limited by": _limit(r, "lo"),
                "hi limited by": _limit(r, "hi"),
            }
        )
    return rows


def format_markdown(rows: list[dict[str, str]]) -> str:
    """The table as GitHub Markdown."""
    if not rows:
        raise ValueError("rows: no rows to format (range_table gives one per actuated joint)")
    header = list(rows[0])
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row[h] for h in header) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def write_tables(rows: list[dict[str, str]], out: Union[str, Path]) -> list[Path]:
    """Writes ranges.md and ranges.csv into the directory `out` (created if missing); returns their paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    md, csv_path = out / "ranges.md", out / "ranges.csv"
    md.write_text(format_markdown(rows))
    with csv_path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    return [md, csv_path]


#: How to get what the figures need.
PLOT_INSTALL_HINT = 'pip install "asmkin[plot]"'


def figures_available() -> bool:
    """True if matplotlib can be imported, so that :func:`write_figures` can draw."""
    try:
        importlib.import_module("matplotlib.figure")
    except ImportError:
        return False
    return True


def write_figures(mechanism: Mechanism, out: Path, formats: Sequence[str] = ("png", "svg")) -> list[Path]:
    """Writes Figs. 8-11 of the paper into `out` (``fig08_steer.png`` ... ``fig11_workspace.svg``, see
    ``asmkin.plotting.FIGURES``); returns their paths. Raises ImportError, naming
    :data:`PLOT_INSTALL_HINT`, if matplotlib is missing."""
    from .plotting import save_figures  # matplotlib is imported only here

    return save_figures(out, mechanism, formats=formats)
