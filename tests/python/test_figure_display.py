"""Every figure asmkin returns shows as an image in IPython whatever matplotlib backend is active
(asmkin._figure): the display bundle IPython's DisplayFormatter builds holds an image/png, once, both with no
backend integration and with the inline backend's printer registered."""

import base64
import io
import re
import types
from pathlib import Path

import asmkin
import numpy as np
import pytest
from asmkin import design, plotting, transmission_plot
from IPython.core.formatters import DisplayFormatter
from IPython.core.pylabtools import print_figure, select_figure_formats
from matplotlib.image import imread

M = asmkin.Mechanism.reference()
T = np.linspace(0, 10, 41)

# One cheap call of each function that returns a new figure.
FIGURES = {
    "fig08_steer": lambda: plotting.fig08_steer(n=21),
    "fig09_rear_pitch": lambda: plotting.fig09_rear_pitch(n=21),
    "fig10_front_pitch": lambda: plotting.fig10_front_pitch(n=21),
    "fig11_workspace": lambda: plotting.fig11_workspace(n_steer=5, n_rear=3, n_front=5),
    "plot_transmission": lambda: transmission_plot.plot_transmission(M, force=1e4, samples=11),
    "plot_path": lambda: asmkin.plot_path(M.articulated_path(T, 0.3 * np.sin(0.5 * T))),
    "plot_nose_rise": lambda: asmkin.plot_nose_rise(M.nose_rise(11)),
    "draw_mechanism": lambda: plotting.draw_mechanism(M, phi=0.2).figure,
    "draw_linkage": lambda: plotting.draw_linkage(M, asmkin.Cylinder.front_pitch, 0.2).figure,
    "plot_turning_radius": lambda: asmkin.plot_turning_radius(M, samples=11),
    "plot_mode_stops": lambda: asmkin.modes.plot_mode_stops(M, samples=11),
    "RangeSensitivity.plot": lambda: design.range_sensitivity(M).plot(),
    "ToleranceResult.plot": lambda: design.monte_carlo_ranges(M, 1e-4, samples=200, seed=1).plot(bins=10),
}


def png_size(data):
    """(width, height) [px] of a PNG given as bytes or base64 text, read back by matplotlib."""
    raw = base64.b64decode(data) if isinstance(data, str) else data
    assert raw[:8] == b"\x89PNG\r\n\x1a\n"
    image = imread(io.BytesIO(raw), format="png")
    return image.shape[1], image.shape[0]


@pytest.fixture(scope="module", params=sorted(FIGURES))
def figure(request):
    return FIGURES[request.param]()


def test_without_a_backend_integration_the_bundle_holds_a_png(figure):
    data, _ = DisplayFormatter().format(figure)
    assert sorted(data) == ["image/png", "text/plain"]
    assert data["text/plain"].startswith("<") and "Figure size" in data["text/plain"]
    # A picture of the whole figure, cropped tight (savefig.dpi is "figure" by default): near its size in pixels.
    width, height = png_size(data["image/png"])
    full_w, full_h = figure.get_size_inches() * figure.dpi
    assert 0.7 * full_w < width < 1.3 * full_w and 0.7 * full_h < height < 1.3 * full_h


def test_with_the_inline_backend_its_printer_gives_the_one_png():
    # What %matplotlib inline does to the shell's formatters (IPython.core.pylabtools); the same lookup for
    # every ShownFigure, so one figure shows it.
    figure = FIGURES["fig08_steer"]()
    formatter = DisplayFormatter()
    select_figure_formats(types.SimpleNamespace(display_formatter=formatter), {"png"})
    data, _ = formatter.format(figure)
    assert sorted(data) == ["image/png", "text/plain"]
    # The inline printer's base64 text, not ShownFigure._repr_png_'s bytes: the printer registered for Figure
    # wins for the subclass, so the cell shows one image.
    assert formatter.formatters["image/png"].lookup(figure).func is print_figure
    assert isinstance(data["image/png"], str) and png_size(data["image/png"]) == png_size(figure._repr_png_())


def test_every_figure_is_made_by_the_one_factory():
    # A new figure anywhere else in the package would be a bare Figure again, text in Jupyter.
    package = Path(asmkin.__file__).parent
    makers = {
        p.name
        for p in package.glob("*.py")
        if p.name != "_figure.py" and re.search(r"\bFigure\(|plt\.(figure|subplots)\(", p.read_text())
    }
    assert makers == set()
