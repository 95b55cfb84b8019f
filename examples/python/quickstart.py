"""The README's Python example: ranges, forward kinematics, cylinder lengths and their inverse, joint vectors."""

import asmkin
import numpy as np

m = asmkin.Mechanism.reference()  # reproduces the paper's ranges
print(m.joint_ranges().front_pitch)  # (lo, hi) [rad] and what stops each end
phi = np.linspace(-0.4, 0.4, 9)  # steer angles [rad], broadcast below
o5 = m.front_center(theta_r=0.1, phi=phi, psi=0.0, theta_f=-0.2)  # (9, 3) front-unit centre [m]
lengths = m.cylinder_lengths(theta_r=0.1, phi=phi, theta_f=-0.2)  # pin-to-pin lengths [m]
back = m.joint_angles(steer_right=lengths.steer_right)  # closed-form inverse
assert back.phi is not None and np.allclose(back.phi, phi)  # None only for a length not given
print(np.round(o5, 3))
q = np.array([[0.1, 0.2, 0.0, -0.2], [0.1, 0.9, 0.0, -0.2]])  # joint vectors (theta_r, phi, psi, theta_f)
T = m.forward(q=q, limits="nan")  # (2, 4, 4); phi = 0.9 is outside the steer range: all NaN
assert np.isnan(T[1]).all() and np.array_equal(T[0], m.forward(*q[0]))
