"""SimConfig rejects the values the kernels cannot divide by, with a message naming the fix."""

import math

import pytest

from currigen.domains.navigation import NavigationOptions
from currigen.domains.navigation.sim import SimConfig


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("radius", 0.0),
        ("radius", -0.02),
        ("radius", math.nan),
        ("sensor_range", 0),
        ("sensor_range", math.inf),
        ("sensor_range", "wide"),
        ("v_max", -0.01),
        ("v_max", math.inf),
    ],
)
def test_a_value_the_kernel_cannot_use_is_refused_by_name(name, value):
    with pytest.raises(ValueError, match=rf"sim option {name} must be a finite number") as err:
        SimConfig(**{name: value})
    assert f"the default is {getattr(SimConfig(), name)!r}" in str(err.value)


def test_a_robot_that_cannot_move_is_allowed():
    assert SimConfig(v_max=0.0).v_max == 0.0


def test_a_run_config_gets_the_same_message():
    with pytest.raises(ValueError, match="sim option sensor_range must be a finite number > 0"):
        NavigationOptions.from_mapping({"sim": {"sensor_range": 0.0}})
