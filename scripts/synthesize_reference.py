#!/usr/bin/env python3
"""Synthesise the whole-millimetre pin dimensions of the asmkin reference design.

The paper (sections 4 and 5) gives the cylinder equations of the three actuated linkages and the
joint ranges they produce, but no dimensions. This script finds whole-millimetre pin dimensions
that reproduce those ranges with five identical cylinders of 150 mm retracted (pin-to-pin) length
and 53 mm stroke, so every cylinder length stays in [0.150, 0.203] m.

Targets
    steer        symmetric ±phi_max; the paper only says "more than 0.4 rad", so we aim at
                 phi_max = 0.42 rad (STEER_TARGET, reasons below)
    rear pitch   theta_r in (-0.22, 0.27) rad
    front pitch  theta_f in (-0.45, 0.50) rad

Hard constraints (a design failing any of them is discarded; --check re-verifies the chosen ones)
    * each end of each range is reached with some cylinder at a stroke limit (0.150 or 0.203 m),
      not at a dead centre (dl/dθ = 0);
    * |dl/dθ| >= 30 mm for every cylinder of the joint over the whole range;
    * at the neutral angle 0 every cylinder is at least 5 mm inside its stroke;
    * every range end is within ERR_TOL = 0.001 rad of its target; for the steer, both the angle
      at which BC reaches 0.203 m and the one at which AD reaches 0.150 m are (so both cylinders
      use their whole stroke), and phi_max >= 0.40 rad;
    * all dimensions are whole millimetres in [10, 300] mm;
    * the rear pitch cylinders run fore and aft: at theta_r = 0 the line EF is inclined at most
      REAR_MAX_SLOPE = 30 degrees to the line AC. Section 2 mounts their cylinder ends in the rear
      pitch brackets 8 above the rear brackets 6 and their piston ends on the pitch spindles of the
      yaw and pitch block 3, ahead of them; a steep cylinder would not fit that arrangement.

Why phi_max = 0.42 rad. Both steer cylinders use their full stroke between -phi_max and +phi_max,
so the mean moment arm is at most 53 mm / (2 phi_max): every extra 0.01 rad of steer costs about
2.4 % of moment arm (steering torque). A 0.02 rad margin over 0.40 rad corresponds to about 1.2 mm
of cylinder length at the ~59 mm arm of the chosen design, so the paper's "more than 0.4 rad" still
holds with a millimetre of pin or stroke tolerance.

Method: two-position synthesis, exhaustive over the integer grid. Each cylinder joins a fixed pin
P to a moving pin Q that turns with the joint, l(θ) = |Q(θ) - P|. If a range end lies within
ERR_TOL of its target θa, where the stroke limit is La, then |l(θa) - La| <= ERR_TOL |Q|, because
|dl/dθ| <= |Q| (the moment arm is the distance from the joint axis to the cylinder line). So P lies
in the annulus of radius La ± ERR_TOL |Q| about Q(θa), and likewise for the other end. For each
linkage the script
    1. enumerates every whole-millimetre moving pin Q in the dimension bounds (291² or 291),
    2. bounds the intersection of the two annuli by boxes, by interval arithmetic on the triangle
       Q(θa) Q(θb) P (fixed_pin_boxes),
    3. takes every whole-millimetre fixed pin in those boxes,
    4. evaluates each candidate exactly with the paper's equations and applies the hard
       constraints, and
    5. selects one design by the criterion below.
No integer design within the bounds that meets the constraints is missed, and no candidate is
kept without the exact evaluation. For the rear pitch both assignments of the stroke limits to the
range ends are searched; the front cylinder always shortens as theta_f grows. A plain grid over
all dimensions would be 291^4 ≈ 7e9 designs for the steer and rear linkages; this evaluates about
1e6 in about 2 s. Continuous optimisation is not used: the moment-arm optimum is a flat ridge (tens
of integer designs lie within 0.5 mm of the best arm), so a local optimiser's integer neighbourhood
would depend on its starting point, whereas the enumeration is global and deterministic.

Selection criterion, per linkage, among the designs meeting every hard constraint:
    1. maximise the minimum |dl/dθ| over the range, up to ARM_SLACK = 0.5 mm (designs within
       0.5 mm, under 1 %, of the best feasible arm count as equal);
    2. then minimise the largest range-end error;
    3. then prefer the compact design: the smallest distance from the joint axis to the farther
       cylinder pin, then the smaller dimensions in the order printed. (Every design has a twin
       with the same kinematics, e.g. the steer's (ab, cd, ge, gf) and (cd, ab, gf, ge); this last
       key picks one.)

Assumptions: the cylinder equations below, derived from the paper's geometric equations (eq. (12)
with the sign of its (1/2) l_AB l_CD cos φ term corrected); l_BC and l_DE of the rear linkage enter
only through l_BC - l_DE, which we split so that the shorter of the two is BRACKET_MIN_MM = 20 mm.

Usage: synthesize_reference.py [--check]   (--check exits 1 if a chosen design breaks a constraint)
"""

