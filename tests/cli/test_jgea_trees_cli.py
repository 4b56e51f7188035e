"""`policy show` and `evaluate` take trees in JGEA's syntax, and print any policy in it."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from currigen.cli.main import cli
from currigen.gp import ADD, CONST, MUL, TANH, VAR, Tree, save_policy
from currigen.gp._jgea_syntax import parse_jgea_tree

# tanh(x2 * 2 + x6), as currigen's prefix arrays.
TREE = Tree(
    np.array([ADD, MUL, VAR, CONST, TANH, VAR], dtype=np.int8),
    np.array([0, 0, 2, 2.0, 0, 6], dtype=np.float64),
)
TEXT = "+(*(x2;2.0);tanh(x6))"


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def test_policy_show_prints_any_policy_in_jgea_syntax(tmp_path):
    path = tmp_path / "best.json"
    save_policy(path, TREE, source="test")
    result = run("policy", "show", path, "--jgea")
    assert result.exit_code == 0, result.output
    assert result.stdout.strip() == TEXT
    assert parse_jgea_tree(result.stdout.strip()) == TREE


def test_policy_show_reads_a_tree_string_and_names_the_jgea_inputs():
    result = run("policy", "show", "--tree", TEXT)
    assert result.exit_code == 0, result.output
    assert TEXT in result.stdout and "jgea profile" in result.stdout
    assert "x0       [-1, 1]   target distance" in result.stdout


def test_a_txt_file_holding_one_tree_is_read_like_the_string(tmp_path):
    path = tmp_path / "tree.txt"
    path.write_text(f"# from the authors' archive\n{TEXT}\n")
    result = run("policy", "show", "--tree", path, "--jgea")
    assert result.exit_code == 0, result.output
    assert result.stdout.strip() == TEXT


def test_a_jgea_policy_file_is_not_run_under_another_profile(tmp_path):
    path = tmp_path / "best.json"
    save_policy(path, TREE, profile="jgea", source="test")
    result = run("evaluate", path, "--arenas", "builtin:expert", "--profile", "paper")
    assert result.exit_code == 2
    assert "evolved under the 'jgea' profile" in result.stderr


def test_bad_tree_input_is_a_one_line_error_with_exit_code_2(tmp_path):
    for args in (
        ["policy", "show", "--tree", "+(x0;"],
        ["policy", "show"],
        ["policy", "show", "--tree", tmp_path / "missing.txt"],
        ["evaluate", "--tree", "nope(x0)", "--arenas", "builtin:expert"],
    ):
        result = run(*args)
        assert result.exit_code == 2, (args, result.output)
        assert "Traceback" not in result.output
        assert len([ln for ln in result.stderr.splitlines() if ln.strip()]) == 1, result.stderr


# The authors' simulator's numbers for two trees on their test arenas (testProgressive), from
# tests/data/oracle/golden-jan11.jsonl.gz (runs that crosscheck.json marks stable):
# name: (fitness, final_d, mean_d, dx, dy).
GOLDEN = {
    "*(-5.0;x1)": {
        "emptyNE2SW": (
            0.07040005163408682,
            0.06484662012113047,
            0.12038093525069395,
            0.0648367501743688,
            -0.0011313566903027317,
        ),
        "smallBarrierS2N": (
            0.17853463911254472,
            0.17616806300551566,
            0.19983382407580638,
            0.00022388326256950197,
            0.17616792074438545,
        ),
        "asymuNW2SE": (
            0.2828366276015383,
            0.27248647215786553,
            0.3759880265945934,
            -0.12147655113161171,
            -0.17081479611537664,
        ),
        "twoBarriersSE2NW": (
            0.6895194921499361,
            0.6879761756530267,
            0.7034093406221209,
            0.4041314148514743,
            0.3416776392377686,
        ),
        "yMazeN2S": (
            0.5365292654291354,
            0.535917312702923,
            0.5420368399650464,
            -0.011142334191287073,
            -0.535801469243499,
        ),
        "easyMazeSW2NE": (
            0.36747322322242476,
            0.3635953164979423,
            0.40237438374276663,
            0.2617509246019645,
            -0.2523648304523741,
        ),
    },
    "-(max(x1;1.5874839078289487);tanh(+(x8;min(-4.7734362980761125;0.2180931717079062))))": {
        "emptyNE2SW": (
            0.990348157272729,
            0.9903650337735259,
            0.9901962687655559,
            0.7003363466322623,
            -0.7002513132490455,
        ),
        "smallBarrierS2N": (
            0.6692514003930251,
            0.6692504464737108,
            0.6692599856668532,
            -0.016378120533752982,
            0.6690500110403131,
        ),
        "asymuNW2SE": (
            1.3601884381448788,
            1.3601770844054992,
            1.360290621799293,
            -0.6151925429569887,
            -0.8463220634343063,
        ),
        "twoBarriersSE2NW": (
            1.0630722985880166,
            1.0630887816900714,
            1.0629239506695227,
            0.6156163437825862,
            0.5382833067320479,
        ),
        "yMazeN2S": (
            0.7699362926215484,
            0.7699370668074039,
            0.7699293249488478,
            -0.03310030672002545,
            -0.7692252313458192,
        ),
        "easyMazeSW2NE": (
            0.990348157272729,
            0.9903650337735259,
            0.9901962687655559,
            0.7003363466322623,
            -0.7002513132490455,
        ),
    },
}


@pytest.mark.parametrize("tree", list(GOLDEN))
def test_evaluate_of_a_jgea_tree_on_the_authors_test_arenas_gives_their_numbers(tree):
    args = ["evaluate", "--profile", "jgea", "--tree", tree, "--arenas", "builtin:jgea-test"]
    result = run(*args, "--json")
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["profile"] == "jgea"
    assert [r["name"] for r in report["arenas"]] == list(GOLDEN[tree])
    for row in report["arenas"]:
        got = [row[k] for k in ("fitness", "final_d", "mean_d", "dx", "dy")]
        assert got == pytest.approx(GOLDEN[tree][row["name"]], abs=1e-9), row["name"]
