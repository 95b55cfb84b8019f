"""Symbolic check of every equation (1)-(27) of the paper against the geometry it comes from.

Uses sympy only (no asmkin import).  For each equation the printed form is transcribed from the paper
as a sympy expression and compared with the same quantity computed from the pin coordinates of the
mechanism (reconstructed from the paper's definitional equations; see docs/errata.md):

* steer, Fig. 4(b): x forward, y left, steer axis G at the origin; fixed pins
  A = (-l_GF, +l_AB/2), B = (-l_GF, -l_AB/2); moving pins C' = R(phi)(l_GE, -l_CD/2),
  D' = R(phi)(l_GE, +l_CD/2), R(phi) the planar rotation by phi;
* rear pitch, Fig. 6: (u, v) with the pitch axis B at the origin, A = (-l_AB, 0), C = (l_BC, 0),
  D = (l_BC, l_CD), fixed pin E = (l_BC - l_DE, l_CD); moving pin F' = R(-theta_r) F, F = (-l_AB, l_AF);
* front pitch, Fig. 7: pitch axis A at the origin, B = (l_AB, 0), fixed pin C = (l_AB, l_BC);
  moving pin D' = R(-theta_f) D, D = (0, l_AD).

An equation is an identity when the difference printed - geometric reduces to 0 after writing sin, cos,
tan of the mechanism angle as s, c, s/c, clearing denominators and reducing modulo c**2 + s**2 - 1
(a polynomial in c, s vanishes on the unit circle iff that remainder is 0).  For the erroneous
equations the test asserts that the difference is not 0 (also numerically at a sample point), that it
equals exactly the error stated in docs/errata.md, and that the corrected form reduces to 0.

Phase angles printed as arctan(N/D) are used through cos = D/h, sin = N/h, h = sqrt(N**2 + D**2), the
principal branch, valid when D > 0; each test asserts D > 0 where it relies on that.
"""

from __future__ import annotations

import pytest
import sympy as sp

# --------------------------------------------------------------------------------------------------
# helpers

s, c = sp.symbols("s c", real=True)  # sin and cos of the mechanism angle being reduced


def _canon_sqrt(expr):
    """Write every sqrt(r) as sqrt(content) * sqrt(primitive part of expand(r)), so that equal
    radicands written differently (e.g. (a - b)**2 and (b - a)**2, or r/4 and r) cancel."""

    def canon(p):
        content, prim = sp.primitive(sp.expand(p.base))
        return sp.sqrt(content) * sp.sqrt(prim)

    return expr.replace(lambda e: e.is_Pow and e.exp == sp.S.Half, canon)


