"""Mechanism.to_mjcf, read by MuJoCo: after ``mj_forward`` at 10^4 configurations inside the ranges the five
tendons' lengths equal ``m.cylinder_lengths`` (the C++ linkage coefficients, eqs. (11), (12), (22), (25)) and
the site O5 equals ``m.front_center`` (eq. (6)); the joints' ranges, the tendons' limits and the actuators'
ctrlranges equal the ranges and the stroke; ``free=True`` gives the rear unit a free joint."""

import asmkin
import mujoco
import numpy as np
import oracles
import pytest

MECHANISMS = {"reference": asmkin.Mechanism.reference(), "local": oracles.local_mechanism()}
N = 10**4
JOINTS = ("theta_r", "phi", "psi", "theta_f")
TENDONS = {  # tendon: the CylinderLengths field of its length
    "steer_right": "steer_right",
    "steer_left": "steer_left",
    "rear_pitch_right": "rear_pitch",
    "rear_pitch_left": "rear_pitch",
    "front_pitch": "front_pitch",
}


def name_id(model, kind, name):
    i = mujoco.mj_name2id(model, kind, name)
    assert i >= 0, f"no {kind} {name!r}"
    return i


@pytest.fixture(params=sorted(MECHANISMS))
def m(request):
    return MECHANISMS[request.param]


@pytest.mark.parametrize("free", [False, True])
def test_tendon_lengths_and_o5_at_random_configurations(m, free):
    model = mujoco.MjModel.from_xml_string(m.to_mjcf(free=free))
    data = mujoco.MjData(model)
    assert model.nq == 4 + 7 * free and model.nu == 5 and model.ntendon == 5
    q = oracles.random_q(m, N, seed=13 + free)
    start = 7 if free else 0
    assert [model.joint(k).name for k in range(start > 0, model.njnt)] == list(JOINTS)
    if free:
        assert model.joint(0).name == "rear_unit_free" and model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
        assert model.jnt_bodyid[0] == model.body("rear_unit").id
    tendons = [name_id(model, mujoco.mjtObj.mjOBJ_TENDON, t) for t in TENDONS]
    o5 = name_id(model, mujoco.mjtObj.mjOBJ_SITE, "O5")
    lengths = np.empty((N, len(TENDONS)))
    centre = np.empty((N, 3))
    rotation = np.empty((N, 3, 3))
    if free:
        data.qpos[:7] = [0, 0, 0, 1, 0, 0, 0]  # the rear unit at the world origin: frame 1 is frame 0
    for k in range(N):
        data.qpos[start:] = q[k]
        mujoco.mj_forward(model, data)
        lengths[k] = data.ten_length[tendons]
        centre[k] = data.site_xpos[o5]
        rotation[k] = data.site_xmat[o5].reshape(3, 3)
    expected = m.cylinder_lengths(q[:, 0], q[:, 1], q[:, 3])
    length_error = max(np.abs(lengths[:, j] - getattr(expected, f)).max() for j, f in enumerate(TENDONS.values()))
    centre_error = np.abs(centre - m.front_center(*q.T)).max()
    rotation_error = np.abs(rotation - m.forward(*q.T)[:, :3, :3]).max()  # the site O5 is frame 5, eq. (6)
    print(
        f"MuJoCo (free={free}): max |error| over {N} configurations: tendon length {length_error:.1e} m, "
        f"O5 position {centre_error:.1e} m, rotation {rotation_error:.1e}"
    )
    assert length_error < 1e-12
    assert centre_error < 1e-12
    assert rotation_error < 1e-12
    # The rear pitch pair, two tendons of one length.
    np.testing.assert_allclose(lengths[:, 2], lengths[:, 3], rtol=0, atol=1e-15)


def test_ranges_stroke_and_actuators(m):
    model = mujoco.MjModel.from_xml_string(m.to_mjcf())
    r = m.joint_ranges()
    expected = {
        "theta_r": (r.rear_pitch.lo, r.rear_pitch.hi),
        "phi": (r.steer.lo, r.steer.hi),
        "psi": (m.roll_limits.lo, m.roll_limits.hi),
        "theta_f": (r.front_pitch.lo, r.front_pitch.hi),
    }
    for name, lo_hi in expected.items():
        joint = model.joint(name)
        assert joint.type == mujoco.mjtJoint.mjJNT_HINGE
        assert tuple(joint.range) == lo_hi  # printed to round trip: equal, not close
    stroke = (m.cylinder.min_length, m.cylinder.max_length)
    for name in TENDONS:
        actuator = model.actuator(name)
        assert tuple(actuator.ctrlrange) == stroke
        assert actuator.trntype == mujoco.mjtTrn.mjTRN_TENDON
        assert actuator.trnid[0] == name_id(model, mujoco.mjtObj.mjOBJ_TENDON, name)
        tendon = name_id(model, mujoco.mjtObj.mjOBJ_TENDON, name)
        assert model.tendon_limited[tendon] and tuple(model.tendon_range[tendon]) == stroke
    assert (model.body_mass[1:].sum()) > 0


def test_an_actuator_drives_its_cylinder_to_the_commanded_length():
    # ACTIVE mode: the front pitch cylinder commanded to a length inside its stroke goes there, short of it by
    # the servo's static sag F/kp, where F is the cylinder force that holds the front unit against gravity:
    # MuJoCo's gravity torque on theta_f (qfrc_bias at rest) over asmkin's moment arm dl/dθ (joint_torque,
    # virtual work). The front pitch angle is then the one m.joint_angles gives for that length (eq. (25)).
    m = MECHANISMS["reference"]
    model = mujoco.MjModel.from_xml_string(m.to_mjcf())
    data = mujoco.MjData(model)
    target = float(m.cylinder_lengths(0.0, 0.0, 0.2).front_pitch)
    neutral = m.cylinder_lengths(0.0, 0.0, 0.0)
    data.ctrl[:] = [neutral.steer_right, neutral.steer_left, neutral.rear_pitch, neutral.rear_pitch, target]
    mujoco.mj_step(model, data, nstep=2000)  # 4 s: at rest
    assert np.abs(data.qvel).max() < 1e-8
    front = name_id(model, mujoco.mjtObj.mjOBJ_TENDON, "front_pitch")
    length, theta_f = data.ten_length[front], data.qpos[3]
    force = data.qfrc_bias[3] / asmkin.joint_torque(m, asmkin.Cylinder.front_pitch, theta_f, 1.0)
    kp = model.actuator_gainprm[name_id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, "front_pitch"), 0]
    assert kp == 1e7
    assert abs(length - (target - force / kp)) < 1e-9  # the sag, about 3.5 mm for the reference design
    assert 1e-3 < target - length < 1e-2
    assert abs(theta_f - m.joint_angles(front_pitch=length).theta_f) < 1e-9


def test_writes_the_file(tmp_path):
    m = MECHANISMS["reference"]
    text = m.to_mjcf(free=True)
    assert m.to_mjcf(tmp_path / "a.xml", free=True) == text
    assert (tmp_path / "a.xml").read_text(encoding="utf-8") == text
    assert m.to_mjcf(str(tmp_path / "b.xml")) == m.to_mjcf() != text
