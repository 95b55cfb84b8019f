"""The paper's closed forms, as printed and as corrected (docs/errata.md).

``printed`` holds eqs. (11)-(17), (23)-(24) and (27) exactly as the paper prints them -- the paper's text,
errors included. ``corrected`` holds the same equations derived again from the paper's own geometric
equations (7)-(10), (18)-(22) and (25)-(26). The library's model uses neither; it computes every length
from the geometry (``asmkin.CylinderLinkage``). Each function returns one side of an equation
(``*_lhs``/``*_rhs``) or an auxiliary angle, elementwise over a scalar or array argument.
"""

from typing import NamedTuple, Optional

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

__all__ = ["PAPER_MIN_STEER", "PAPER_RANGES", "PaperRange", "corrected", "printed"]
