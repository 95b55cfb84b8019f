"""Numeric check of asmkin.paper.printed / asmkin.paper.corrected against the mechanisms' geometry.

The true cylinder lengths are computed here from the pin coordinates (docs/errata.md; the same
reconstruction as tests/python/test_paper_symbolic.py), independently of the library:

* steer, Fig. 4(b): A = (-gf, ab/2), B = (-gf, -ab/2), C' = R(phi)(ge, -cd/2), D' = R(phi)(ge, cd/2);
* rear pitch, Fig. 6: B = (0, 0), E = (bc - de, cd), F' = R(-theta_r)(-ab, af);
* front pitch, Fig. 7: A = (0, 0), C = (ab, bc), D' = R(-theta_f)(0, ad) = ad (sin, cos);

R(a) the planar rotation by a.  Phase angles (beta1, beta2, alpha1, alpha2) are recovered from the true
lengths too: a function k + a sin(x) + b cos(x) is sampled at x = 0, pi/2, pi.

For each equation the test shows that the corrected form agrees with the geometry to 1e-12 relative
to the magnitude of the terms, that printed == corrected where the paper is right, and that the
printed form disagrees (relative residual > 1e-3) where the paper is wrong: everywhere when the error
cannot vanish on the sampled range, otherwise at most samples.
"""

from __future__ import annotations

import importlib
import math

import asmkin
import numpy as np
import pytest

try:
    _paper = importlib.import_module("asmkin.paper")
except ImportError:  # paper exposed only as an attribute (extension submodule)
    _paper = asmkin.paper
printed = _paper.printed
corrected = _paper.corrected

N = 400  # random geometries per mechanism, each with its own random angle
TOL = 1e-12  # agreement, relative to the magnitude of the terms
WRONG = 1e-3  # disagreement threshold for the printed erroneous forms
SEED = 20240611


def _rot(a, v):
    ca, sa = math.cos(a), math.sin(a)
    return np.array([ca * v[0] - sa * v[1], sa * v[0] + ca * v[1]])


def _sq(v):
    return float(v[0] ** 2 + v[1] ** 2)


def _harmonic(f):
    """f(x) = k + a sin x + b cos x: return (a, b, k) from f at 0, pi/2, pi."""
    f0, f1, f2 = f(0.0), f(math.pi / 2), f(math.pi)
    k = (f0 + f2) / 2
    return f1 - k, (f0 - f2) / 2, k


# ---------------------------------------------------------------------------------------------
# geometry (independent of the library)


class _Pins:
    """Pin dimensions d, the library's geometry built from them, and the size of the terms of l^2 (scale).

    A subclass names as ``length2`` the squared cylinder length whose value at angle 0 is ``neutral2``.
    """

    def __init__(self, geometry, *d):
        self.d = d
        self.g = geometry(*d)
        self.scale = sum(x * x for x in d)  # magnitude of the terms of l^2

    @property
    def neutral2(self):
        return self.length2(0.0)


class Steer(_Pins):
    def __init__(self, ab, cd, ge, gf):
        super().__init__(asmkin.SteerGeometry, ab, cd, ge, gf)
        self.A = np.array([-gf, ab / 2])
        self.B = np.array([-gf, -ab / 2])
        self.C = np.array([ge, -cd / 2])
        self.D = np.array([ge, cd / 2])

    def bc2(self, phi):
        return _sq(_rot(phi, self.C) - self.B)

    def ad2(self, phi):
        return _sq(_rot(phi, self.D) - self.A)

    length2 = bc2  # l_BC = l_AD at phi = 0


class Rear(_Pins):
    def __init__(self, ab, af, bc, cd, de):
        super().__init__(asmkin.RearPitchGeometry, ab, af, bc, cd, de)
        self.E = np.array([bc - de, cd])
        self.F = np.array([-ab, af])
        self.gamma = math.atan2(af, ab)  # angle of F from the -u axis

    def ef2(self, theta):
        return _sq(self.E - _rot(-theta, self.F))

    length2 = ef2


