"""Shared fixtures and the hypothesis profiles of the asmkin Python tests.

Profiles: "ci" (loaded when the environment variable CI is set) runs 1000 examples per property test;
with the property tests of this suite that is well over 10^4 examples in total. "default" runs 60
examples per property test, for a quick local run. ASMKIN_HYPOTHESIS_PROFILE overrides the choice.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

sys.path.insert(0, str(Path(__file__).resolve().parent))

import oracles  # noqa: E402

settings.register_profile(
    "ci",
    max_examples=1000,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("default", max_examples=60, deadline=None)
settings.load_profile(os.environ.get("ASMKIN_HYPOTHESIS_PROFILE") or ("ci" if os.environ.get("CI") else "default"))


@pytest.fixture(scope="session")
def mech():
    """A valid locally built Mechanism (see oracles.py), independent of the reference design."""
    return oracles.local_mechanism()


@pytest.fixture(scope="session")
def reference():
    """Mechanism.reference(); the tests using it fail (not skip) if the reference design is invalid."""
    import asmkin

    return asmkin.Mechanism.reference()
