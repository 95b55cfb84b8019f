"""Mechanism.to_urdf, read by two peers: Pinocchio (``pin``, urdfdom's parser and its own kinematics) and
yourdfpy (lxml and NumPy). Their forward kinematics of every link and pin frame, at 10^4 configurations
inside the ranges, equals ``m.frames`` (eqs. (2)-(6)) and the pins placed by ``m.pin_layout()``; their pin-to-
pin distances equal ``m.cylinder_lengths`` (the C++ linkage coefficients, which do not read the layout);
their limits equal the ranges."""

import io

import asmkin
import numpy as np
import oracles
import pinocchio
import pytest
import yourdfpy

MECHANISMS = {"reference": asmkin.Mechanism.reference(), "local": oracles.local_mechanism()}
N = 10**4
JOINTS = ("theta_r", "phi", "psi", "theta_f")
# The links of frames 1 ... 5 (to_urdf's docstring).
FRAME_LINKS = ("rear_unit", "yaw_pitch_block", "rear_roll_block", "front_roll_block", "front_unit")
CYLINDERS = ("steer_right", "steer_left", "rear_pitch_right", "rear_pitch_left", "front_pitch")
LENGTH_OF = {"rear_pitch_right": "rear_pitch", "rear_pitch_left": "rear_pitch"}


@pytest.fixture(scope="module", params=sorted(MECHANISMS))
def case(request):
    m = MECHANISMS[request.param]
    return m, m.to_urdf(), oracles.random_q(m, N, seed=11)


def expected_pins(m, T):
    """{pin link: its position in frame 1 (N, 3)} from the C++ layout and the chain's frames ¹T_i."""
    out = {}
    for name, c in zip(CYLINDERS, m.pin_layout()):
        for letter, frame, p in (
            (c.fixed_letter, c.fixed_frame, c.fixed_pin),
            (c.moving_letter, c.moving_frame, c.moving_pin),
        ):
            Ti = T[:, frame - 1]
            out[f"{name}_{letter}"] = Ti[:, :3, :3] @ p + Ti[:, :3, 3]
    return out


def check_kinematics(m, q, placements):
    """`placements`: {link name: the peer's (N, 4, 4) pose of it in frame 1}. Asserts and returns the largest
    errors: (position [m], rotation matrix element [-], pin-to-pin distance against cylinder_lengths [m])."""
    T = m.frames(*q.T)
    np.testing.assert_array_equal(m.forward(*q.T), T[:, 4])
    position = max(np.abs(placements[link][..., :3, 3] - T[:, i, :3, 3]).max() for i, link in enumerate(FRAME_LINKS))
    rotation = max(np.abs(placements[link][..., :3, :3] - T[:, i, :3, :3]).max() for i, link in enumerate(FRAME_LINKS))
    for link, p in expected_pins(m, T).items():
        position = max(position, np.abs(placements[link][:, :3, 3] - p).max())
    lengths = m.cylinder_lengths(q[:, 0], q[:, 1], q[:, 3])
    length = 0.0
    for name, c in zip(CYLINDERS, m.pin_layout()):
        a = placements[f"{name}_{c.fixed_letter}"][:, :3, 3]
        b = placements[f"{name}_{c.moving_letter}"][:, :3, 3]
        length = max(length, np.abs(np.linalg.norm(a - b, axis=-1) - getattr(lengths, LENGTH_OF.get(name, name))).max())
    assert position < 1e-12 and rotation < 1e-12 and length < 1e-12, (position, rotation, length)
    return position, rotation, length


def report(peer, q, errors):
    print(
        f"{peer}: max |error| over {len(q)} configurations: position {errors[0]:.1e} m, rotation "
        f"{errors[1]:.1e}, cylinder length {errors[2]:.1e} m"
    )


def test_pinocchio_forward_kinematics_and_limits(case):
    m, urdf, q = case
    model = pinocchio.buildModelFromXML(urdf)
    data = model.createData()
    assert list(model.names)[1:] == list(JOINTS) and model.nq == 4
    r = m.joint_ranges()
    lo = [r.rear_pitch.lo, r.steer.lo, m.roll_limits.lo, r.front_pitch.lo]
    hi = [r.rear_pitch.hi, r.steer.hi, m.roll_limits.hi, r.front_pitch.hi]
    np.testing.assert_array_equal(model.lowerPositionLimit, lo)  # printed to round trip: equal, not close
    np.testing.assert_array_equal(model.upperPositionLimit, hi)
    links = FRAME_LINKS + tuple(expected_pins(m, m.frames(*q[:1].T)))
    ids = [model.getFrameId(name, pinocchio.BODY) for name in links]
    assert all(i < model.nframes for i in ids)
    poses = np.empty((len(links), len(q), 4, 4))
    for k, qk in enumerate(q):
        pinocchio.framesForwardKinematics(model, data, qk)
        for j, i in enumerate(ids):
            poses[j, k] = data.oMf[i].homogeneous
    report("Pinocchio", q, check_kinematics(m, q, dict(zip(links, poses))))


def test_yourdfpy_forward_kinematics_and_limits(case):
    m, urdf, q = case
    robot = yourdfpy.URDF.load(io.StringIO(urdf), load_meshes=False)  # the scene graph gives base_link
    assert robot.actuated_joint_names == list(JOINTS)
    r = m.joint_ranges()
    limits = {j.name: (j.limit.lower, j.limit.upper) for j in robot.robot.joints if j.type == "revolute"}
    assert limits == {
        "theta_r": (r.rear_pitch.lo, r.rear_pitch.hi),
        "phi": (r.steer.lo, r.steer.hi),
        "psi": (m.roll_limits.lo, m.roll_limits.hi),
        "theta_f": (r.front_pitch.lo, r.front_pitch.hi),
    }
    # yourdfpy's own transform of each joint at each configuration, composed from the root down the tree.
    placements = {robot.base_link: np.broadcast_to(np.eye(4), (len(q), 4, 4))}
    pending = list(robot.robot.joints)
    while pending:
        joint = next(j for j in pending if j.parent in placements)
        pending.remove(joint)
        if joint.type == "revolute":
            column = q[:, JOINTS.index(joint.name)]
            local = np.stack([robot._forward_kinematics_joint(joint, float(t))[0] for t in column])
        else:
            local = robot._forward_kinematics_joint(joint)[0]
        placements[joint.child] = placements[joint.parent] @ local
    assert robot.base_link == "rear_unit"
    report("yourdfpy", q, check_kinematics(m, q, placements))


def test_writes_the_file(tmp_path):
    m = MECHANISMS["reference"]
    text = m.to_urdf()
    assert m.to_urdf(tmp_path / "a.urdf") == text  # os.PathLike
    assert m.to_urdf(str(tmp_path / "b.urdf")) == text  # str
    assert (
        (tmp_path / "a.urdf").read_text(encoding="utf-8") == text == (tmp_path / "b.urdf").read_text(encoding="utf-8")
    )


def test_the_paper_gives_no_effort_or_velocity():
    # URDF requires both; written as 0 and said to mean "not given", never a made-up number.
    urdf = MECHANISMS["reference"].to_urdf()
    assert urdf.count('effort="0" velocity="0"/>') == 4  # the four limits
    assert "means not given" in urdf