class Front(_Pins):
    def __init__(self, ab, bc, ad):
        super().__init__(asmkin.FrontPitchGeometry, ab, bc, ad)
        self.C = np.array([ab, bc])
        self.D = np.array([0.0, ad])

    def cd2(self, theta):
        return _sq(self.C - _rot(-theta, self.D))

    length2 = cd2


def _samples(kind, n=N):
    rng = np.random.default_rng(SEED + {"steer": 0, "rear": 1, "front": 2}[kind])
    nd = {"steer": 4, "rear": 5, "front": 3}[kind]
    cls = {"steer": Steer, "rear": Rear, "front": Front}[kind]
    dims = rng.uniform(0.02, 0.3, size=(n, nd))
    angles = rng.uniform(-0.6, 0.6, size=n)
    # keep clear of the neutral position, where every Δ (and every error in a Δ) vanishes
    angles = np.where(np.abs(angles) < 0.02, 0.3, angles)
    return [(cls(*map(float, d)), float(a)) for d, a in zip(dims, angles)]


STEER = _samples("steer")
REAR = _samples("rear")
FRONT = _samples("front")


def _assert_agree(values, truths, scales, what):
    values, truths, scales = map(np.asarray, (values, truths, scales))
    rel = np.abs(values - truths) / scales
    assert rel.max() < TOL, f"{what}: max relative residual {rel.max():.3e}"


def _rel(values, truths, scales):
    values, truths, scales = map(np.asarray, (values, truths, scales))
    return np.abs(values - truths) / scales


def _assert_wrong_everywhere(values, truths, scales, what):
    rel = _rel(values, truths, scales)
    assert rel.min() > WRONG, f"{what}: printed form agrees somewhere (min rel {rel.min():.3e})"


def _assert_wrong_mostly(values, truths, scales, what, fraction=0.9):
    rel = _rel(values, truths, scales)
    assert np.mean(rel > WRONG) > fraction, f"{what}: only {np.mean(rel > WRONG):.2%} of samples disagree"
    assert rel.max() > 10 * WRONG


# ---------------------------------------------------------------------------------------------
# steer, eqs (11)-(17)


def check_eq11():
    for label, mod in (("printed", printed), ("corrected", corrected)):
        _assert_agree(
            [mod.eq11_bc_squared(m.g, p) for m, p in STEER],
            [m.bc2(p) for m, p in STEER],
            [m.scale for m, _ in STEER],
            f"{label} eq11",
        )


def check_eq12():
    truth = [m.ad2(p) for m, p in STEER]
    sc = [m.scale for m, _ in STEER]
    _assert_agree([corrected.eq12_ad_squared(m.g, p) for m, p in STEER], truth, sc, "corrected eq12")
    vals = [printed.eq12_ad_squared(m.g, p) for m, p in STEER]
    _assert_wrong_everywhere(vals, truth, sc, "printed eq12")
    # the whole error is + l_AB l_CD cos(phi)
    _assert_agree(np.subtract(vals, truth), [m.d[0] * m.d[1] * math.cos(p) for m, p in STEER], sc, "eq12 error")
    # printed (12) at phi = 0 contradicts (13)
    _assert_wrong_everywhere(
        [printed.eq12_ad_squared(m.g, 0.0) for m, _ in STEER],
        [printed.eq13_neutral_squared(m.g) for m, _ in STEER],
        sc,
        "printed eq12 vs eq13",
    )


def check_eq13():
    for label, mod in (("printed", printed), ("corrected", corrected)):
        _assert_agree(
            [mod.eq13_neutral_squared(m.g) for m, _ in STEER],
            [m.neutral2 for m, _ in STEER],
            [m.scale for m, _ in STEER],
            f"{label} eq13",
        )
    _assert_agree(
        [m.ad2(0.0) for m, _ in STEER],
        [m.neutral2 for m, _ in STEER],
        [m.scale for m, _ in STEER],
        "l_AD = l_BC at phi = 0",
    )


