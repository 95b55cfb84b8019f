"""asmkin.design: the synthesis against the reference design and against brute force over whole coarse grids
(ranges found from the pin coordinates, not from the library), infeasible targets and best effort, the
range-end sensitivities against central differences through Mechanism.joint_ranges(), the Monte Carlo
tolerance analysis against its definition and the linear prediction, the plot, and argument validation."""

import dataclasses
import math
import subprocess
import sys
from pathlib import Path

import asmkin
import numpy as np
import oracles
import pytest
from asmkin import CylinderSpec, FrontPitchGeometry, Mechanism, RearPitchGeometry, SteerGeometry, design
from hypothesis import given
from hypothesis import strategies as st
from oracles import L_MAX, L_MIN, central_difference, geometry_tuples

SPEC = CylinderSpec.paper()
GEOMETRY = {"steer": SteerGeometry, "rear_pitch": RearPitchGeometry, "front_pitch": FrontPitchGeometry}


@pytest.fixture(scope="module")
def paper_synthesis():
    return design.synthesize(SPEC)


# --------------------------------------------------------------------------------------------------
# An independent range finder: pins placed as in Figs. 4(b), 6 and 7, the moving pin Q turned by
# R(sense·θ), the dead centres where R(sense·θ)Q is parallel (shortest) or antiparallel (longest) to the
# fixed pin P, and each stroke limit found by bisection between 0 and the dead centre on its side.


def _rot(p, t):
    c, s = np.cos(t), np.sin(t)
    return np.stack([c * p[..., 0] - s * p[..., 1], s * p[..., 0] + c * p[..., 1]], axis=-1)


def _wrap(a):
    return np.pi - np.mod(np.pi - a, 2 * np.pi)  # into (-pi, pi]


def pin_side(P, Q, sense, side, iters=48):
    """(angle, kind): the end on `side` of the neutral branch of each cylinder (n, 2 pins); kind 0 min
    length, 1 max length, 2 dead centre."""

    def length(t):
        return np.linalg.norm(_rot(Q, sense * t) - P, axis=-1)

    a_min = _wrap(np.arctan2(P[:, 1], P[:, 0]) - np.arctan2(Q[:, 1], Q[:, 0]))  # sense·θ at the shortest length
    t_min, t_max = sense * a_min, sense * _wrap(a_min + np.pi)
    dead = np.where(side * t_min > 0, t_min, t_max)
    towards_min = dead == t_min
    limit = np.where(towards_min, L_MIN, L_MAX)
    passes = np.where(towards_min, length(dead) < limit, length(dead) > limit)
    a, b = np.zeros(len(P)), dead.copy()
    for _ in range(iters):
        mid = 0.5 * (a + b)
        inside = np.where(towards_min, length(mid) > limit, length(mid) < limit)
        a, b = np.where(inside, mid, a), np.where(inside, b, mid)
    return np.where(passes, 0.5 * (a + b), dead), np.where(passes, np.where(towards_min, 0, 1), 2)


def arm_at(P, Q, sense, t):
    """|dl/dθ| at θ = t: the component of d/dθ R(sense·θ)Q along the cylinder."""
    v = _rot(Q, sense * t) - P
    return np.abs(np.sum(v * sense * _rot(Q, sense * t + np.pi / 2), axis=-1)) / np.linalg.norm(v, axis=-1)


def pins_of(joint, d):
    """[(P, Q, sense)] of each cylinder for designs d (n, k) [m], columns in the order of the geometry's fields."""
    n = len(d)
    if joint == "steer":
        ab, cd, ge, gf = d.T
        return [
            (np.stack([-gf, -ab / 2], -1), np.stack([ge, -cd / 2], -1), 1),
            (np.stack([-gf, ab / 2], -1), np.stack([ge, cd / 2], -1), 1),
        ]
    if joint == "rear_pitch":
        ab, af, bc, cd, de = d.T
        return [(np.stack([bc - de, cd], -1), np.stack([-ab, af], -1), -1)]
    ab, bc, ad = d.T
    return [(np.stack([ab, bc], -1), np.stack([np.zeros(n), ad], -1), -1)]


def brute_force(
    joint,
    d,
    target,
    *,
    tolerance,
    min_arm=design.MIN_ARM,
    margin=design.NEUTRAL_MARGIN,
    max_slope=design.REAR_MAX_SLOPE,
):
    """Per design: feasible (every constraint of the synthesis), error, smallest arm, reach (NaN error and arm
    where a neutral length is not margin inside the stroke: those are infeasible whatever the rest)."""
    n = len(d)
    ok = np.ones(n, bool)
    for P, Q, _ in pins_of(joint, d):
        l0 = np.linalg.norm(Q - P, axis=-1)
        ok &= (l0 >= L_MIN + margin) & (l0 <= L_MAX - margin)
    reach = np.max(
        [np.maximum(np.linalg.norm(P, axis=-1), np.linalg.norm(Q, axis=-1)) for P, Q, _ in pins_of(joint, d)], axis=0
    )
    err, arm = np.full(n, np.nan), np.full(n, np.nan)
    rows = np.flatnonzero(ok)
    cyl = pins_of(joint, d[rows])
    ends = {(i, side): pin_side(P, Q, s, side) for i, (P, Q, s) in enumerate(cyl) for side in (-1, 1)}
    lo = np.max([ends[i, -1][0] for i in range(len(cyl))], axis=0)  # the joint's range
    hi = np.min([ends[i, 1][0] for i in range(len(cyl))], axis=0)
    arm[rows] = np.min([arm_at(P, Q, s, t) for P, Q, s in cyl for t in (lo, hi)], axis=0)
    if joint == "steer":
        # BC reaches max_length and AD min_length on the + side, both near +phi_max
        (bc_hi, bc_kind), (ad_hi, ad_kind) = ends[0, 1], ends[1, 1]
        good = (bc_kind == 1) & (ad_kind == 0)
        err[rows] = np.maximum(np.abs(bc_hi - target[1]), np.abs(ad_hi - target[1]))
    else:
        good = (ends[0, -1][1] != 2) & (ends[0, 1][1] != 2)
        err[rows] = np.maximum(np.abs(lo - target[0]), np.abs(hi - target[1]))
        if joint == "rear_pitch":
            P, Q, _ = cyl[0]
            good &= np.arctan2(np.abs(P[:, 1] - Q[:, 1]), np.abs(P[:, 0] - Q[:, 0])) <= max_slope
    ok[rows] = good & (err[rows] <= tolerance) & (arm[rows] >= min_arm)
    return ok, err, arm, reach


