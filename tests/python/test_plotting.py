"""asmkin.plotting: Figs. 8-11 of section 5. The paper's statements about each figure are asserted on the
pure data (fig08_data ... fig11_data), then the drawn figures are checked artist by artist (labels with
units, legend entries, the plotted lines against the data), without comparing images."""

import json
import os
from pathlib import Path

os.environ.setdefault("MPLBACKEND", "Agg")

import asmkin
import numpy as np
import oracles
import pytest
from asmkin import plotting
from matplotlib.figure import Figure
from oracles import PAPER_PITCH

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


@pytest.fixture(scope="module")
def m():
    return asmkin.Mechanism.reference()


def legend_texts(ax):
    legend = ax.get_legend()
    assert legend is not None
    return [t.get_text() for t in legend.get_texts()]


def all_texts(ax):
    return [t.get_text() for t in ax.texts]


# ------------------------------------------------------------------------------------------ Fig. 8 data


@pytest.fixture(scope="module")
def fig08(m):
    return plotting.fig08_data(m, n=401)


def test_fig08_samples_span_the_steer_range(m, fig08):
    r = m.joint_ranges().steer
    assert fig08.phi.shape == fig08.elongation.shape == fig08.shortening.shape == (401,)
    assert fig08.phi[0] == r.lo and fig08.phi[-1] == r.hi
    assert np.all(np.diff(fig08.phi) > 0)
    assert fig08.phi[200] == pytest.approx(0.0, abs=1e-15)
    assert fig08.steer_range == r


def test_fig08_curves_are_the_linkage_lengths(m, fig08):
    bc, ad = m.linkage(asmkin.Cylinder.steer_right), m.linkage(asmkin.Cylinder.steer_left)
    np.testing.assert_allclose(fig08.elongation, bc.length(fig08.phi) - bc.neutral_length(), atol=1e-15)
    np.testing.assert_allclose(fig08.shortening, ad.neutral_length() - ad.length(fig08.phi), atol=1e-15)
    lengths = m.cylinder_lengths(0.0, fig08.phi, 0.0)
    np.testing.assert_allclose(fig08.elongation, lengths.steer_right - bc.neutral_length(), atol=1e-14)


def test_fig08_symmetric_about_the_origin(fig08):
    # (2): (Δ, φ) on the elongation curve puts (−Δ, −φ) on the shortening curve, and vice versa
    np.testing.assert_allclose(fig08.phi[::-1], -fig08.phi, atol=1e-15)
    np.testing.assert_allclose(fig08.shortening[::-1], -fig08.elongation, atol=1e-13)
    assert fig08.elongation[200] == pytest.approx(0.0, abs=1e-15)
    assert fig08.shortening[200] == pytest.approx(0.0, abs=1e-15)


def test_fig08_nearly_equal_for_small_phi_but_different(fig08):
    small = (np.abs(fig08.phi) > 0) & (np.abs(fig08.phi) <= 0.02)
    assert small.sum() >= 10
    rel = np.abs(fig08.difference()[small] / fig08.elongation[small])
    assert rel.max() < 1e-3  # (1): approximately the same
    # the difference vanishes to second order: Δl_BC − Δl_AD is even in φ and O(φ²)
    np.testing.assert_allclose(fig08.difference(), fig08.difference()[::-1], atol=1e-13)
    assert np.all(np.abs(fig08.difference()[small]) <= 2e-3 * fig08.phi[small] ** 2)  # [m], φ in rad
    # (5): at a given φ the two differ (by tens of micrometres here), because of the trapezoid
    assert np.abs(fig08.difference()).max() > 1e-5


def test_fig08_sign_of_the_length_changes(fig08):
    # (3): the elongation is negative (rod moves in) exactly where φ < 0; the shortening likewise
    neg = fig08.phi < 0
    assert np.all(fig08.elongation[neg] < 0) and np.all(fig08.elongation[fig08.phi > 0] > 0)
    assert np.all(fig08.shortening[neg] < 0) and np.all(fig08.shortening[fig08.phi > 0] > 0)
    assert np.all(np.diff(fig08.elongation) > 0) and np.all(np.diff(fig08.shortening) > 0)


