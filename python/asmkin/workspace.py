"""The materialised workspace (section 5, Fig. 11) and its export to CSV, NPZ and PLY: ``asmkin.Workspace``,
defined in the C++ core and returned by ``Mechanism.workspace``."""

from ._core import Workspace

__all__ = ["Workspace"]
