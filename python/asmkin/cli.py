"""The ``asmkin`` console command."""

import argparse
import sys
from pathlib import Path
from typing import Optional

from . import design_file
from ._core import Mechanism
from .reproduce import PLOT_INSTALL_HINT, figures_available, format_markdown, range_table, write_figures, write_tables


def _reproduce(args: argparse.Namespace) -> int:
    if args.design is None:
        m, what = Mechanism.reference(), "the reference design, paper against computed"
    else:
        try:
            m, what = design_file.load(args.design), f"the design in {args.design}"
        except (OSError, TypeError, ValueError) as exc:  # unreadable, not a design: one line, no traceback
            reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else exc
            print(f"asmkin reproduce: --design {args.design}: {reason}", file=sys.stderr)
            return 2
    rows = range_table(m)
    print(f"Joint ranges of {what}:\n")
    print(format_markdown(rows))
    if args.out is None:
        print("Pass --out DIR to write the table (Markdown, CSV), Figs. 8-11 and the drawings (PNG, SVG, GIF).")
        return 0
    if not args.out:
        print("asmkin reproduce: --out '': give a directory", file=sys.stderr)
        return 2
    out = Path(args.out)
    try:
        for path in write_tables(rows, out):
            print(f"wrote {path}")
        if args.no_figures:
            return 0
        if not figures_available():
            print(
                f"Figs. 8-11 and the drawings not written: they need matplotlib, which is not installed. To get them: "
                f"{PLOT_INSTALL_HINT}"
            )
            return 0
        for path in write_figures(m, out):
            print(f"wrote {path}")
    except OSError as exc:  # a file where the directory should be, no permission, a full disk: one line, no traceback
        print(f"asmkin reproduce: --out {args.out}: cannot write there: {exc.strerror or exc}", file=sys.stderr)
        return 1
    return 0


def main(argv: Optional[list[str]] = None) -> int:
    """The ``asmkin`` command: ``asmkin reproduce [--design FILE] [--out DIR] [--no-figures]``.

    Parameters
    ----------
    argv : list of str or None, default None
        The arguments; None for ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit status: 0, 1 if a file cannot be written, 2 for ``--out ''`` or a ``--design`` file that
        cannot be read or holds no valid design.

    Raises
    ------
    SystemExit
        For ``--help`` and for arguments argparse refuses (status 2).
    """
    parser = argparse.ArgumentParser(prog="asmkin", description="Kinematics of a 4-DOF articulated steering mechanism.")
    commands = parser.add_subparsers(dest="command", required=True)
    reproduce = commands.add_parser(
        "reproduce",
        help="print the paper's range table, computed (or that of --design FILE); write it, Figs. 8-11 and the "
        "drawings with --out",
    )
    reproduce.add_argument(
        "--out",
        metavar="DIR",
        help="directory for ranges.md, ranges.csv, the figures fig08_steer ... fig11_workspace and the drawings "
        "mechanism_* and linkage_* (.png, .svg), and sweep.gif",
    )
    reproduce.add_argument(
        "--design",
        metavar="FILE",
        help="the design to tabulate and draw instead of the reference design: a .json (asmkin.design_file.to_json) "
        "or .toml file of the Mechanism's dimensions [m, rad]; the paper's values are then left out",
    )
    reproduce.add_argument("--no-figures", action="store_true", help="with --out, write the table only")
    reproduce.set_defaults(run=_reproduce)
    args = parser.parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
