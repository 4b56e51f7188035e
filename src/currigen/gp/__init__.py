"""Genetic-programming trees as flat prefix opcode arrays.

A :class:`Tree` is two arrays in prefix order (DEAP's encoding, as integer opcodes): a subtree
is a slice, evaluated without Python objects: :func:`tree_values` on many points at once for
any number of inputs, and a domain's own stack machine (navigation's numba kernel) in its
simulator. This package builds trees (full, grow, ramped half-and-half), mutates them (subtree
and Gaussian constant mutation), simplifies them exactly before simulation, and prints them as
readable, exact formulas (:func:`readable_formula`: text, LaTeX, SymPy; :func:`to_python`: a
standalone function), naming the inputs as the domain's :class:`InputSpace` says, and reads and
writes JGEA's ``Tree.toString()`` syntax (:func:`parse_jgea_tree`, :func:`to_jgea_string`).
Generated text is never evaluated.
"""

from currigen.gp._builders import (
    TreeShape,
    concatenate_programs,
    full_tree,
    grow_tree,
    ramped_half_and_half,
)
from currigen.gp._formula import (
    DEFAULT_TIME_LIMIT,
    Formula,
    FormulaError,
    readable_formula,
    simplified_formula,
    to_infix,
    to_latex,
    to_python,
    to_sympy,
)
from currigen.gp._genotype import TreeGenotype
from currigen.gp._input_space import InputSpace, neutral_inputs
from currigen.gp._intervals import INPUT_DOMAINS
from currigen.gp._jgea_syntax import parse_jgea_tree, to_jgea_string
from currigen.gp._jgea_variation import JgeaTreeGenotype
from currigen.gp._mutation import (
    MutationConfig,
    constant_mutation,
    mutate,
    mutate_all,
    subtree_mutation,
)
from currigen.gp._opcodes import (
    ADD,
    ARITY,
    CONST,
    DIV,
    GT,
    IF,
    LOG,
    LT,
    MAX,
    MIN,
    MUL,
    N_INPUTS,
    NAMES,
    SUB,
    TANH,
    VAR,
)
from currigen.gp._policy_file import POLICY_FORMAT, PolicyFile, load_policy, save_policy
from currigen.gp._scalar import apply_op
from currigen.gp._simplify import simplify_for_display, simplify_program
from currigen.gp._structure import node_depths, subtree_end, tree_height
from currigen.gp._tree import Tree, TreeFormatError, check_inputs, subtree
from currigen.gp._vector import tree_values
from currigen.gp._wrap import wrap_formula

__all__ = [
    "concatenate_programs",
    "ADD",
    "ARITY",
    "CONST",
    "DIV",
    "GT",
    "IF",
    "LOG",
    "LT",
    "MAX",
    "MIN",
    "MUL",
    "N_INPUTS",
    "NAMES",
    "SUB",
    "TANH",
    "VAR",
    "DEFAULT_TIME_LIMIT",
    "INPUT_DOMAINS",
    "Formula",
    "FormulaError",
    "InputSpace",
    "MutationConfig",
    "POLICY_FORMAT",
    "PolicyFile",
    "JgeaTreeGenotype",
    "Tree",
    "TreeFormatError",
    "TreeGenotype",
    "TreeShape",
    "apply_op",
    "check_inputs",
    "constant_mutation",
    "full_tree",
    "grow_tree",
    "load_policy",
    "mutate",
    "mutate_all",
    "neutral_inputs",
    "node_depths",
    "parse_jgea_tree",
    "save_policy",
    "to_jgea_string",
    "ramped_half_and_half",
    "readable_formula",
    "simplified_formula",
    "simplify_for_display",
    "simplify_program",
    "subtree",
    "subtree_end",
    "subtree_mutation",
    "to_infix",
    "to_latex",
    "to_python",
    "to_sympy",
    "tree_height",
    "tree_values",
    "wrap_formula",
]
