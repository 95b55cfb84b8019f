"""Independent formulations used as expected values by the asmkin test suite.

Nothing here calls asmkin's numerics: the matrices are the paper's printed eqs. (1)-(5) written out
element by element in NumPy, the chain has a second formulation with scipy.spatial.transform.Rotation,
and every cylinder length is the plain distance between two pins placed as in Figs. 4(b), 6 and 7.
The only asmkin use is building a valid local Mechanism (a value type) for the tests that do not
concern the reference design.
"""

from __future__ import annotations

import math

import numpy as np

# --------------------------------------------------------------------------------------------------
# The stroke of section 5: "stroke length 53 mm and mounting distance 150 mm".

L_MIN = 0.150
L_MAX = 0.150 + 0.053

# The pitch ranges of the abstract and section 5 [rad]: "the range of the rear pitch angle is (-0.22,0.27) rad,
# and the range of the front pitch angle is (-0.45,0.5) rad".
PAPER_PITCH = {"rear_pitch": (-0.22, 0.27), "front_pitch": (-0.45, 0.50)}

# --------------------------------------------------------------------------------------------------
# A locally built, valid mechanism (neutral lengths inside the stroke; computed by hand below).
#
# steer (ab, cd, ge, gf) = (0.100, 0.060, 0.080, 0.090):
#     l_BC(0)^2 = (ge + gf)^2 + (ab/2 - cd/2)^2 = 0.170^2 + 0.020^2 = 0.0293  ->  0.17117 m
# rear (ab, af, bc, cd, de) = (0.080, 0.060, 0.150, 0.040, 0.060):
#     F = (-0.08, 0.06), E = (0.09, 0.04): |EF|^2 = 0.17^2 + 0.02^2 = 0.0293      ->  0.17117 m
# front (ab, bc, ad) = (0.160, 0.120, 0.060):
#     D = (0, 0.06), C = (0.16, 0.12): |CD|^2 = 0.16^2 + 0.06^2 = 0.0292          ->  0.17088 m
# All three lie well inside [0.150, 0.203].

LOCAL_CHAIN = (0.55, 0.11, 0.17, 0.62)
LOCAL_STEER = (0.100, 0.060, 0.080, 0.090)
LOCAL_REAR = (0.080, 0.060, 0.150, 0.040, 0.060)
LOCAL_FRONT = (0.160, 0.120, 0.060)
LOCAL_ROLL = (-0.5, 0.4)


def local_parts(**changes):
    """The keyword arguments of Mechanism for the local design, with `changes` replacing some of them."""
    import asmkin

    parts = dict(
        chain=asmkin.ChainLengths(*LOCAL_CHAIN),
        steer=asmkin.SteerGeometry(*LOCAL_STEER),
        rear_pitch=asmkin.RearPitchGeometry(*LOCAL_REAR),
        front_pitch=asmkin.FrontPitchGeometry(*LOCAL_FRONT),
        cylinder=asmkin.CylinderSpec(0.150, 0.053),
        roll_limits=asmkin.RollLimits(*LOCAL_ROLL),
    )
    parts.update(changes)
    return parts


def local_mechanism():
    import asmkin

    return asmkin.Mechanism(**local_parts())


# --------------------------------------------------------------------------------------------------
# The designer's task of issue 13: a cylinder of 0.20 m retracted with a 0.08 m stroke, and the target
# ranges [rad] of each actuated joint (the steer as +/-0.45).

TASK_CYLINDER = (0.20, 0.08)
TASK_TARGETS = {"steer": (-0.45, 0.45), "rear_pitch": (-0.25, 0.30), "front_pitch": (-0.50, 0.55)}


def task_synthesis():
    """design.synthesize for the task (about 3 s)."""
    import asmkin

    t = TASK_TARGETS
    return asmkin.design.synthesize(
        asmkin.CylinderSpec(*TASK_CYLINDER),
        steer=t["steer"][1],
        rear_pitch=t["rear_pitch"],
        front_pitch=t["front_pitch"],
    )


# --------------------------------------------------------------------------------------------------
# Section 3: the printed matrices, element by element.


def Trans(x, y, z):
    return np.array([[1.0, 0, 0, x], [0, 1.0, 0, y], [0, 0, 1.0, z], [0, 0, 0, 1.0]])


def Rot(axis, t):
    c, s = math.cos(t), math.sin(t)
    if axis == "x":
        return np.array([[1.0, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])
    if axis == "y":
        return np.array([[c, 0, s, 0], [0, 1.0, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])
    if axis == "z":
        return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]])
    raise ValueError(axis)


