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
from matplotlib.backends.backend_agg import FigureCanvasAgg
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
        at = asmkin.linkage_pins(M, cylinder, a, limits="ignore")
        np.testing.assert_allclose(one(ax, f"dead_centre:{which}").get_xydata()[0], at.ends[1] * 1e3, atol=1e-9)
        assert np.linalg.norm(at.ends[1] - at.ends[0]) == pytest.approx(l, rel=1e-12)
    assert f"{angle:+.3f} rad" in one(ax, "angle:label").get_text()
    assert ax.get_aspect() == 1.0
    ghosts = [a for a in ax.findobj() if str(a.get_gid()).startswith("neutral:")]
    assert bool(ghosts) == (angle != 0.0)


def test_animation_frames_and_gif(tmp_path):
    path = asmkin.sweep_path(M, n=5)[::3]  # five frames: every third of the sweep, its ends among them
    anim = plotting.animate_mechanism(M, path, interval=40)
    assert len(list(anim.new_frame_seq())) == len(path) == 5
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


R = M.joint_ranges()
#: The range ends the lead looked at: neutral, the steer at each end, both pitches at their upper and at their
#: lower ends.
RANGE_ENDS = np.array(
    [
        [0.0, 0.0, 0.0, 0.0],
        [0.0, R.steer.hi, 0.0, 0.0],
        [0.0, R.steer.lo, 0.0, 0.0],
        [R.rear_pitch.hi, 0.0, 0.0, R.front_pitch.hi],
        [R.rear_pitch.lo, 0.0, 0.0, R.front_pitch.lo],
    ]
)


def limits(ax):
    return np.array([ax.get_xlim(), ax.get_ylim(), ax.get_zlim()])


def drawn_points(ax):
    """Every point a line or a text of the 3-D axes is drawn at [m]."""
    points = [line3d(line) for line in ax.lines]
    for t in ax.texts:
        if hasattr(t, "get_position_3d"):
            points.append(np.array([t.get_position_3d()]))
    points = np.concatenate(points)
    return points[~np.isnan(points).any(axis=1)]


def rendered(ax):
    """The figure of `ax`, drawn on an Agg canvas, and the renderer to measure it with."""
    fig = ax.get_figure()
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return fig, canvas.get_renderer()


@pytest.mark.parametrize("q", [RANGE_ENDS[0], RANGE_ENDS])
def test_articulation_view_frames_the_pins_and_draws_nothing_outside(q):
    ax = plotting.draw_mechanism(M, q=q, view="articulation")
    rows = np.reshape(q, (-1, 4))
    T = M.frames(rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3])
    pins = asmkin.mechanism_pins(M, q=rows)
    lim = limits(ax)
    # It holds every pin and O2 ... O4, with a margin, and nothing drawn lies outside its limits (3-D axes do
    # not clip to their box).
    held = np.concatenate([getattr(pins, n).reshape(-1, 3) for n in CYLINDERS] + [T[:, 1:4, :3, 3].reshape(-1, 3)])
    margin = 0.02 * (lim[:, 1] - lim[:, 0])
    assert np.all(held.min(axis=0) >= lim[:, 0] + margin) and np.all(held.max(axis=0) <= lim[:, 1] - margin)
    points = drawn_points(ax)
    assert np.all(points >= lim[:, 0] - 1e-12) and np.all(points <= lim[:, 1] + 1e-12)
    # Far smaller than the whole vehicle: the units are their near ends.
    whole = limits(plotting.draw_mechanism(M, q=q))
    assert np.ptp(lim[0]) < 0.5 * np.ptp(whole[0])
    # The rear unit's front face at O2 (x = l1, width and height UNIT_WIDTH, UNIT_HEIGHT times l1), and a
    # stub behind it that holds the rear pitch pins E and F, the rear unit's.
    l1 = M.chain.l1
    rear = line3d(by_gid(ax, "unit:rear" + ("@0" if rows.shape[0] > 1 else ""))[0])
    rear = rear[~np.isnan(rear[:, 0])]
    face = [
        [l1, sy * plotting.UNIT_WIDTH * l1 / 2, sz * plotting.UNIT_HEIGHT * l1 / 2] for sy in (-1, 1) for sz in (-1, 1)
    ]
    for corner in face:
        assert np.min(np.linalg.norm(rear - corner, axis=1)) < 1e-12
    assert rear[:, 0].max() == pytest.approx(l1, abs=1e-12)
    assert rear[:, 0].min() < min(pins.rear_pitch_right[..., 1, 0].min(), pins.rear_pitch_right[..., 0, 0].min())
    # Only the frames in view: O2 ... O4.
    gids = {str(a.get_gid()) for a in ax.findobj()}
    assert {f"frame:O{j}:x" for j in (2, 3, 4)} <= {g.split("@")[0] for g in gids}
    assert not any(g.startswith(("frame:O1", "frame:O5", "frame_label:O1", "frame_label:O5")) for g in gids)
    # Equal scales.
    aspect = np.array(ax.get_box_aspect())
    np.testing.assert_allclose(aspect / aspect[0], np.ptp(lim, axis=1) / np.ptp(lim[0]), rtol=1e-9)


