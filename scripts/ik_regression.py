"""Write tests/python/data/ik_regression.npz: IK targets with the solutions of the grid-and-golden-section
search (asmkin before the analytic search of issue 12), for test_ik_regression.py.

Run once, at commit 8e0aed0, before the search changed: the file records what the old search found, so
that the new one is checked to be no worse by each policy's objective (issue 12). Rerunning it later
records the current library instead and makes the test compare the library with itself.

Targets, for the reference design (roll limits (-pi, pi)) and the tests' local design (roll limits
(-0.5, 0.4)): the rotation and O5 of random in-range configurations, half of them with one or two joints
drawn exactly at a range end (the cases the old search resolves only on its fine grids).
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "python"))

import asmkin
import oracles

COUNT = 300  # targets per design and problem


def configurations(m, seed):
    rng = np.random.default_rng(seed)
    r = m.joint_ranges()
    box = np.array(
        [
            (r.rear_pitch.lo, r.rear_pitch.hi),
            (r.steer.lo, r.steer.hi),
            (m.roll_limits.lo, m.roll_limits.hi),
            (r.front_pitch.lo, r.front_pitch.hi),
        ]
    )
    q = box[:, 0] + rng.random((COUNT, 4)) * (box[:, 1] - box[:, 0])
    for i in range(COUNT // 2, COUNT):  # one or two joints at a range end
        for j in rng.choice(4, size=1 + i % 2, replace=False):
            q[i, j] = box[j, rng.integers(2)]
    return q


def pitch_margin(s):
    return np.minimum(s.stroke_margin.rear_pitch, s.stroke_margin.front_pitch)


def main():
    out = {}
    for name, m, seed in (("reference", asmkin.Mechanism.reference(), 1), ("local", oracles.local_mechanism(), 2)):
        q = configurations(m, seed)
        R = m.forward(q=q)[:, :3, :3]
        p = m.front_center(q=q)
        for policy in ("max_margin", "equal_split"):
            s = m.orientation_ik(R, policy=policy)
            out[f"{name}/{policy}/R"] = R
            out[f"{name}/{policy}/joints"] = np.stack(s.joints, axis=-1)
            out[f"{name}/{policy}/objective"] = (
                pitch_margin(s) if policy == "max_margin" else -np.abs(s.joints.theta_r - s.joints.theta_f)
            )
        s = m.position_ik(p)
        out[f"{name}/position/target"] = p
        out[f"{name}/position/joints"] = np.stack(s.joints, axis=-1)
        out[f"{name}/position/objective"] = np.sum(np.stack(s.joints, axis=-1) ** 2, axis=-1)
    path = os.path.join(os.path.dirname(__file__), "..", "tests", "python", "data", "ik_regression.npz")
    np.savez_compressed(path, **out)


if __name__ == "__main__":
    main()