def grid_designs(joint, values, bracket):
    """Every design on the grid (indices), the rear's bc, de split from u = bc - de as the synthesis does."""
    if joint == "rear_pitch":
        top = values.max()
        u = np.arange(bracket - top, top - bracket + 1)
        ab, af, uu, cd = (a.ravel() for a in np.meshgrid(values, values, u, values, indexing="ij"))
        bc = np.maximum(uu, 0) + bracket
        return np.stack([ab, af, bc, cd, bc - uu], -1)
    k = sum(name.startswith(joint + ".") for name in design.PIN_DIMENSION_NAMES)
    return np.stack([a.ravel() for a in np.meshgrid(*[values] * k, indexing="ij")], -1)


def chosen(idx_designs, ok, err, arm, reach, slack=design.ARM_SLACK, equal=1e-9):
    """The selection rule of the synthesis, applied to the brute-force feasible set: the largest arm (within
    slack), then the smallest error, the smallest reach, the smallest dimensions in order; errors and reaches
    within 1e-9 count as equal (twins with the same kinematics, whose computed errors differ by rounding)."""
    idx = np.flatnonzero(ok)
    idx = idx[arm[idx] >= arm[idx].max() - slack]
    keys = [idx_designs[idx, j] for j in reversed(range(idx_designs.shape[1]))]
    return idx[np.lexsort([*keys, np.round(reach[idx] / equal), np.round(err[idx] / equal)])[0]]


# --------------------------------------------------------------------------------------------------
# Synthesis


def test_default_synthesis_is_the_reference_design(paper_synthesis):
    ref = Mechanism.reference()
    assert paper_synthesis.mechanism == ref
    # the counts docs/reference-design.md reports
    assert [d.feasible for d in paper_synthesis.joints] == [2466, 6093, 2]


def test_default_synthesis_report_against_the_pins(paper_synthesis):
    """Each linkage's report on the reference design, its moment arm and neutral length from the pin distances
    (the ranges against walking the pins, and their moment arms over the range: test_reference_design.py)."""
    ref = Mechanism.reference()
    geom = geometry_tuples(ref)
    targets = {"steer": (-0.42, 0.42), "rear_pitch": (-0.22, 0.27), "front_pitch": (-0.45, 0.50)}
    for d in paper_synthesis.joints:
        assert d.range == getattr(ref.joint_ranges(), d.joint)
        assert d.target == targets[d.joint]
        assert d.within_tolerance and d.tolerance == design.TOLERANCE and d.max_error <= 0.001
        arms = [
            abs(central_difference(lambda t: oracles.lengths_of(geom, d.joint, t)[name], angle, 1e-7))
            for angle in (d.range.lo, d.range.hi)
            for name in oracles.JOINT_CYLINDERS[d.joint]
        ]
        assert d.min_moment_arm == pytest.approx(min(arms), abs=1e-8)
        name = oracles.JOINT_CYLINDERS[d.joint][0]
        assert d.neutral_length == pytest.approx(oracles.lengths_of(geom, d.joint, 0.0)[name], abs=1e-15)
    table = paper_synthesis.table()
    assert "| steer |" in table and "steer_left min_length" in table and "| 2 |" in table


@pytest.mark.parametrize(
    "joint, grid, tolerance, bounds, target",
    [
        ("front_pitch", 0.005, 0.02, (0.010, 0.300), (-0.45, 0.50)),
        ("front_pitch", 0.005, 0.01, (0.010, 0.300), (-0.30, 0.30)),
        ("steer", 0.010, 0.02, (0.030, 0.250), (-0.42, 0.42)),
        ("rear_pitch", 0.010, 0.01, (0.020, 0.250), (-0.22, 0.27)),
    ],
)
def test_synthesis_finds_every_feasible_design_of_a_coarse_grid(joint, grid, tolerance, bounds, target):
    """Brute force over the whole grid, ranges from the pins: the same feasible count and the same choice."""
    kwargs = dict(settings=design.SynthesisSettings(grid=grid, tolerance=tolerance, bounds=bounds))
    if joint == "steer":
        result = design.synthesize_steer(SPEC, target[1], **kwargs)
    elif joint == "rear_pitch":
        result = design.synthesize_rear_pitch(SPEC, target, bracket_min=0.020, **kwargs)
    else:
        result = design.synthesize_front_pitch(SPEC, target, **kwargs)
    n = round(1 / grid)
    values = np.arange(math.ceil(bounds[0] * n - 1e-9), math.floor(bounds[1] * n + 1e-9) + 1)
    idx = grid_designs(joint, values, round(0.020 * n))
    ok, err, arm, reach = brute_force(joint, idx / n, target, tolerance=tolerance)
    assert ok.sum() > 0
    assert result.feasible == ok.sum()
    best = chosen(idx, ok, err, arm, reach)
    assert result.geometry == GEOMETRY[joint](*(idx[best] / n))
    assert result.max_error <= tolerance


def test_front_pitch_1_5_rad_from_a_53_mm_stroke_is_infeasible():
    # of the designs reaching both ends at the stroke limits, none within 0.001 rad: the tolerance is blamed
    with pytest.raises(
        design.DesignInfeasibleError,
        match=r"tolerance = 0\.001 rad of the target \(-0\.75, 0\.75\).*the closest of them comes within",
    ) as e:
        design.synthesize_front_pitch(SPEC, target=(-0.75, 0.75))
    assert e.value.joint == "front_pitch" and e.value.constraint == "tolerance" and e.value.best > 0.001
    assert "best_effort=True" in str(e.value)
    assert isinstance(e.value, ValueError)


def _front_arm():
    m = Mechanism.reference()
    L, r = m.linkage(asmkin.Cylinder.front_pitch), m.joint_ranges().front_pitch
    return min(abs(L.moment_arm(r.lo)), abs(L.moment_arm(r.hi)))


def _front_margin():
    L = Mechanism.reference().linkage(asmkin.Cylinder.front_pitch)
    return min(L.neutral_length() - SPEC.min_length, SPEC.max_length - L.neutral_length())