def eq1_expanded(x1, y1, z1, psi1, theta1, phi1):
    """Eq. (1), last line: the expanded product, as printed."""
    cf, sf = math.cos(phi1), math.sin(phi1)
    ct, st = math.cos(theta1), math.sin(theta1)
    cp, sp = math.cos(psi1), math.sin(psi1)
    return np.array(
        [
            [cf * ct, cf * st * sp - sf * cp, cf * st * cp + sf * sp, x1],
            [sf * ct, sf * st * sp + cf * cp, sf * st * cp - cf * sp, y1],
            [-st, ct * sp, ct * cp, z1],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def eq2(l1, tr):
    c, s = math.cos(tr), math.sin(tr)
    return np.array([[c, 0, s, l1], [0, 1.0, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def eq3(l2, phi):
    c, s = math.cos(phi), math.sin(phi)
    return np.array([[c, -s, 0, l2], [s, c, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]])


def eq4(l3, psi):
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[1.0, 0, 0, l3], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def eq5(l4, tf):
    c, s = math.cos(tf), math.sin(tf)
    return np.array([[c, 0, s, l4 * c], [0, 1.0, 0, 0], [-s, 0, c, -l4 * s], [0, 0, 0, 1.0]])


def paper_frames(lengths, q, pose=(0, 0, 0, 0, 0, 0)):
    """0T1 ... 0T5 by eq. (6) with the printed matrices. q = (theta_r, phi, psi, theta_f)."""
    l1, l2, l3, l4 = lengths
    tr, phi, psi, tf = q
    T1 = eq1_expanded(*pose)
    T2 = T1 @ eq2(l1, tr)
    T3 = T2 @ eq3(l2, phi)
    T4 = T3 @ eq4(l3, psi)
    T5 = T4 @ eq5(l4, tf)
    return np.stack([T1, T2, T3, T4, T5])


def scipy_forward(lengths, q, pose=(0, 0, 0, 0, 0, 0)):
    """0T5 by a second formulation: scipy rotations composed, positions accumulated link by link."""
    from scipy.spatial.transform import Rotation as R

    l1, l2, l3, l4 = lengths
    tr, phi, psi, tf = q
    x1, y1, z1, psi1, theta1, phi1 = pose
    R1 = R.from_euler("ZYX", [phi1, theta1, psi1])  # intrinsic z-y'-x'' = Rz Ry Rx
    R2 = R1 * R.from_rotvec([0, tr, 0])
    R3 = R2 * R.from_rotvec([0, 0, phi])
    R4 = R3 * R.from_rotvec([psi, 0, 0])
    R5 = R4 * R.from_rotvec([0, tf, 0])
    ex = np.array([1.0, 0, 0])
    p = np.array([x1, y1, z1], float)
    p = p + R1.apply(l1 * ex)  # O2: Trans(l1) in frame 1
    p = p + R2.apply(l2 * ex)  # O3: Trans(l2) in frame 2
    p = p + R3.apply(l3 * ex)  # O4: Trans(l3) in frame 3
    p = p + R5.apply(l4 * ex)  # O5: Trans(l4) after Rot(y, theta_f), eq. (5)
    T = np.eye(4)
    T[:3, :3] = R5.as_matrix()
    T[:3, 3] = p
    return T


# --------------------------------------------------------------------------------------------------
# Section 4: pin geometry.


def rot2(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s], [s, c]])


def steer_pins(ab, cd, ge, gf, phi):
    """Fig. 4(b): returns (A, B, C', D')."""
    A = np.array([-gf, ab / 2])
    B = np.array([-gf, -ab / 2])
    C = rot2(phi) @ np.array([ge, -cd / 2])
    D = rot2(phi) @ np.array([ge, cd / 2])
    return A, B, C, D


def steer_lengths(geometry, phi):
    """(l_BC, l_AD) at steer angle phi."""
    A, B, C, D = steer_pins(*geometry, phi)
    return float(np.linalg.norm(C - B)), float(np.linalg.norm(D - A))


def rear_length(geometry, theta_r):
    """Fig. 6: F' = (-bf cos(theta+gamma), bf sin(theta+gamma)), E = (bc - de, cd)."""
    ab, af, bc, cd, de = geometry
    gamma = math.atan(af / ab)
    bf = math.hypot(ab, af)
    F = np.array([-bf * math.cos(theta_r + gamma), bf * math.sin(theta_r + gamma)])
    E = np.array([bc - de, cd])
    return float(np.linalg.norm(F - E))


def front_length(geometry, theta_f):
    """Fig. 7: D' = (ad sin theta, ad cos theta), C = (ab, bc)."""
    ab, bc, ad = geometry
    D = np.array([ad * math.sin(theta_f), ad * math.cos(theta_f)])
    C = np.array([ab, bc])
    return float(np.linalg.norm(D - C))


def pin_length(fixed, moving, theta):
    """|R(theta) moving - fixed|: a cylinder across a joint at the origin."""
    return float(np.linalg.norm(rot2(theta) @ np.asarray(moving, float) - np.asarray(fixed, float)))


def lengths_of(geometry_tuple_by_joint, joint, angle):
    """Dict cylinder-name -> length for the cylinders of one joint."""
    steer, rear, front = geometry_tuple_by_joint
    if joint == "steer":
        bc, ad = steer_lengths(steer, angle)
        return {"steer_right": bc, "steer_left": ad}
    if joint == "rear_pitch":
        return {"rear_pitch": rear_length(rear, angle)}
    if joint == "front_pitch":
        return {"front_pitch": front_length(front, angle)}
    raise ValueError(joint)


def central_difference(f, x, h=1e-6):
    return (f(x + h) - f(x - h)) / (2 * h)


def geometry_tuples(m):
    """The pin dimensions of a Mechanism as plain tuples (read from its fields, no numerics)."""
    s, r, f = m.steer, m.rear_pitch, m.front_pitch
    return (s.ab, s.cd, s.ge, s.gf), (r.ab, r.af, r.bc, r.cd, r.de), (f.ab, f.bc, f.ad)


# --------------------------------------------------------------------------------------------------
# Section 5: joint ranges found by walking the pin geometry out from the neutral position.

JOINT_CYLINDERS = {
    "steer": ("steer_right", "steer_left"),
    "rear_pitch": ("rear_pitch",),
    "front_pitch": ("front_pitch",),
}
JOINT_OF = {name: joint for joint, names in JOINT_CYLINDERS.items() for name in names}  # cylinder -> joint


def _bisect(f, a, b, iters=200):
    """A root of f between a and b, f(a) and f(b) of opposite signs (or zero)."""
    fa = f(a)
    for _ in range(iters):
        mid = 0.5 * (a + b)
        fm = f(mid)
        if fm == 0 or mid in (a, b):
            return mid
        if (fm > 0) == (fa > 0):
            a, fa = mid, fm
        else:
            b = mid
    return 0.5 * (a + b)


def walk_range(geometry, joint, side, l_min=L_MIN, l_max=L_MAX, step=1e-3, limit=math.pi):
    """How far the joint turns from 0 towards `side` (+1/-1) before a cylinder leaves the stroke or
    reaches a dead centre. Returns (angle, cylinder name, kind) with kind 'min_length', 'max_length' or
    'dead_centre'. Pure pin geometry: no asmkin calls."""
    names = JOINT_CYLINDERS[joint]

    def lengths(t):
        return lengths_of(geometry, joint, t)

    def slope(name, t):
        return central_difference(lambda x: lengths(x)[name], t, 1e-7)

    s0 = {n: math.copysign(1.0, slope(n, 0.0)) for n in names}
    t_prev = 0.0
    n_steps = int(limit / step)
    for k in range(1, n_steps + 1):
        t = side * k * step
        ls = lengths(t)
        events = []
        for n in names:
            if ls[n] < l_min:
                events.append((_bisect(lambda x: lengths(x)[n] - l_min, t_prev, t), n, "min_length"))
            elif ls[n] > l_max:
                events.append((_bisect(lambda x: lengths(x)[n] - l_max, t_prev, t), n, "max_length"))
            elif math.copysign(1.0, slope(n, t)) != s0[n]:
                events.append((_bisect(lambda x: slope(n, x), t_prev, t), n, "dead_centre"))
        if events:
            return min(events, key=lambda e: abs(e[0]))
        t_prev = t
    raise AssertionError(f"{joint}: no limit within {limit} rad on side {side}")


# --------------------------------------------------------------------------------------------------
# The Monte Carlo sampler as docs/design.md specifies it, in Python integers and floats: SplitMix64
# (Steele, Lea & Flood 2014) keyed by mix64(seed), output (12·sample + j)·2 + k, its top 53 bits as u,
# a uniform deviation t·(2u − 1) with a sum rounded past ±t moved to the next double inward, and a normal
# one by Box–Muller.

_MASK64 = (1 << 64) - 1
_GOLDEN_GAMMA = 0x9E3779B97F4A7C15


def mix64(z):
    """The SplitMix64 output function of a 64-bit state."""
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK64
    return z ^ (z >> 31)


def splitmix_unit(key, position):
    """u ∈ [0, 1) from output number `position` (0-based) of the SplitMix64 stream starting at `key`."""
    return (mix64((key + (position + 1) * _GOLDEN_GAMMA) & _MASK64) >> 11) * 2.0**-53


def perturbed_dimension(nominal, tolerance, distribution, seed, sample, j):
    """Dimension j of Monte Carlo sample `sample` about `nominal` [m]."""
    if tolerance == 0.0:
        return nominal
    key, position = mix64(seed), (sample * 12 + j) * 2
    u0 = splitmix_unit(key, position)
    if distribution == "uniform":
        d = nominal + tolerance * (2.0 * u0 - 1.0)
        while abs(d - nominal) > tolerance:
            d = math.nextafter(d, nominal)
        return d
    u1 = splitmix_unit(key, position + 1)
    return nominal + tolerance / 3.0 * math.sqrt(-2.0 * math.log(1.0 - u0)) * math.cos(2.0 * math.pi * u1)


def random_q(m, k=200, seed=5):
    """k configurations (k, 4) drawn uniformly within the joint ranges and roll limits."""
    rng = np.random.default_rng(seed)
    r = m.joint_ranges()
    roll = m.roll_limits
    bounds = [
        (r.rear_pitch.lo, r.rear_pitch.hi),
        (r.steer.lo, r.steer.hi),
        (roll.lo, roll.hi),
        (r.front_pitch.lo, r.front_pitch.hi),
    ]
    return np.column_stack([rng.uniform(lo, hi, k) for lo, hi in bounds])