def test_fig08_maximum_steer_beyond_04_within_the_stroke(m, fig08):
    # (4): the maximum steer angle is more than 0.4 rad
    assert fig08.phi.max() > 0.40 and fig08.phi.min() < -0.40
    lo, hi = fig08.elongation_stroke
    assert lo == pytest.approx(m.cylinder.min_length - m.linkage(asmkin.Cylinder.steer_right).neutral_length())
    assert np.all((fig08.elongation >= lo - 1e-12) & (fig08.elongation <= hi + 1e-12))
    slo, shi = fig08.shortening_stroke
    assert np.all((fig08.shortening >= slo - 1e-12) & (fig08.shortening <= shi + 1e-12))
    # each end of the range is a cylinder fully retracted: BC at φ = lo, AD at φ = hi
    assert fig08.elongation[0] == pytest.approx(lo, abs=1e-12)
    assert fig08.shortening[-1] == pytest.approx(shi, abs=1e-12)


# --------------------------------------------------------------------------------------- Figs. 9-10 data

PITCH = [
    ("rear_pitch", plotting.fig09_data, asmkin.Cylinder.rear_pitch),
    ("front_pitch", plotting.fig10_data, asmkin.Cylinder.front_pitch),
]


@pytest.mark.parametrize("joint, data, cylinder", PITCH)
def test_pitch_range_as_the_paper_states(m, joint, data, cylinder):
    d = data(m, n=301)
    assert d.joint == joint
    assert d.paper_range == PAPER_PITCH[joint]
    assert d.pitch_range == getattr(m.joint_ranges(), joint)  # within 0.005 rad of the paper: test_mechanism.cpp
    assert (d.theta[0], d.theta[-1]) == tuple(d.pitch_range)


@pytest.mark.parametrize("joint, data, cylinder", PITCH)
def test_pitch_curve_is_the_linkage_and_ends_at_the_stroke(m, joint, data, cylinder):
    d = data(m, n=301)
    link = m.linkage(cylinder)
    np.testing.assert_allclose(d.elongation, link.length(d.theta) - link.neutral_length(), atol=1e-15)
    np.testing.assert_allclose(d.moment_arm, link.moment_arm(d.theta), atol=1e-15)
    assert d.elongation[np.argmin(np.abs(d.theta))] == pytest.approx(0.0, abs=1e-3)
    assert np.all(np.diff(d.elongation) < 0)  # θ > 0 shortens the cylinder (front unit down)
    smin, smax = d.stroke
    assert np.all((d.elongation >= smin - 1e-12) & (d.elongation <= smax + 1e-12))
    # both range ends are stroke limits, as joint_ranges() says
    for i, limit in ((0, d.pitch_range.lo_limit), (-1, d.pitch_range.hi_limit)):
        assert limit.cylinder == cylinder
        expected = smin if limit.kind == asmkin.LimitKind.min_length else smax
        assert d.elongation[i] == pytest.approx(expected, abs=1e-12)


@pytest.mark.parametrize("joint, data, cylinder", PITCH)
def test_pitch_relation_is_nonlinear(m, joint, data, cylinder):
    """(1) "the relationship between the pitch angle and the length variation of pitch cylinders is
    nonlinear": the slope dθ/dΔl changes by more than 2 % across the range, and θ departs from the
    straight line through the range ends by more than 0.1 % of the range (rear 0.22 %, front 0.8 %)."""
    d = data(m, n=301)
    slope = 1.0 / d.moment_arm
    assert d.slope_variation() == pytest.approx(np.abs(slope).max() / np.abs(slope).min() - 1)
    assert d.slope_variation() > 0.02
    span = d.theta[-1] - d.theta[0]
    assert d.nonlinearity() > 1e-3 * span
    # the finite-difference slope agrees with the moment arm, so this is curvature, not noise
    fd = np.gradient(d.theta, d.elongation)
    np.testing.assert_allclose(fd[1:-1], slope[1:-1], rtol=1e-3)
    # a straight line through the ends fits the samples exactly only at the ends
    dev = plotting.chord_deviation(d.elongation, d.theta)
    assert dev[0] == pytest.approx(0, abs=1e-15) and dev[-1] == pytest.approx(0, abs=1e-15)