def reduce_circle(expr, angle=None, clear_denominators=True):
    """Reduce expr (a rational function of sin, cos, tan of `angle`) to a canonical numerator.

    Returns 0 iff expr vanishes identically for all values of `angle` (and all parameters).  With
    clear_denominators=False expr must be a polynomial in sin, cos; the result is then expr itself
    written with degree <= 1 in c (used to read off coefficients)."""
    expr = sp.sympify(expr)
    if angle is not None:
        expr = expr.subs({sp.tan(angle): s / c}).subs({sp.sin(angle): s, sp.cos(angle): c})
        assert not expr.has(angle), expr
    expr = _canon_sqrt(expr)
    num = sp.expand(sp.numer(sp.together(expr)) if clear_denominators else expr)
    if num == 0 or not num.has(c):
        return sp.expand(num)
    poly = sp.Poly(num, c)
    out = 0
    for (k,), coeff in poly.terms():
        out += coeff * (1 - s**2) ** (k // 2) * c ** (k % 2)
    return sp.expand(out)


def identical(a, b, angle=None) -> bool:
    return reduce_circle(a - b, angle) == 0


def differ(a, b, angle, point) -> bool:
    """a != b symbolically, and also numerically at `point` (so that != 0 is not a simplification
    artefact)."""
    if identical(a, b, angle):
        return False
    value = (a - b).subs(point)
    return abs(float(sp.N(value, 30))) > 1e-9


class Ang:
    """An angle given by exact (sin, cos) expressions, with angle addition."""

    def __init__(self, sin, cos):
        self.sin, self.cos = sin, cos

    @staticmethod
    def of(x):
        return Ang(sp.sin(x), sp.cos(x))

    @staticmethod
    def atan(num, den, sign=1):
        """arctan(num/den): principal branch for sign=+1 when den > 0; sign=-1 gives the angle
        differing by pi (the other angle with the same tangent)."""
        h = sp.sqrt(num**2 + den**2)
        return Ang(sign * num / h, sign * den / h)

    def __add__(self, other):
        return Ang(self.sin * other.cos + self.cos * other.sin, self.cos * other.cos - self.sin * other.sin)

    def __neg__(self):
        return Ang(-self.sin, self.cos)


def rot2(a: Ang, v):
    """Planar rotation of the column vector v by the angle a (counter-clockwise for a > 0)."""
    return sp.Matrix([[a.cos, -a.sin], [a.sin, a.cos]]) * sp.Matrix(v)


def sq(v):
    return sp.expand(v[0] ** 2 + v[1] ** 2)


def positive(expr) -> bool:
    return sp.expand(expr).is_positive is True


def sign_coefficients(expr, angle):
    """expr = a*sin(angle) + b*cos(angle) + k on the circle: return (a, b, k)."""
    r = reduce_circle(expr, angle, clear_denominators=False)
    p = sp.Poly(r, s, c)
    assert p.total_degree() <= 1, r
    return p.coeff_monomial(s), p.coeff_monomial(c), p.coeff_monomial(1)


# --------------------------------------------------------------------------------------------------
# symbols and geometry

# chain, eqs (1)-(6)
x1, y1, z1, l1, l2, l3, l4 = sp.symbols("x_1 y_1 z_1 l_1 l_2 l_3 l_4", real=True)
phi1, th1, psi1, thr, phi_, psi, thf = sp.symbols("varphi_1 theta_1 psi_1 theta_r varphi psi theta_f", real=True)

# steer, Fig. 4(b)
phi = sp.Symbol("phi", real=True)
sAB, sCD, sGE, sGF = sp.symbols("l_AB l_CD l_GE l_GF", positive=True)
SB = sp.Matrix([-sGF, -sAB / 2])
SA = sp.Matrix([-sGF, sAB / 2])
SC = rot2(Ang.of(phi), [sGE, -sCD / 2])  # C'
SD = rot2(Ang.of(phi), [sGE, sCD / 2])  # D'
S_BC2 = sq(SC - SB)  # l_BC'^2
S_AD2 = sq(SD - SA)  # l_AD'^2
S_N2 = sp.expand(S_BC2.subs(phi, 0))  # l_BC^2 = l_AD^2 at phi = 0
S_P = sAB * sGE + sCD * sGF  # coefficient of sin(phi) in l_BC'^2
S_Q = 2 * sGF * sGE - sAB * sCD / 2  # coefficient of cos(phi) in l_BC'^2
S_PT = {
    phi: sp.Rational(3, 10),
    sAB: sp.Rational(1, 5),
    sCD: sp.Rational(3, 20),
    sGE: sp.Rational(1, 10),
    sGF: sp.Rational(1, 8),
}

# rear pitch, Fig. 6
th = sp.Symbol("theta_r", real=True)
rAB, rAF, rBC, rCD, rDE = sp.symbols("l_AB l_AF l_BC l_CD l_DE", positive=True)
rBF = sp.sqrt(rAB**2 + rAF**2)  # implied, not defined in the paper
rAC = rAB + rBC  # implied, not defined in the paper
RA = sp.Matrix([-rAB, 0])
RB = sp.Matrix([0, 0])
RC = sp.Matrix([rBC, 0])
RE = sp.Matrix([rBC - rDE, rCD])
RF = sp.Matrix([-rAB, rAF])
RF1 = rot2(-Ang.of(th), RF)  # F', turned by theta_r about B
RG = sp.Matrix([RF1[0], 0])  # foot of F' on the line AC
R_EF2 = sq(RE - RF)
R_EF12 = sq(RE - RF1)
R_PT = {
    th: sp.Rational(1, 5),
    rAB: sp.Rational(1, 10),
    rAF: sp.Rational(3, 25),
    rBC: sp.Rational(1, 5),
    rCD: sp.Rational(1, 20),
    rDE: sp.Rational(3, 50),
}
GAMMA = Ang.atan(rAF, rAB)  # arctan(l_AF / l_AB), l_AB > 0

# front pitch, Fig. 7
tf = sp.Symbol("theta_f", real=True)
fAB, fBC, fAD = sp.symbols("l_AB l_BC l_AD", positive=True)
FC = sp.Matrix([fAB, fBC])
FD = sp.Matrix([0, fAD])
FD1 = rot2(-Ang.of(tf), FD)  # D' = (l_AD sin, l_AD cos)
F_CD12 = sq(FC - FD1)
F_CD2 = sq(FC - FD)
F_PT = {tf: sp.Rational(2, 5), fAB: sp.Rational(1, 10), fBC: sp.Rational(1, 5), fAD: sp.Rational(3, 20)}

delta, L = sp.symbols("Delta l_0", positive=True)  # Δ and the neutral length in the LHS checks


# --------------------------------------------------------------------------------------------------
# eqs (1)-(6): homogeneous transforms


def rot(axis, t):
    """Rot(axis, t) from Rodrigues' formula R = I + sin t K + (1 - cos t) K^2 (independent of the
    paper's matrices)."""
    u = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}[axis]
    K = sp.Matrix([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    R = sp.eye(3) + sp.sin(t) * K + (1 - sp.cos(t)) * K * K
    T = sp.eye(4)
    T[:3, :3] = R
    return T


def trans(x, y, z):
    T = sp.eye(4)
    T[0, 3], T[1, 3], T[2, 3] = x, y, z
    return T


def zero_matrix(M) -> bool:
    return all(sp.expand(e) == 0 for e in M)


C, S = sp.cos, sp.sin

# printed factor matrices of (1)
P1_TRANS = sp.Matrix([[1, 0, 0, x1], [0, 1, 0, y1], [0, 0, 1, z1], [0, 0, 0, 1]])
P1_RZ = sp.Matrix([[C(phi1), -S(phi1), 0, 0], [S(phi1), C(phi1), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
P1_RY = sp.Matrix([[C(th1), 0, S(th1), 0], [0, 1, 0, 0], [-S(th1), 0, C(th1), 0], [0, 0, 0, 1]])
P1_RX = sp.Matrix([[1, 0, 0, 0], [0, C(psi1), -S(psi1), 0], [0, S(psi1), C(psi1), 0], [0, 0, 0, 1]])
P1 = sp.Matrix(
    [
        [
            C(phi1) * C(th1),
            C(phi1) * S(th1) * S(psi1) - S(phi1) * C(psi1),
            C(phi1) * S(th1) * C(psi1) + S(phi1) * S(psi1),
            x1,
        ],
        [
            S(phi1) * C(th1),
            S(phi1) * S(th1) * S(psi1) + C(phi1) * C(psi1),
            S(phi1) * S(th1) * C(psi1) - C(phi1) * S(psi1),
            y1,
        ],
        [-S(th1), C(th1) * S(psi1), C(th1) * C(psi1), z1],
        [0, 0, 0, 1],
    ]
)
P2 = sp.Matrix([[C(thr), 0, S(thr), l1], [0, 1, 0, 0], [-S(thr), 0, C(thr), 0], [0, 0, 0, 1]])
P3 = sp.Matrix([[C(phi_), -S(phi_), 0, l2], [S(phi_), C(phi_), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
P4 = sp.Matrix([[1, 0, 0, l3], [0, C(psi), -S(psi), 0], [0, S(psi), C(psi), 0], [0, 0, 0, 1]])
P5 = sp.Matrix([[C(thf), 0, S(thf), l4 * C(thf)], [0, 1, 0, 0], [-S(thf), 0, C(thf), -l4 * S(thf)], [0, 0, 0, 1]])


def check_eq1():
    assert zero_matrix(P1_TRANS - trans(x1, y1, z1))
    assert zero_matrix(P1_RZ - rot("z", phi1))
    assert zero_matrix(P1_RY - rot("y", th1))
    assert zero_matrix(P1_RX - rot("x", psi1))
    assert zero_matrix(P1 - trans(x1, y1, z1) * rot("z", phi1) * rot("y", th1) * rot("x", psi1))
    assert zero_matrix(P1 - P1_TRANS * P1_RZ * P1_RY * P1_RX)


def check_eq2():
    assert zero_matrix(P2 - trans(l1, 0, 0) * rot("y", thr))


def check_eq3():
    assert zero_matrix(P3 - trans(l2, 0, 0) * rot("z", phi_))


def check_eq4():
    assert zero_matrix(P4 - trans(l3, 0, 0) * rot("x", psi))


def check_eq5():
    # (5) is the only factor with the rotation first: Rot(y, theta_f) Trans(l_4, 0, 0).
    assert zero_matrix(P5 - rot("y", thf) * trans(l4, 0, 0))
    # ... which differs from Trans * Rot (translation column (l_4 c, 0, -l_4 s), not (l_4, 0, 0))
    assert not zero_matrix(P5 - trans(l4, 0, 0) * rot("y", thf))


def check_eq6():
    # (6) is a definition: the product of (1)-(5).  It is a rigid transform, and at zero joint
    # angles the front unit's centre O5 is l_1 + l_2 + l_3 + l_4 ahead of O1 along x1.
    # Each printed factor is a rigid transform (rotation block orthonormal with determinant 1,
    # last row (0, 0, 0, 1)), so their product is one.
    for M in (P1_RZ, P1_RY, P1_RX, P1, P2, P3, P4, P5):
        R = M[:3, :3]
        assert zero_matrix((R.T * R - sp.eye(3)).applyfunc(lambda e: sp.trigsimp(sp.expand(e))))
        assert sp.trigsimp(sp.expand(R.det())) == 1
        assert list(M[3, :]) == [0, 0, 0, 1]
    T0 = (P2 * P3 * P4 * P5).subs({thr: 0, phi_: 0, psi: 0, thf: 0})
    assert zero_matrix(T0 - trans(l1 + l2 + l3 + l4, 0, 0))


# --------------------------------------------------------------------------------------------------
# eqs (7)-(17): steer

t = sp.tan
P7 = (sCD / 2 - sGE * t(phi)) * S(phi) + sGF + sGE / C(phi)  # l_H'C'
P8 = sAB / 2 - (sCD / 2 - sGE * t(phi)) * C(phi)  # l_BH'
P9 = sGF + sGE / C(phi) - (sCD / 2 + sGE * t(phi)) * S(phi)  # l_D'J
P10 = sAB / 2 - (sCD / 2 + sGE * t(phi)) * C(phi)  # l_AJ
K0 = sAB**2 / 4 + sCD**2 / 4 + sGE**2 + sGF**2
P11 = S(phi) * sAB * sGE + S(phi) * sCD * sGF - sAB * sCD * C(phi) / 2 + 2 * C(phi) * sGE * sGF + K0
P12 = sAB * sCD * C(phi) / 2 + 2 * C(phi) * sGE * sGF - S(phi) * sAB * sGE - S(phi) * sCD * sGF + K0
C12 = -sAB * sCD * C(phi) / 2 + 2 * C(phi) * sGE * sGF - S(phi) * sAB * sGE - S(phi) * sCD * sGF + K0
P13 = sAB**2 / 4 - sAB * sCD / 2 + sCD**2 / 4 + sGE**2 + 2 * sGF * sGE + sGF**2
P14_AMP = sp.sqrt((sAB * sGE + sCD * sGF) ** 2 + (sAB * sCD - 4 * sGF * sGE) ** 2 / 4)
P14_K = sAB * sCD / 2 - 2 * sGF * sGE
P15_NUM, P15_DEN = 4 * sGF * sGE - sAB * sCD, 2 * (sAB * sGE + sCD * sGF)  # tan(beta1) = NUM / DEN
P16_AMP = sp.sqrt((sAB * sCD - 4 * sGF * sGE) ** 2 / 4 + (sAB * sGE + sCD * sGF) ** 2)
P16_K = -sAB * sCD / 2 + 2 * sGF * sGE
P17_NUM, P17_DEN = 2 * sAB * sGE + 2 * sCD * sGF, sAB * sCD - 4 * sGF * sGE  # printed tan(beta2)
C17_NUM, C17_DEN = P17_DEN, P17_NUM  # corrected: the reciprocal


def check_eq7():
    assert identical(P7, (SC - SB)[0], phi)


def check_eq8():
    assert identical(P8, (SC - SB)[1], phi)


def check_eq9():
    assert identical(P9, (SD - SA)[0], phi)


def check_eq10():
    assert identical(P10, (SA - SD)[1], phi)


def check_eq11():
    assert identical(P7**2 + P8**2, S_BC2, phi)  # first line (Pythagoras on (7), (8))
    assert identical(P11, S_BC2, phi)  # expanded form
    assert identical(P11, K0 + S_P * S(phi) + S_Q * C(phi), phi)


def check_eq12():
    assert identical(P9**2 + P10**2, S_AD2, phi)  # first line is right
    assert differ(P12, S_AD2, phi, S_PT)  # expanded form is not
    assert identical(P12 - S_AD2, sAB * sCD * C(phi), phi)  # the error: +1/2 instead of -1/2
    assert identical(C12, S_AD2, phi)  # corrected
    # printed (12) at phi = 0 contradicts (13) (l_AD = l_BC at phi = 0), the corrected one does not
    assert sp.expand(P12.subs(phi, 0) - P13) == sAB * sCD
    assert sp.expand(C12.subs(phi, 0) - P13) == 0


def check_eq13():
    assert sp.expand(P13 - S_N2) == 0
    assert sp.expand(P13 - sq(SD - SA).subs(phi, 0)) == 0  # l_AD = l_BC
    assert sp.expand(P13 - ((sAB - sCD) ** 2 / 4 + (sGE + sGF) ** 2)) == 0


def check_eq14():
    # LHS: with Delta the elongation, l_BC'^2 - l_BC^2 = (l_BC + Delta)^2 - l_BC^2 = Delta(Delta + 2 l_BC)
    geom = (L + delta) ** 2 - L**2
    printed = delta * (delta + L)
    assert sp.expand(printed - geom) == -delta * L  # printed LHS misses l_BC * Delta
    assert sp.expand(delta * (delta + 2 * L) - geom) == 0  # corrected
    # RHS, with beta1 from printed (15) (principal arctan: its denominator is > 0)
    assert positive(P15_DEN)
    rhs = P14_AMP * (Ang.of(phi) + Ang.atan(P15_NUM, P15_DEN)).sin + P14_K
    assert identical(rhs, S_BC2 - S_N2, phi)
    assert identical(rhs, P11 - P13, phi)  # "(11) minus (13)"


def check_eq15():
    a, b, k = sign_coefficients(S_BC2 - S_N2, phi)  # a sin + b cos + k
    assert positive(a)  # so beta1 = arctan(b / a) lies in (-pi/2, pi/2), cos(beta1) > 0
    assert sp.cancel(P15_NUM / P15_DEN - b / a) == 0
    assert sp.expand(P14_AMP**2 - (a**2 + b**2)) == 0
    assert sp.expand(P14_K - k) == 0


def check_eq16():
    # Delta l_AD is a shortening: l_AD' = l_AD - Delta, l_AD^2 - l_AD'^2 = Delta(2 l_AD - Delta)
    shortening = L**2 - (L - delta) ** 2
    elongation = (L + delta) ** 2 - L**2
    printed = delta * (delta + L)
    assert sp.expand(printed - shortening) == 2 * delta**2 - delta * L
    assert sp.expand(printed - elongation) == -delta * L  # wrong for an elongation too
    assert sp.expand(delta * (2 * L - delta) - shortening) == 0  # corrected
    target = S_N2 - S_AD2  # l_AD^2 - l_AD'^2, the quantity the printed constant belongs to
    # RHS with the printed (17): wrong for either angle whose tangent is the printed tan(beta2)
    for sign in (1, -1):
        rhs = P16_AMP * (Ang.of(phi) + Ang.atan(P17_NUM, P17_DEN, sign)).sin + P16_K
        assert differ(rhs, target, phi, S_PT)
        assert differ(rhs, -target, phi, S_PT)
    # RHS with the corrected (17) (principal arctan, denominator > 0) is right
    assert positive(C17_DEN)
    rhs = P16_AMP * (Ang.of(phi) + Ang.atan(C17_NUM, C17_DEN)).sin + P16_K
    assert identical(rhs, target, phi)
    # ... and the corrected beta2 is -beta1
    b1, b2 = Ang.atan(P15_NUM, P15_DEN), Ang.atan(C17_NUM, C17_DEN)
    assert sp.expand(b1.cos - b2.cos) == 0 and sp.expand(b1.sin + b2.sin) == 0


def check_eq17():
    a, b, _ = sign_coefficients(S_N2 - S_AD2, phi)  # a sin + b cos + k
    assert positive(a)
    correct_tan = b / a
    assert sp.cancel(C17_NUM / C17_DEN - correct_tan) == 0
    assert sp.cancel(P17_NUM / P17_DEN - correct_tan) != 0
    assert sp.cancel(P17_NUM / P17_DEN * correct_tan) == 1  # printed is the reciprocal
    assert sp.cancel(correct_tan + P15_NUM / P15_DEN) == 0  # tan(beta2) = -tan(beta1)
    assert abs(float((P17_NUM / P17_DEN - correct_tan).subs(S_PT))) > 1e-3


# --------------------------------------------------------------------------------------------------
# eqs (18)-(24): rear pitch

X = Ang.of(th) + GAMMA  # theta_r + arctan(l_AF / l_AB)
P18 = rBF * X.sin  # l_GF'
P19 = -rBF * X.cos  # l_BG (signed u-coordinate of G)
P20 = rBC + rBF * X.cos  # l_GC
P21 = (rAC - rDE) ** 2 + (rAF - rCD) ** 2
P22 = (P20 - rDE) ** 2 + (P18 - rCD) ** 2
ALPHA1 = Ang.atan(rDE - rBC, rCD)  # (24), principal arctan (l_CD > 0)
P23_K = rAC**2 + rAF**2 - rBC**2 - rBF**2 - 2 * rAC * rDE - 2 * rAF * rCD
P23_AMP = 2 * rBF * sp.sqrt(rCD**2 + (rBC - rDE) ** 2)
P23_RHS = P23_K + P23_AMP * (X + ALPHA1).sin
C23_K = P23_K + 2 * rBC * rDE  # = AB^2 + 2 AB BC - AB^2 ... = 2 l_AB (l_BC - l_DE) - 2 l_AF l_CD
C23_RHS = -(C23_K + P23_AMP * (X + ALPHA1).sin)  # = l_EF'^2 - l_EF^2


def check_eq18():
    assert sp.expand(RF1.subs(th, 0) - RF) == sp.zeros(2, 1)
    assert identical(sq(RF1 - RB), rAB**2 + rAF**2, th)  # F' on the circle of radius l_BF about B
    assert identical(P18, RF1[1] - RG[1], th)


def check_eq19():
    assert identical(P19, RG[0] - RB[0], th)  # signed: -l_AB at theta_r = 0 (G at A)
    assert sp.expand(_canon_sqrt(P19.subs(th, 0)) + rAB) == 0


def check_eq20():
    assert identical(P20, RC[0] - RG[0], th)
    assert identical(P20, rBC - P19, th)


def check_eq21():
    assert sp.expand(P21 - R_EF2) == 0
    assert sp.expand(sq(RE - RA - sp.Matrix([0, rAF])) - R_EF2) == 0  # F = A + (0, l_AF)


def check_eq22():
    assert identical(P22, R_EF12, th)


def check_eq23():
    # LHS Delta(2 l_EF - Delta) is l_EF^2 - l_EF'^2 for a shortening Delta, not for an elongation
    printed_lhs = delta * (2 * L - delta)
    assert sp.expand(printed_lhs - (L**2 - (L - delta) ** 2)) == 0
    assert sp.expand(printed_lhs - ((L + delta) ** 2 - L**2)) == -2 * delta**2
    assert sp.expand(delta * (2 * L + delta) - ((L + delta) ** 2 - L**2)) == 0  # corrected LHS
    # RHS: (l_EF^2 - l_EF'^2) minus 2 l_BC l_DE
    shortening = R_EF2 - R_EF12
    assert differ(P23_RHS, shortening, th, R_PT)
    assert differ(P23_RHS, -shortening, th, R_PT)
    assert identical(P23_RHS - shortening, -2 * rBC * rDE, th)
    assert identical(P23_RHS + 2 * rBC * rDE, shortening, th)  # constant corrected
    # equivalently: -2 l_AC l_DE should be -2 l_AB l_DE
    assert sp.expand(C23_K - (rAC**2 + rAF**2 - rBC**2 - rBF**2 - 2 * rAB * rDE - 2 * rAF * rCD)) == 0
    assert sp.expand(C23_K - (2 * rAB * (rBC - rDE) - 2 * rAF * rCD)) == 0
    # corrected, for an elongation Delta = l_EF' - l_EF: RHS = l_EF'^2 - l_EF^2
    assert identical(C23_RHS, R_EF12 - R_EF2, th)
    # at theta_r = 0 the printed RHS is -2 l_BC l_DE, not 0
    assert sp.expand(_canon_sqrt(P23_RHS.subs(th, 0)) + 2 * rBC * rDE) == 0


def check_eq24():
    # l_EF^2 - l_EF'^2 in terms of x = theta_r + gamma: F' = (-l_BF cos x, l_BF sin x)
    x = sp.Symbol("x", real=True)
    F1x = sp.Matrix([-rBF * sp.cos(x), rBF * sp.sin(x)])
    a, b, _ = sign_coefficients(R_EF2 - sq(RE - F1x), x)
    assert positive(a)  # 2 l_BF l_CD: principal arctan
    assert sp.cancel(ALPHA1.sin / ALPHA1.cos - b / a) == 0
    assert sp.cancel((rDE - rBC) / rCD - b / a) == 0
    assert sp.expand(P23_AMP**2 - (a**2 + b**2)) == 0


# --------------------------------------------------------------------------------------------------
# eqs (25)-(27): front pitch

P25_LINE1 = (fAB - fAD * S(tf)) ** 2 + (fBC - fAD * C(tf)) ** 2
P25_LINE2 = fAB**2 + fAD**2 + fBC**2 - 2 * fAB * fAD * S(tf) - 2 * fAD * fBC * C(tf)
P26 = fAB**2 + (fBC - fAD) ** 2
P27_LINE1 = 2 * fAD * (fAB * S(tf) + fBC * C(tf) - fBC)
C27_LINE1 = -P27_LINE1
ALPHA2 = Ang.atan(fBC, fAB)  # needed, not printed: tan(alpha2) = l_BC / l_AB


def check_eq25():
    assert identical(P25_LINE1, F_CD12, tf)
    assert identical(P25_LINE2, F_CD12, tf)


def check_eq26():
    assert sp.expand(P26 - F_CD2) == 0
    assert sp.expand(P25_LINE2.subs(tf, 0) - P26) == 0


def check_eq27():
    elong = F_CD12 - F_CD2  # l_C'D^2 - l_CD^2 = Delta(2 l_CD + Delta) for an elongation Delta
    assert sp.expand(delta * (2 * L + delta) - ((L + delta) ** 2 - L**2)) == 0  # LHS is right
    assert differ(P27_LINE1, elong, tf, F_PT)
    assert identical(P27_LINE1, -elong, tf)  # printed first line is l_CD^2 - l_C'D^2
    assert identical(C27_LINE1, elong, tf)  # corrected
    # no flip theta_f -> -theta_f of (25) rescues the printed sign (the cos term would be wrong)
    assert differ(P27_LINE1, elong.subs({S(tf): -S(tf)}), tf, F_PT)
    # second line: alpha2 is never defined; tan(alpha2) = l_BC / l_AB makes it equal the first
    line2 = 2 * fAD * (sp.sqrt(fAB**2 + fBC**2) * (Ang.of(tf) + ALPHA2).sin - fBC)
    assert identical(line2, P27_LINE1, tf)
    a, b, _ = sign_coefficients(fAB * S(tf) + fBC * C(tf), tf)
    assert positive(a) and sp.cancel(b / a - fBC / fAB) == 0  # the only alpha2 that works


CHECKS = {f"eq{n}": globals()[f"check_eq{n}"] for n in range(1, 28)}


@pytest.mark.parametrize("name", list(CHECKS))
def test_equation(name):
    CHECKS[name]()


# --------------------------------------------------------------------------------------------------
# observations (docs/errata.md)


def test_fig8_point_symmetry():
    """Section 5 (Fig. 8): the shortening of AD at phi is minus the elongation of BC at -phi (the geometric
    l_AD'(phi) is l_BC'(-phi), the mirror symmetry of the trapezoid)."""
    assert sp.expand(S_AD2 - S_BC2.subs(phi, -phi)) == 0


def test_steer_text_directions():
    """For phi > 0, BC' elongates and AD' shortens (the text's naming)."""
    assert positive(sp.diff(S_BC2, phi).subs(phi, 0))
    assert positive(-sp.diff(S_AD2, phi).subs(phi, 0))


def test_front_pitch_convention():
    """With (25) retracting the front cylinder means theta_f > 0, and with (5) theta_f > 0 puts O5
    below the pitch axis (front unit nose down); section 2 says retracting raises the front unit."""
    assert positive(-sp.diff(F_CD12, tf).subs(tf, 0))  # d(l^2)/d theta_f = -2 l_AB l_AD < 0
    z5 = P5[2, 3]
    assert sp.expand(z5 + l4 * S(thf)) == 0  # z of O5 in frame 4 is -l_4 sin(theta_f)
    # the printed (27) would give the opposite: elongation for theta_f > 0
    assert positive(sp.diff(P27_LINE1, tf).subs(tf, 0))