@pytest.mark.parametrize(
    "kwargs, constraint, best",
    [
        # of the four front designs within tolerance, the reference's keeps the largest arm and margin
        (dict(min_arm=0.06), "min_arm", _front_arm),
        (dict(neutral_margin=0.0264), "neutral_margin", _front_margin),
    ],
)
def test_the_constraint_that_rules_out_the_designs_is_named(kwargs, constraint, best):
    with pytest.raises(design.DesignInfeasibleError, match=rf"{constraint} = {next(iter(kwargs.values()))} m") as e:
        design.synthesize_front_pitch(SPEC, settings=design.SynthesisSettings(**kwargs))
    assert e.value.constraint == constraint
    assert e.value.best == pytest.approx(best(), abs=1e-12)


def test_phi_min_is_named_and_max_slope_is_met():
    with pytest.raises(
        design.DesignInfeasibleError, match=r"reach phi_min = 0\.43 rad; the largest phi_max is 0\.42"
    ) as e:
        design.synthesize_steer(SPEC, 0.42, phi_min=0.43)
    assert e.value.constraint == "phi_min" and e.value.best < 0.43
    # the rear cylinder exactly parallel to the line AC at θr = 0: E - F = (bc - de + ab, cd - af), cd = af
    g = design.synthesize_rear_pitch(SPEC, max_slope=1e-9).geometry
    assert g.cd == g.af


def test_best_effort_returns_the_closest_feasible_design_of_the_grid():
    target, grid = (-0.75, 0.75), 0.005
    d = design.synthesize_front_pitch(
        SPEC, target=target, settings=design.SynthesisSettings(grid=grid, best_effort=True)
    )
    assert not d.within_tolerance and d.tolerance > design.TOLERANCE
    n = round(1 / grid)
    values = np.arange(2, 61)
    idx = grid_designs("front_pitch", values, 4)
    ok, err, _arm, _reach = brute_force("front_pitch", idx / n, target, tolerance=math.inf)
    best = np.flatnonzero(ok)[np.argmin(err[ok])]
    assert d.geometry == FrontPitchGeometry(*(idx[best] / n))
    assert d.max_error == pytest.approx(err[best], abs=1e-9)
    assert d.min_moment_arm >= design.MIN_ARM
    assert d.error == pytest.approx((d.range.lo + 0.75, d.range.hi - 0.75), abs=1e-15)
    # Synthesis.table() says so: within_tolerance False and the widened tolerance, the others as asked.
    syn = design.synthesize(
        SPEC, front_pitch={"target": target, "settings": design.SynthesisSettings(grid=grid, best_effort=True)}
    )
    assert syn.front_pitch == d
    rows = {line.split(" | ")[0].lstrip("| "): line.strip("| ").split(" | ") for line in syn.table().splitlines()[2:]}
    header = [c.strip() for c in syn.table().splitlines()[0].strip("| ").split(" | ")]
    assert header[-2:] == ["tolerance [rad]", "within_tolerance"]
    assert rows["front_pitch"][-1] == "False" and float(rows["front_pitch"][-2]) == pytest.approx(d.tolerance, rel=1e-3)
    assert float(rows["front_pitch"][-2]) > design.TOLERANCE
    for joint in ("steer", "rear_pitch"):
        assert rows[joint][-2:] == [f"{design.TOLERANCE:.4g}", "True"]
    # a feasible target: best_effort changes nothing
    best_effort = design.SynthesisSettings(best_effort=True)
    assert design.synthesize_front_pitch(SPEC, settings=best_effort) == design.synthesize_front_pitch(SPEC)


def test_synthesize_with_overrides_builds_a_consistent_mechanism():
    r = design.synthesize(
        SPEC,
        steer=0.45,
        rear_pitch=(-0.20, 0.25),
        front_pitch={"target": (-0.40, 0.45), "settings": design.SynthesisSettings(tolerance=0.002, arm_slack=0.001)},
        settings=design.SynthesisSettings(arm_slack=0.001),
        roll_limits=(-0.3, 0.3),
    )
    ranges = r.mechanism.joint_ranges()
    assert r.mechanism.roll_limits == asmkin.RollLimits(-0.3, 0.3)
    assert r.mechanism.chain == Mechanism.reference().chain
    for d in r.joints:
        assert d.range == getattr(ranges, d.joint)
        assert d.tolerance == (0.002 if d.joint == "front_pitch" else design.TOLERANCE)
        assert d.max_error <= d.tolerance and d.within_tolerance
    assert r.steer.target == (-0.45, 0.45) and r.rear_pitch.target == (-0.20, 0.25)
    mm = design.pin_dimensions(r.mechanism) * 1000
    assert np.all(np.abs(mm - np.round(mm)) < 1e-9)


# Bad arguments beyond those of the errors table (tests/python/test_errors_table.py, P-129 to P-132)
BAD_SYNTHESIS = [
    (design.synthesize_steer, dict(phi_max="0.4"), TypeError, "phi_max: expected a real number"),
    (design.synthesize_steer, dict(phi_min=-0.1), ValueError, "phi_min = -0.1"),
    (design.synthesize_steer, dict(settings=design.SynthesisSettings(tolerance=0.5)), ValueError, "MAX_CANDIDATES"),
    (
        design.synthesize_steer,
        dict(settings=design.SynthesisSettings(neutral_margin=0.03)),
        ValueError,
        r"neutral_margin = 0\.03: must lie in \[0, 0\.0265\) m \(less than half the stroke\)",
    ),
    (
        design.synthesize_rear_pitch,
        dict(bracket_min=0.0205),
        ValueError,
        "bracket_min = 0.0205: must be a whole multiple",
    ),
    (design.synthesize_rear_pitch, dict(bracket_min=0.5), ValueError, "bracket_min = 0.5"),
    (design.synthesize_rear_pitch, dict(max_slope=0.0), ValueError, "max_slope = 0.0"),
    (design.synthesize, dict(rear_pitch=0.3), TypeError, "rear_pitch: expected None, a target"),
]


@pytest.mark.parametrize(
    "function, kwargs, error, message",
    BAD_SYNTHESIS,
    ids=[f"{f.__name__}-{'-'.join(k)}" for f, k, _, _ in BAD_SYNTHESIS],
)
def test_synthesis_arguments_are_validated(function, kwargs, error, message):
    with pytest.raises(error, match=message):
        function(SPEC, **kwargs)


