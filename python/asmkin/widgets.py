"""An explorer of the mechanism in Jupyter: sliders, a live drawing and a table of the cylinders.

:func:`explore` returns an :class:`Explorer`; shown as a cell's value it displays its widgets. Needs ipywidgets
and matplotlib (``pip install "asmkin[widgets]"``); loaded on first use, like :mod:`asmkin.plotting`.

>>> from asmkin import Mechanism, widgets
>>> ex = widgets.explore(Mechanism.reference())      # doctest: +SKIP
>>> ex.sliders["phi"].value = 0.3                    # doctest: +SKIP  (the drawing and the table follow)
"""

import html
import math
from typing import Any, Optional

try:
    import ipywidgets
except ImportError as exc:  # pragma: no cover - depends on the environment
    raise ImportError('asmkin.widgets needs ipywidgets: pip install "asmkin[widgets]"') from exc

from ._core import CylinderLengths, Mechanism, Mode
from .pins import _check_mechanism, stroke_margins
from .plotting import _check_view, draw_mechanism

__all__ = ["NEAR_END", "Explorer", "explore"]

#: A cylinder is *near an end* of its stroke when its margin (:func:`asmkin.stroke_margins`) is below this
#: fraction of the stroke; its row of the table is then red.
NEAR_END = 0.10

# The joints' sliders: (name, label) of θr, φ, ψ, θf; the cylinders' of the ACTIVE mode: (name, label, the
# joint it drives). One steer slider: BC's length fixes φ, and AD follows (eqs. (11), (12)).
_JOINTS = (("theta_r", "θr [rad]"), ("phi", "φ [rad]"), ("psi", "ψ [rad]"), ("theta_f", "θf [rad]"))
_CYLINDERS = (("steer_right", "steer BC [mm]", "steer"), ("rear_pitch", "rear EF [mm]", "rear_pitch"),
              ("front_pitch", "front CD [mm]", "front_pitch"))  # fmt: skip
_RANGE = {"theta_r": "rear_pitch", "phi": "steer", "theta_f": "front_pitch"}
_MM = 1e3


class Explorer:
    """The explorer :func:`explore` returns: its sliders, table and drawing, and the widget holding them.

    Attributes
    ----------
    mechanism : Mechanism
        The mechanism explored.
    mode : {'joints', 'active'}
        What the sliders set: the four joint angles [rad], or the three cylinder lengths [mm] and ψ [rad].
    view : {'articulation', 'vehicle'}
        What the drawing frames (as :func:`asmkin.plotting.draw_mechanism` takes it).
    sliders : dict of str to ipywidgets.FloatSlider
        By name: ``theta_r``, ``phi``, ``psi``, ``theta_f``; in ACTIVE mode ``steer_right``, ``rear_pitch``,
        ``front_pitch`` [mm] and ``psi``.
    table : ipywidgets.HTML
        The cylinder lengths and stroke margins [mm] at the configuration; a row is red near an end
        (:data:`NEAR_END`).
    image : ipywidgets.Image
        The drawing (:func:`asmkin.plotting.draw_mechanism`) as a PNG.
    figure : matplotlib.figure.Figure
        The figure of the current drawing.
    widget : ipywidgets.VBox
        The sliders, the drawing and the table, as Jupyter shows them.
    """

    def __init__(self, m: Mechanism, mode: str, view: str) -> None:
        self.mechanism = m
        self.mode = mode
        self.view = view
        ranges = m.joint_ranges()
        slide = {"continuous_update": False, "readout_format": ".3f", "layout": {"width": "32em"}}
        self.sliders: dict[str, Any] = {}
        if mode == "joints":
            for name, label in _JOINTS:
                lo, hi = (m.roll_limits.lo, m.roll_limits.hi) if name == "psi" else getattr(ranges, _RANGE[name])
                self.sliders[name] = ipywidgets.FloatSlider(0.0, min=lo, max=hi, step=0.001, description=label, **slide)
        else:
            # A cylinder's slider spans the lengths of its joint's range, which lie within the stroke, rounded
            # inwards to its 0.01 mm steps so that every value maps back into the range.
            neutral = m.cylinder_lengths(0.0, 0.0, 0.0)
            for name, label, joint in _CYLINDERS:
                ends = []
                r = getattr(ranges, joint)
                for a in (r.lo, r.hi):
                    angles = {"theta_r": 0.0, "phi": 0.0, "theta_f": 0.0, _ANGLE[joint]: a}
                    ends.append(float(getattr(m.cylinder_lengths(**angles), name)) * _MM)
                lo, hi = math.ceil(min(ends) * 100) / 100, math.floor(max(ends) * 100) / 100
                self.sliders[name] = ipywidgets.FloatSlider(
                    float(getattr(neutral, name)) * _MM, min=lo, max=hi, step=0.01, description=label, **slide
                )
            self.sliders["psi"] = ipywidgets.FloatSlider(
                0.0, min=m.roll_limits.lo, max=m.roll_limits.hi, step=0.001, description="ψ [rad]", **slide
            )
        self.table = ipywidgets.HTML()
        self.image = ipywidgets.Image(format="png")
        self.figure: Any = None
        self._held = False  # set() moves several sliders and redraws once
        for s in self.sliders.values():
            s.observe(self._moved, names="value")
        self.widget = ipywidgets.VBox([*self.sliders.values(), self.table, self.image])
        self.update()

    @property
    def q(self) -> tuple[float, float, float, float]:
        """The configuration (θr, φ, ψ, θf) [rad] the sliders set; in ACTIVE mode through ``m.joint_angles``."""
        v = {name: s.value for name, s in self.sliders.items()}
        if self.mode == "joints":
            return (v["theta_r"], v["phi"], v["psi"], v["theta_f"])
        a = self.mechanism.joint_angles(
            steer_right=v["steer_right"] / _MM, rear_pitch=v["rear_pitch"] / _MM, front_pitch=v["front_pitch"] / _MM
        )
        return (float(a.theta_r), float(a.phi), v["psi"], float(a.theta_f))

    def _moved(self, _change: Any) -> None:
        if not self._held:
            self.update()

    def set(self, **values: float) -> None:
        """Move several sliders (by name, in their units), then redraw once.

        Raises
        ------
        KeyError
            A name that is not one of :attr:`sliders`.
        """
        unknown = sorted(set(values) - set(self.sliders))
        if unknown:
            raise KeyError(f"{unknown[0]!r}: not a slider of this explorer; expected one of {sorted(self.sliders)}")
        self._held = True
        try:
            for name, value in values.items():
                self.sliders[name].value = value
        finally:
            self._held = False
        self.update()

    def update(self) -> None:
        """Redraw the drawing and the table at the sliders' configuration (the sliders call it)."""
        q, m = self.q, self.mechanism
        lengths = m.cylinder_lengths(q=q)
        margins = stroke_margins(m, q=q)
        self.table.value = _table(lengths, margins, m.cylinder.stroke)
        self.figure = draw_mechanism(m, q=q, view=self.view).figure
        self.image.value = self.figure._repr_png_()

    def _ipython_display_(self) -> None:
        from IPython.display import display

        display(self.widget)


