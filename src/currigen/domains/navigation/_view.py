"""What people are told about a navigation run: d(T), "reached", f, and the policy's formula.

Every sentence is built from the run's own settings (:class:`NavigationOptions`), so a run with
another ``final_weight``, ``reach_threshold`` or ``steps`` reads its own numbers.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from currigen.curriculum import GlossaryEntry, Picture, SolutionView, SolvedRule
from currigen.domains.navigation._profile import DEFAULT_PROFILE

#: SymPy time for the formula of a report, seconds (the exact tier is shown if it runs out).
FORMULA_SECONDS = 5.0


class NavigationView:
    """The navigation plug-in's :class:`currigen.curriculum.DomainView`.

    Args:
        options: The run's navigation settings (``NavigationOptions``).
    """

    case_noun = "arena"

    def __init__(self, options: Any) -> None:
        self.sim = options.sim
        self.profile = options.profile
        steps, weight = self.sim.steps, self.sim.final_weight
        self.quality_label = f"d({steps})"
        self.quality_heading = f"mean d({steps})"
        self.fitness_legend = (
            f"f = {weight:g} d({steps}) + {1 - weight:g} mean distance; d({steps}): final "
            "distance to the target (m)"
        )

    def one_time_setup_s(self) -> float | None:
        """About how long the first stage of a first run spends compiling the simulator's
        kernels (numba), or None when they are in the cache already."""
        from currigen.domains.navigation.sim._jit_cache import pending_compilation_s

        return pending_compilation_s("paper" if self.profile == DEFAULT_PROFILE else "jgea")

    def solved_rule(self) -> SolvedRule:
        reach, weight, steps = self.sim.reach_threshold, self.sim.final_weight, self.sim.steps
        return SolvedRule(
            word="reached",
            sentence=(
                f"An arena counts as reached when the robot ends within {reach:g} m "
                f"of the target: d(T) < {reach:g} m after T = {steps} steps "
                "(currigen.domains.navigation.sim.REACH_THRESHOLD). f = "
                f"{weight:g} d(T) + {1 - weight:g} mean_t d(t), in metres; lower is "
                "better, 0 is on the target from the first step."
            ),
            threshold=reach,
            short=f"reached: d(T) < {reach:g} m",
        )

    def solution_view(self, policy: Path, *, width: int) -> SolutionView:
        """s* as the simplest exact formula on the inputs the robot can sense, with the
        conventions of its operators and the glossary of the inputs it reads."""
        from currigen.domains.navigation._inputs import (
            CONVENTIONS,
            NAVIGATION_INPUTS,
            SCALES,
            input_glossary,
        )
        from currigen.gp import N_INPUTS, load_policy, readable_formula, wrap_formula
        from currigen.gp._formula import DOMAIN_TEXT

        tree = load_policy(policy, n_inputs=N_INPUTS).tree  # TreeFormatError is a ValueError
        if self.profile != DEFAULT_PROFILE:
            return jgea_solution_view(tree, self.profile, width=width)
        formula = readable_formula(
            tree,
            time_limit=FORMULA_SECONDS,
            inputs="in-range",
            inline_ternary=True,
            space=NAVIGATION_INPUTS,
        )
        by = "SymPy" if formula.method == "sympy" else "exact rewriting"
        about = (
            f"{formula.nodes} nodes (the tree has {formula.tree_nodes}), by {by}; it equals the "
            f"tree {DOMAIN_TEXT[formula.inputs]}, which is every input the robot can sense. "
            "`currigen policy show RUN --inputs in-range` prints this form; its default, "
            "--inputs finite, also keeps the branches for inputs the robot never senses, so it "
            "can be longer."
        )
        if formula.note:
            about += f" ({formula.note}.)"
        used = formula.inputs_used
        glossary = tuple(
            GlossaryEntry(i.name, i.range_text, i.meaning) for i in input_glossary(used)
        )
        title = (
            f"The {len(used)} of 21 inputs this formula reads:"
            if used
            else "The formula reads no input: the policy always does the same."
        )
        return SolutionView(
            lines=tuple(wrap_formula(f"a' = {formula.text}", width=width, indent=6)),
            latex=formula.latex,
            lhs="a'",
            about=about,
            conventions=tuple(CONVENTIONS),
            glossary_title=title,
            glossary=glossary if used else (),
            notes=tuple(SCALES) if used else (),
        )

    def case_html(self, text: str) -> str | None:
        """The grid as a table of cells, marked like the arena plots (start and target with the
        symbols and colours of :data:`~currigen.domains.navigation.arena._render.SYMBOLS`,
        walls as dark cells), with a legend; None when the text is not a grid of s/t/w/e."""
        from html import escape

        from currigen.domains.navigation.arena._render import SYMBOLS

        rows = text.split("|")
        if not rows or any(len(r) != len(rows[0]) or set(r) - set("stwe") for r in rows):
            return None
        start, target = SYMBOLS["start"], SYMBOLS["target"]
        marks = {
            "s": f'<td class="s" style="color:{start.color}">&#9679;</td>',
            "t": f'<td class="t" style="color:{target.color}">&#9733;</td>',
            "w": '<td class="w"></td>',
            "e": '<td class="e"></td>',
        }
        body = "".join("<tr>" + "".join(marks[c] for c in r) + "</tr>" for r in rows)
        legend = (
            '<div class="grid-legend">'
            f'<span style="color:{start.color}">&#9679;</span> {escape(start.label)} '
            f'<span style="color:{target.color}">&#9733;</span> {escape(target.label)} '
            '<span class="wall-cell"></span> wall cell</div>'
        )
        table = f'<table class="grid" title="{escape(text)}">{body}</table>'
        return f'<div class="grid-box">{table}{legend}</div>'

    def picture_size(
        self, picture: Picture, n_cases: int, *, max_side_px: int | None
    ) -> tuple[int, int] | None:
        if picture == "progression":
            from currigen.domains.navigation import _plots

            width = _plots._WIDTH_IN
            if max_side_px is not None:
                width = min(width, max_side_px / 100)
            return int(width * 100), int(width * _plots._HEIGHT_IN / _plots._WIDTH_IN * 100)
        from currigen.domains.navigation.arena import sheet_size_px

        return sheet_size_px(n_cases, max_side_px=max_side_px)

    def typical_cases(self, n: int) -> list[Any]:
        """The expert arenas, again from the first when ``n`` is larger (never test arenas)."""
        from currigen.domains.navigation.arena import load_builtin

        expert = load_builtin("expert")
        return [expert[i % len(expert)] for i in range(n)]


def jgea_solution_view(tree: Any, profile: str, *, width: int) -> SolutionView:
    """A policy of a jgea profile in JGEA's syntax, with that profile's inputs and operators.

    No formula is simplified: the paper profile's simplifier folds constants with the paper's
    protected operators and names the paper's inputs, which are not these.
    """
    import textwrap

    from currigen.domains.navigation._profile import (
        JGEA_CONVENTIONS,
        JGEA_INPUTS,
        JGEA_STEERING,
        profile_named,
    )
    from currigen.gp._jgea_syntax import to_jgea_string

    operators = profile_named(profile).operators or "jan11"
    text = to_jgea_string(tree)
    return SolutionView(
        lines=tuple(textwrap.wrap(f"y = {text}", width=width, subsequent_indent="    ")),
        lhs="y",
        about=(
            f"The tree as evolved ({tree.size} nodes, height {tree.height}), in JGEA's "
            f"syntax: the {profile} profile runs it as the authors' code does."
        ),
        conventions=(JGEA_CONVENTIONS[operators], JGEA_STEERING),
        glossary_title="The 21 inputs, in JGEA's order:",
        glossary=tuple(GlossaryEntry(n, r, m) for n, r, m in JGEA_INPUTS),
    )