def test_front_pitch_more_nonlinear_than_rear(m):
    assert plotting.fig10_data(m).nonlinearity() > plotting.fig09_data(m).nonlinearity()


# ----------------------------------------------------------------------------------- Figs. 8-10 artists


def test_fig08_artists(fig08):
    fig = plotting.fig08_steer(n=401)
    assert isinstance(fig, Figure)
    ax = fig.axes[0]
    assert "Fig. 8" in ax.get_title()
    assert ax.get_xlabel().endswith("[mm]") and ax.get_ylabel().endswith("[rad]")
    curves = [line for line in ax.lines if line.get_gid() in ("elongation", "shortening")]
    assert [c.get_gid() for c in curves] == ["elongation", "shortening"]
    np.testing.assert_allclose(curves[0].get_xydata(), np.c_[fig08.elongation * 1e3, fig08.phi])
    np.testing.assert_allclose(curves[1].get_xydata(), np.c_[fig08.shortening * 1e3, fig08.phi])
    texts = legend_texts(ax)
    assert len(texts) == 5
    assert "elongation" in texts[0] and "BC" in texts[0] and "shortening" in texts[1] and "AD" in texts[1]
    assert texts[2:] == ["stroke limits", "range ends (computed)", texts[4]] and "0.4" in texts[4]
    strokes = sorted(line.get_xdata()[0] for line in ax.lines if line.get_gid() == "stroke_limit")
    np.testing.assert_allclose(
        strokes,
        sorted(
            {
                *np.round(np.array(fig08.elongation_stroke) * 1e3, 9),
                *np.round(np.array(fig08.shortening_stroke) * 1e3, 9),
            }
        ),
    )
    ends = sorted(line.get_ydata()[0] for line in ax.lines if line.get_gid() == "range_end")
    assert ends == pytest.approx([fig08.steer_range.lo, fig08.steer_range.hi])
    paper = sorted(line.get_ydata()[0] for line in ax.lines if line.get_gid() == "paper")
    assert paper == pytest.approx([-0.4, 0.4])
    labels = [t for t in all_texts(ax) if "rad" in t]
    assert any("0.4198" in t and "AD fully retracted" in t for t in labels)
    assert any("0.4198" in t and "BC fully retracted" in t for t in labels)
    # the right-hand axis in degrees, and the inset with Δl_BC − Δl_AD in µm
    assert any("[°]" in a.get_ylabel() for a in fig.axes[0].child_axes)
    inset = [a for a in ax.child_axes if a.lines and a.lines[0].get_gid() == "difference"]
    assert len(inset) == 1 and "[µm]" in inset[0].get_ylabel()
    np.testing.assert_allclose(inset[0].lines[0].get_ydata(), fig08.difference() * 1e6)


