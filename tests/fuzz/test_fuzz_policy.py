"""Fuzz: policy files (``best.json``).

Invariant: every file either loads into a tree that the independent validator accepts, node
for node, or raises TreeFormatError naming the file; never another exception, never an invalid
tree (or an unknown format version) accepted, never a valid policy rejected.
"""

from __future__ import annotations

import json
import random

import pytest
from hypothesis import given
from hypothesis import strategies as st
from oracles import N_INPUTS, OPERATOR_ARITY, tree_nodes
from strategies import huge_numbers, json_values

from currigen.gp import NAMES, TreeFormatError, load_policy
from reliability import checked, fuzz_settings

QUICK = 200
MARK = "__HOSTILE__"
JSON_DEPTH_LIMIT = 64  # documented in currigen._safe_json: deeper files are refused


def _random_prefix(seed: int, size_hint: int) -> list[list]:
    rng = random.Random(seed)
    prefix, open_slots = [], 1
    while open_slots:
        if len(prefix) < size_hint and rng.random() < 0.6:
            name = rng.choice(list(OPERATOR_ARITY))
            prefix.append([name])
            open_slots += OPERATOR_ARITY[name] - 1
        else:
            leaf = ["const", round(rng.uniform(-5, 5), 3)] if rng.random() < 0.5 else None
            prefix.append(leaf or ["var", rng.randrange(21)])
            open_slots -= 1
    return prefix


@st.composite
def policy_documents(draw) -> str:
    """The text of a policy file: a valid one, damaged in 0-3 ways."""
    prefix = _random_prefix(draw(st.integers(0, 2**32)), draw(st.integers(0, 40)))
    tree = {"format": "currigen-tree/1", "prefix": prefix}
    doc = {"format": "currigen-policy/1", "fitness": 0.5, "tree": tree}
    for _ in range(draw(st.integers(0, 3))):
        kind = draw(
            st.sampled_from(
                ["value", "name", "node", "drop", "add", "opvalue", "format", "tformat", "meta"]
            )
        )
        i = draw(st.integers(0, max(len(prefix) - 1, 0)))
        if not prefix:
            break
        node_ok = isinstance(prefix[i], list) and prefix[i]
        if kind in ("value", "name", "opvalue") and not node_ok:
            continue
        if kind == "value" and len(prefix[i]) == 2:
            prefix[i][1] = draw(
                st.one_of(json_values, st.just(MARK), st.sampled_from([1e308, -0.0, 21, 20.5]))
            )
        elif kind == "name":
            bad_names = st.sampled_from(["ADD", "pow", "", "Const"])
            prefix[i][0] = draw(st.one_of(bad_names, json_values))
        elif kind == "node":
            prefix[i] = draw(json_values)
        elif kind == "drop":
            prefix.pop(i)
        elif kind == "add":
            prefix.insert(i, [draw(st.sampled_from(NAMES))])
        elif kind == "opvalue":
            prefix[i] = [prefix[i][0], 1.0]
        elif kind == "format":
            other = st.sampled_from(["currigen-policy/2", None])
            doc["format"] = draw(st.one_of(other, json_values))
        elif kind == "tformat":
            tree["format"] = draw(st.sampled_from(["currigen-tree/2", "currigen-policy/1", 7]))
        else:
            doc["meta"] = draw(json_values)
    shape = draw(st.sampled_from(["policy"] * 6 + ["bare", "deep", "junk"]))
    if shape == "bare":
        text = json.dumps(tree, allow_nan=True)
    elif shape == "deep":
        depth = draw(st.integers(60, 3000))
        text = '{"tree": ' + "[" * depth + "]" * depth + "}"
    elif shape == "junk":
        text = json.dumps(draw(json_values), allow_nan=True)
    else:
        text = json.dumps(doc, allow_nan=True)
    return text.replace(f'"{MARK}"', draw(huge_numbers))


def _expected_nodes(text: str):
    """What a correct loader must return for this text: the nodes, or None (an error)."""
    try:
        data = json.loads(text, parse_int=lambda s: float(s) if len(s) > 4000 else int(s))
    except (ValueError, RecursionError):
        return None
    if not isinstance(data, dict) or _depth(data) > JSON_DEPTH_LIMIT:
        return None
    version = data.get("format", "currigen-policy/1")
    if version not in ("currigen-policy/1", "currigen-tree/1"):
        return None
    return tree_nodes(data.get("tree", data))


def _depth(value) -> int:
    deepest, stack = 0, [(value, 0)]
    while stack:
        item, level = stack.pop()
        if isinstance(item, dict | list):
            deepest = max(deepest, level + 1)
            children = item.values() if isinstance(item, dict) else item
            stack.extend((child, level + 1) for child in children)
    return deepest


@pytest.fixture(scope="module")
def scratch(tmp_path_factory):
    return tmp_path_factory.mktemp("policies")


@fuzz_settings(QUICK)
@given(st.one_of(policy_documents(), policy_documents(), st.text(max_size=200)))
def test_a_policy_file_loads_exactly_when_the_independent_validator_accepts_it(scratch, text):
    with checked("fuzz.policy"):
        path = scratch / "best.json"
        path.write_text(text, encoding="utf-8")
        expected = _expected_nodes(text)
        try:
            policy = load_policy(path, n_inputs=N_INPUTS)  # navigation's 21 inputs
        except TreeFormatError as exc:
            assert str(path) in str(exc), "the error names the file"
            assert expected is None, f"a valid policy was rejected: {exc}"
        else:
            assert expected is not None, "an invalid policy was accepted"
            tree = policy.tree
            got = [(NAMES[op], val) for op, val in zip(tree.ops, tree.vals, strict=True)]
            assert got == expected
