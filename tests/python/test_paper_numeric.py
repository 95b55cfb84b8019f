"""Numeric check of asmkin.paper.printed / asmkin.paper.corrected against the mechanisms' geometry, for what
tests/cpp/test_paper.cpp does not assert: that the printed eq. (17) is the reciprocal of the right tan(beta2),
and that the printed left side of eq. (23) is right for a shortening. The agreement of every corrected form
and the disagreement of every printed erroneous one are asserted there, on the same pin geometry.

The true cylinder lengths are computed here from the pin coordinates (docs/errata.md; the same
reconstruction as tests/python/test_paper_symbolic.py), independently of the library:

* steer, Fig. 4(b): A = (-gf, ab/2), B = (-gf, -ab/2), C' = R(phi)(ge, -cd/2), D' = R(phi)(ge, cd/2);
* rear pitch, Fig. 6: B = (0, 0), E = (bc - de, cd), F' = R(-theta_r)(-ab, af);

R(a) the planar rotation by a.  The phase angle beta2 is recovered from the true lengths too: a function
k + a sin(x) + b cos(x) is sampled at x = 0, pi/2, pi.
"""

from __future__ import annotations

import importlib
import math

import asmkin
import numpy as np

try:
    _paper = importlib.import_module("asmkin.paper")
except ImportError:  # paper exposed only as an attribute (extension submodule)
    _paper = asmkin.paper
printed = _paper.printed

N = 400  # random geometries per mechanism, each with its own random angle
TOL = 1e-12  # agreement, relative to the magnitude of the terms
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

    def ef2(self, theta):
        return _sq(self.E - _rot(-theta, self.F))

    length2 = ef2


def _samples(kind, n=N):
    rng = np.random.default_rng(SEED + {"steer": 0, "rear": 1}[kind])
    nd = {"steer": 4, "rear": 5}[kind]
    cls = {"steer": Steer, "rear": Rear}[kind]
    dims = rng.uniform(0.02, 0.3, size=(n, nd))
    angles = rng.uniform(-0.6, 0.6, size=n)
    # keep clear of the neutral position, where every Δ (and every error in a Δ) vanishes
    angles = np.where(np.abs(angles) < 0.02, 0.3, angles)
    return [(cls(*map(float, d)), float(a)) for d, a in zip(dims, angles)]


STEER = _samples("steer")
REAR = _samples("rear")


def _assert_agree(values, truths, scales, what):
    values, truths, scales = map(np.asarray, (values, truths, scales))
    rel = np.abs(values - truths) / scales
    assert rel.max() < TOL, f"{what}: max relative residual {rel.max():.3e}"


# ---------------------------------------------------------------------------------------------
# the printed forms, eqs. (17) and (23)


def test_printed_eq17_is_the_reciprocal_of_the_right_tangent():
    truth = []
    for m, _ in STEER:
        a, b, _k = _harmonic(lambda x: m.neutral2 - m.ad2(x))
        assert a > 0
        truth.append(math.atan2(b, a))
    beta2 = [printed.eq17_beta2(m.g) for m, _ in STEER]
    _assert_agree(beta2, [math.atan(1.0 / math.tan(t)) for t in truth], [1.0] * len(STEER), "printed eq17 reciprocal")


def test_printed_eq23_lhs_is_right_for_a_shortening():
    """Delta(2 l_EF - Delta) is l_EF^2 - l_EF'^2 for a shortening Delta, not for the elongation the text defines."""
    short = [m.neutral2 - m.ef2(t) for m, t in REAR]  # l_EF^2 - l_EF'^2
    d_short = [math.sqrt(m.neutral2) - math.sqrt(m.ef2(t)) for m, t in REAR]
    sc = [m.scale for m, _ in REAR]
    _assert_agree(
        [printed.eq23_lhs(m.g, d) for (m, _), d in zip(REAR, d_short)], short, sc, "printed eq23 lhs (shortening)"
    )