# Bad settings beyond those of the errors table (P-129, P-130), each also through dataclasses.replace
BAD_SETTINGS = [
    (dict(tolerance=math.pi), ValueError, r"tolerance = 3\.14.*: must lie in \(0, 3\.14159265359\) rad"),
    (dict(arm_slack=math.inf), ValueError, "arm_slack = inf"),
    (dict(bounds=(0.0, 0.3)), ValueError, r"bounds = \(0\.0, 0\.3\)"),
    (dict(bounds=0.3), TypeError, "bounds: expected a pair"),
]


@pytest.mark.parametrize("kwargs, error, message", BAD_SETTINGS, ids=[str(k) for k, _, _ in BAD_SETTINGS])
def test_settings_are_validated_on_construction_and_replace(kwargs, error, message):
    with pytest.raises(error, match=message):
        design.SynthesisSettings(**kwargs)
    with pytest.raises(error, match=message):
        dataclasses.replace(design.SynthesisSettings(), **kwargs)


def test_settings_are_frozen_values_with_the_reference_defaults():
    s = design.SynthesisSettings(grid=1 / 200, bounds=[0.02, 0.2], min_arm=0)
    assert s.bounds == (0.02, 0.2) and type(s.min_arm) is float and s.grid == 0.005
    assert s == design.SynthesisSettings(grid=0.005, bounds=(0.02, 0.2), min_arm=0.0) and hash(s) == hash(
        design.SynthesisSettings(grid=0.005, bounds=(0.02, 0.2), min_arm=0.0)
    )
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.grid = 0.01
    d = design.SynthesisSettings()
    assert (d.min_arm, d.neutral_margin, d.tolerance, d.arm_slack, d.bounds, d.grid, d.best_effort) == (
        0.030,
        0.005,
        0.001,
        0.0005,
        (0.010, 0.300),
        0.001,
        False,
    )


# --------------------------------------------------------------------------------------------------
# Sensitivity


@pytest.mark.parametrize("which", ["reference", "local"])
def test_sensitivity_matches_central_differences_of_joint_ranges(which):
    m = Mechanism.reference() if which == "reference" else oracles.local_mechanism()
    s = design.range_sensitivity(m)
    assert s.values.shape == (3, 2, 12)
    d0 = design.pin_dimensions(m)  # the geometry fields in order: test_pin_dimensions_round_trip
    h = 1e-7
    for k, name in enumerate(design.PIN_DIMENSION_NAMES):
        up, down = d0.copy(), d0.copy()
        up[k] += h
        down[k] -= h
        r_up, r_down = (design.with_pin_dimensions(m, x).joint_ranges() for x in (up, down))
        for joint in design.JOINTS:
            for e in range(2):
                fd = (getattr(r_up, joint)[e] - getattr(r_down, joint)[e]) / (2 * h)
                got = s[joint, design.ENDS[e], name]
                if not name.startswith(joint + "."):
                    assert got == 0.0 and fd == 0.0
                else:
                    assert got == pytest.approx(fd, rel=1e-5, abs=1e-5), (joint, e, name)


def test_sensitivity_api():
    m = Mechanism.reference()
    s = design.range_sensitivity(m)
    assert [s.ranges.steer, s.ranges.rear_pitch, s.ranges.front_pitch] == [
        m.joint_ranges().steer,
        m.joint_ranges().rear_pitch,
        m.joint_ranges().front_pitch,
    ]
    np.testing.assert_array_equal(s["front_pitch", "hi"], s.values[2, 1])
    assert s["rear_pitch", "lo", design.PinDimension.rear_pitch_af] == s.values[1, 0, 5]
    assert design.PIN_DIMENSION_NAMES[5] == "rear_pitch.af"
    with pytest.raises(ValueError):
        s.values[0, 0, 0] = 1.0  # read-only
    sigma = np.linspace(1e-5, 2e-5, 12)
    np.testing.assert_allclose(s.linear_std(sigma), np.sqrt(((s.values * sigma) ** 2).sum(-1)), rtol=1e-15)
    table = s.table()
    assert "| rear_pitch end | ab | af | bc | cd | de |" in table


def test_sensitivity_plot_draws_each_ends_bars_from_central_differences():
    """The tornado: per range end, one bar per dimension of its own linkage, the largest on top, of length
    ∂(end)/∂(dimension) [mrad/mm] as central differences of joint_ranges() give it, named by the field,
    green where a longer dimension widens the range."""
    from matplotlib.colors import to_rgba

    m = Mechanism.reference()
    fig = design.range_sensitivity(m).plot()
    axes = fig.get_axes()
    assert len(axes) == 6
    d0, h = design.pin_dimensions(m), 1e-7
    for j, joint in enumerate(design.JOINTS):
        fields = [n.split(".")[1] for n in design.PIN_DIMENSION_NAMES if n.startswith(joint + ".")]
        for e, end in enumerate(design.ENDS):
            ax = axes[2 * j + e]
            labels = [t.get_text() for t in ax.get_yticklabels()]
            assert sorted(labels) == sorted(fields), (joint, end, labels)
            assert ax.get_title().startswith(f"{joint} {end}: ")
            assert ax.get_xlabel().endswith("[mrad/mm]") and ax.get_ylabel() == f"m.{joint}"
            bars = sorted(ax.patches, key=lambda b: b.get_y())  # bottom to top, as the tick labels
            assert len(bars) == len(fields)
            widths = []
            for bar, field in zip(bars, labels):
                k = design.PIN_DIMENSION_NAMES.index(f"{joint}.{field}")
                up, down = d0.copy(), d0.copy()
                up[k] += h
                down[k] -= h
                r_up, r_down = (getattr(design.with_pin_dimensions(m, x).joint_ranges(), joint)[e] for x in (up, down))
                fd = (r_up - r_down) / (2 * h)
                # rad/m and mrad/mm are the same number
                assert bar.get_width() == pytest.approx(fd, rel=1e-5, abs=1e-5), (joint, end, field)
                widens = fd < 0 if end == "lo" else fd > 0
                assert bar.get_facecolor() == to_rgba("C2" if widens else "C3"), (joint, end, field)
                widths.append(abs(bar.get_width()))
            assert widths == sorted(widths)  # the largest on top (a non-empty fig: errors table, P-171)


# --------------------------------------------------------------------------------------------------
# Monte Carlo


