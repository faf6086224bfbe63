"""Shared test settings.

Property tests run a bounded number of examples by default (CI); set
``APXFORM_HYPOTHESIS_EXAMPLES`` to run more, e.g. ``APXFORM_HYPOTHESIS_EXAMPLES=2000``.
"""

from __future__ import annotations

import os

from hypothesis import HealthCheck, settings

EXAMPLES = int(os.environ.get("APXFORM_HYPOTHESIS_EXAMPLES", "60"))

settings.register_profile(
    "apxform",
    max_examples=EXAMPLES,
    deadline=None,
    derandomize=os.environ.get("APXFORM_HYPOTHESIS_RANDOM") is None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
settings.load_profile("apxform")