@pytest.mark.parametrize(
    "draw, data, joint, symbol",
    [
        (plotting.fig09_rear_pitch, plotting.fig09_data, "rear_pitch", "theta_r"),
        (plotting.fig10_front_pitch, plotting.fig10_data, "front_pitch", "theta_f"),
    ],
)
def test_pitch_artists(draw, data, joint, symbol):
    d = data(n=151)
    fig = draw(n=151)
    ax = fig.axes[0]
    number = "9" if joint == "rear_pitch" else "10"
    assert ax.get_title().startswith(f"Fig. {number} ")
    assert ax.get_xlabel().endswith("[mm]") and ax.get_ylabel().endswith("[rad]")
    assert f"\\{symbol}" in ax.get_ylabel()
    curve = [line for line in ax.lines if line.get_gid() == "curve"]
    assert len(curve) == 1
    np.testing.assert_allclose(curve[0].get_xydata(), np.c_[d.elongation * 1e3, d.theta])
    chord = [line for line in ax.lines if line.get_gid() == "chord"]
    assert len(chord) == 1 and len(chord[0].get_xdata()) == 2
    assert len([line for line in ax.lines if line.get_gid() == "stroke_limit"]) == 2
    ends = sorted(line.get_ydata()[0] for line in ax.lines if line.get_gid() == "range_end")
    assert ends == pytest.approx(list(d.pitch_range))
    texts = legend_texts(ax)
    assert len(texts) == 4
    assert texts[1:] == ["straight line through the range ends", "stroke limits", "range ends (computed)"]
    labels = all_texts(ax)
    lo, hi = PAPER_PITCH[joint]
    assert any(f"(paper \u2212{-lo:.2f})" in t for t in labels), labels
    assert any(f"(paper +{hi:.2f})" in t for t in labels), labels
    assert sum("fully retracted" in t for t in labels) == 2  # the stroke line and the range end it sets
    assert any("[°]" in a.get_ylabel() for a in ax.child_axes)
    inset = [a for a in ax.child_axes if a.lines and a.lines[0].get_gid() == "deviation"]
    assert len(inset) == 1 and "[mrad]" in inset[0].get_ylabel()


@pytest.mark.parametrize("draw", [plotting.fig08_steer, plotting.fig09_rear_pitch, plotting.fig10_front_pitch])
def test_draws_into_the_given_axes(draw):
    fig = Figure()
    ax = fig.add_subplot(1, 2, 2)
    assert draw(n=11, ax=ax) is fig
    assert len([a for a in fig.axes if a is ax]) == 1 and len(ax.lines) > 3


def test_another_mechanism_changes_the_figures(m):
    longer = m.replace(cylinder=asmkin.CylinderSpec(retracted_length=0.150, stroke=0.056))
    d, ref = plotting.fig09_data(longer), plotting.fig09_data(m)
    assert d.pitch_range.lo < ref.pitch_range.lo and d.stroke[1] > ref.stroke[1]


# ----------------------------------------------------------------------------------------- Fig. 11


@pytest.fixture(scope="module")
def fig11(m):
    return plotting.fig11_data(m)


def test_fig11_points_are_the_workspace(m, fig11):
    s = plotting.FIG11_SAMPLES
    assert fig11.shape == (s["n_rear"], s["n_steer"], 1, s["n_front"])
    assert fig11.points.shape == (int(np.prod(fig11.shape)), 3) and fig11.joints.shape == (len(fig11.points), 4)
    np.testing.assert_array_equal(fig11.joints[:, 2], 0.0)  # ψ = 0
    # every point is O5 of its joints, eq. (6)
    idx = np.linspace(0, len(fig11.points) - 1, 97).astype(int)
    np.testing.assert_allclose(m.front_center(*fig11.joints[idx].T), fig11.points[idx], atol=1e-12)
    r = m.joint_ranges()
    for key, joint in (("theta_r", "rear_pitch"), ("phi", "steer"), ("theta_f", "front_pitch")):
        assert fig11.axes[key][0] == pytest.approx(getattr(r, joint)[0], abs=1e-12)
        assert fig11.axes[key][-1] == pytest.approx(getattr(r, joint)[1], abs=1e-12)
    np.testing.assert_array_equal(fig11.rear_pitch_axis, [m.chain.l1, 0, 0])


def _mirror_matches(points, tol=1e-9):
    key = lambda p: p[np.lexsort(np.round(p / tol).T[::-1])]  # noqa: E731
    return np.allclose(key(points), key(points * [1, -1, 1]), atol=10 * tol)


