"""Fixtures that run the shared hand cases over every simulation implementation.

To check another implementation against the same hand cases, add it to the registries below.
An episode implementation is any callable with the signature of
``currigen.domains.navigation.sim._reference.reference_episode``::

    impl(ops, vals, segments, start, target, *, steps, record_inputs=False) -> record

where ``record`` has the attributes of ``ReferenceEpisode`` (``poses``, ``distances``,
``final_distance``, ``mean_distance``, ``min_distance``, ``collisions``, ``reached``,
``fitness`` and, when ``record_inputs`` is true, the ``(steps, 21)`` ``inputs``). Cases use
the default ``radius``, ``v_max`` and ``sensor_range``.

A sensor implementation maps ``(pose (3,), segments (n, 4), target (2,))`` to the 7 raw
readings, and a tree implementation maps ``(ops, vals, inputs (21,))`` to a float.
"""

from __future__ import annotations

import pytest

from currigen.domains.navigation.sim._reference import (
    observe,
    reference_episode,
    reference_tree_value,
)
from currigen.domains.navigation.sim._single import kernel_episode, kernel_tree_value

EPISODE_IMPLS = {"reference": reference_episode, "numba": kernel_episode}
SENSOR_IMPLS = {"reference": observe}
TREE_IMPLS = {"reference": reference_tree_value, "numba": kernel_tree_value}


@pytest.fixture(params=sorted(EPISODE_IMPLS))
def episode_impl(request):
    """An episode function (see the module docstring), one per registered implementation."""
    return EPISODE_IMPLS[request.param]


@pytest.fixture(params=sorted(SENSOR_IMPLS))
def sensor_impl(request):
    """A function ``(pose, segments, target) -> (7,)`` raw readings."""
    return SENSOR_IMPLS[request.param]


@pytest.fixture(params=sorted(TREE_IMPLS))
def tree_impl(request):
    """A function ``(ops, vals, inputs) -> float`` evaluating a prefix tree."""
    return TREE_IMPLS[request.param]