def test_zero_tolerance_gives_the_nominal_ranges_exactly():
    m = Mechanism.reference()
    mc = design.monte_carlo_ranges(m, 0.0, samples=500, seed=3)
    assert mc.samples == 500
    np.testing.assert_array_equal(mc.dimensions, np.tile(design.pin_dimensions(m), (500, 1)))
    for joint in design.JOINTS:
        nominal, r = getattr(m.joint_ranges(), joint), mc.joint(joint)
        assert r.limit_counts("lo") == {(nominal.lo_limit.cylinder, nominal.lo_limit.kind): 500}
        assert r.limit_counts("hi") == {(nominal.hi_limit.cylinder, nominal.hi_limit.kind): 500}
        assert r.status_counts() == {design.SampleStatus.valid: 500}


@pytest.mark.parametrize("distribution", ["uniform", "normal"])
def test_spread_follows_the_linear_sensitivity(distribution):
    """std(range end) ≈ sqrt(Σ (∂θ/∂d σ_d)²) for the steer at 1 µm, small enough that its ends keep their
    limiting cylinder (the reference steer's two stroke-limit angles lie 8e-5 rad apart); the pitch joints at
    0.1 mm: tests/cpp/test_tolerance.cpp."""
    m = Mechanism.reference()
    n, tolerance = 40000, 1e-6
    margin = 5 / math.sqrt(2 * n) + 0.005  # 5 standard errors of a standard deviation, plus nonlinearity
    mc = design.monte_carlo_ranges(m, tolerance, distribution, samples=n, seed=11)
    sigma = tolerance / math.sqrt(3) if distribution == "uniform" else tolerance / 3
    np.testing.assert_allclose(mc.sigma, sigma, rtol=1e-15)
    linear = design.range_sensitivity(m).linear_std(sigma)
    np.testing.assert_allclose(mc.linear_std(), linear, rtol=1e-15)
    r, nominal = mc.steer, m.joint_ranges().steer
    assert r.limit_counts("lo") == {(nominal.lo_limit.cylinder, nominal.lo_limit.kind): n}
    assert r.limit_counts("hi") == {(nominal.hi_limit.cylinder, nominal.hi_limit.kind): n}
    for e, end in enumerate(design.ENDS):
        x = r.end(end)
        assert abs(x.std(ddof=1) / linear[0, e] - 1) < margin, (end, x.std(ddof=1), linear[0, e])
        assert abs(x.mean() - nominal[e]) < 5 * linear[0, e] / math.sqrt(n) + 1e-9
    assert "linear std" in mc.summary()


def test_monte_carlo_mappings_perturb_only_the_dimensions_they_name():
    """Tolerances and distributions as mappings (row i is perturbed_pin_dimensions(sample=i): the property test
    below; the same bits for any thread count: test_threads.py; another seed, other draws: test_tolerance.cpp)."""
    m = Mechanism.reference()
    tol = {"steer.gf": 2e-4, "rear_pitch.de": 3e-4, "front_pitch.bc": 1e-4}
    mc = design.monte_carlo_ranges(m, tol, {"rear_pitch.de": "normal"}, samples=6000, seed=99)
    d0 = design.pin_dimensions(m)
    varied = np.any(mc.dimensions != d0, axis=0)
    assert [design.PIN_DIMENSION_NAMES[k] for k in np.flatnonzero(varied)] == list(tol)
    assert mc.distribution[8] == "normal" and mc.distribution[3] == "uniform"
    assert np.all(np.abs(mc.dimensions[:, 3] - d0[3]) <= 2e-4)


@given(st.integers(0, 2**64 - 1), st.floats(0.0, 3e-3), st.sampled_from(["uniform", "normal"]))
def test_monte_carlo_samples_are_the_perturbed_designs(seed, tolerance, distribution):
    """Row i of a Monte Carlo run is perturbed_pin_dimensions(sample=i), uniform draws lie within
    ±tolerance, and each sample's ranges are those Mechanism.joint_ranges() gives the perturbed design."""
    m = oracles.local_mechanism()
    d0 = design.pin_dimensions(m)
    mc = design.monte_carlo_ranges(m, tolerance, distribution, samples=4, seed=seed, threads=1)
    for i, row in enumerate(mc.dimensions):
        np.testing.assert_array_equal(
            row, design.perturbed_pin_dimensions(d0, tolerance, distribution, seed=seed, sample=i)
        )
        if distribution == "uniform":
            assert np.all(np.abs(row - d0) <= tolerance)
        try:
            ranges = design.with_pin_dimensions(m, row).joint_ranges()
        except ValueError:  # a neutral length outside the stroke: no design, and no range for that joint
            assert not all(mc.joint(j).valid[i] for j in design.JOINTS)
            continue
        for joint in design.JOINTS:
            r, samples = getattr(ranges, joint), mc.joint(joint)
            assert (samples.lo[i], samples.hi[i]) == (r.lo, r.hi)
            for code, limit in ((samples.lo_limit[i], r.lo_limit), (samples.hi_limit[i], r.hi_limit)):
                assert code == 3 * int(limit.cylinder) + int(limit.kind)


def test_the_splitmix_oracle_is_splitmix64():
    # the first outputs of SplitMix64 from state 0 (Steele, Lea & Flood 2014; Vigna's splitmix64.c)
    gamma = 0x9E3779B97F4A7C15
    outputs = [oracles.mix64((k * gamma) % 2**64) for k in (1, 2, 3)]
    assert outputs == [0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4, 0x06C45D188009454F]


@pytest.mark.parametrize("seed", [0, 1, 12345, 2**64 - 1])
@pytest.mark.parametrize("sample", [0, 1, 999, 2**40 + 3])
def test_perturbed_pins_follow_the_documented_generator(seed, sample):
    """docs/design.md's generator, re-implemented in tests/python/oracles.py: uniform draws bit for bit
    (two roundings, the same in Python), normal ones to the rounding of libm's log and cos."""
    d0 = design.pin_dimensions(oracles.local_mechanism())
    tol = np.linspace(1e-5, 1.2e-3, 12)
    for distribution in ("uniform", "normal"):
        got = design.perturbed_pin_dimensions(d0, tol, distribution, seed=seed, sample=sample)
        expected = [
            oracles.perturbed_dimension(float(d0[j]), float(tol[j]), distribution, seed, sample, j) for j in range(12)
        ]
        if distribution == "uniform":
            np.testing.assert_array_equal(got, expected)
        else:
            np.testing.assert_allclose(got - d0, np.subtract(expected, d0), rtol=1e-12, atol=1e-18)


