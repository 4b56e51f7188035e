"""Contract tests over every built-in arena set, and resolving arena specs."""

import re

import pytest

from currigen.domains.navigation.arena import (
    UnknownArenaSetError,
    builtin_names,
    builtin_path,
    load_arenas,
    load_builtin,
    resolve_arenas,
)


@pytest.mark.parametrize("name", builtin_names())
def test_every_builtin_set_loads_valid_arenas_whose_repeated_names_are_the_same_arena(name):
    arenas = load_builtin(name)
    assert arenas, name
    # Only the authors' curriculum repeats an arena (mazeS2N at stages 3 and 6).
    assert len({a.name for a in arenas}) == len(set(arenas))
    # Every built-in arena is named in its file, none gets an automatic "<set>_<k>" name.
    assert not [a.name for a in arenas if re.fullmatch(rf"{name}_\d\d", a.name)]


@pytest.mark.parametrize("name", builtin_names())
def test_builtin_path_is_the_packaged_file_with_the_same_arenas(name):
    path = builtin_path(name)
    assert path.name == f"{name}.txt" and path.is_file()
    assert load_arenas(path) == load_builtin(name)


@pytest.mark.parametrize("name", builtin_names())
def test_builtin_sets_vary_start_and_target(name):
    arenas = load_builtin(name)
    assert len({tuple(a.start) for a in arenas}) > 1
    assert len({tuple(a.target) for a in arenas}) > 1


def test_builtin_names_are_ours_then_the_authors():
    assert builtin_names() == [
        "expert",
        "classic",
        "test",
        "test-wide",
        "jgea-train",
        "jgea-test",
        "jgea-test-alt",
    ]


def test_expert_set_is_eight_arenas_from_open_field_to_maze():
    names = [a.name for a in load_builtin("expert")]
    assert len(names) == 8
    assert names[0] == "open_field" and names[-1] == "maze"
    walls = [int(a.wall_mask.sum()) for a in load_builtin("expert")]
    assert walls[0] == 0 and walls[-1] > walls[1]


def test_test_set_has_at_least_six_arenas_never_used_for_training():
    test = load_builtin("test")
    assert len(test) >= 6
    training = {a.grid for name in ("expert", "classic") for a in load_builtin(name)}
    assert not training & {a.grid for a in test}


def test_classic_set_contains_the_deceptive_classics():
    names = {a.name for a in load_builtin("classic")}
    assert {"barrier", "u_trap", "deceptive_maze", "snake"} <= names


def test_unknown_builtin_name_lists_the_valid_ones():
    with pytest.raises(UnknownArenaSetError) as info:
        load_builtin("hard")
    assert (
        str(info.value) == "unknown built-in arena set 'hard'; choose one of expert, classic, "
        "test, test-wide, jgea-train, jgea-test, jgea-test-alt"
    )
    assert isinstance(info.value, KeyError) and isinstance(info.value, ValueError)


def test_resolve_accepts_builtin_prefix_and_file_paths(tmp_path):
    assert resolve_arenas("builtin:classic") == load_builtin("classic")
    assert resolve_arenas(str(builtin_path("test"))) == load_builtin("test")


def test_resolve_missing_file_says_what_was_tried_and_how_to_name_a_builtin(tmp_path):
    missing = tmp_path / "nope.txt"
    with pytest.raises(FileNotFoundError) as info:
        resolve_arenas(str(missing))
    assert str(missing) in str(info.value) and "builtin:NAME" in str(info.value)


def test_resolve_bare_builtin_name_suggests_the_prefix(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(FileNotFoundError, match="did you mean builtin:expert"):
        resolve_arenas("expert")
