#!/usr/bin/env python3
"""Synthesise the whole-millimetre pin dimensions of the asmkin reference design.

A command-line wrapper over asmkin.design.synthesize, the search that chose the pins of
Mechanism.reference() (docs/design.md describes the method, docs/reference-design.md the assumptions
and the result). It runs it with the paper's cylinder type (section 5: 150 mm retracted pin-to-pin
length, 53 mm stroke, so every length stays in [0.150, 0.203] m), the targets

    steer        ±0.42 rad (asmkin.design.STEER_TARGET), and at least 0.40 rad: the paper only says
                 "more than 0.4 rad"
    rear pitch   (-0.22, 0.27) rad (section 5)
    front pitch  (-0.45, 0.50) rad (section 5)

and the default asmkin.design.SynthesisSettings (min_arm = 30 mm, neutral_margin = 5 mm, tolerance =
0.001 rad, whole millimetres in [10, 300] mm, ...), and prints each chosen design.

--check re-verifies every chosen design from its pin coordinates, independently of the search, on
2001 angles: each range end at a stroke limit, |dl/dθ| >= 30 mm, no dead centre inside the range, the
neutral length inside the stroke, every end within the tolerance of its target; and that the result
is Mechanism.reference(). It exits 1 on a violation.

Usage: synthesize_reference.py [--check]
"""

import argparse
import sys

import asmkin
import numpy as np
from asmkin import design
from asmkin.paper import PAPER_MIN_STEER

SPEC = asmkin.CylinderSpec.paper()
SETTINGS = design.SynthesisSettings()  # the defaults, which chose Mechanism.reference()
L_MIN, L_MAX = SPEC.min_length, SPEC.max_length
GRID_POINTS = 2001  # angles on which --check samples each range
NAMES = {"steer_right": "BC", "steer_left": "AD", "rear_pitch": "EF", "front_pitch": "CD"}
TITLES = {"steer": "Steer, Fig. 4(b)", "rear_pitch": "Rear pitch, Fig. 6", "front_pitch": "Front pitch, Fig. 7"}
# each linkage's geometry fields in order, from the library's names of the pin dimensions ("steer.ab", ...)
FIELDS = {j: [n.split(".")[1] for n in design.PIN_DIMENSION_NAMES if n.startswith(j + ".")] for j in design.JOINTS}


