"""How far apart are v2 and the references? Median differences with confidence intervals.

The issue's bar asks for significance (v2 below Expert and Random, Holm p < 0.05). This script
answers the question one asks before choosing a bar: how large is the difference, and how sure
are we of it? For each measure it prints v2's median minus the reference's (negative: v2
better) with a 95% bootstrap interval (``scipy.stats.bootstrap``, BCa, seeds resampled within
each method), and the smallest non-inferiority margin the data support: the interval's upper
end, i.e. "v2 is worse than the reference by at most this much".

Two sources, kept apart:

- the lab rows (our own validation sets, 16 seeds each, sessions 7-9; what every tuning
  decision read);
- the final stage of the teachers campaigns on ``builtin:test`` (10 repetitions). This is a
  measurement of the shipped teacher, taken after it was fixed; nothing here tunes anything.

    python shift.py        (from this folder, in the checkout's venv)
"""

import csv
import sys
from pathlib import Path

import numpy as np
from scipy.stats import bootstrap

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "tuning" / "session8"))
from table import rows  # noqa: E402  (the eighth session's reader of the lab rows)

LAB_FOLDERS = tuple(HERE / "tuning" / f"session{k}" for k in (7, 8, 9))
LAB_TAGS = {"v2": "v2chk_10k", "expert": "expert7_10k", "random": "random7_10k"}
CAMPAIGNS = {"8 x 10,000": HERE / "budget-10k", "8 x 2,000": HERE / "budget-2k"}
CAMPAIGN_TAGS = {"v2": "procedural", "expert": "expert", "random": "random"}
MEASURES_ON_TEST = (("f(s*; C_test)", "f_test"), ("archive-best on test", "archive_best_test"))


def median_shift(a, b):
    return np.median(a) - np.median(b)


def interval(v2, ref) -> tuple[float, float]:
    res = bootstrap(
        (v2, ref),
        median_shift,
        n_resamples=9999,
        method="BCa",
        random_state=np.random.default_rng(2026_12_22),
    )
    return res.confidence_interval.low, res.confidence_interval.high


def print_rows(title: str, values: dict[str, dict[str, np.ndarray]]) -> None:
    print(f"\n{title}\n")
    print(
        "| measure | against | n (v2, it) | v2 median | its median | shift (v2 - it) | 95% CI "
        "| v2 worse by at most |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for measure, by_tag in values.items():
        v2 = by_tag["v2"]
        for ref in ("expert", "random"):
            it = by_tag[ref]
            lo, hi = interval(v2, it)
            print(
                f"| {measure} | {ref} | {len(v2)}, {len(it)} | {np.median(v2):.3f} | "
                f"{np.median(it):.3f} | {median_shift(v2, it):+.3f} | {lo:+.3f} to {hi:+.3f} "
                f"| {max(hi, 0.0):.3f} |"
            )


def lab_values() -> dict:
    lab = rows("results.jsonl", LAB_FOLDERS)
    f2 = rows("rescore_lab_foreign2.jsonl", LAB_FOLDERS)
    measures = {
        "f(s*) lab": (lab, "f_lab"),
        "archive-best lab": (lab, "arch_best"),
        "f(s*) foreign2": (f2, "f_star"),
        "archive-best foreign2": (f2, "arch_best"),
    }
    return {
        name: {
            k: np.array([src[t][s][key] for s in range(1, 17) if s in src[t]])
            for k, t in LAB_TAGS.items()
        }
        for name, (src, key) in measures.items()
    }


def campaign_values(folder: Path) -> dict:
    with (folder / "results.csv").open() as f:
        final = [r for r in csv.DictReader(f) if (r["stage"], r["variant"]) == ("8", "progressive")]
    return {
        name: {
            k: np.array([float(r[key]) for r in final if r["method"] == m])
            for k, m in CAMPAIGN_TAGS.items()
        }
        for name, key in MEASURES_ON_TEST
    }


if __name__ == "__main__":
    print_rows("Lab sets (validation only), 8 x 10,000, seeds 1-16", lab_values())
    for label, folder in CAMPAIGNS.items():
        print_rows(f"builtin:test, teachers campaign {label}, final stage", campaign_values(folder))