def test_fig11_symmetric_about_y0(fig11):
    # (2): the workspace is symmetrical about the plane y = 0, as a set of points ...
    assert _mirror_matches(fig11.points)
    assert fig11.points[:, 1].min() == pytest.approx(-fig11.points[:, 1].max(), abs=1e-12)
    # ... and sample by sample: the steer samples are symmetric, and φ → −φ mirrors O5
    phi = fig11.axes["phi"]
    np.testing.assert_allclose(phi[::-1], -phi, atol=1e-12)
    grid = fig11.points.reshape(*fig11.shape, 3)
    np.testing.assert_allclose(grid[:, ::-1, ::-1] * [1, -1, 1], grid, atol=1e-12)


def test_fig11_depression_exceeds_elevation(m, fig11):
    # (3): the depression angle is bigger than the elevation angle, seen from O1 (the definition) ...
    below = np.arctan2(-fig11.points[:, 2], np.hypot(fig11.points[:, 0], fig11.points[:, 1]))
    assert fig11.depression == below.max() and fig11.elevation == -below.min()
    assert fig11.depression > fig11.elevation > 0
    assert fig11.angles() == (fig11.depression, fig11.elevation)
    # ... and from the rear pitch axis, the other natural vertex
    dep, ele = fig11.angles(fig11.rear_pitch_axis)
    assert dep > ele > 0 and dep > fig11.depression and ele > fig11.elevation
    # the extremes are the range ends at φ = 0: front unit fully down, fully up
    r = m.joint_ranges()
    low = m.front_center(r.rear_pitch.hi, 0.0, 0.0, r.front_pitch.hi)
    high = m.front_center(r.rear_pitch.lo, 0.0, 0.0, r.front_pitch.lo)
    assert fig11.depression == pytest.approx(plotting.angles_below_horizontal(low), abs=1e-3)
    assert fig11.elevation == pytest.approx(-plotting.angles_below_horizontal(high), abs=1e-3)
    lowest, highest = fig11.extreme_points()
    assert plotting.angles_below_horizontal(lowest) == fig11.depression
    assert -plotting.angles_below_horizontal(highest) == fig11.elevation


def test_fig11_with_roll_keeps_the_properties(m):
    d = plotting.fig11_data(m, n_steer=21, n_rear=11, n_front=21, n_roll=5)
    assert d.shape == (11, 21, 5, 21)
    assert d.axes["psi"][0] == pytest.approx(m.roll_limits.lo) and d.axes["psi"][-1] == pytest.approx(m.roll_limits.hi)
    assert _mirror_matches(d.points)
    assert d.depression > d.elevation


def test_angles_below_horizontal():
    pts = np.array([[1.0, 0.0, -1.0], [1.0, 0.0, 1.0], [0.0, 2.0, 0.0], [3.0, 4.0, -5.0]])
    np.testing.assert_allclose(plotting.angles_below_horizontal(pts), [np.pi / 4, -np.pi / 4, 0.0, np.pi / 4])
    np.testing.assert_allclose(plotting.angles_below_horizontal(pts, (1.0, 0.0, 0.0))[:2], [np.pi / 2, -np.pi / 2])


