"""How big is v2's edge over expert and random on our own sets? Sixteen seeds each at 8 x 10,000.

Reads the lab rows of the seventh to ninth sessions (``results.jsonl`` and
``rescore_lab_foreign2.jsonl`` in ``../session7``, ``../session8`` and this folder; the ninth
session added seeds 9-16 of expert and random, see ``queue.sh``; ``builtin:test`` is read by
none) and prints, for each measure,
v2's median against each reference's, the two-sided Mann-Whitney p, Holm over the two
references, and A12 (below 0.5: v2 better). Then it estimates, by resampling the observed seeds
with replacement, how often a 10-repetition campaign would pass the issue's bar on that measure
(v2 below both, Holm p < 0.05), and how many repetitions would make it pass 80% of the time.

    python effect.py [SEEDS]      (default 1-16; run from this folder)
"""

import sys
from pathlib import Path

import numpy as np
from scipy.stats import mannwhitneyu

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "session8"))
from table import rows  # noqa: E402  (the eighth session's reader of the lab rows)

from currigen.experiments import holm  # noqa: E402
from currigen.experiments import vargha_delaney_a12 as a12  # noqa: E402

FOLDERS = (HERE.parent / "session7", HERE.parent / "session8", HERE)
V2, REFS = "v2chk_10k", ("expert7_10k", "random7_10k")


def passes(v2, refs) -> bool:
    ps = [mannwhitneyu(v2, r).pvalue for r in refs]
    better = all(np.median(v2) < np.median(r) for r in refs)
    return better and bool((holm(ps) < 0.05).all())


def pass_rate(groups, n, rng, trials=400) -> float:
    """Share of ``trials`` campaigns of ``n`` seeds per group, drawn with replacement from
    ``groups`` (the teacher's values first, then the references'), that pass."""
    hits = 0
    for _ in range(trials):
        draw = [rng.choice(g, n) for g in groups]
        hits += passes(draw[0], draw[1:])
    return hits / trials


def report(tag: str = V2, folders=FOLDERS, seeds: str = "1-16") -> None:
    """The table above for teacher ``tag`` against the references (later sessions pass their
    own tag and folders)."""
    lo, hi = map(int, seeds.split("-"))
    lab, f2 = rows("results.jsonl", folders), rows("rescore_lab_foreign2.jsonl", folders)
    measures = [
        ("f(s*) lab", lab, "f_lab"),
        ("archive-best lab", lab, "arch_best"),
        ("f(s*) foreign2", f2, "f_star"),
        ("archive-best foreign2", f2, "arch_best"),
    ]
    rng = np.random.default_rng(2026_12_22)
    print(f"{tag}, seeds {lo}-{hi}\n")
    print(f"| measure | {tag} | expert | p | A12 | random | p | A12 | Holm p (expert, random) "
          "| a 10-rep campaign passes | reps for 80% |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for label, src, key in measures:
        vals = {t: np.array([src[t][s][key] for s in range(lo, hi + 1) if s in src[t]])
                for t in (tag, *REFS)}  # fmt: skip
        v2 = vals[tag]
        ps = [mannwhitneyu(v2, vals[t]).pvalue for t in REFS]
        hp = holm(ps)
        cells = [f"{np.median(v2):.3f} (n {len(v2)})"]
        for t, p in zip(REFS, ps, strict=True):
            cells += [f"{np.median(vals[t]):.3f} (n {len(vals[t])})", f"{p:.3f}",
                      f"{a12(v2, vals[t]):.2f}"]  # fmt: skip
        cells.append(f"{hp[0]:.3f}, {hp[1]:.3f}")
        groups = [vals[t] for t in (tag, *REFS)]
        cells.append(f"{pass_rate(groups, 10, rng):.0%}")
        need = next((n for n in (10, 20, 40, 80, 160) if pass_rate(groups, n, rng) >= 0.8), None)
        cells.append(f"{need}" if need else "> 160")
        print(f"| {label} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    report(seeds=sys.argv[1] if len(sys.argv) > 1 else "1-16")
