"""The ``asmkin`` console command."""

import argparse
import sys
from pathlib import Path
from typing import List, Optional

from ._core import Mechanism
from .reproduce import format_markdown, range_table, write_tables


def _reproduce(args: argparse.Namespace) -> int:
    rows = range_table(Mechanism.reference())
    print("Joint ranges of the reference design, paper against computed:\n")
    print(format_markdown(rows))
    if args.out is not None:
        for path in write_tables(rows, Path(args.out)):
            print(f"wrote {path}")
    return 0


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="asmkin", description="Kinematics of a 4-DOF articulated steering mechanism.")
    commands = parser.add_subparsers(dest="command", required=True)
    reproduce = commands.add_parser("reproduce", help="print the paper's range table, computed; write it with --out")
    reproduce.add_argument("--out", metavar="DIR", help="directory for ranges.md and ranges.csv")
    reproduce.set_defaults(run=_reproduce)
    args = parser.parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
