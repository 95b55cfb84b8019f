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
    "fig_raises": """Raises
    ------
    ValueError
        `fig` not empty.
    ImportError
        matplotlib is not installed.""",
    "out": """out : str or pathlib.Path
        The directory, created if needed.""",
    "formats": """formats : sequence of str, default ('png', 'svg')
        The file formats, as matplotlib's ``savefig`` names them.""",
    "targets": """targets : Synthesis, mapping or None, default None
        The target range of each joint [rad], drawn with the computed one: an ``asmkin.design.Synthesis``
        (the targets its linkages were synthesised for), or a mapping from joint ("steer", "rear_pitch",
        "front_pitch"; any subset) to (lo, hi) with lo < 0 < hi, for the steer also phi_max for ±phi_max;
        None for none.""",
    "paper": """paper : bool or None, default None
        Whether to draw the paper's values (section 5: a steer beyond 0.4 rad, θr in (−0.22, 0.27) rad, θf
        in (−0.45, 0.5) rad); None draws them for the reference design only (``Mechanism.reference()``,
        compared by value).""",
}


def with_pieces(**more: str) -> Callable[[_F], _F]:
    """A decorator that fills the ``{name}`` fields of a function's docstring from PIECES and `more`."""
    return _filled(PIECES | more)


def with_method_pieces(**more: str) -> Callable[[_F], _F]:
    """:func:`with_pieces` for a method's docstring: the pieces' later lines indented 4 spaces more."""
    return _filled({k: v.replace("\n", "\n    ") for k, v in (PIECES | more).items()})


def _filled(pieces: dict[str, str]) -> Callable[[_F], _F]:
    def fill(f: _F) -> _F:
        f.__doc__ = (f.__doc__ or "").format(**pieces)
        return f

    return fill