def test_fig11_artists(fig11):
    fig = plotting.fig11_workspace()
    axes = [a for a in fig.axes if a.get_label() != "<colorbar>"]
    assert len(axes) == 4
    ax3, top, front, left = axes
    assert [a.get_title()[:3] for a in axes] == ["(a)", "(b)", "(c)", "(d)"]
    assert "top" in top.get_title() and "front" in front.get_title() and "left" in left.get_title()
    assert ax3.name == "3d"
    assert (ax3.get_xlabel(), ax3.get_ylabel(), ax3.get_zlabel()) == ("x [m]", "y [m]", "z [m]")
    assert (top.get_xlabel(), top.get_ylabel()) == ("x [m]", "y [m]")
    assert (front.get_xlabel(), front.get_ylabel()) == ("y [m]", "z [m]")
    assert (left.get_xlabel(), left.get_ylabel()) == ("x [m]", "z [m]")
    for ax, cols in ((top, [0, 1]), (front, [1, 2]), (left, [0, 2])):
        (sc,) = [c for c in ax.collections if c.get_gid() == "workspace"]
        np.testing.assert_allclose(sc.get_offsets(), fig11.points[:, cols])
        assert sc.get_rasterized()
    (sc3,) = [c for c in ax3.collections if c.get_gid() == "workspace"]
    assert len(sc3.get_offsets()) == len(fig11.points)
    assert len([line for line in top.lines if line.get_gid() == "symmetry"]) == 1
    assert len([line for line in front.lines if line.get_gid() == "symmetry"]) == 1
    assert legend_texts(top) == ["symmetry plane y = 0"]
    texts = legend_texts(left)
    assert texts[0] == "rear pitch axis"
    assert f"{fig11.depression:.3f} rad" in texts[1] and texts[1].startswith("depression")
    assert f"{fig11.elevation:.3f} rad" in texts[2] and texts[2].startswith("elevation")
    low, high = fig11.extreme_points()
    (dep,) = [line for line in left.lines if line.get_gid() == "depression"]
    (ele,) = [line for line in left.lines if line.get_gid() == "elevation"]
    np.testing.assert_allclose(dep.get_xydata(), [[0, 0], low[[0, 2]]])
    np.testing.assert_allclose(ele.get_xydata(), [[0, 0], high[[0, 2]]])
    colorbars = [a for a in fig.axes if a.get_label() == "<colorbar>"]
    assert len(colorbars) == 1 and "[m]" in colorbars[0].get_ylabel()


def test_fig11_draws_into_the_given_figure():
    fig = Figure()
    assert plotting.fig11_workspace(fig=fig, n_steer=5, n_rear=3, n_front=5) is fig
    assert len(fig.axes) == 5


# ------------------------------------------------------------------------------------ saving, notebooks


def test_save_figures(tmp_path, m):
    stems = ["fig08_steer", "mechanism_neutral", "linkage_rear_pitch"]
    paths = plotting.save_figures(tmp_path / "new", m, formats=("png", "svg"), dpi=50, stems=stems)
    assert [p.name for p in paths] == [f"{s}.{e}" for s in stems for e in ("png", "svg")]
    for p in paths:
        data = p.read_bytes()
        if p.suffix == ".png":
            assert data.startswith(b"\x89PNG\r\n\x1a\n")
        else:
            assert b"<svg" in data[:2000]
    # the SVGs carry no date and fixed ids, so a second run writes the same file, 2-D and 3-D alike
    again = plotting.save_figures(tmp_path / "again", m, formats=("png", "svg"), dpi=50, stems=stems[:2])
    assert [p.name for p in again] == [f"{s}.{e}" for s in stems[:2] for e in ("png", "svg")]
    for p in again[1::2]:
        assert p.read_bytes() == (tmp_path / "new" / p.name).read_bytes()


def test_figures_are_the_paper_figures_then_the_drawings(m):
    """FIGURES: Figs. 8-11, then the mechanism at neutral and at each joint's range ends over neutral (the
    configurations drawn are read back from the cylinder table, whose last row is the hi end), then the four
    linkage schematics at half their joint's upper range end (read back from the schematic's title)."""
    draw = dict(plotting.FIGURES)
    assert list(draw)[:4] == ["fig08_steer", "fig09_rear_pitch", "fig10_front_pitch", "fig11_workspace"]
    r = m.joint_ranges()
    for joint, column in (("steer", 1), ("rear_pitch", 0), ("front_pitch", 3)):
        fig = draw[f"mechanism_{joint}_ends"](m)
        hi = getattr(r, joint).hi
        lengths = m.cylinder_lengths(
            *(hi if column == i else 0.0 for i in (0, 1, 3))  # theta_r, phi, theta_f
        )
        table = " ".join(t.get_text() for ax in fig.axes for t in ax.texts)
        for value in lengths:
            assert f"{value * 1e3:.1f} mm" in table
    for cylinder in asmkin.Cylinder.__members__.values():
        joint = "steer" if cylinder.name.startswith("steer") else cylinder.name
        ax = draw[f"linkage_{cylinder.name}"](m).axes[0]
        assert f"{0.5 * getattr(r, joint).hi:+.3f} rad" in ax.get_title()