def check_eq14():
    diff = [m.bc2(p) - m.neutral2 for m, p in STEER]  # l_BC'^2 - l_BC^2
    delta = [math.sqrt(m.bc2(p)) - math.sqrt(m.neutral2) for m, p in STEER]  # elongation
    sc = [m.scale for m, _ in STEER]
    for label, mod in (("printed", printed), ("corrected", corrected)):
        _assert_agree([mod.eq14_rhs(m.g, p) for m, p in STEER], diff, sc, f"{label} eq14 rhs")
    _assert_agree([corrected.eq14_lhs(m.g, d) for (m, _), d in zip(STEER, delta)], diff, sc, "corrected eq14 lhs")
    # the printed LHS is off by Δ l_BC, about half of the true value
    lhs = [printed.eq14_lhs(m.g, d) for (m, _), d in zip(STEER, delta)]
    _assert_wrong_everywhere(lhs, diff, np.abs(diff), "printed eq14 lhs")


def check_eq15():
    truth = []
    for m, _ in STEER:
        a, b, _k = _harmonic(lambda x: m.bc2(x) - m.neutral2)
        assert a > 0
        truth.append(math.atan2(b, a))
    for label, mod in (("printed", printed), ("corrected", corrected)):
        _assert_agree([mod.eq15_beta1(m.g) for m, _ in STEER], truth, [1.0] * len(STEER), f"{label} eq15")


def check_eq16():
    diff = [m.neutral2 - m.ad2(p) for m, p in STEER]  # l_AD^2 - l_AD'^2
    delta = [math.sqrt(m.neutral2) - math.sqrt(m.ad2(p)) for m, p in STEER]  # shortening
    sc = [m.scale for m, _ in STEER]
    _assert_agree([corrected.eq16_lhs(m.g, d) for (m, _), d in zip(STEER, delta)], diff, sc, "corrected eq16 lhs")
    _assert_agree([corrected.eq16_rhs(m.g, p) for m, p in STEER], diff, sc, "corrected eq16 rhs")
    # printed LHS Δ(Δ + l_AD) vs Δ(2 l_AD - Δ): equal only where Δ = l_AD / 2
    lhs = [printed.eq16_lhs(m.g, d) for (m, _), d in zip(STEER, delta)]
    _assert_wrong_mostly(lhs, diff, np.abs(diff), "printed eq16 lhs")
    # printed RHS (with the printed beta2) vs the truth: equal only at isolated angles
    rhs = [printed.eq16_rhs(m.g, p) for m, p in STEER]
    _assert_wrong_mostly(rhs, diff, np.abs(diff) + 1e-300, "printed eq16 rhs")


def check_eq17():
    truth = []
    for m, _ in STEER:
        a, b, _k = _harmonic(lambda x: m.neutral2 - m.ad2(x))
        assert a > 0
        truth.append(math.atan2(b, a))
    ones = [1.0] * len(STEER)
    _assert_agree([corrected.eq17_beta2(m.g) for m, _ in STEER], truth, ones, "corrected eq17")
    _assert_agree(
        [corrected.eq17_beta2(m.g) for m, _ in STEER],
        [-corrected.eq15_beta1(m.g) for m, _ in STEER],
        ones,
        "beta2 = -beta1",
    )
    beta2 = [printed.eq17_beta2(m.g) for m, _ in STEER]
    _assert_wrong_mostly(beta2, truth, ones, "printed eq17")
    # printed tan(beta2) is the reciprocal of the right one
    _assert_agree(beta2, [math.atan(1.0 / math.tan(t)) for t in truth], ones, "printed eq17 reciprocal")


# ---------------------------------------------------------------------------------------------
# rear pitch, eqs (23)-(24)


