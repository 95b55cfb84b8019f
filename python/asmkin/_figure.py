"""The one figure type that asmkin returns: a matplotlib ``Figure`` that shows itself as a PNG in IPython.

asmkin draws on bare ``Figure`` objects (no pyplot, so no global state and no backend of the user's is
touched). A bare Figure has no image form of its own: IPython shows one as an image only while the inline
backend's formatter is registered for ``Figure`` (``%matplotlib inline``); under any other backend, or none,
it prints ``<Figure size ... with N Axes>``. :class:`ShownFigure` adds ``_repr_png_``, which IPython's PNG
formatter calls when no printer is registered for the type. When the inline backend is active its printer
is registered for ``Figure`` and wins for the subclass too (IPython looks printers up along the MRO before
it tries ``_repr_png_``), so the cell shows one image either way. Loaded on first use: it imports matplotlib.
"""

import io
from typing import Literal, Optional

from matplotlib.figure import Figure


class ShownFigure(Figure):
    """A matplotlib ``Figure`` that IPython displays as a PNG whatever backend is active."""

    #: True for a figure whose layout is its picture: :func:`asmkin.plotting.draw_mechanism` fits its 3-D
    #: axes, whose rectangle overfills the figure, so that the drawing and its labels fill the figure.
    #: A tight crop (``savefig(bbox_inches="tight")``, the inline backend, ``_repr_png_``) would take in
    #: that rectangle and add wide blank margins; it keeps the whole figure instead.
    framed = False

    def get_tightbbox(self, renderer=None, bbox_extra_artists=None):  # type: ignore[no-untyped-def]
        if self.framed:
            return self.bbox_inches
        return super().get_tightbbox(renderer, bbox_extra_artists=bbox_extra_artists)

    def _repr_png_(self) -> bytes:
        # savefig renders through the Agg canvas for "png" whatever canvas the figure has; "tight" as
        # the inline backend crops.
        buffer = io.BytesIO()
        self.savefig(buffer, format="png", bbox_inches="tight")
        return buffer.getvalue()


def new_figure(
    width: float, height: float, layout: Optional[Literal["constrained", "tight"]] = "constrained"
) -> ShownFigure:
    """A new :class:`ShownFigure` of `width` × `height` inches, with matplotlib's `layout` engine (None: none)."""
    return ShownFigure(figsize=(width, height), layout=layout)
