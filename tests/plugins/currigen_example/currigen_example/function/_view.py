"""What people read about a run of the function domain: its words, its rule, its formula."""

from pathlib import Path

from currigen.curriculum import SolutionView, SolvedRule
from currigen.gp import load_policy, to_infix, wrap_formula
from currigen_example.function._domain import Curve
from currigen_example.function._problem import SOLVED_BELOW

PANEL = 160  # pixels: draw_curves' side of one panel


class FunctionView:
    case_noun = "target curve"
    quality_label = "gap"
    quality_heading = "mean gap"
    fitness_legend = "f = root-mean-square gap to the curve; quality: the mean gap (y units)"

    def solved_rule(self) -> SolvedRule:
        return SolvedRule(
            word="matched",
            sentence=f"A curve counts as matched when the formula stays within {SOLVED_BELOW:g} "
            "of it at every point; f is the root-mean-square gap, lower is better.",
        )

    def solution_view(self, policy: Path, *, width: int) -> SolutionView:
        tree = load_policy(policy, n_inputs=1).tree
        return SolutionView(lines=tuple(wrap_formula(f"y = {to_infix(tree, ('x',))}", width)))

    def case_html(self, text: str) -> str | None:
        return None  # the coefficients, as written

    def picture_size(self, picture, n_cases: int, *, max_side_px=None):
        return PANEL * n_cases, PANEL  # one panel per case (draw_curves), in either picture

    def typical_cases(self, n: int) -> list[Curve]:
        shapes = [(0.5,), (0.0, 1.0), (0.5, -1.0, 1.0), (0.0, 1.0, 0.0, -1.0)]
        return [Curve(f"c{i}", shapes[i % len(shapes)]) for i in range(n)]
