"""Error paths beyond docs/errors.md (whose rows test_errors_table.py runs): a failed batch leaves its
inputs untouched, and an out-of-range message carries the joint range to full precision."""

import math
import re

import numpy as np
import oracles
import pytest

M = oracles.local_mechanism()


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