import argparse
import sys

import numpy as np

MM = 1e-3                        # one millimetre [m]
L_MIN = 0.150                    # retracted pin-to-pin length [m] (section 5)
L_MAX = L_MIN + 0.053            # fully extended: retracted length + 53 mm stroke (section 5)
STEER_TARGET = 0.42              # phi_max aimed at [rad]; see the module docstring
STEER_MIN = 0.40                 # section 5: "the maximum steer angle is more than 0.4 rad"
REAR_TARGET = (-0.22, 0.27)      # section 5: rear pitch range [rad]
FRONT_TARGET = (-0.45, 0.50)     # section 5: front pitch range [rad]
MIN_ARM = 0.030                  # smallest allowed |dl/dθ| [m]
NEUTRAL_MARGIN = 0.005           # smallest distance of l(0) from a stroke limit [m]
ERR_TOL = 0.001                  # largest allowed range-end error [rad]
ARM_SLACK = 0.0005               # moment arms closer than this to the best count as equal [m]
DIM_MIN_MM, DIM_MAX_MM = 10, 300  # bounds of every dimension [mm]
BRACKET_MIN_MM = 20              # shorter of l_BC and l_DE of the rear linkage [mm]
REAR_MAX_SLOPE = np.radians(30)  # steepest rear pitch cylinder at θr = 0, against the line AC [rad]
GRID_POINTS = 2001               # angles on which --check samples each range


# ----------------------------------------------------------------------------------------------
# The paper's cylinder equations. Each returns (k0, kc, ks) with l² = k0 + kc cos θ + ks sin θ;
# arguments in metres (numpy arrays or floats).

def steer_coeffs(ab, cd, ge, gf):
    """Right cylinder BC, Fig. 4(b), eq. (11) (from eqs. (7), (8)). The left cylinder AD is eq. (12)
    with its sign corrected: the same k0 and kc and -ks, so l_AD(φ) = l_BC(-φ)."""
    k0 = ab**2 / 4 + cd**2 / 4 + ge**2 + gf**2
    kc = 2 * ge * gf - ab * cd / 2
    ks = ab * ge + cd * gf
    return k0, kc, ks


def rear_coeffs(ab, af, bc, cd, de):
    """Cylinder EF, Fig. 6: eq. (22), l² = (l_GC - l_DE)² + (l_GF' - l_CD)², with l_GF' from eq. (18)
    and l_GC from eq. (20), l_BF = sqrt(ab² + af²), expanded in cos θr and sin θr."""
    u = bc - de
    k0 = u**2 + cd**2 + ab**2 + af**2
    kc = 2 * (ab * u - af * cd)
    ks = -2 * (af * u + ab * cd)
    return k0, kc, ks


def front_coeffs(ab, bc, ad):
    """Cylinder CD, Fig. 7, eq. (25), second line."""
    k0 = ab**2 + ad**2 + bc**2
    kc = -2 * ad * bc
    ks = -2 * ab * ad
    return k0, kc, ks


def mirrored(k):
    """l(-θ) of a cylinder l(θ): the corrected eq. (12) from eq. (11)."""
    return k[0], k[1], -k[2]


def length(k, theta):
    k0, kc, ks = k
    return np.sqrt(k0 + kc * np.cos(theta) + ks * np.sin(theta))


def rate(k, theta):
    """dl/dθ = (ks cos θ - kc sin θ) / (2 l), the moment arm of the cylinder about the joint axis."""
    k0, kc, ks = k
    return (ks * np.cos(theta) - kc * np.sin(theta)) / (2 * length(k, theta))


