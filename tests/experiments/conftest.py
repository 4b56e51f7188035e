"""Fixtures: a synthetic campaign in the documented run-directory format, run once."""

from __future__ import annotations

from pathlib import Path

import pytest
from experiments_helpers import make_campaign, run_synthetic


@pytest.fixture(scope="session")
def analysed_campaign(tmp_path_factory) -> Path:
    """Three methods x 4 reps x 3 stages with batch, run and analysed once per session."""
    out = tmp_path_factory.mktemp("campaign")
    run_synthetic(make_campaign(methods=("expert", "procedural", "random"), reps=4), out)
    return out
