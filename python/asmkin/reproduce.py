"""Reproduce the paper's results: the joint-range table of section 5 and the abstract, Figs. 8-11, and
drawings of the mechanism and its linkages.

The paper reports: "the maximum steer angle is beyond 0.4 rad, the range of the rear pitch angle is
(-0.22, 0.27) rad, and the range of the front pitch angle is (-0.45, 0.5) rad". The figures are drawn by
:mod:`asmkin.plotting`, which needs matplotlib (``pip install "asmkin[plot]"``); the table does not.
"""

import csv
import importlib
from collections.abc import Sequence
from pathlib import Path
from typing import Optional, Union

from ._core import JointRange, Mechanism
from ._doc import with_pieces
from .paper import PAPER_MIN_STEER, PAPER_RANGES, _shown


def _limit(r: JointRange, end: str) -> str:
    limit = r.lo_limit if end == "lo" else r.hi_limit
    return f"{limit.cylinder.name} {limit.kind.name}"


@with_pieces()
def range_table(mechanism: Mechanism, paper: Optional[bool] = None) -> list[dict[str, str]]:
    """One row per actuated joint: the computed range and what limits each end, and the paper's range.

    Parameters
    ----------
    mechanism : Mechanism
        The design whose ``joint_ranges()`` are tabled, and compared with the paper's
        (:data:`asmkin.paper.PAPER_RANGES`) where `paper` says.
    {paper}

    Returns
    -------
    list of dict of str to str
        Steer, rear pitch, front pitch: each a mapping from column heading (the unit in it, [rad]) to the
        formatted cell: joint, paper, computed, computed − paper, lo and hi limited by; without the paper,
        joint, computed and the limits.

    Raises
    ------
    TypeError
        `mechanism` not a Mechanism; `paper` not a bool or None.
    """
    if not isinstance(mechanism, Mechanism):
        raise TypeError(f"mechanism: expected an asmkin.Mechanism, got {type(mechanism).__name__}")
    ranges = mechanism.joint_ranges()
    compare = _shown(mechanism, paper)
    rows = []
    for p in PAPER_RANGES:
        r = getattr(ranges, p.joint)
        row = {"joint": f"{p.joint} ({p.symbol})"}
        if compare and p.lo is None:
            row["paper [rad]"] = f"+/-(> {PAPER_MIN_STEER:.2f})"
            error = f"phi_max - {PAPER_MIN_STEER:.2f} = {r.hi - PAPER_MIN_STEER:+.4f}"
        elif compare:
            row["paper [rad]"] = f"({p.lo:+.2f}, {p.hi:+.2f})"
            error = f"{r.lo - p.lo:+.4f}, {r.hi - p.hi:+.4f}"
        row["computed [rad]"] = f"({r.lo:+.4f}, {r.hi:+.4f})"
        if compare:
            row["computed - paper [rad]"] = error
        row["lo limited by"], row["hi limited by"] = _limit(r, "lo"), _limit(r, "hi")
        rows.append(row)
    return rows


def format_markdown(rows: list[dict[str, str]]) -> str:
    """The table as GitHub Markdown.

    Parameters
    ----------
    rows : list of dict of str to str
        From :func:`range_table`; the first row's keys are the headings.

    Returns
    -------
    str
        The table, one line a row, a newline at the end.

    Raises
    ------
    ValueError
        `rows` is empty.
    """
    if not rows:
        raise ValueError("rows: no rows to format (range_table gives one per actuated joint)")
    header = list(rows[0])
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row[h] for h in header) + " |" for row in rows]
    return "\n".join(lines) + "\n"


@with_pieces()
def write_tables(rows: list[dict[str, str]], out: Union[str, Path]) -> list[Path]:
    """Write the table as ``ranges.md`` (:func:`format_markdown`) and ``ranges.csv`` into `out`.

    Parameters
    ----------
    rows : list of dict of str to str
        As in :func:`format_markdown`.
    {out}

    Returns
    -------
    list of pathlib.Path
        The Markdown file and the CSV file.

    Raises
    ------
    ValueError
        `rows` is empty.
    OSError
        `out` cannot be created or written.
    """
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
    """Whether matplotlib can be imported, so that :func:`write_figures` can draw.

    Returns
    -------
    bool
        True if ``matplotlib.figure`` imports.
    """
    try:
        importlib.import_module("matplotlib.figure")
    except ImportError:
        return False
    return True


@with_pieces()
def write_figures(mechanism: Mechanism, out: Path, formats: Sequence[str] = ("png", "svg")) -> list[Path]:
    """Write Figs. 8-11 of the paper and the drawings of the mechanism into `out`.

    The pictures are those of :data:`asmkin.plotting.FIGURES` (:func:`asmkin.plotting.save_figures`): the
    paper's figures, the mechanism at neutral and at each actuated joint's range ends, and the schematics of
    the four linkages; then ``sweep.gif``, which sweeps the steer, then the pitches
    (:func:`asmkin.plotting.save_sweep`).

    Parameters
    ----------
    mechanism : Mechanism
        The design drawn.
    {out}
    {formats}

    Returns
    -------
    list of pathlib.Path
        The files written, ``fig08_steer.png`` ... ``linkage_front_pitch.svg``, then ``sweep.gif``.

    Raises
    ------
    ImportError
        matplotlib is missing; the message names :data:`PLOT_INSTALL_HINT`.
    TypeError, ValueError, OSError
        As :func:`asmkin.plotting.save_figures`.
    """
    from .plotting import save_figures, save_sweep  # matplotlib is imported only here

    return [*save_figures(out, mechanism, formats=formats), save_sweep(out, mechanism)]
