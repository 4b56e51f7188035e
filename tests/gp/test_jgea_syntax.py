"""JGEA's tree syntax: reading and writing ``Tree.toString()`` strings."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from currigen.gp import (
    ADD,
    CONST,
    DIV,
    IF,
    LOG,
    VAR,
    Tree,
    TreeFormatError,
    parse_jgea_tree,
    ramped_half_and_half,
    to_jgea_string,
)
from currigen.gp._jgea_syntax import java_plain_double

_TREES = Path(__file__).resolve().parents[1] / "data" / "oracle" / "trees.txt"


def _oracle_lines() -> list[list[str]]:
    lines = _TREES.read_text(encoding="utf-8").splitlines()
    return [line.split("\t") for line in lines if line.strip() and not line.startswith("#")]


def test_every_oracle_tree_reads_and_prints_back_to_the_same_text():
    rows = _oracle_lines()
    assert len(rows) == 54
    for tid, _kind, height, size, text in rows:
        tree = parse_jgea_tree(text)
        assert to_jgea_string(tree) == text, tid
        assert (tree.size, tree.height) == (int(size), int(height)), tid


def test_a_tree_reads_into_currigens_prefix_program():
    tree = parse_jgea_tree("+(x3;p÷(plog(i21);ternary(-0.5;x0;2.0)))")
    assert tree.ops.tolist() == [ADD, VAR, DIV, LOG, VAR, IF, CONST, VAR, CONST]
    assert tree.vals.tolist() == [0, 3, 0, 0, 20, 0, -0.5, 0, 2.0]


def test_jgeas_own_input_names_print_as_i01_to_i21():
    tree = parse_jgea_tree("-(x0;x20)")
    assert to_jgea_string(tree, inputs="i") == "-(i01;i21)"
    assert parse_jgea_tree(to_jgea_string(tree, inputs="i")) == tree


def test_whitespace_and_exponents_are_read():
    assert parse_jgea_tree(" *( 1.5E2 ; x1 ) ") == parse_jgea_tree("*(150.0;x1)")


def test_any_built_tree_prints_and_reads_back_equal():
    trees = ramped_half_and_half(np.random.default_rng(7), 40)
    for tree in trees:
        assert parse_jgea_tree(to_jgea_string(tree)) == tree


@pytest.mark.parametrize(
    ("value", "text"),
    [
        (2.107396275716601, "2.107396275716601"),
        (-0.0, "-0.0"),
        (1e9, "1000000000.0"),
        (0.00012, "0.00012"),
        (1e200, "1" + "0" * 200 + ".0"),
    ],
)
def test_constants_print_in_plain_decimal_that_reads_back_exactly(value, text):
    assert java_plain_double(value) == text
    assert float(text) == value


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "empty"),
        ("+(x0;x1", "the text ends inside an operator"),
        ("+(x0)", "expected ';'"),
        ("tanh(x0;x1)", "after the operator's last operand"),
        ("x21", "unknown input 'x21'"),
        ("i00", "unknown input 'i00'"),
        ("log(x0)", "'log' is not one of the 11"),
        ("÷(x0;x1)", "expected an operator"),
        ("*(1e999;x0)", "not a finite double"),
        ("x0 x1", "text after the end"),
    ],
)
def test_bad_tree_text_gets_an_error_that_names_the_problem(text, message):
    with pytest.raises(TreeFormatError, match=re.escape(message)):
        parse_jgea_tree(text)


def test_printing_rejects_an_unknown_input_style():
    with pytest.raises(ValueError, match="inputs must be one of"):
        to_jgea_string(Tree(np.array([CONST], np.int8), np.array([1.0])), inputs="y")
