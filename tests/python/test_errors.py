"""Error paths: non-finite inputs name the argument and, for arrays, the element; invalid designs name
the offending field; nothing is written on failure."""

import math
import re

import numpy as np
import pytest

import asmkin
import oracles
from asmkin import ChainLengths, CylinderSpec, FrontPitchGeometry, Mechanism, RearPitchGeometry, RollLimits, SteerGeometry

M = oracles.local_mechanism()
NAMES = ["theta_r", "phi", "psi", "theta_f"]
NON_FINITE = [math.nan, math.inf, -math.inf]


@pytest.mark.parametrize("bad", NON_FINITE, ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("position", range(4), ids=NAMES)
@pytest.mark.parametrize("check_limits", [True, False])
def test_non_finite_angles_name_the_element(bad, position, check_limits):
    name = NAMES[position]
    scalar = [0.0] * 4
    scalar[position] = bad
    array = [0.0] * 4
    array[position] = np.array([0.0, bad, 0.0])
    for call, extra in ((M.forward, ()), (M.frames, ()), (M.front_center, ()), (M.point_in_rear, ((0.1, 0, 0),)),
                        (M.point_in_world, ((0.1, 0, 0),))):
        with pytest.raises(ValueError, match=rf"^{name} = "):
            call(*extra, *scalar, check_limits=check_limits)
        with pytest.raises(ValueError, match=rf"^{name}\[1\] = "):
            call(*extra, *array, check_limits=check_limits)


@pytest.mark.parametrize("position, name", [(0, "theta_r"), (1, "phi"), (2, "theta_f")])
@pytest.mark.parametrize("check_limits", [True, False])
def test_non_finite_angles_in_cylinder_lengths(position, name, check_limits):
    args = [0.0, 0.0, 0.0]
    args[position] = math.nan
    with pytest.raises(ValueError, match=rf"^{name} = nan"):
        M.cylinder_lengths(*args, check_limits=check_limits)
    args[position] = np.array([0.0, 0.0, math.inf])
    with pytest.raises(ValueError, match=rf"^{name}\[2\] = inf"):
        M.cylinder_lengths(*args, check_limits=check_limits)


@pytest.mark.parametrize("name", ["steer_right", "steer_left", "rear_pitch", "front_pitch"])
@pytest.mark.parametrize("bad", NON_FINITE, ids=["nan", "inf", "-inf"])
def test_non_finite_lengths_name_the_element(name, bad):
    with pytest.raises(ValueError, match=rf"^{name} = "):
        M.joint_angles(**{name: bad})
    with pytest.raises(ValueError, match=rf"^{name}\[1\] = "):
        M.joint_angles(**{name: np.array([0.17, bad])})


def test_non_finite_with_both_steer_lengths():
    with pytest.raises(ValueError, match=r"^steer_left\[1\] = nan"):
        M.joint_angles(steer_right=np.full(2, 0.1711724276862369), steer_left=np.array([0.1711724276862369, math.nan]))


def test_non_finite_points_and_poses_name_the_element():
    with pytest.raises(ValueError, match=r"^point\[1\]\[1\]"):
        M.point_in_rear(np.array([[0.0, 0.0, 0.0], [0.0, math.nan, 0.0]]), 0.0, 0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match=r"^point\[2\]"):
        M.point_in_rear((0.0, 0.0, math.inf), 0.0, 0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match=r"^rear_pose\[1\]\.z1"):
        M.forward(0.0, 0.0, 0.0, 0.0, rear_pose=np.array([[0.0] * 6, [0, 0, math.inf, 0, 0, 0]]))
    with pytest.raises(ValueError, match=r"^rear_pose\.phi1"):
        M.forward(0.0, 0.0, 0.0, 0.0, rear_pose=np.array([0, 0, 0, 0, 0, math.nan]))


def test_failed_batch_leaves_inputs_untouched():
    # The first element is fine, the second is not: the call raises and the input array is not modified.
    phi = np.array([0.0, math.nan])
    before = phi.copy()
    with pytest.raises(ValueError):
        M.forward(0.0, phi, 0.0, 0.0)
    np.testing.assert_array_equal(phi, before)  # inputs untouched


def test_out_of_range_message_names_joint_element_and_range():
    r = M.joint_ranges().front_pitch
    theta_f = np.array([0.0, 0.0, 0.0, r.lo - 0.2])
    with pytest.raises(ValueError) as info:
        M.forward(0.0, 0.0, 0.0, theta_f)
    message = str(info.value)
    assert message.startswith("theta_f[3] = ")
    assert "front pitch range" in message
    found = re.search(r"\[([-+0-9.eE]+), ([-+0-9.eE]+)\]", message)
    assert found, message
    assert (float(found.group(1)), float(found.group(2))) == pytest.approx((r.lo, r.hi), rel=1e-10)
    with pytest.raises(ValueError, match=r"^psi = 0\.45: outside the roll limits \[-0\.5, 0\.4\]"):
        M.forward(0.0, 0.0, 0.45, 0.0)


# ---- invalid designs -------------------------------------------------------------------------------


def parts(**changes):
    p = dict(
        chain=ChainLengths(*oracles.LOCAL_CHAIN),
        steer=SteerGeometry(*oracles.LOCAL_STEER),
        rear_pitch=RearPitchGeometry(*oracles.LOCAL_REAR),
        front_pitch=FrontPitchGeometry(*oracles.LOCAL_FRONT),
        cylinder=CylinderSpec(0.150, 0.053),
        roll_limits=RollLimits(*oracles.LOCAL_ROLL),
    )
    p.update(changes)
    return p


def test_neutral_outside_the_stroke_names_the_cylinder():
    # rear: E = (0.13, 0.04), F = (-0.08, 0.06): |EF(0)| = sqrt(0.21^2 + 0.02^2) = 0.2110 > 0.203
    with pytest.raises(ValueError, match="neutral length of rear_pitch"):
        Mechanism(**parts(rear_pitch=RearPitchGeometry(0.08, 0.06, 0.15, 0.04, 0.02)))
    # front: |CD(0)| = sqrt(0.1^2 + 0.05^2) = 0.1118 < 0.150
    with pytest.raises(ValueError, match="neutral length of front_pitch"):
        Mechanism(**parts(front_pitch=FrontPitchGeometry(0.1, 0.1, 0.05)))
    # steer: |BC(0)| = sqrt(0.12^2 + 0.02^2) = 0.1217 < 0.150
    with pytest.raises(ValueError, match="neutral length of steer_"):
        Mechanism(**parts(steer=SteerGeometry(0.1, 0.06, 0.06, 0.06)))


def test_roll_limits_are_validated_in_the_mechanism():
    with pytest.raises(ValueError, match="RollLimits.lo"):
        Mechanism(**parts(roll_limits=(0.1, 0.5)))
    with pytest.raises(ValueError, match="RollLimits.hi"):
        Mechanism(**parts(roll_limits=(-0.1, 5.0)))
    with pytest.raises(ValueError, match="roll_limits"):
        Mechanism(**parts(roll_limits=(0.1, 0.2, 0.3)))


def test_wrong_argument_types():
    with pytest.raises(TypeError):
        Mechanism(**parts(steer=RearPitchGeometry(*oracles.LOCAL_REAR)))
    with pytest.raises(TypeError):
        M.linkage("steer_right")
    with pytest.raises(TypeError):
        asmkin.ChainLengths(0.1, 0.2, 0.3)


def test_positive_dimensions_at_construction():
    with pytest.raises(ValueError, match=r"ChainLengths\.l3"):
        ChainLengths(0.1, 0.1, -0.1, 0.1)
    with pytest.raises(ValueError, match=r"CylinderSpec\.stroke"):
        CylinderSpec(0.15, 0.0)
    with pytest.raises(ValueError, match=r"SteerGeometry\.gf"):
        SteerGeometry(0.1, 0.06, 0.08, math.nan)
    with pytest.raises(ValueError, match=r"RearPitchGeometry\.de"):
        RearPitchGeometry(0.08, 0.06, 0.15, 0.04, -1.0)
    with pytest.raises(ValueError, match=r"FrontPitchGeometry\.ab"):
        FrontPitchGeometry(math.inf, 0.12, 0.06)


def test_scalar_chain_functions_reject_bad_poses():
    with pytest.raises(ValueError, match="rear_pose"):
        asmkin.forward(M.chain, asmkin.JointAngles(), (1.0, 2.0))
    with pytest.raises(TypeError, match="rear_pose"):
        asmkin.forward(M.chain, asmkin.JointAngles(), np.array([True] * 6))
    with pytest.raises(ValueError, match=r"rear_pose\.x1"):
        asmkin.frames(M.chain, asmkin.JointAngles(), (math.nan, 0, 0, 0, 0, 0))