def rot(p, angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.stack([c * p[..., 0] - s * p[..., 1], s * p[..., 0] + c * p[..., 1]], axis=-1)


def pins(joint, g):
    """Pin coordinates in the plane of each figure, joint axis at the origin [m] (the frames of the geometry
    types): (cylinder, fixed pin P, moving pin Q at θ = 0, sense s) with Q(θ) = rot(Q, s θ)."""
    if joint == "steer":  # Fig. 4(b), x forward, y left: A, B at x = -gf; C, D at x = ge turn by φ
        return [
            ("steer_right", np.array([-g.gf, -g.ab / 2]), np.array([g.ge, -g.cd / 2]), 1),
            ("steer_left", np.array([-g.gf, g.ab / 2]), np.array([g.ge, g.cd / 2]), 1),
        ]
    if joint == "rear_pitch":  # Fig. 6, B at the origin: E = (bc - de, cd) fixed; F = (-ab, af) turns by -θr
        return [("rear_pitch", np.array([g.bc - g.de, g.cd]), np.array([-g.ab, g.af]), -1)]
    # Fig. 7, A at the origin: C = (ab, bc) fixed; D = (0, ad) turns by -θf
    return [("front_pitch", np.array([g.ab, g.bc]), np.array([0.0, g.ad]), -1)]


def linkages(joint, g):
    if joint == "steer":
        return {"steer_right": g.right_linkage(), "steer_left": g.left_linkage()}
    return {joint: g.linkage()}


def check(d):
    """Constraint violations of one design, from its pin coordinates sampled over its range."""
    problems = []
    lo, hi = d.range
    theta = np.linspace(lo, hi, GRID_POINTS)
    reached = {"low": [], "high": []}
    links = linkages(d.joint, d.geometry)
    for cyl, p, q0, sense in pins(d.joint, d.geometry):
        name = NAMES[cyl]
        v = rot(q0, sense * theta) - p
        l = np.linalg.norm(v, axis=-1)
        dl = np.sum(v * sense * rot(q0, sense * theta + np.pi / 2), axis=-1) / l
        if np.max(np.abs(l - links[cyl].length(theta))) > 1e-12:
            problems.append(f"{name}: pin geometry disagrees with the paper's equation")
        if l.min() < L_MIN - 1e-12 or l.max() > L_MAX + 1e-12:
            problems.append(f"{name}: leaves the stroke inside the range")
        if np.abs(dl).min() < SETTINGS.min_arm:
            problems.append(f"{name}: |dl/dθ| = {np.abs(dl).min():.4f} m < {SETTINGS.min_arm} m")
        if not (np.all(dl > 0) or np.all(dl < 0)):
            problems.append(f"{name}: passes a dead centre inside the range")
        l0 = np.linalg.norm(q0 - p)
        if not L_MIN + SETTINGS.neutral_margin <= l0 <= L_MAX - SETTINGS.neutral_margin:
            problems.append(f"{name}: neutral length {l0:.4f} m too close to a stroke limit")
        for end, i, outward in (("low", 0, -dl[0]), ("high", -1, dl[-1])):
            # at a stroke limit, and going past the end would leave the stroke
            if (abs(l[i] - L_MAX) < 1e-9 and outward > 0) or (abs(l[i] - L_MIN) < 1e-9 and outward < 0):
                reached[end].append(name)
    for end, cyls in reached.items():
        if not cyls:
            problems.append(f"{end} end is not reached at a stroke limit")
    for end, angle, goal in (("low", lo, d.target[0]), ("high", hi, d.target[1])):
        if abs(angle - goal) > SETTINGS.tolerance:
            problems.append(f"{end} end {angle:.6f} rad is {abs(angle - goal):.6f} rad off {goal}")
    dims = np.array([getattr(d.geometry, f) for f in FIELDS[d.joint]])
    if np.any(dims < SETTINGS.bounds[0]) or np.any(dims > SETTINGS.bounds[1]):
        problems.append(f"a dimension is outside [{SETTINGS.bounds[0] * 1e3:.0f}, {SETTINGS.bounds[1] * 1e3:.0f}] mm")
    if np.any(np.abs(dims * 1e3 - np.round(dims * 1e3)) > 1e-9):
        problems.append("a dimension is not a whole millimetre")
    if d.joint == "steer":
        if hi < PAPER_MIN_STEER:
            problems.append(f"phi_max {hi:.6f} rad < {PAPER_MIN_STEER} rad")
        bc_full, ad_retracted = links["steer_right"].angle(L_MAX), links["steer_left"].angle(L_MIN)
        if max(abs(bc_full - hi), abs(ad_retracted - hi)) > SETTINGS.tolerance:
            problems.append("BC and AD do not both reach their stroke limits near the target")
    return problems


def end_text(d, limit, angle):
    """'BC at 0.150 m (AD at 0.202995 m)' for the steer, 'EF at 0.203 m' for a pitch joint."""
    length = L_MIN if limit.kind == asmkin.LimitKind.min_length else L_MAX
    if d.joint != "steer":
        return f"{NAMES[limit.cylinder.name]} at {length:.3f} m"
    other = "steer_left" if limit.cylinder.name == "steer_right" else "steer_right"
    at = float(linkages("steer", d.geometry)[other].length(angle))
    return f"{NAMES[limit.cylinder.name]} at {length:.3f} m ({NAMES[other]} at {at:.6f} m)"


def report(d, run_check):
    g = d.geometry
    lo, hi = d.range
    print(f"{TITLES[d.joint]}: {d.candidates} candidates, {d.feasible} feasible")
    print("  dimensions [mm]: " + ", ".join(f"l_{f.upper()} = {round(getattr(g, f) * 1e3)}" for f in FIELDS[d.joint]))
    links = linkages(d.joint, g)
    if d.joint == "steer":
        target = design.STEER_TARGET
        bc_full, ad_retracted = float(links["steer_right"].angle(L_MAX)), float(links["steer_left"].angle(L_MIN))
        print(
            f"  BC reaches {L_MAX:.3f} m at φ = {bc_full:.6f} rad (error {bc_full - target:+.6f}), "
            f"AD reaches {L_MIN:.3f} m at φ = {ad_retracted:.6f} rad (error {ad_retracted - target:+.6f}); "
            f"target {target}"
        )
    print(
        f"  range [{lo:.6f}, {hi:.6f}] rad; errors to ({d.target[0]:g}, {d.target[1]:g}): "
        f"{d.error[0]:+.6f}, {d.error[1]:+.6f}"
    )
    print(f"  low end: {end_text(d, d.range.lo_limit, lo)}; high end: {end_text(d, d.range.hi_limit, hi)}")
    grid = np.linspace(lo, hi, GRID_POINTS)
    for cyl, L in links.items():
        arm_lo, arm_hi = float(L.moment_arm(lo)), float(L.moment_arm(hi))
        print(
            f"  {NAMES[cyl]}: l(0) = {L.neutral_length():.6f} m, dl/dθ(0) = {float(L.moment_arm(0.0)):+.6f} m, "
            f"dl/dθ at ends {arm_lo:+.6f} / {arm_hi:+.6f} m, min |dl/dθ| = {min(abs(arm_lo), abs(arm_hi)):.6f} m "
            f"(grid {np.abs(L.moment_arm(grid)).min():.6f} m)"
        )
    if not run_check:
        return []
    problems = check(d)
    for msg in problems:
        print(f"  CHECK FAILED: {msg}")
    if not problems:
        print(
            f"  check passed on {GRID_POINTS} angles: stroke limits at both ends, "
            f"|dl/dθ| >= {SETTINGS.min_arm * 1e3:.0f} mm, no dead centre, neutral inside the stroke"
        )
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--check", action="store_true", help="re-verify the chosen designs on a fine grid; exit 1 on a violation"
    )
    args = parser.parse_args()
    result = design.synthesize(
        SPEC, steer={"phi_max": design.STEER_TARGET, "phi_min": PAPER_MIN_STEER}, settings=SETTINGS
    )
    problems = []
    for d in result.joints:
        problems += report(d, args.check)
    if args.check:
        if result.mechanism != asmkin.Mechanism.reference():
            problems.append("the synthesised design is not Mechanism.reference()")
            print(f"CHECK FAILED: {problems[-1]}")
        else:
            print("The synthesised design is Mechanism.reference().")
    if problems:
        sys.exit(1)


if __name__ == "__main__":
    main()