@pytest.mark.parametrize("name", ["local", "reference"])
def test_uniform_draws_below_an_ulp_stay_within_the_tolerance(name):
    """docs/errors.md N-6: d + t(2u - 1) rounds to a double up to half an ulp beyond ±t when t is below an
    ulp; the sampler moves it inward. With t under the gap to both neighbours, d itself is the only double
    in [d - t, d + t], so every sample is the nominal; from 1.5 gaps up, the neighbours appear."""
    m = oracles.local_mechanism() if name == "local" else Mechanism.reference()
    d0 = design.pin_dimensions(m)
    # the distances from each dimension to its nearer and its farther neighbouring double [m]
    up, down = np.nextafter(d0, np.inf) - d0, d0 - np.nextafter(d0, 0.0)
    gap, wide = np.minimum(up, down), np.maximum(up, down)
    # the case hypothesis found, seed 0: 0.1 m (local steer.ab) has neighbours 1.39e-17 m away
    tolerances = [np.full(12, 1.1842193021309374e-17)] + [f * gap for f in (0.3, 0.51, 0.85, 0.999999)]
    for tol in tolerances:
        mc = design.monte_carlo_ranges(m, tol, "uniform", samples=400, seed=0, threads=1)
        assert np.all(np.abs(mc.dimensions - d0) <= tol)
        lone = tol < gap  # d0 the only double within ±tol
        assert np.count_nonzero(lone) >= 6
        np.testing.assert_array_equal(mc.dimensions[:, lone], np.broadcast_to(d0[lone], (400, np.count_nonzero(lone))))
        np.testing.assert_array_equal(design.perturbed_pin_dimensions(d0, tol, seed=0, sample=7)[lone], d0[lone])
    for f in (1.5, 2.7, 40.0):
        mc = design.monte_carlo_ranges(m, f * wide, "uniform", samples=400, seed=3, threads=1)
        dev = mc.dimensions - d0
        assert np.all(np.abs(dev) <= f * wide)
        assert np.all(np.any(dev > 0, axis=0)) and np.all(np.any(dev < 0, axis=0))


def test_samples_inside_the_stroke_by_rounding_only_have_no_range():
    """docs/errors.md N-8 in a Monte Carlo run: the local design's front pitch (l_AB = 0.164 m) with its stroke
    ending 64 ulps above the neutral length, l_AB varied by about twice that. Samples whose neutral length
    ends up past l_max or within rounding of it have no range, exactly those whose design Mechanism refuses,
    and the rounding rule of joint_range is among the reasons."""
    front = FrontPitchGeometry(0.164, 0.12, 0.06)
    l0 = front.linkage().neutral_length()
    top = l0 + 64 * math.ulp(l0)
    m = oracles.local_mechanism().replace(front_pitch=front, cylinder=CylinderSpec(0.1, top - 0.1))
    # dl0/d(ab) = ab / l0: ±128 ulps of l0
    mc = design.monte_carlo_ranges(m, {"front_pitch.ab": 128 * math.ulp(l0) * l0 / 0.164}, samples=20000, seed=1)
    status = mc.front_pitch.status
    refused = np.flatnonzero(status != int(design.SampleStatus.valid))
    assert np.all(status[refused] == int(design.SampleStatus.neutral_outside_stroke))
    assert 3000 < len(refused) < 7000
    rounding = 0
    for i in refused:
        with pytest.raises(ValueError, match="must lie strictly inside the stroke") as e:
            design.with_pin_dimensions(m, mc.dimensions[i])
        rounding += "by more than rounding" in str(e.value)
    assert rounding >= 20
    for i in np.flatnonzero(status == int(design.SampleStatus.valid))[::500]:
        r = design.with_pin_dimensions(m, mc.dimensions[i]).joint_ranges().front_pitch
        assert (mc.front_pitch.lo[i], mc.front_pitch.hi[i]) == (r.lo, r.hi)
        assert r.lo < 0 < r.hi


def test_designs_without_a_range_are_reported():
    """Reference rear pitch, ±30 mm on ab: l(0) passes 0.203 m in some samples (which ones, from the pins:
    tests/cpp/test_tolerance.cpp); they are kept, with NaN ends, no limits and their status."""
    mc = design.monte_carlo_ranges(Mechanism.reference(), {"rear_pitch.ab": 0.030}, samples=3000, seed=5)
    r = mc.rear_pitch
    outside = ~r.valid
    assert 50 < np.count_nonzero(outside) < 3000
    np.testing.assert_array_equal(r.status[outside], int(design.SampleStatus.neutral_outside_stroke))
    assert np.all(np.isnan(r.lo[outside])) and np.all(np.isnan(r.hi[outside]))
    assert np.all(r.lo_limit[outside] == -1) and np.all(r.hi_limit[outside] == -1)
    assert not np.any(np.isnan(r.lo[~outside])) and np.all(r.lo_limit[~outside] >= 0)
    assert mc.steer.valid.all() and mc.front_pitch.valid.all()
    assert r.status_counts()[design.SampleStatus.neutral_outside_stroke] == np.count_nonzero(outside)
    assert f"invalid={{'steer': 0, 'rear_pitch': {np.count_nonzero(outside)}" in repr(mc)


def test_plot_draws_six_histograms_and_matplotlib_is_imported_lazily():
    code = "import sys, asmkin.design; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"
    mc = design.monte_carlo_ranges(Mechanism.reference(), 1e-4, samples=2000, seed=1)
    fig = mc.plot(bins=30)
    axes = fig.get_axes()
    assert len(axes) == 6
    assert axes[0].get_title().startswith("φ lo") and axes[5].get_title().startswith("θf hi")
    # the paper's front pitch upper end, 0.5 rad, is drawn on the last panel
    assert any(np.allclose(line.get_xdata(), 0.5) for line in axes[5].get_lines())
    assert sum(len(ax.patches) for ax in axes) == 6 * 30


def gid_lines(ax, gid):
    return [line.get_xdata()[0] for line in ax.get_lines() if line.get_gid() == gid]


