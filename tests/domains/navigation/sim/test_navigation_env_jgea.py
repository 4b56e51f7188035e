"""The Gymnasium environment under the jgea profile drives as the authors' simulator does."""

from __future__ import annotations

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from jgea_oracle_data import oracle_arenas, parsed_trees

from currigen.domains.navigation.sim import NavigationEnv
from currigen.domains.navigation.sim._jgea import simulate_jgea
from currigen.domains.navigation.sim._jgea_math import java_tanh
from currigen.domains.navigation.sim._jgea_tree import VARIANTS, eval_tree


def _drive(env: NavigationEnv, tree) -> tuple[float, dict]:
    """Runs ``tree`` as the authors' agent does: tanh of its output steers."""
    obs, _ = env.reset(seed=0)
    stack = np.empty(max(tree.size, 1))
    total, truncated, info = 0.0, False, {}
    while not truncated:
        out = eval_tree(tree.ops, tree.vals, 0, tree.size, obs, stack, VARIANTS.index("jan11"))
        obs, reward, terminated, truncated, info = env.step(np.array([java_tanh(out)]))
        assert not terminated
        total += reward
    return total, info


@pytest.mark.parametrize("name", ["emptySW2NE", "twoBarriersSE2NW", "corridorNW2SE"])
def test_a_tree_driven_through_the_env_ends_where_the_jgea_kernel_ends(name):
    arena = oracle_arenas()[name]
    tree = parsed_trees()["r01"]
    episodes = simulate_jgea([tree], arena)
    env = NavigationEnv(arena, profile="jgea")
    total, info = _drive(env, tree)
    assert env._jgea.pose == tuple(episodes.final_pose[0, 0])
    assert info["distance"] == episodes.final_d[0, 0]
    assert total == pytest.approx(-episodes.fitness[0, 0], abs=1e-12)


def test_the_first_step_does_not_move_and_the_first_inputs_are_all_zeros():
    env = NavigationEnv(oracle_arenas()["emptySW2NE"], profile="jgea")
    obs, _ = env.reset(seed=0)
    assert obs.shape == (21,) and not obs.any()
    start = env._jgea.pose
    env.step(np.array([0.0]))
    assert env._jgea.pose == start


def test_the_jgea_env_passes_the_gymnasium_env_checker():
    check_env(NavigationEnv(oracle_arenas()["uS2N"], profile="jgea"), skip_render_check=True)


def test_an_unknown_profile_is_refused_with_the_known_ones():
    with pytest.raises(ValueError, match="paper, jgea, jgea-jan29"):
        NavigationEnv(profile="java")