@pytest.mark.parametrize("row", range(len(RANGE_ENDS)))
def test_articulation_labels_are_lettered_and_do_not_overlap(row):
    q = RANGE_ENDS[row]
    ax = plotting.draw_mechanism(M, *q, view="articulation")
    pins = asmkin.mechanism_pins(M, *q)
    for name, (letters, _) in CYLINDERS.items():  # every pin lettered, next to it
        for end, letter in zip(getattr(pins, name), letters):
            label = one(ax, f"pin_label:{name}:{letter}")
            assert label.get_text() == letter
            assert np.linalg.norm(np.array(label.get_position_3d()) - end) < 0.1 * M.chain.l1
    fig, renderer = rendered(ax)
    kinds = ("tag:", "pin_label:", "axis_label:", "frame_label:")
    boxes = {t.get_gid(): plotting._text3d_extent(t, renderer) for t in ax.texts if str(t.get_gid()).startswith(kinds)}
    assert len(boxes) == 4 + 10 + 4 + 3
    names = sorted(boxes)
    touching = [(a, b) for i, a in enumerate(names) for b in names[i + 1 :] if boxes[a].overlaps(boxes[b])]
    assert touching == []
    for gid, box in boxes.items():
        assert fig.bbox.x0 <= box.x0 and box.x1 <= fig.bbox.x1 and fig.bbox.y0 <= box.y0 and box.y1 <= fig.bbox.y1, gid


@pytest.mark.parametrize("view", ["vehicle", "articulation"])
@pytest.mark.parametrize("q", [RANGE_ENDS[0], RANGE_ENDS], ids=["neutral", "range_ends"])
def test_axis_labels_and_title_stay_inside_the_figure(view, q):
    ax = plotting.draw_mechanism(M, q=q, view=view)
    fig, renderer = rendered(ax)
    # Each axis with its drawn ticks, tick labels and label; the title; the lengths.
    boxes = {f"{axis.label.get_text()}": axis.get_tightbbox(renderer) for axis in (ax.xaxis, ax.yaxis, ax.zaxis)}
    assert set(boxes) == {"x [m]", "y [m]", "z [m]"}
    for t in [fig._suptitle] + [t for t in ax.texts if str(t.get_gid()).startswith("length:")]:
        boxes[t.get_text()] = t.get_window_extent(renderer)
    for text, box in boxes.items():
        assert fig.bbox.x0 <= box.x0 and box.x1 <= fig.bbox.x1, text
        assert fig.bbox.y0 <= box.y0 and box.y1 <= fig.bbox.y1, text
    # The 3-D box and its labels are clear of the length table above and the colorbar to the right.
    top = min(t.get_window_extent(renderer).y0 for t in ax.texts if str(t.get_gid()).startswith("length:"))
    bar = next(a for a in fig.axes if a.get_gid() == "colorbar:stroke_margin").get_window_extent(renderer)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        box = axis.get_tightbbox(renderer)
        assert box.y1 <= top and box.x1 <= bar.x0