# The joint-angle argument of m.cylinder_lengths that a cylinder's joint is.
_ANGLE = {"steer": "phi", "rear_pitch": "theta_r", "front_pitch": "theta_f"}


def _table(lengths: CylinderLengths, margins: CylinderLengths, stroke: float) -> str:
    """The HTML table: a row a cylinder, its length and margin [mm] to 0.1 mm; red where margin < NEAR_END·stroke."""
    rows = []
    for name in CylinderLengths._fields:
        margin = float(getattr(margins, name))
        near = margin < NEAR_END * stroke
        style = ' style="color:#c00000;font-weight:bold"' if near else ""
        rows.append(
            f'<tr class="{"near" if near else "ok"}" data-cylinder="{name}"{style}><td>{html.escape(name)}</td>'
            f"<td>{float(getattr(lengths, name)) * _MM:.1f}</td><td>{margin * _MM:.1f}</td></tr>"
        )
    head = "<tr><th>cylinder</th><th>length [mm]</th><th>stroke margin [mm]</th></tr>"
    return f"<table>{head}{''.join(rows)}</table>"


def explore(m: Optional[Mechanism] = None, *, mode: Any = "joints", view: str = "articulation") -> Explorer:
    """Sliders for the mechanism's configuration, a live drawing of it and a table of its cylinders.

    The drawing is :func:`asmkin.plotting.draw_mechanism` at the sliders' configuration; the table gives each
    cylinder's length (``m.cylinder_lengths``, eqs. (11), (12), (22), (25)) and stroke margin
    (:func:`asmkin.stroke_margins`) [mm], its row red when the margin is below :data:`NEAR_END` (10 %) of the
    stroke. The sliders redraw when released.

    Parameters
    ----------
    m : Mechanism or None, default None
        The mechanism; None for ``Mechanism.reference()``.
    mode : {'joints', 'active'} or Mode, default 'joints'
        'joints': sliders for θr, φ, θf within ``m.joint_ranges()`` and ψ within ``m.roll_limits`` [rad].
        'active' (or ``Mode.active``, the cylinders driving their joints, section 2): sliders for the
        lengths of the steer cylinder BC, the rear pitch cylinders EF and the front pitch cylinder CD [mm],
        each over the lengths of its joint's range, mapped to the angles by ``m.joint_angles``; and ψ.
    view : {'articulation', 'vehicle'}, default 'articulation'
        What the drawing frames: the cylinders and pins between the units' near ends, or the whole vehicle
        (:func:`asmkin.plotting.draw_mechanism`).

    Returns
    -------
    Explorer
        Its ``widget`` shows in Jupyter as the value of a cell; ``sliders``, ``table`` and ``figure`` let
        code drive and read it.

    Raises
    ------
    TypeError
        `m` not a Mechanism (or None).
    ValueError
        `mode` not 'joints', 'active' or ``Mode.active``; `view` not 'articulation' or 'vehicle'.
    """
    m = Mechanism.reference() if m is None else _check_mechanism(m)
    if mode is Mode.active:
        mode = "active"
    if mode not in ("joints", "active"):
        raise ValueError(f"mode = {mode!r}: must be 'joints', 'active' or Mode.active")
    return Explorer(m, mode, _check_view(view))