def check_eq23():
    short = [m.neutral2 - m.ef2(t) for m, t in REAR]  # l_EF^2 - l_EF'^2
    elong = [-x for x in short]
    d_elong = [math.sqrt(m.ef2(t)) - math.sqrt(m.neutral2) for m, t in REAR]
    d_short = [-d for d in d_elong]
    sc = [m.scale for m, _ in REAR]
    # corrected: elongation Δ, both sides = l_EF'^2 - l_EF^2
    _assert_agree([corrected.eq23_lhs(m.g, d) for (m, _), d in zip(REAR, d_elong)], elong, sc, "corrected eq23 lhs")
    _assert_agree([corrected.eq23_rhs(m.g, t) for m, t in REAR], elong, sc, "corrected eq23 rhs")
    # printed LHS Δ(2 l_EF - Δ) is right for a shortening Δ ...
    _assert_agree(
        [printed.eq23_lhs(m.g, d) for (m, _), d in zip(REAR, d_short)], short, sc, "printed eq23 lhs (shortening)"
    )
    # ... but not for the elongation the text defines (error -2Δ^2, relative Δ / l_EF)
    lhs = [printed.eq23_lhs(m.g, d) for (m, _), d in zip(REAR, d_elong)]
    _assert_wrong_mostly(lhs, elong, np.abs(elong), "printed eq23 lhs (elongation)", fraction=0.5)
    # printed RHS is l_EF^2 - l_EF'^2 minus 2 l_BC l_DE (and never the elongation's)
    rhs = [printed.eq23_rhs(m.g, t) for m, t in REAR]
    _assert_agree(np.subtract(rhs, short), [-2 * m.d[2] * m.d[4] for m, _ in REAR], sc, "printed eq23 rhs error")
    _assert_wrong_everywhere(rhs, short, np.abs(short) + np.abs(rhs), "printed eq23 rhs")
    _assert_wrong_mostly(rhs, elong, np.abs(elong) + np.abs(rhs), "printed eq23 rhs vs elongation")


def check_eq24():
    truth = []
    for m, _ in REAR:
        # l_EF^2 - l_EF'^2 as a function of x = theta_r + gamma
        a, b, _k = _harmonic(lambda x: m.neutral2 - m.ef2(x - m.gamma))
        assert a > 0
        truth.append(math.atan2(b, a))
    for label, mod in (("printed", printed), ("corrected", corrected)):
        _assert_agree([mod.eq24_alpha1(m.g) for m, _ in REAR], truth, [1.0] * len(REAR), f"{label} eq24")


# ---------------------------------------------------------------------------------------------
# front pitch, eq (27)


def check_eq27():
    elong = [m.cd2(t) - m.neutral2 for m, t in FRONT]  # l_C'D^2 - l_CD^2
    d_elong = [math.sqrt(m.cd2(t)) - math.sqrt(m.neutral2) for m, t in FRONT]
    sc = [m.scale for m, _ in FRONT]
    for label, mod in (("printed", printed), ("corrected", corrected)):
        _assert_agree([mod.eq27_lhs(m.g, d) for (m, _), d in zip(FRONT, d_elong)], elong, sc, f"{label} eq27 lhs")
    _assert_agree([corrected.eq27_rhs(m.g, t) for m, t in FRONT], elong, sc, "corrected eq27 rhs")
    rhs = [printed.eq27_rhs(m.g, t) for m, t in FRONT]
    _assert_wrong_everywhere(rhs, elong, np.abs(elong), "printed eq27 rhs")
    _assert_agree(rhs, [-e for e in elong], sc, "printed eq27 rhs = l_CD^2 - l_C'D^2")
    # alpha2 (never defined in the paper)
    truth = []
    for m, _ in FRONT:
        a, b, _k = _harmonic(lambda x: m.neutral2 - m.cd2(x))  # 2 l_AD (l_AB sin + l_BC cos) + k
        assert a > 0
        truth.append(math.atan2(b, a))
    _assert_agree([corrected.eq27_alpha2(m.g) for m, _ in FRONT], truth, [1.0] * len(FRONT), "corrected eq27 alpha2")
    for m, t in FRONT:
        ab, bc, ad = m.d
        line2 = -2 * ad * (math.hypot(ab, bc) * math.sin(t + corrected.eq27_alpha2(m.g)) - bc)
        assert abs(line2 - (m.cd2(t) - m.neutral2)) < TOL * m.scale


CHECKS = {name[len("check_") :]: fn for name, fn in sorted(globals().items()) if name.startswith("check_eq")}


@pytest.mark.parametrize("name", sorted(CHECKS, key=lambda s: int(s[2:])))
def test_equation(name):
    CHECKS[name]()


def test_front_pitch_convention():
    """Retracting the front pitch cylinder means theta_f > 0 with (25) (docs/errata.md)."""
    for m, _ in FRONT:
        assert m.cd2(0.05) < m.neutral2 < m.cd2(-0.05)
