"""cylinder_linkage.hpp through Python: CylinderLinkage elementwise over arrays, and its inverse at the dead
centres (docs/errors.md N-3). The linkage against pin rotation, finite differences and the paper's
eqs. (11)-(13), (18)-(22), (25)-(26) is asserted in tests/cpp/test_cylinder_linkage.cpp and the
tests/cpp/test_*_linkage.cpp files; its errors in test_errors_table.py (P-19 to P-25)."""

import asmkin
import numpy as np
import pytest


def test_angle_at_the_dead_centres():
    L = asmkin.CylinderLinkage.from_pins((0.1, 0.02), (-0.05, 0.08))
    assert L.angle(L.max_length()) == pytest.approx(L.max_length_angle(), abs=1e-6)
    assert L.angle(L.min_length()) == pytest.approx(L.min_length_angle(), abs=1e-6)


def test_methods_are_elementwise_over_arrays():
    L = asmkin.CylinderLinkage.from_pins((0.1, 0.02), (-0.05, 0.08))
    lo, hi = L.branch()
    theta = np.linspace(lo + 0.1, hi - 0.1, 12).reshape(3, 4)
    for name in ("length", "length_squared", "moment_arm"):
        out = getattr(L, name)(theta)
        assert out.shape == (3, 4) and out.dtype == np.float64
        np.testing.assert_array_equal(out, [[getattr(L, name)(float(t)) for t in row] for row in theta])
    np.testing.assert_allclose(L.angle(L.length(theta)), theta, atol=1e-10)
    assert isinstance(L.length(0.1), np.float64)