def test_the_histograms_of_a_custom_design_show_its_targets_not_the_paper():
    m = oracles.local_mechanism()
    mc = design.monte_carlo_ranges(m, 1e-4, samples=200, seed=1)
    targets = {"steer": 0.45, "front_pitch": (-0.5, 0.55)}
    axes = mc.plot(bins=10, targets=targets).get_axes()
    assert all(gid_lines(ax, "paper") == [] for ax in axes)
    assert not any("paper" in t.get_text() for ax in axes for t in ax.get_legend().get_texts())
    assert [gid_lines(ax, "target") for ax in axes] == [[-0.45], [0.45], [], [], [-0.5], [0.55]]
    nominal = m.joint_ranges()
    assert [gid_lines(ax, "nominal") for ax in axes] == [[x] for j in design.JOINTS for x in getattr(nominal, j)]
    # on request the paper's values come back: ±0.40 for the steer, (-0.22, 0.27), (-0.45, 0.5)
    axes = mc.plot(bins=10, paper=True).get_axes()
    assert [gid_lines(ax, "paper") for ax in axes] == [[-0.4], [0.4], [-0.22], [0.27], [-0.45], [0.5]]
    with pytest.raises(ValueError, match=r"unknown joint 'rear_pich' \(did you mean 'rear_pitch'\?\)"):
        mc.plot(targets={"rear_pich": (-0.2, 0.2)})


def test_a_bool_tolerance_is_refused():
    # the other bad arguments of monte_carlo_ranges: the errors table, P-123 to P-128
    with pytest.raises(TypeError, match="tolerances"):
        design.monte_carlo_ranges(Mechanism.reference(), True, samples=10)


def _or_nan(f, *args):
    try:
        return f(*args)
    except (ValueError, TypeError):
        return math.nan


def test_the_batched_linkage_kernels_are_the_linkages_element_by_element():
    """The private _core kernels of the synthesis against the public geometry and CylinderLinkage methods,
    called one element at a time: the same numbers, and NaN exactly where a method refuses its argument."""
    core = asmkin._core
    rng = np.random.default_rng(5)
    cases = {
        asmkin.Cylinder.steer_right: (SteerGeometry, "right_linkage", 4),
        asmkin.Cylinder.steer_left: (SteerGeometry, "left_linkage", 4),
        asmkin.Cylinder.rear_pitch: (RearPitchGeometry, "linkage", 5),
        asmkin.Cylinder.front_pitch: (FrontPitchGeometry, "linkage", 3),
    }
    for cylinder, (geometry, method, fields) in cases.items():
        dims = rng.uniform(0.01, 0.3, (200, fields))
        dims[0, 0] = -0.1  # no geometry: a NaN row
        k = core._linkage_coefficients(cylinder, dims)
        linkages = [_or_nan(lambda d: getattr(geometry(*d), method)(), d) for d in dims]
        assert np.isnan(k[0]).all()
        for row, L in zip(k[1:], linkages[1:]):
            assert tuple(row) == (L.k0, L.kc, L.ks)
        k, linkages = k[1:], linkages[1:]
        theta = rng.uniform(-1.5, 1.5, len(k))
        theta[0] = math.nan
        # lengths from 0.9x the shortest to 1.1x the longest, the extremes themselves, and a hair past them
        lengths = np.array([L.min_length() for L in linkages]) * rng.uniform(0.9, 1.0, len(k))
        lengths[1::2] = [L.max_length() * rng.uniform(1.0, 1.1) for L in linkages[1::2]]
        lengths[2:10:4] = [L.min_length() for L in linkages[2:10:4]]
        lengths[3:10:4] = [L.max_length() for L in linkages[3:10:4]]
        lengths[10:14] = [L.max_length() * (1 + d) for L, d in zip(linkages[10:14], (1e-16, 1e-15, 1e-7, -1e-7))]
        lengths[14::3] = [L.neutral_length() for L in linkages[14::3]]
        for got, want in (
            (core._linkage_lengths(k, theta), [_or_nan(L.length, t) for L, t in zip(linkages, theta)]),
            (core._linkage_moment_arms(k, theta), [_or_nan(L.moment_arm, t) for L, t in zip(linkages, theta)]),
            (core._linkage_angles(k, lengths), [_or_nan(L.angle, x) for L, x in zip(linkages, lengths)]),
        ):
            np.testing.assert_array_equal(got, want)
        assert np.isnan(core._linkage_angles(k, lengths)).sum() > 50  # the refusals were exercised
        branches = core._linkage_branches(k)
        np.testing.assert_array_equal(branches, [L.branch() for L in linkages])
        # broadcasting: (n, 1, 3) against (2,) evaluates each linkage at both values
        both = core._linkage_lengths(k[:, None, :], np.array([0.0, 0.3]))
        np.testing.assert_array_equal(both, [[L.length(0.0), L.length(0.3)] for L in linkages])


def test_pin_dimensions_round_trip():
    m = oracles.local_mechanism()
    d = design.pin_dimensions(m)
    assert tuple(d) == geometry_tuples(m)[0] + geometry_tuples(m)[1] + geometry_tuples(m)[2]
    assert design.with_pin_dimensions(m, d) == m
    d[11] += 0.001
    assert design.with_pin_dimensions(m, d).front_pitch.ad == pytest.approx(oracles.LOCAL_FRONT[2] + 0.001, abs=1e-15)


