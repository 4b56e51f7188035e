"""Fixtures for the loop tests: the toy number domain and a small run configuration."""

from __future__ import annotations

import pytest
from toy_number_domain import number_plugin

from currigen.curriculum import RunConfig


@pytest.fixture
def plugin():
    return number_plugin()


@pytest.fixture
def small_config():
    return RunConfig(teacher="scripted", domain="number", stages=3, evaluations=40, seed=3)