def test_no_pyplot_figures_left_open():
    import matplotlib.pyplot as plt

    before = plt.get_fignums()
    plotting.fig08_steer(n=11)
    plotting.fig11_workspace(n_steer=3, n_rear=3, n_front=3)
    assert plt.get_fignums() == before


FIGURE_NOTEBOOKS = ["08_steer.ipynb", "09_rear_pitch.ipynb", "10_front_pitch.ipynb", "11_workspace.ipynb"]


@pytest.mark.parametrize("name", FIGURE_NOTEBOOKS)
def test_figure_notebooks_are_stored_without_outputs(name):
    nb = json.loads((NOTEBOOKS / name).read_text())
    assert nb["nbformat"] == 4
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert code and all(c["outputs"] == [] and c["execution_count"] is None for c in code)
    source = "".join("".join(c["source"]) for c in nb["cells"])
    assert "assert" in source and "from asmkin import plotting" in source
    assert any(c["cell_type"] == "markdown" for c in nb["cells"])


# ------------------------------------------------------------------ the user's own design and targets (issue 13)

CURVE_FIGURES = [plotting.fig08_steer, plotting.fig09_rear_pitch, plotting.fig10_front_pitch]
CURVE_JOINTS = {
    plotting.fig08_steer: "steer",
    plotting.fig09_rear_pitch: "rear_pitch",
    plotting.fig10_front_pitch: "front_pitch",
}


def paper_marks(fig):
    """The artists with gid "paper" and every text (annotations, legends) that names the paper."""
    ax = fig.axes[0]
    texts = all_texts(ax) + legend_texts(ax)
    return [a for a in ax.lines if a.get_gid() == "paper"], [t for t in texts if "paper" in t]


def target_values(ax):
    return sorted(line.get_ydata()[0] for line in ax.lines if line.get_gid() == "target")


@pytest.fixture(scope="module")
def own():
    return oracles.local_mechanism()


@pytest.mark.parametrize("draw", CURVE_FIGURES)
def test_a_custom_design_is_drawn_without_the_paper(draw, own, m):
    lines, texts = paper_marks(draw(own, n=21))
    assert lines == [] and texts == []
    # the reference design keeps them (Fig. 8: the ±0.4 lines; Figs. 9-10: "(paper ...)" on the range ends)
    lines, texts = paper_marks(draw(m, n=21))
    assert texts and (draw is not plotting.fig08_steer or len(lines) == 2)
    # and either on request
    assert paper_marks(draw(own, n=21, paper=True))[1]
    assert paper_marks(draw(Mechanism_copy(m), n=21, paper=False)) == ([], [])


def Mechanism_copy(m):
    """An equal Mechanism built anew: the reference is recognised by value, not identity."""
    return asmkin.Mechanism(m.chain, m.steer, m.rear_pitch, m.front_pitch, m.cylinder, m.roll_limits)


def test_the_reference_is_recognised_by_value(m):
    assert paper_marks(plotting.fig09_rear_pitch(Mechanism_copy(m), n=21))[1]
    shifted = m.replace(chain=m.chain.replace(l4=0.8))  # the same ranges, another design
    assert paper_marks(plotting.fig09_rear_pitch(shifted, n=21))[1] == []


@pytest.mark.parametrize("draw", CURVE_FIGURES)
def test_targets_are_drawn_at_their_values(draw, own):
    targets = {"steer": (-0.31, 0.33), "rear_pitch": (-0.2, 0.25), "front_pitch": (-0.35, 0.4)}
    ax = draw(own, n=21, targets=targets).axes[0]
    assert target_values(ax) == pytest.approx(sorted(targets[CURVE_JOINTS[draw]]), abs=0)
    (label,) = [t for t in legend_texts(ax) if t.startswith("target")]
    lo, hi = targets[CURVE_JOINTS[draw]]
    assert f"{hi:+.3f}" in label and f"{-lo:.3f}" in label
    lo_y, hi_y = ax.get_ylim()
    assert lo_y < lo and hi < hi_y
    # a partial mapping draws only its joints; no targets, no lines
    other = {k: v for k, v in targets.items() if k != CURVE_JOINTS[draw]}
    assert target_values(draw(own, n=21, targets=other).axes[0]) == []
    assert target_values(draw(own, n=21).axes[0]) == []


