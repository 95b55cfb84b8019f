"""The paper's closed forms, as printed and as corrected (docs/errata.md).

``printed`` holds eqs. (11)-(17), (23)-(24) and (27) exactly as the paper prints them -- the paper's text,
errors included. ``corrected`` holds the same equations derived again from the paper's own geometric
equations (7)-(10), (18)-(22) and (25)-(26). The library's model uses neither; it computes every length
from the geometry (``asmkin.CylinderLinkage``). Each function returns one side of an equation
(``*_lhs``/``*_rhs``) or an auxiliary angle, elementwise over a scalar or array argument.

``PAPER_RANGES`` and ``PAPER_MIN_STEER`` are the joint ranges the paper states (section 5 and the abstract),
which ``asmkin.reproduce`` and ``asmkin.plotting`` compare the computed ranges with. The drawings show them
for the reference design only, unless asked (``paper=True``): for another design they are noise.
"""

from typing import Any, NamedTuple, Optional

from ._core import Mechanism
from ._core import paper as _paper

printed = _paper.printed
corrected = _paper.corrected


class PaperRange(NamedTuple):
    """A range as the paper states it [rad]; None where the paper gives only a bound."""

    joint: str  #: field of JointRanges
    symbol: str  #: the paper's symbol
    lo: Optional[float]  #: lower end [rad], None if not stated
    hi: Optional[float]  #: upper end [rad], None if not stated
    statement: str  #: the paper's words


#: The ranges of section 5 as the paper states them, one PaperRange per joint.
PAPER_RANGES = (
    PaperRange("steer", "phi", None, None, "symmetric, maximum steer angle beyond 0.4 rad"),
    PaperRange("rear_pitch", "theta_r", -0.22, 0.27, "(-0.22, 0.27) rad"),
    PaperRange("front_pitch", "theta_f", -0.45, 0.50, "(-0.45, 0.5) rad"),
)

#: The paper's bound on the maximum steer angle [rad].
PAPER_MIN_STEER = 0.40


def _shown(mechanism: Mechanism, paper: Any) -> bool:
    """Whether a drawing of `mechanism` shows the paper's values: `paper` if True or False; if None, whether
    `mechanism` is the reference design (``Mechanism.reference()``, compared by value), whose ranges are the
    paper's. TypeError for another `paper`."""
    if paper is None:
        return bool(mechanism == Mechanism.reference())
    if not isinstance(paper, bool):
        raise TypeError(f"paper: expected True, False or None (the reference design only), got {type(paper).__name__}")
    return paper


__all__ = ["PAPER_MIN_STEER", "PAPER_RANGES", "PaperRange", "corrected", "printed"]
