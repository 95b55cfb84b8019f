"""The numpydoc pieces that the docstrings of several modules share, each written once."""

from typing import Any, Callable, TypeVar

_F = TypeVar("_F", bound=Callable[..., Any])

#: The pieces of the drawing and writing functions, written for a module-level function's docstring (later
#: lines indented by 4 spaces).
PIECES = {
    "ax": """ax : matplotlib.axes.Axes or None, default None
        The axes to draw into; None for a new bare ``Figure`` (not registered with pyplot).""",
    "fig": """fig : matplotlib.figure.Figure or None, default None
        An empty figure to draw into; None for a new bare ``Figure`` (not registered with pyplot).""",
    "figure": """Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into.""",
    "out": """out : str or pathlib.Path
        The directory, created if needed.""",
    "formats": """formats : sequence of str, default ('png', 'svg')
        The file formats, as matplotlib's ``savefig`` names them.""",
}


def with_pieces(**more: str) -> Callable[[_F], _F]:
    """A decorator that fills the ``{name}`` fields of a function's docstring from PIECES and `more`."""

    def fill(f: _F) -> _F:
        f.__doc__ = (f.__doc__ or "").format(**PIECES, **more)
        return f

    return fill
