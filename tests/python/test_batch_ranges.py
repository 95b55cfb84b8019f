"""asmkin.design.batch_ranges: N designs at once, bit for bit the ranges of N separate Mechanism(...) calls
(the independent path: the Mechanism constructor and its joint_ranges()), whatever the thread count; the
designs Mechanism refuses, raised by row or masked; the NumPy-shaped result."""

import math
import pickle

import numpy as np
import oracles
import pytest
from asmkin import FrontPitchGeometry, Mechanism, RearPitchGeometry, SteerGeometry, design
from asmkin.design import SampleStatus

M = oracles.local_mechanism()
JOINTS = design.JOINTS
CODES = {v: k for k, v in design.LIMIT_CODES.items()}


def sweep(n, seed=0, spread=2e-3):
    rng = np.random.default_rng(seed)
    return design.pin_dimensions(M) + rng.uniform(-spread, spread, (n, 12))


def built(m, row):
    """Mechanism(...) of the pins `row`, in the order of PIN_DIMENSION_NAMES, on the rest of `m`."""
    steer, rear, front = SteerGeometry(*row[:4]), RearPitchGeometry(*row[4:9]), FrontPitchGeometry(*row[9:])
    return Mechanism(m.chain, steer, rear, front, m.cylinder, m.roll_limits)


def separately(dims):
    """lo, hi (n, 3) and the limit codes (n, 3) from one Mechanism per row; NaN / -1 where it refuses."""
    lo, hi = np.full((len(dims), 3), np.nan), np.full((len(dims), 3), np.nan)
    lo_c, hi_c = np.full((len(dims), 3), -1, np.int8), np.full((len(dims), 3), -1, np.int8)
    for i, row in enumerate(dims):
        try:
            r = built(M, row).joint_ranges()
        except ValueError:
            continue
        for j, name in enumerate(JOINTS):
            g = getattr(r, name)
            lo[i, j], hi[i, j] = g.lo, g.hi
            lo_c[i, j] = CODES[(g.lo_limit.cylinder, g.lo_limit.kind)]
            hi_c[i, j] = CODES[(g.hi_limit.cylinder, g.hi_limit.kind)]
    return lo, hi, lo_c, hi_c


def test_bit_for_bit_the_ranges_of_separate_mechanisms_whatever_the_threads():
    dims = sweep(3000, spread=2e-2)  # ±20 mm: a third leave a stroke (checked below that both kinds occur)
    lo, hi, lo_c, hi_c = separately(dims)
    one = design.batch_ranges(dims, M, invalid="nan", threads=1)
    valid = ~np.isnan(lo).any(axis=1)
    assert 0 < valid.sum() < len(dims)
    np.testing.assert_array_equal(one.valid, valid)
    # Exact: the same doubles, NaN where Mechanism refuses the design (for all three joints of a refused row,
    # the batch keeps the joints that have a range, so compare the valid rows).
    assert np.array_equal(one.lo[valid], lo[valid]) and np.array_equal(one.hi[valid], hi[valid])
    assert np.array_equal(one.lo_limit[valid], lo_c[valid]) and np.array_equal(one.hi_limit[valid], hi_c[valid])
    assert (one.status[valid] == int(SampleStatus.valid)).all()
    assert (one.status[~valid] != int(SampleStatus.valid)).any(axis=1).all()
    for threads in (2, 3, None):
        assert design.batch_ranges(dims, M, invalid="nan", threads=threads) == one
    assert one.lo.shape == one.lo_limit.shape == one.status.shape == (3000, 3) and one.valid.shape == (3000,)
    assert one.lo.dtype == np.float64 and one.lo_limit.dtype == np.int8 and one.status.dtype == np.uint8
    np.testing.assert_array_equal(one.joint("rear_pitch").lo, one.lo[:, 1])
    assert len(one) == 3000 and np.array_equal(one.dimensions, dims)


def test_a_refused_design_raises_naming_its_row_and_the_reason():
    dims = sweep(20, spread=1e-4)
    dims[17, 4] = -0.01
    with pytest.raises(
        ValueError, match=r"^dimensions\[17\]: rear_pitch: RearPitchGeometry\.ab = -0\.01: must be positive"
    ):
        design.batch_ranges(dims, M)
    masked = design.batch_ranges(dims, M, invalid="nan")
    assert list(np.flatnonzero(~masked.valid)) == [17]
    assert masked.status[17].tolist() == [0, int(SampleStatus.nonpositive_dimension), 0]
    assert math.isnan(masked.lo[17, 1]) and masked.lo_limit[17, 1] == -1
    # The other joints keep their ranges: those of the design with the rear pitch pins made nominal again.
    fixed = dims[17].copy()
    fixed[4:9] = design.pin_dimensions(M)[4:9]
    ranges = built(M, fixed).joint_ranges()
    assert (masked.lo[17, 0], masked.hi[17, 2]) == (ranges.steer.lo, ranges.front_pitch.hi)


def test_bad_arguments():
    dims = sweep(2)
    with pytest.raises(ValueError, match=r"^dimensions: expected shape \(N, 12\)"):
        design.batch_ranges(dims[:, :11], M)
    with pytest.raises(ValueError, match=r"^dimensions: expected shape \(N, 12\)"):
        design.batch_ranges(np.zeros((0, 12)), M)
    bad = dims.copy()
    bad[1, 3] = math.inf
    with pytest.raises(ValueError, match=r"^dimensions\[1, 3\] = inf: must be finite"):
        design.batch_ranges(bad, M, invalid="nan")
    with pytest.raises(TypeError, match=r"^dimensions: expected real numbers"):
        design.batch_ranges(dims.astype(complex), M)
    with pytest.raises(TypeError, match=r"^base: expected a Mechanism, got str"):
        design.batch_ranges(dims, "m")
    with pytest.raises(ValueError, match=r"^invalid = 'skip': must be 'raise' or 'nan'"):
        design.batch_ranges(dims, M, invalid="skip")
    with pytest.raises(ValueError, match="must be an integer from 1 to 1024"):
        design.batch_ranges(dims, M, threads=0)


def test_result_pickles_and_concatenates():
    dims = sweep(10)
    whole = design.batch_ranges(dims, M)
    assert pickle.loads(pickle.dumps(whole)) == whole
    parts = [design.batch_ranges(dims[:4], M), design.batch_ranges(dims[4:], M)]
    assert design.BatchRanges.concatenate(parts) == whole
    assert whole != design.batch_ranges(dims[::-1], M)
    with pytest.raises(ValueError, match="different bases"):
        design.BatchRanges.concatenate([parts[0], design.batch_ranges(dims[4:], Mechanism.reference())])