def test_a_margin_at_a_range_end_prints_as_zero():
    # At the bottom of the rear pitch range the rear pitch cylinders are at a stroke end: their margin is a
    # rounding error below zero (stroke_margins, from m.cylinder_lengths), printed 0.0, not -0.0.
    theta_r = R.rear_pitch.lo
    margin = float(asmkin.stroke_margins(M, theta_r, 0.0, 0.0).rear_pitch)
    assert -1e-12 < margin < 0.0
    for view in ("vehicle", "articulation"):
        text = one(plotting.draw_mechanism(M, theta_r=theta_r, view=view), "length:rear_pitch").get_text()
        assert "(margin 0.0 mm)" in text
    ax = plotting.draw_linkage(M, Cylinder.rear_pitch, theta_r)
    assert "(margin 0.0 mm)" in one(ax, "length:rear_pitch").get_text()
    # The sign goes only where the printed value is zero: a margin of -0.06 mm (beyond an end, as
    # limits="ignore" can give) still prints negative.
    assert [plotting._fixed(v) for v in (-1e-13, -0.04, -0.06, 0.04, -2.25)] == ["0.0", "0.0", "-0.1", "0.0", "-2.2"]


def test_animation_in_the_articulation_view(tmp_path):
    path = asmkin.sweep_path(M, n=5)[::3]
    anim = plotting.animate_mechanism(M, path, view="articulation", interval=40)
    ax = anim._fig.axes[0]
    pins = asmkin.mechanism_pins(M, q=path)
    held = np.concatenate([getattr(pins, n).reshape(-1, 3) for n in CYLINDERS])
    for i in (0, 2, len(path) - 1):
        anim._func(i)
        lim = limits(ax)
        if i == 0:
            first = lim
        np.testing.assert_array_equal(lim, first)  # one extent, that of the whole path
        assert np.all(held.min(axis=0) >= lim[:, 0]) and np.all(held.max(axis=0) <= lim[:, 1])
        points = drawn_points(ax)
        assert np.all(points >= lim[:, 0] - 1e-12) and np.all(points <= lim[:, 1] + 1e-12)
        np.testing.assert_allclose(line3d(one(ax, "cylinder:front_pitch")), pins.front_pitch[i], atol=1e-15)
        assert not [a for a in ax.findobj() if str(a.get_gid()).startswith("frame:O1")]
    out = tmp_path / "articulation.gif"
    anim.save(out, writer="pillow", dpi=20)  # (an animation never drawn warns when deleted)
    with Image.open(out) as gif:
        assert gif.n_frames == len(path)


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (
            lambda: plotting.draw_linkage(M, "steer_rite"),  # a name is taken: this one is mistyped
            ValueError,
            r"^Cylinder 'steer_rite': not a Cylinder; .*\(did you mean 'steer_right'\?\)$",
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
        (
            lambda: plotting.draw_mechanism(M, view="front"),
            ValueError,
            r"^view = 'front': must be one of 'vehicle', 'articulation'",
        ),
        (
            lambda: plotting.animate_mechanism(M, np.zeros((1, 4)), view=None),
            ValueError,
            r"^view = None: must be one of",
        ),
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


def test_title_is_the_figure_title_of_an_own_figure_and_the_axes_title_of_given_axes():
    ax = plotting.draw_mechanism(M, title="steer ends")
    assert ax.get_figure().get_suptitle() == "steer ends"
    assert "The mechanism in frame 1" in plotting.draw_mechanism(M).get_figure().get_suptitle()
    given = plotting.Figure().add_subplot(projection="3d")
    assert plotting.draw_mechanism(M, ax=given, title="mine").get_title() == "mine"