def test_a_steer_target_may_be_phi_max():
    ax = plotting.fig08_steer(n=21, targets={"steer": 0.45}).axes[0]
    assert target_values(ax) == [-0.45, 0.45]


@pytest.fixture(scope="module")
def task():
    return oracles.task_synthesis()


def test_a_synthesis_gives_its_targets(task):
    for draw in CURVE_FIGURES:
        ax = draw(task.mechanism, n=21, targets=task).axes[0]
        assert target_values(ax) == list(oracles.TASK_TARGETS[CURVE_JOINTS[draw]])
        assert paper_marks(ax.figure) == ([], [])


@pytest.mark.parametrize(
    "targets, error, match",
    [
        ({"front_pich": (-0.5, 0.5)}, ValueError, r"unknown joint 'front_pich' \(did you mean 'front_pitch'\?\)"),
        ({"rear_pitch": (0.1, 0.3)}, ValueError, r"targets\['rear_pitch'\] = \(0.1, 0.3\): need lo < 0 < hi"),
        ({"rear_pitch": 0.3}, TypeError, r"targets\['rear_pitch'\]: expected a pair \(lo, hi\)"),
        ({"steer": -0.4}, ValueError, r"targets\['steer'\] = -0.4: must lie in \(0, 1.5707963\d*\) rad"),
        ([(-0.4, 0.4)], TypeError, "targets: expected a Synthesis, a mapping"),
    ],
)
def test_bad_targets_are_named(targets, error, match):
    with pytest.raises(error, match=match):
        plotting.fig09_rear_pitch(n=11, targets=targets)


def test_paper_must_be_a_bool_or_none():
    with pytest.raises(TypeError, match="paper: expected True, False or None"):
        plotting.fig08_steer(n=11, paper="yes")


def test_save_figures_passes_targets_and_the_paper_choice(tmp_path, own, m):
    """The SVGs keep the artists' gids as element ids, and each text as a comment: the target lines are in
    Figs. 8-10, the paper's values (Fig. 8's lines, the range-end labels of Figs. 9-10) only for the reference
    design."""
    stems = ["fig08_steer", "fig09_rear_pitch", "fig10_front_pitch"]
    targets = {"steer": 0.3, "rear_pitch": (-0.2, 0.25), "front_pitch": (-0.35, 0.4)}
    for design, paper in ((own, False), (m, True)):
        paths = plotting.save_figures(
            tmp_path / str(paper), design, formats=("svg",), dpi=50, stems=stems, targets=targets
        )
        for p in paths:
            svg = p.read_text()
            assert 'id="target' in svg
            assert ("paper" in svg) is paper
            assert ('id="paper' in svg) is (paper and p.stem == "fig08_steer")
    with pytest.raises(ValueError, match="unknown joint"):
        plotting.save_figures(tmp_path / "bad", own, stems=stems, targets={"stear": 0.3})
    assert not (tmp_path / "bad").exists()  # checked before anything is written


def test_a_range_end_at_a_dead_centre_is_labelled(own):
    """The local design's rear pitch range ends low at a dead centre of EF (dl/dθr = 0 before the stroke
    end): the label says so (it raised KeyError before issue 13)."""
    r = own.joint_ranges().rear_pitch
    assert r.lo_limit.kind == asmkin.LimitKind.dead_centre
    labels = all_texts(plotting.fig09_rear_pitch(own, n=21).axes[0])
    assert any(f"{r.lo:+.4f} rad, EF at a dead centre".replace("-", "\u2212") in t for t in labels), labels