def test_the_script_is_a_wrapper_that_reproduces_the_reference():
    script = Path(__file__).resolve().parents[2] / "scripts" / "synthesize_reference.py"
    run = subprocess.run([sys.executable, str(script), "--check"], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "dimensions [mm]: l_AB = 127, l_CD = 197, l_GE = 159, l_GF = 14" in run.stdout
    assert "Front pitch, Fig. 7: 334 candidates, 2 feasible" in run.stdout
    assert run.stdout.count("check passed on 2001 angles") == 3
    assert run.stdout.rstrip().endswith("The synthesised design is Mechanism.reference().")


# --------------------------------------------------------------------------------------------------
# Which dimension matters: contributions (issue 13)

#: Small enough that every sample keeps the nominal limiting cylinders (the reference steer's two
#: stroke-limit angles lie 8e-5 rad apart: test_spread_follows_the_linear_sensitivity), so that the ends are
#: smooth functions of the pins and the linearisation holds: 1 µm on the steer pins, 0.1 mm on the others.
SMALL = {n: (1e-6 if n.startswith("steer.") else 1e-4) for n in design.PIN_DIMENSION_NAMES}


def central_rate(m, joint, quantity, k, h=1e-7):
    """∂(lo, hi or hi - lo)/∂(dimension k) [rad/m] by central differences of joint_ranges()."""
    d0 = design.pin_dimensions(m)

    def q(d):
        r = getattr(design.with_pin_dimensions(m, d).joint_ranges(), joint)
        return {"lo": r.lo, "hi": r.hi, "width": r.hi - r.lo}[quantity]

    up, down = d0.copy(), d0.copy()
    up[k] += h
    down[k] -= h
    return (q(up) - q(down)) / (2 * h)


@pytest.mark.parametrize("distribution", ["uniform", "normal"])
def test_contributions_sum_to_the_monte_carlo_variance(distribution):
    """Σ_d (rate_d σ_d)², the linear variance, against the sample variance of each end and width of 40 000
    Monte Carlo designs: within 5 standard errors of a sample variance (from the sample's fourth moment),
    plus 1 % for the nonlinearity."""
    m, n = Mechanism.reference(), 40000
    mc = design.monte_carlo_ranges(m, SMALL, distribution, samples=n, seed=7)
    c = mc.contributions()
    linear_var = c.variance.sum(axis=-1)
    np.testing.assert_allclose(c.linear_std**2, linear_var, rtol=1e-15)
    for j, joint in enumerate(design.JOINTS):
        r = mc.joint(joint)
        assert r.valid.all()
        for q, x in enumerate((r.lo, r.hi, r.hi - r.lo)):
            var = x.var(ddof=1)
            se = math.sqrt((np.mean((x - x.mean()) ** 4) - var**2) / n)
            assert abs(var - linear_var[j, q]) < 5 * se + 0.01 * linear_var[j, q], (joint, q, var, linear_var[j, q])
            assert c.sampled_std[j, q] == pytest.approx(math.sqrt(var), rel=1e-12)
            np.testing.assert_allclose(c.share[j, q].sum(), 1.0, rtol=1e-12)


def test_contribution_rates_and_sigmas_by_hand():
    """Rates from central differences of joint_ranges() (the width's too), σ = t/√3 uniform and t/3 normal,
    share = (rate σ)² / Σ (rate σ)², the other linkages' dimensions exactly 0."""
    m = Mechanism.reference()
    tol = np.linspace(1e-4, 2e-4, 12)
    dist = ["uniform", "normal"] * 6
    c = design.monte_carlo_ranges(m, tol, dist, samples=10, seed=1).contributions()
    sigma = np.where(np.array(dist) == "uniform", tol / math.sqrt(3), tol / 3)
    np.testing.assert_allclose(c.sigma, sigma, rtol=1e-15)
    for j, joint in enumerate(design.JOINTS):
        own = [k for k, n in enumerate(design.PIN_DIMENSION_NAMES) if n.startswith(joint + ".")]
        for q, quantity in enumerate(design.QUANTITIES):
            for k in range(12):
                if k not in own:
                    assert c.rate[j, q, k] == 0.0 and c.share[j, q, k] == 0.0
                    continue
                assert c.rate[j, q, k] == pytest.approx(central_rate(m, joint, quantity, k), rel=1e-5, abs=1e-5)
            v = (c.rate[j, q] * sigma) ** 2
            np.testing.assert_allclose(c.share[j, q], v / v.sum(), rtol=1e-12)
            ranked = c.ranking(joint, quantity)
            assert [x.dimension for x in ranked] == [
                design.PIN_DIMENSION_NAMES[k] for k in sorted(own, key=lambda k: -v[k])
            ]
            assert all(
                x.std == pytest.approx(abs(x.rate) * sigma[design.PIN_DIMENSION_NAMES.index(x.dimension)])
                for x in ranked
            )


def test_the_width_ranks_the_dimensions_otherwise_than_the_ends():
    """The reference front pitch: l_AD moves both ends by about +18.6 mrad/mm (docs/design.md), so it leads
    the variance of each end but hardly changes the width, which l_AB leads; the rear pitch width is led by
    l_CD, fourth and last for its ends."""
    c = design.monte_carlo_ranges(Mechanism.reference(), 1e-4, samples=10, seed=1).contributions()
    first = {q: [x.dimension for x in c.ranking("front_pitch", q)] for q in design.QUANTITIES}
    assert first["lo"][0] == "front_pitch.ad" and first["hi"][:2] == ["front_pitch.bc", "front_pitch.ad"]
    assert first["width"] == ["front_pitch.ab", "front_pitch.bc", "front_pitch.ad"]
    (ad,) = [x for x in c.ranking("front_pitch", "width") if x.dimension == "front_pitch.ad"]
    assert ad.share < 1e-3 and abs(ad.rate) < 0.1
    rear = {q: [x.dimension for x in c.ranking("rear_pitch", q)] for q in design.QUANTITIES}
    assert rear["width"][0] == "rear_pitch.cd" and rear["lo"].index("rear_pitch.cd") == 3
    assert rear["hi"].index("rear_pitch.cd") == 4
    table = c.table()
    assert table.splitlines()[0].startswith(
        "| joint | quantity | std linear, Monte Carlo [mrad] | dimension | share [%]"
    )
    assert "| front_pitch | width |" in table and "| front_pitch.ab | 93.3 | -17.142 | 0.05774 |" in table


def test_contributions_plot_is_a_tornado_of_rate_times_sigma():
    from matplotlib.colors import to_rgba

    c = design.monte_carlo_ranges(Mechanism.reference(), SMALL, samples=200, seed=1).contributions()
    axes = c.plot().get_axes()
    assert len(axes) == 9
    for j, joint in enumerate(design.JOINTS):
        for q, quantity in enumerate(design.QUANTITIES):
            ax = axes[3 * j + q]
            ranked = c.ranking(joint, quantity)
            bars = sorted(ax.patches, key=lambda b: b.get_y())  # bottom to top
            labels = [t.get_text() for t in ax.get_yticklabels()]
            assert labels == [x.dimension.split(".")[1] for x in ranked[::-1]]  # the largest share on top
            for bar, x in zip(bars, ranked[::-1]):
                k = design.PIN_DIMENSION_NAMES.index(x.dimension)
                assert bar.get_width() == pytest.approx(x.rate * c.sigma[k] * 1e3, rel=1e-12)
                widens = bar.get_width() < 0 if quantity == "lo" else bar.get_width() > 0
                if bar.get_width() != 0:
                    assert bar.get_facecolor() == to_rgba("C2" if widens else "C3")
            assert [t.get_text() for t in ax.texts] == [f"{100 * x.share:.0f} %" for x in ranked[::-1]]
            assert f"std {c.linear_std[j, q] * 1e3:.3g} mrad" in ax.get_title()
