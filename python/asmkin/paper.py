"""The paper's closed forms, as printed and as corrected (docs/errata.md).

``printed`` holds eqs. (11)-(17), (23)-(24) and (27) exactly as the paper prints them -- the paper's text,
errors included. ``corrected`` holds the same equations derived again from the paper's own geometric
equations (7)-(10), (18)-(22) and (25)-(26). The library's model uses neither; it computes every length
from the geometry (``asmkin.CylinderLinkage``). Each function returns one side of an equation
(``*_lhs``/``*_rhs``) or an auxiliary angle, elementwise over a scalar or array argument.
"""

from ._core import paper as _paper

printed = _paper.printed
corrected = _paper.corrected

__all__ = ["corrected", "printed"]
