"""asmkin.widgets.explore, driven as a user drives it: set the sliders, read the table and the drawing.

The table's numbers are checked against m.cylinder_lengths (the C++ linkage coefficients) and the stroke by
hand; the drawn cylinders against the same lengths, pin to pin; ACTIVE mode's angles against the lengths
set, through m.cylinder_lengths again (the forward map of the inverse the explorer uses)."""

import re

import asmkin
import numpy as np
import pytest
from asmkin import widgets

M = asmkin.Mechanism.reference()
NAMES = ("steer_right", "steer_left", "rear_pitch", "front_pitch")
ANGLE = {"steer_right": "phi", "rear_pitch": "theta_r", "front_pitch": "theta_f"}


def table_rows(explorer):
    """{cylinder: (length, margin, near)} [mm] read back from the table's HTML."""
    rows = re.findall(
        r'<tr class="(near|ok)" data-cylinder="(\w+)"[^>]*><td>\w+</td><td>([-\d.]+)</td><td>([-\d.]+)</td></tr>',
        explorer.table.value,
    )
    return {name: (float(length), float(margin), cls == "near") for cls, name, length, margin in rows}


def drawn_length(explorer, name):
    (line,) = [a for a in explorer.figure.axes[0].findobj() if a.get_gid() == f"cylinder:{name}"]
    x, y, z = line.get_data_3d()
    return float(np.hypot.reduce([x[1] - x[0], y[1] - y[0], z[1] - z[0]]))


def check_shows(explorer, theta_r, phi, theta_f):
    lengths = M.cylinder_lengths(theta_r, phi, theta_f)
    lo, hi = M.cylinder.min_length, M.cylinder.max_length
    rows = table_rows(explorer)
    assert sorted(rows) == sorted(NAMES)
    for name in NAMES:
        l = float(getattr(lengths, name))
        margin = min(l - lo, hi - l)
        length_mm, margin_mm, near = rows[name]
        assert length_mm == pytest.approx(l * 1e3, abs=0.05) and margin_mm == pytest.approx(margin * 1e3, abs=0.05)
        assert near == (margin < 0.1 * M.cylinder.stroke)
        # drawn pin to pin: the rear pitch pair as rear_pitch_right and rear_pitch_left
        for drawn in (f"{name}_right", f"{name}_left") if name == "rear_pitch" else (name,):
            assert drawn_length(explorer, drawn) == pytest.approx(l, rel=1e-12)


def test_joint_sliders_span_the_ranges_and_start_at_neutral():
    ex = widgets.explore(M)
    r = M.joint_ranges()
    spans = {n: (s.min, s.max, s.value) for n, s in ex.sliders.items()}
    assert spans == {
        "theta_r": (r.rear_pitch.lo, r.rear_pitch.hi, 0.0),
        "phi": (r.steer.lo, r.steer.hi, 0.0),
        "psi": (M.roll_limits.lo, M.roll_limits.hi, 0.0),
        "theta_f": (r.front_pitch.lo, r.front_pitch.hi, 0.0),
    }
    check_shows(ex, 0.0, 0.0, 0.0)
    assert not any(near for _, _, near in table_rows(ex).values())  # 26.5 mm of a 53 mm stroke at neutral


def test_setting_the_joint_sliders_updates_table_and_drawing():
    ex = widgets.explore(M)
    ex.set(theta_r=0.1, psi=0.2, theta_f=-0.3)
    ex.sliders["phi"].value = 0.41  # a slider alone redraws too; near the steer end: both steer cylinders
    assert ex.q == (0.1, 0.41, 0.2, -0.3)  # within 10 % of their ends
    check_shows(ex, 0.1, 0.41, -0.3)
    rows = table_rows(ex)
    assert rows["steer_right"][2] and rows["steer_left"][2] and not rows["rear_pitch"][2]
    assert 'style="color:#c00000' in ex.table.value
    assert ex.image.value[:8] == b"\x89PNG\r\n\x1a\n"


def test_active_mode_sets_the_cylinder_lengths():
    ex = widgets.explore(M, mode="active")
    assert widgets.explore(M, mode=asmkin.Mode.active).mode == "active"
    assert sorted(ex.sliders) == ["front_pitch", "psi", "rear_pitch", "steer_right"]
    ex.set(steer_right=190.0, rear_pitch=160.0, front_pitch=200.0)
    theta_r, phi, _, theta_f = ex.q
    # the angles the explorer found give back the lengths set (the forward map, eqs. (11), (22), (25))
    lengths = M.cylinder_lengths(theta_r, phi, theta_f)
    np.testing.assert_allclose(
        [lengths.steer_right, lengths.rear_pitch, lengths.front_pitch], [0.190, 0.160, 0.200], rtol=1e-12
    )
    check_shows(ex, theta_r, phi, theta_f)
    assert table_rows(ex)["rear_pitch"][0] == 160.0 and table_rows(ex)["front_pitch"][2]  # 3 mm from the end


def test_active_sliders_span_the_lengths_of_the_joint_ranges():
    ex = widgets.explore(M, mode="active")
    r = M.joint_ranges()
    ends = M.cylinder_lengths(
        [r.rear_pitch.lo, r.rear_pitch.hi], [r.steer.lo, r.steer.hi], [r.front_pitch.lo, r.front_pitch.hi]
    )
    for name in ("steer_right", "rear_pitch", "front_pitch"):
        s = ex.sliders[name]
        lo, hi = sorted(getattr(ends, name) * 1e3)
        assert lo <= s.min < lo + 0.01 and hi - 0.01 < s.max <= hi
        # every slider end maps back into the joint range (no ValueError)
        assert np.isfinite(getattr(M.joint_angles(**{name: np.array([s.min, s.max]) / 1e3}), ANGLE[name])).all()


def test_bad_arguments():
    with pytest.raises(TypeError, match=r"^m: expected an asmkin.Mechanism, got str"):
        widgets.explore("reference")
    with pytest.raises(ValueError, match=r"^mode = 'float': must be 'joints', 'active' or Mode.active"):
        widgets.explore(M, mode="float")
    with pytest.raises(ValueError, match=r"^mode = <Mode.lock: 1>: must be"):
        widgets.explore(M, mode=asmkin.Mode.lock)
    with pytest.raises(KeyError, match=r"'steer_right': not a slider of this explorer"):
        widgets.explore(M).set(steer_right=0.18)


def test_the_explorer_displays_its_widget(monkeypatch):
    import IPython.display
    from IPython.core.formatters import DisplayFormatter

    ex = widgets.explore(M)
    shown = []
    monkeypatch.setattr(IPython.display, "display", shown.append)
    # IPython's formatter hands the Explorer to its _ipython_display_, which shows the VBox of the sliders,
    # the table and the drawing, and nothing else.
    assert DisplayFormatter().format(ex) == ({}, {})
    assert shown == [ex.widget]
    assert [*ex.widget.children] == [*ex.sliders.values(), ex.table, ex.image]


def test_the_drawing_frames_the_articulation_unless_asked_for_the_vehicle():
    m = asmkin.Mechanism.reference()
    assert "The articulation in frame 1" in widgets.explore(m).figure.get_suptitle()
    assert "The mechanism in frame 1" in widgets.explore(m, view="vehicle").figure.get_suptitle()