def angle_at(k, target_length):
    """θ with l(θ) = target_length on the monotone branch of l through θ = 0, NaN if none.

    With R = hypot(kc, ks) and δ = atan2(ks, kc), l² = k0 + R cos(θ - δ), so
    θ = δ - sign(ks) acos((L² - k0) / R). The branch through 0 is (δ - π, δ) for ks > 0 and
    (δ, δ + π) for ks < 0; its ends are the dead centres. NaN means the cylinder meets a dead
    centre before that length.
    """
    k0, kc, ks = k
    x = (target_length**2 - k0) / np.hypot(kc, ks)
    with np.errstate(invalid="ignore"):
        return np.arctan2(ks, kc) - np.sign(ks) * np.arccos(x)


def min_abs_rate(k, lo, hi):
    """min |dl/dθ| over [lo, hi] on a monotone branch, attained at an end.

    With x = cos(θ - δ), (dl/dθ)² = R² (1 - x²) / (4 (k0 + R x)), whose only stationary point in
    [-1, 1] is a maximum (x = (sqrt(k0² - R²) - k0) / R; k0 >= R as k0 - R is the square of the
    shortest length). x is monotone in θ on the branch, so the minimum is at lo or hi.
    """
    return np.minimum(np.abs(rate(k, lo)), np.abs(rate(k, hi)))


# ----------------------------------------------------------------------------------------------
# Joint ranges

def pitch_range(k):
    """Range of a one-cylinder pitch joint: the angles at the two stroke limits on the branch
    through 0. Returns (lo, hi, limit at lo, limit at hi, ok); ok is False where a side ends at a
    dead centre or l(0) is outside the stroke."""
    at_min = angle_at(k, L_MIN)
    at_max = angle_at(k, L_MAX)
    neutral = length(k, 0.0)
    ok = np.isfinite(at_min) & np.isfinite(at_max) & (neutral > L_MIN) & (neutral < L_MAX)
    shortens_up = at_min > at_max
    lo = np.where(shortens_up, at_max, at_min)
    hi = np.where(shortens_up, at_min, at_max)
    return lo, hi, np.where(shortens_up, L_MAX, L_MIN), np.where(shortens_up, L_MIN, L_MAX), ok


def steer_range(k_bc):
    """Steer angles at which BC reaches 0.203 m and AD reaches 0.150 m (NaN if a dead centre comes
    first), phi_max (the smaller: the range is [-phi_max, phi_max], as l_AD(φ) = l_BC(-φ)) and ok,
    False where a dead centre (BC's at φ = δ, AD's at φ = π - δ) precedes phi_max or l(0) is
    outside the stroke."""
    bc_full = angle_at(k_bc, L_MAX)
    ad_retracted = angle_at(mirrored(k_bc), L_MIN)
    phi_max = np.fmin(bc_full, ad_retracted)
    delta = np.arctan2(k_bc[2], k_bc[1])
    neutral = length(k_bc, 0.0)
    with np.errstate(invalid="ignore"):
        ok = (phi_max < delta) & (phi_max < np.pi - delta) & (neutral > L_MIN) & (neutral < L_MAX)
    return bc_full, ad_retracted, phi_max, ok


# ----------------------------------------------------------------------------------------------
# Pin coordinates in the plane of each figure, joint axis at the origin [m]. Each cylinder is
# (name, fixed pin P, moving pin Q at θ = 0, sense s) with Q(θ) = rot(Q, s θ).

