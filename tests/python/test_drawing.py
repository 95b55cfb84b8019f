"""asmkin.plotting.draw_mechanism, draw_linkage, animate_mechanism: the drawings checked by their data, artist by
artist (found by gid): the cylinder lines end at the pins of ``mechanism_pins``, their labels are the lengths of
``m.cylinder_lengths`` in mm, their colours the colormap of the margins; the schematic's pins are where
``linkage_pins`` puts them and its dimension labels carry the geometry's values; the animation has a frame per
row and its last frame is ``draw_mechanism`` at the last row; its GIF has those frames."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

import asmkin
import matplotlib
import numpy as np
import pytest
from asmkin import Cylinder, plotting
from PIL import Image

M = asmkin.Mechanism.reference()
CYLINDERS = {  # mechanism_pins field -> (letters, CylinderLengths field)
    "steer_right": ("BC", "steer_right"),
    "steer_left": ("AD", "steer_left"),
    "rear_pitch_right": ("EF", "rear_pitch"),
    "rear_pitch_left": ("EF", "rear_pitch"),
    "front_pitch": ("CD", "front_pitch"),
}


def by_gid(ax, gid):
    found = [a for a in ax.findobj() if a.get_gid() == gid]
    assert found, f"no artist with gid {gid!r}"
    return found


def one(ax, gid):
    found = by_gid(ax, gid)
    assert len(found) == 1, f"{len(found)} artists with gid {gid!r}"
    return found[0]


def line3d(artist):
    x, y, z = artist.get_data_3d()
    return np.column_stack([x, y, z])


def expected_colour(margin_m):
    norm = matplotlib.colors.Normalize(0.0, M.cylinder.stroke / 2 * 1e3)
    return matplotlib.colormaps[plotting.MARGIN_CMAP](norm(margin_m * 1e3))


@pytest.mark.parametrize("q", [(0.0, 0.0, 0.0, 0.0), (0.1, 0.3, 0.05, -0.2), (-0.2, -0.4, -0.1, 0.45)])
def test_cylinders_are_drawn_pin_to_pin_labelled_and_coloured_by_margin(q):
    ax = plotting.draw_mechanism(M, *q)
    pins = asmkin.mechanism_pins(M, *q)
    lengths = M.cylinder_lengths(q[0], q[1], q[3])
    lo, hi = M.cylinder.min_length, M.cylinder.max_length
    for name, (letters, field) in CYLINDERS.items():
        line = one(ax, f"cylinder:{name}")
        np.testing.assert_allclose(line3d(line), getattr(pins, name), rtol=0, atol=1e-15)
        length = float(getattr(lengths, field))
        np.testing.assert_allclose(line.get_color(), expected_colour(min(length - lo, hi - length)), atol=1e-12)
        text = one(ax, f"length:{field}").get_text()
        assert text.startswith(letters) and f"{field}: {length * 1e3:.1f} mm" in text
        assert f"(margin {min(length - lo, hi - length) * 1e3:.1f} mm)" in text
    colorbar = [a for a in ax.get_figure().axes if a.get_gid() == "colorbar:stroke_margin"]
    assert len(colorbar) == 1 and "stroke margin" in colorbar[0].get_ylabel()


def test_frames_axes_units_and_equal_scales():
    q = (0.1, 0.3, 0.05, -0.2)
    ax = plotting.draw_mechanism(M, *q)
    T = M.frames(*q)
    for j in range(5):
        for c, direction in enumerate("xyz"):
            start, end = line3d(one(ax, f"frame:O{j + 1}:{direction}"))
            np.testing.assert_allclose(start, T[j, :3, 3], atol=1e-15)
            np.testing.assert_allclose((end - start) / np.linalg.norm(end - start), T[j, :3, c], atol=1e-12)
        assert one(ax, f"frame_label:O{j + 1}").get_text() == f"O$_{j + 1}$"
    # The steer axis is the z axis of frame 3 through O3; the rear pitch the y axis of frame 2 through O2.
    steer = line3d(one(ax, "axis:steer"))
    np.testing.assert_allclose(steer.mean(axis=0), T[2, :3, 3], atol=1e-15)
    np.testing.assert_allclose(np.cross(steer[1] - steer[0], T[2, :3, 2]), 0.0, atol=1e-15)
    rear = line3d(one(ax, "axis:rear_pitch"))
    np.testing.assert_allclose(rear.mean(axis=0), [M.chain.l1, 0, 0], atol=1e-15)
    # The units: 2·l1 about O1, 2·l4 about O5 along frame 5's x axis.
    for unit, frame, half in (("rear", 0, M.chain.l1), ("front", 4, M.chain.l4)):
        points = line3d(one(ax, f"unit:{unit}"))
        corners = np.unique(points[~np.isnan(points[:, 0])].round(12), axis=0)
        assert len(corners) == 8
        np.testing.assert_allclose(corners.mean(axis=0), T[frame, :3, 3], atol=1e-12)
        along = (corners - T[frame, :3, 3]) @ T[frame, :3, 0]
        np.testing.assert_allclose(np.abs(along), half, atol=1e-12)
    # Equal scales: the box aspect is the data extent.
    extent = np.array([np.diff(ax.get_xlim())[0], np.diff(ax.get_ylim())[0], np.diff(ax.get_zlim())[0]])
    aspect = np.array(ax.get_box_aspect())
    np.testing.assert_allclose(aspect / aspect[0], extent / extent[0], rtol=1e-9)


def test_overlays_of_q_and_of_repeated_calls():
    r = M.joint_ranges()
    q = np.array([[0.0, r.steer.lo, 0.0, 0.0], [0.0, r.steer.hi, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]])
    ax = plotting.draw_mechanism(M, q=q)
    pins = asmkin.mechanism_pins(M, q=q)
    alphas = []
    for i in range(3):
        line = one(ax, f"cylinder:steer_right@{i}")
        np.testing.assert_allclose(line3d(line), pins.steer_right[i], atol=1e-15)
        alphas.append(line.get_alpha())
    assert alphas[0] < alphas[1] < alphas[2] == 1.0
    # Only the last configuration is labelled.
    labels = by_gid(ax, "length:steer_right")
    assert len(labels) == 1 and f"{M.cylinder_lengths(0, 0, 0).steer_right * 1e3:.1f} mm" in labels[0].get_text()
    # At the top of the steer range the right cylinder BC is at a stroke end: red, the colormap's 0.
    np.testing.assert_allclose(one(ax, "cylinder:steer_left@1").get_color(), expected_colour(0.0), atol=1e-6)
    # A second call on the same axes adds a drawing, keeps one colorbar and widens the extent to both.
    xlim = ax.get_xlim()
    again = plotting.draw_mechanism(M, theta_r=r.rear_pitch.lo, ax=ax, alpha=0.5)
    assert again is ax and len(by_gid(ax, "cylinder:front_pitch")) == 1
    assert by_gid(ax, "cylinder:front_pitch")[0].get_alpha() == 0.5
    assert sum(a.get_gid() == "colorbar:stroke_margin" for a in ax.get_figure().axes) == 1
    assert ax.get_xlim()[0] <= xlim[0] and ax.get_xlim()[1] >= xlim[1]


def test_cleared_axes_start_a_new_extent():
    # A widget redraws into the same axes after ax.cla(): the extent is then that of the new drawing alone.
    r = M.joint_ranges()
    ax = plotting.draw_mechanism(M, theta_r=r.rear_pitch.hi, theta_f=r.front_pitch.hi)
    ax.cla()
    plotting.draw_mechanism(M, ax=ax)
    fresh = plotting.draw_mechanism(M)
    assert (ax.get_xlim(), ax.get_ylim(), ax.get_zlim()) == (fresh.get_xlim(), fresh.get_ylim(), fresh.get_zlim())


def test_labels_can_be_left_out():
    ax = plotting.draw_mechanism(M, labels=False)
    assert not [
        a for a in ax.findobj() if str(a.get_gid()).startswith(("length:", "tag:", "frame_label:", "axis_label:"))
    ]


@pytest.mark.parametrize("cylinder", list(Cylinder.__members__.values()))
@pytest.mark.parametrize("angle", [0.0, 0.2])
def test_linkage_schematic(cylinder, angle):
    ax = plotting.draw_linkage(M, cylinder, angle)
    pins = asmkin.linkage_pins(M, cylinder, angle)
    letters = [f for f in pins._fields if len(f) == 1]
    for k in letters:
        np.testing.assert_allclose(one(ax, f"pin:{k}").get_xydata()[0], getattr(pins, k) * 1e3, atol=1e-12)
        assert one(ax, f"pin_label:{k}").get_text() == k.upper()
    kind = "steer" if cylinder.name.startswith("steer") else cylinder.name
    geometry = getattr(M, kind)
    fields = [f for f in ("ab", "af", "bc", "cd", "de", "ge", "gf", "ad") if hasattr(geometry, f)]
    for f in fields:
        assert one(ax, f"dimension:{f}:label").get_text() == f"{f} = {getattr(geometry, f) * 1e3:.1f} mm"
    line = one(ax, f"cylinder:{cylinder.name}")
    np.testing.assert_allclose(line.get_xydata(), np.array(pins.ends) * 1e3, atol=1e-12)
    length = float(
        getattr(
            M.cylinder_lengths(**{"theta_r": 0.0, "phi": 0.0, "theta_f": 0.0, asmkin.pins._JOINT[cylinder]: angle}),
            cylinder.name,
        )
    )
    assert f"= {length * 1e3:.1f} mm" in one(ax, f"length:{cylinder.name}").get_text()
    # The dead centres lie where the moving pin is at the angles of the linkage's extreme lengths.
    linkage = M.linkage(cylinder)
    for which, a, l in (
        ("min", linkage.min_length_angle(), linkage.min_length()),
        ("max", linkage.max_length_angle(), linkage.max_length()),
    ):
        at = asmkin.linkage_pins(M, cylinder, a, check_limits=False)
        np.testing.assert_allclose(one(ax, f"dead_centre:{which}").get_xydata()[0], at.ends[1] * 1e3, atol=1e-9)
        assert np.linalg.norm(at.ends[1] - at.ends[0]) == pytest.approx(l, rel=1e-12)
    assert f"{angle:+.3f} rad" in one(ax, "angle:label").get_text()
    assert ax.get_aspect() == 1.0
    ghosts = [a for a in ax.findobj() if str(a.get_gid()).startswith("neutral:")]
    assert bool(ghosts) == (angle != 0.0)


def test_animation_frames_and_gif(tmp_path):
    path = asmkin.sweep_path(M, n=5)
    anim = plotting.animate_mechanism(M, path, interval=40)
    assert len(list(anim.new_frame_seq())) == len(path) == 13
    ax = anim._fig.axes[0]
    anim._func(len(path) - 1)
    pins = asmkin.mechanism_pins(M, q=path[-1])
    lengths = M.cylinder_lengths(path[-1, 0], path[-1, 1], path[-1, 3])
    for name in CYLINDERS:
        np.testing.assert_allclose(line3d(one(ax, f"cylinder:{name}")), getattr(pins, name), atol=1e-15)
    assert f"{lengths.front_pitch * 1e3:.1f} mm" in one(ax, "length:front_pitch").get_text()
    # The extent is that of the whole path, the same at every frame.
    limits = (ax.get_xlim(), ax.get_zlim())
    anim._func(4)
    assert (ax.get_xlim(), ax.get_zlim()) == limits
    out = tmp_path / "sweep.gif"
    anim.save(out, writer="pillow", dpi=40)
    with Image.open(out) as gif:
        assert gif.n_frames == len(path)


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (
            lambda: plotting.draw_linkage(M, "steer_right"),
            TypeError,
            r"^cylinder: expected an asmkin.Cylinder, got str",
        ),
        (lambda: plotting.draw_linkage(M, Cylinder.front_pitch, [0.1, 0.2]), ValueError, r"^angle: expected a scalar"),
        (lambda: plotting.draw_linkage(M, Cylinder.front_pitch, 0.9), ValueError, r"^theta_f = 0\.9.*outside"),
        (lambda: plotting.draw_linkage(M, Cylinder.rear_pitch, np.inf), ValueError, r"^theta_r = inf: must be finite"),
        (lambda: plotting.draw_mechanism(M, q=np.zeros((2, 3))), ValueError, r"^q: expected shape \(4,\) or \(k, 4\)"),
        (lambda: plotting.draw_mechanism(M, phi=0.1, q=np.zeros(4)), TypeError, r"got q and phi"),
        (lambda: plotting.draw_mechanism(M, phi=np.nan), ValueError, r"phi = nan: must be finite"),
        (lambda: plotting.draw_mechanism(M, phi=0.6), ValueError, r"^phi = 0\.6.*outside"),
        (lambda: plotting.draw_mechanism(M, phi=[0.1, 0.2]), ValueError, r"^phi: expected a scalar"),
        (lambda: plotting.draw_mechanism(M, alpha=2), ValueError, r"^alpha = 2: must be a number from 0 to 1"),
        (lambda: plotting.draw_mechanism("m"), TypeError, r"^m: expected an asmkin.Mechanism"),
        (lambda: plotting.draw_mechanism(M, ax=plotting.Figure().add_subplot()), ValueError, r"^ax: expected 3-D axes"),
        (lambda: plotting.animate_mechanism(M, np.zeros(4)), ValueError, r"^q_path: expected shape \(N, 4\)"),
        (lambda: plotting.animate_mechanism(M, [[0.0, 0.6, 0.0, 0.0]]), ValueError, r"^phi = 0\.6.*outside"),
        (
            lambda: plotting.animate_mechanism(M, np.zeros((2, 4)), interval=0),
            ValueError,
            r"^interval = 0: must be an integer from 1",
        ),
        (
            lambda: plotting.animate_mechanism(M, np.zeros((2, 4)), interval=2.5),
            TypeError,
            r"^interval: expected an integer",
        ),
    ],
)
def test_errors(call, error, message):
    with pytest.raises(error, match=message):
        call()