def rot(p, angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.stack([c * p[..., 0] - s * p[..., 1], s * p[..., 0] + c * p[..., 1]], axis=-1)


def steer_pins(ab, cd, ge, gf):
    """Fig. 4(b), x forward, y left: A, B at x = -gf on one body; C, D at x = ge turn by φ."""
    return [("BC", np.array([-gf, -ab / 2]), np.array([ge, -cd / 2]), 1),
            ("AD", np.array([-gf, ab / 2]), np.array([ge, cd / 2]), 1)]


def rear_pins(ab, af, bc, cd, de):
    """Fig. 6, B at the origin, A = (-ab, 0), C = (bc, 0), D = (bc, cd): the fixed pin E = (bc - de,
    cd); F = (-ab, af) turns about B to l_BF (-cos(θr + atan(af/ab)), sin(θr + atan(af/ab))), whose
    coordinates are -l_BG and l_GF' of eqs. (19) and (18)."""
    return [("EF", np.array([bc - de, cd]), np.array([-ab, af]), -1)]


def front_pins(ab, bc, ad):
    """Fig. 7, A at the origin: the fixed pin C = (ab, bc); D = (0, ad) turns about A to
    l_AD (sin θf, cos θf) (eq. (25))."""
    return [("CD", np.array([ab, bc]), np.array([0.0, ad]), -1)]


# ----------------------------------------------------------------------------------------------
# Synthesis: for every whole-millimetre moving pin, every whole-millimetre fixed pin of a design
# whose range ends can be within ERR_TOL of their targets

def fixed_pin_boxes(q_a, q_b, l_a, l_b, width):
    """Boxes containing every fixed pin P within `width` of the circle of radius l_a about q_a and
    of the circle of radius l_b about q_b; q_a, q_b: (n, 2) positions of the moving pin at the two
    range ends, width: (n,). Returns the boxes' (lo, hi) corners, two (n, 2) arrays for each side
    of the chord q_a q_b.

    P is the apex of the triangle q_a q_b P with sides r_a in [l_a - w, l_a + w] and r_b in
    [l_b - w, l_b + w]: P = q_a + s e ± h n, e along the chord (length d), n normal to it, with
    s = (r_a² - r_b² + d²) / (2 d), increasing in r_a and decreasing in r_b, and h² = r_a² - s².
    Interval arithmetic on these bounds P's coordinates.
    """
    chord = q_b - q_a
    d = np.hypot(chord[:, 0], chord[:, 1])
    e = chord / d[:, None]
    n = np.stack([-e[:, 1], e[:, 0]], axis=-1)
    w = width
    s_lo = ((l_a - w) ** 2 - (l_b + w) ** 2 + d**2) / (2 * d)
    s_hi = ((l_a + w) ** 2 - (l_b - w) ** 2 + d**2) / (2 * d)
    s2_max = np.maximum(s_lo**2, s_hi**2)
    s2_min = np.where(s_lo * s_hi <= 0, 0.0, np.minimum(s_lo**2, s_hi**2))
    h2_max = (l_a + w) ** 2 - s2_min                 # < 0: the annuli do not meet
    h_lo = np.sqrt(np.clip((l_a - w) ** 2 - s2_max, 0.0, None))
    h_hi = np.sqrt(np.clip(h2_max, 0.0, None))
    along = np.stack([s_lo[:, None] * e, s_hi[:, None] * e])
    boxes = []
    for side in (1, -1):
        across = np.stack([side * h_lo[:, None] * n, side * h_hi[:, None] * n])
        lo = q_a + along.min(axis=0) + across.min(axis=0)
        hi = q_a + along.max(axis=0) + across.max(axis=0)
        lo[h2_max < 0] = hi[h2_max < 0] = np.nan       # no box: the annuli do not meet
        boxes.append((lo, hi))
    return boxes


def lattice_in_boxes(boxes, step, bounds):
    """Integer (i, j) with (i, j) * step inside a box and i, j within bounds ((i_min, i_max),
    (j_min, j_max)); step: metres per unit of i and of j (negative where the dimension runs
    against the axis). Returns the arrays (row, i, j), row being the box's row."""
    rows, ii, jj = [], [], []
    for lo, hi in boxes:
        a = np.sort(np.stack([lo / step, hi / step]), axis=0)
        first = np.maximum(np.ceil(a[0]), [bounds[0][0], bounds[1][0]])
        last = np.minimum(np.floor(a[1]), [bounds[0][1], bounds[1][1]])
        count = np.nan_to_num(np.maximum(last - first + 1, 0)).astype(np.int64)  # NaN: no box
        total = count[:, 0] * count[:, 1]
        row = np.repeat(np.arange(len(total)), total)
        k = np.arange(total.sum()) - np.repeat(np.cumsum(total) - total, total)
        rows.append(row)
        ii.append(first[row, 0].astype(np.int64) + k // count[row, 1])
        jj.append(first[row, 1].astype(np.int64) + k % count[row, 1])
    return np.concatenate(rows), np.concatenate(ii), np.concatenate(jj)


def end_width(q):
    """Half-width of the annuli: a design whose end is within ERR_TOL of its target is, at the
    target, within ERR_TOL * max|dl/dθ| of the stroke limit, and |dl/dθ| <= |Q| (the moment arm is
    the distance from the joint axis to the cylinder line, at most the moving pin's distance)."""
    return ERR_TOL * np.hypot(q[:, 0], q[:, 1])


DIM_BOUNDS = (DIM_MIN_MM, DIM_MAX_MM)
DIM_VALUES = np.arange(DIM_MIN_MM, DIM_MAX_MM + 1)


def moving_pin_grid():
    """Every pair of whole-millimetre dimensions in the bounds, as two flat int arrays."""
    a, b = np.meshgrid(DIM_VALUES, DIM_VALUES, indexing="ij")
    return a.ravel(), b.ravel()


def steer_candidates():
    """Moving pin C = (ge, -cd/2) turning by φ; BC at 0.150 m at -STEER_TARGET and 0.203 m at
    +STEER_TARGET, i.e. (as l_AD(φ) = l_BC(-φ)) both cylinders at their stroke limits at
    +STEER_TARGET. The fixed pin B = (-gf, -ab/2)."""
    ge, cd = moving_pin_grid()
    c = np.stack([ge, -cd / 2], axis=-1) * MM
    boxes = fixed_pin_boxes(rot(c, -STEER_TARGET), rot(c, STEER_TARGET), L_MIN, L_MAX, end_width(c))
    row, gf, ab = lattice_in_boxes(boxes, np.array([-MM, -MM / 2]), (DIM_BOUNDS, DIM_BOUNDS))
    return np.unique(np.stack([ab, cd[row], ge[row], gf], axis=-1), axis=0)


def rear_candidates():
    """Moving pin F = (-ab, af) turning by -θr; either end may be at either limit. The fixed pin
    E = (u, cd) with u = bc - de, split into bc and de as described in the module docstring."""
    ab, af = moving_pin_grid()
    f = np.stack([-ab, af], axis=-1) * MM
    lo, hi = REAR_TARGET
    u_bounds = (BRACKET_MIN_MM - DIM_MAX_MM, DIM_MAX_MM - BRACKET_MIN_MM)
    found = []
    for l_lo, l_hi in ((L_MIN, L_MAX), (L_MAX, L_MIN)):
        boxes = fixed_pin_boxes(rot(f, -lo), rot(f, -hi), l_lo, l_hi, end_width(f))
        row, u, cd = lattice_in_boxes(boxes, np.array([MM, MM]), (u_bounds, DIM_BOUNDS))
        bc = np.maximum(u, 0) + BRACKET_MIN_MM
        found.append(np.stack([ab[row], af[row], bc, cd, bc - u], axis=-1))
    return np.unique(np.concatenate(found), axis=0)


def front_candidates():
    """Moving pin D = (0, ad) turning by -θf; CD at 0.203 m at the low end and 0.150 m at the high
    end (it shortens as θf grows). The fixed pin C = (ab, bc)."""
    ad = DIM_VALUES
    d = np.stack([np.zeros_like(ad), ad], axis=-1) * MM
    lo, hi = FRONT_TARGET
    boxes = fixed_pin_boxes(rot(d, -lo), rot(d, -hi), L_MAX, L_MIN, end_width(d))
    row, ab, bc = lattice_in_boxes(boxes, np.array([MM, MM]), (DIM_BOUNDS, DIM_BOUNDS))
    return np.unique(np.stack([ab, bc, ad[row]], axis=-1), axis=0)


# ----------------------------------------------------------------------------------------------
# Evaluation of candidate arrays (one row per design, dimensions in mm)

def evaluate(kind, dims_mm):
    """Dict of per-design arrays: range ends, limits reached, errors, moment arms, neutral length,
    feasibility, and the distance from the joint axis to the farther cylinder pin."""
    m = dims_mm.T * MM
    if kind == "steer":
        k = steer_coeffs(*m)
        bc_full, ad_retracted, phi_max, ok = steer_range(k)
        lo, hi = -phi_max, phi_max
        # both cylinders reach their limits near the target (see steer_candidates); NaN where one
        # of them meets a dead centre first, which fails the test below
        err = np.maximum(np.abs(bc_full - STEER_TARGET), np.abs(ad_retracted - STEER_TARGET))
        ok &= phi_max >= STEER_MIN
        ab, cd, ge, gf = m
        reach = np.maximum(np.hypot(gf, ab / 2), np.hypot(ge, cd / 2))
        extra = {"bc_full": bc_full, "ad_retracted": ad_retracted}
    else:
        k = rear_coeffs(*m) if kind == "rear" else front_coeffs(*m)
        lo, hi, lim_lo, lim_hi, ok = pitch_range(k)
        target = REAR_TARGET if kind == "rear" else FRONT_TARGET
        err = np.maximum(np.abs(lo - target[0]), np.abs(hi - target[1]))
        if kind == "rear":
            ab, af, bc, cd, de = m
            reach = np.maximum(np.hypot(ab, af), np.hypot(bc - de, cd))
            # E - F at θr = 0 is (l_AC - l_DE, l_CD - l_AF), eq. (21)
            ok &= np.arctan2(np.abs(cd - af), np.abs(ab + bc - de)) <= REAR_MAX_SLOPE
        else:
            ab, bc, ad = m
            reach = np.maximum(ad, np.hypot(ab, bc))
        extra = {"lim_lo": lim_lo, "lim_hi": lim_hi}
    arm = min_abs_rate(k, lo, hi)   # for the steer: BC's; AD's over the range are BC's mirrored
    neutral = length(k, 0.0)        # for the steer: l_AD(0) = l_BC(0)
    with np.errstate(invalid="ignore"):
        ok &= (err <= ERR_TOL) & (arm >= MIN_ARM)
        ok &= (neutral >= L_MIN + NEUTRAL_MARGIN) & (neutral <= L_MAX - NEUTRAL_MARGIN)
    return dict(k=k, lo=lo, hi=hi, err=err, arm=arm, ok=ok, reach=reach, **extra)


def select(dims_mm, ev):
    """Index of the chosen design (criterion in the module docstring)."""
    idx = np.flatnonzero(ev["ok"])
    if idx.size == 0:
        sys.exit("no feasible design")
    best_arm = ev["arm"][idx].max()
    idx = idx[ev["arm"][idx] >= best_arm - ARM_SLACK]
    keys = [dims_mm[idx, j] for j in reversed(range(dims_mm.shape[1]))]
    order = np.lexsort(keys + [ev["reach"][idx], ev["err"][idx]])
    return idx[order[0]], int(np.count_nonzero(ev["ok"]))


# ----------------------------------------------------------------------------------------------
# Independent check of a chosen design from its pin coordinates, sampled on a fine grid

def check(cylinders, lo, hi, target, k_of):
    """Constraint violations of one design over [lo, hi], computed from its pin coordinates.
    cylinders: pin list as from steer_pins etc.; k_of: cylinder name -> (k0, kc, ks) of the
    paper's equation for it, compared with the pin geometry."""
    problems = []
    theta = np.linspace(lo, hi, GRID_POINTS)
    reached = {"low": [], "high": []}
    for cyl, p, q0, sense in cylinders:
        q = rot(q0, sense * theta)
        v = q - p
        l = np.linalg.norm(v, axis=-1)
        dl = np.sum(v * sense * rot(q0, sense * theta + np.pi / 2), axis=-1) / l
        if np.max(np.abs(l - length(k_of[cyl], theta))) > 1e-12:
            problems.append(f"{cyl}: pin geometry disagrees with the paper's equation")
        if l.min() < L_MIN - 1e-12 or l.max() > L_MAX + 1e-12:
            problems.append(f"{cyl}: leaves the stroke inside the range")
        if np.abs(dl).min() < MIN_ARM:
            problems.append(f"{cyl}: |dl/dθ| = {np.abs(dl).min():.4f} m < {MIN_ARM} m")
        if not (np.all(dl > 0) or np.all(dl < 0)):
            problems.append(f"{cyl}: passes a dead centre inside the range")
        l0 = np.linalg.norm(q0 - p)
        if not L_MIN + NEUTRAL_MARGIN <= l0 <= L_MAX - NEUTRAL_MARGIN:
            problems.append(f"{cyl}: neutral length {l0:.4f} m too close to a stroke limit")
        for end, i, outward in (("low", 0, -dl[0]), ("high", -1, dl[-1])):
            # at a stroke limit, and going past the end would leave the stroke
            if (abs(l[i] - L_MAX) < 1e-9 and outward > 0) or (abs(l[i] - L_MIN) < 1e-9 and outward < 0):
                reached[end].append(cyl)
    for end, cyls in reached.items():
        if not cyls:
            problems.append(f"{end} end is not reached at a stroke limit")
    for end, angle, goal in (("low", lo, target[0]), ("high", hi, target[1])):
        if abs(angle - goal) > ERR_TOL:
            problems.append(f"{end} end {angle:.6f} rad is {abs(angle - goal):.6f} rad off {goal}")
    return problems


def report(kind, dims_mm, ev, i, n_feasible, n_candidates, run_check):
    names = {"steer": ("ab", "cd", "ge", "gf"), "rear": ("ab", "af", "bc", "cd", "de"),
             "front": ("ab", "bc", "ad")}[kind]
    title = {"steer": "Steer, Fig. 4(b)", "rear": "Rear pitch, Fig. 6", "front": "Front pitch, Fig. 7"}
    dims = dims_mm[i]
    k = tuple(np.asarray(c)[i] for c in ev["k"])
    lo, hi = float(ev["lo"][i]), float(ev["hi"][i])
    print(f"{title[kind]}: {n_candidates} candidates, {n_feasible} feasible")
    print("  dimensions [mm]: " + ", ".join(f"l_{n.upper()} = {d}" for n, d in zip(names, dims)))
    m = dims * MM
    if kind == "steer":
        target = (-STEER_TARGET, STEER_TARGET)
        cylinders = steer_pins(*m)
        k_of = {"BC": k, "AD": mirrored(k)}
        bc_full, ad_retracted = float(ev["bc_full"][i]), float(ev["ad_retracted"][i])
        print(f"  BC reaches 0.203 m at φ = {bc_full:.6f} rad (error {bc_full - STEER_TARGET:+.6f}), "
              f"AD reaches 0.150 m at φ = {ad_retracted:.6f} rad "
              f"(error {ad_retracted - STEER_TARGET:+.6f}); target {STEER_TARGET}")
        if bc_full <= ad_retracted:
            ends = (f"AD at 0.203 m (BC at {length(k, lo):.6f} m)",
                    f"BC at 0.203 m (AD at {length(mirrored(k), hi):.6f} m)")
        else:
            ends = (f"BC at 0.150 m (AD at {length(mirrored(k), lo):.6f} m)",
                    f"AD at 0.150 m (BC at {length(k, hi):.6f} m)")
    else:
        target = REAR_TARGET if kind == "rear" else FRONT_TARGET
        cylinders = rear_pins(*m) if kind == "rear" else front_pins(*m)
        name = cylinders[0][0]
        k_of = {name: k}
        ends = tuple(f"{name} at {float(ev[key][i]):.3f} m" for key in ("lim_lo", "lim_hi"))
    print(f"  range [{lo:.6f}, {hi:.6f}] rad; errors to ({target[0]}, {target[1]}): "
          f"{lo - target[0]:+.6f}, {hi - target[1]:+.6f}")
    print(f"  low end: {ends[0]}; high end: {ends[1]}")
    grid = np.linspace(lo, hi, GRID_POINTS)
    for cyl, kk in k_of.items():
        print(f"  {cyl}: l(0) = {length(kk, 0.0):.6f} m, dl/dθ(0) = {rate(kk, 0.0):+.6f} m, "
              f"dl/dθ at ends {rate(kk, lo):+.6f} / {rate(kk, hi):+.6f} m, "
              f"min |dl/dθ| = {float(min_abs_rate(kk, lo, hi)):.6f} m "
              f"(grid {np.abs(rate(kk, grid)).min():.6f} m)")
    if not run_check:
        return []
    problems = check(cylinders, lo, hi, target, k_of)
    if np.any(dims < DIM_MIN_MM) or np.any(dims > DIM_MAX_MM):
        problems.append(f"a dimension is outside [{DIM_MIN_MM}, {DIM_MAX_MM}] mm")
    if kind == "steer":
        if hi < STEER_MIN:
            problems.append(f"phi_max {hi:.6f} rad < {STEER_MIN} rad")
        if max(abs(bc_full - STEER_TARGET), abs(ad_retracted - STEER_TARGET)) > ERR_TOL:
            problems.append("BC and AD do not both reach their stroke limits near the target")
    for msg in problems:
        print(f"  CHECK FAILED: {msg}")
    if not problems:
        print(f"  check passed on {GRID_POINTS} angles: stroke limits at both ends, "
              f"|dl/dθ| >= {MIN_ARM * 1e3:.0f} mm, no dead centre, neutral inside the stroke")
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="re-verify the chosen designs on a fine grid; exit 1 on a violation")
    args = parser.parse_args()
    problems = []
    for kind, candidates in (("steer", steer_candidates), ("rear", rear_candidates),
                             ("front", front_candidates)):
        dims_mm = candidates()
        ev = evaluate(kind, dims_mm)
        i, n_feasible = select(dims_mm, ev)
        problems += report(kind, dims_mm, ev, i, n_feasible, len(dims_mm), args.check)
    if problems:
        sys.exit(1)


if __name__ == "__main__":
    main()
