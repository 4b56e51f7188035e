"""The verdicts sections of a campaign report: how large each difference is, what it means,
and (for ``claims = "paper"``) which of the paper's claims our runs support.

It reads ``stats/verdicts.csv`` and, with several test sets, ``stats/verdicts_by_set.csv``
(both written by the analysis), so the report says exactly what the tables say. "Equivalent"
appears only where the equivalence test passed (``currigen.experiments._effects``).
"""

from __future__ import annotations

from pathlib import Path

from currigen.report._html import esc, frame_table

_EXPLAINED = (
    '<p class="note">a - b: median(a) - median(b), with its 95 % BCa bootstrap interval (runs '
    "paired by seed where both methods have them). Every metric is a cost, so a negative "
    "difference means a is better. <b>better</b> / <b>worse</b>: the Holm-corrected "
    "Mann-Whitney p is below 0.05 and the interval excludes 0. <b>equivalent within ±m</b>: the "
    "90 % interval lies inside ±m (two one-sided tests). <b>inconclusive</b>: neither was "
    "shown; p &gt; 0.05 alone never means equivalent. detectable: the smallest median "
    "difference this design detects with 80 % power (estimated by resampling the campaign's "
    "own runs); <code>currigen campaign FILE --plan DIR</code> says how many repetitions a "
    "pair would need.</p>"
)


def verdicts_section(root: Path) -> str:
    """The verdict tables of a campaign, or a note when there are none yet."""
    import pandas as pd

    stats = root / "stats"
    path = stats / "verdicts.csv"
    if not path.exists():
        return '<p class="note">no verdicts yet: no run has finished</p>'
    parts = [_EXPLAINED]
    by_set = stats / "verdicts_by_set.csv"
    if by_set.exists():
        table = pd.read_csv(by_set, keep_default_na=False)
        flipped = table[table["flips"].astype(str) == "True"]
        if len(flipped):
            pairs = ", ".join(
                f"{r.a} vs {r.b} on {r.measure}" for r in flipped.itertuples(index=False)
            )
            parts.append(
                f'<p class="error"><b>Verdicts that flip between test sets</b>: {esc(pairs)}. '
                "A conclusion drawn from one set does not hold on another.</p>"
            )
        else:
            parts.append('<p class="note">No verdict flips between the test sets.</p>')
        parts.append("<h3>Verdict on each test set, and pooled</h3>" + frame_table(table))
    parts.append(
        "<h3>Every pair of methods on every metric</h3>"
        + frame_table(pd.read_csv(path, keep_default_na=False))
    )
    return "".join(parts)


_CLAIMS_NOTE = (
    '<p class="note">Each claim of the paper that this campaign\'s methods can test: our '
    "measurement on f(s*; C_test) (pooled over the test sets) and our verdict. <b>holds</b>: the "
    "data show it; <b>fails</b>: they show the opposite; <b>not shown</b>: neither, yet; "
    "<b>untested</b>: a method the claim needs did not run, and the last column says what it "
    "takes. Methods play the paper's roles by their teacher (llm with feedback n, np, npb; "
    'llm-static; random; expert). "Across stages" compares the final stage with the first, '
    "run by run. A method's <code>role</code> setting gives it a role its teacher does not "
    "(a replayed curriculum).</p>"
)
_BY_PROFILE_NOTE = (
    '<p class="note">This campaign ran under several semantics profiles: each claim is checked '
    "once per profile, on that profile's methods only.</p>"
)


def claims_section(root: Path) -> str:
    """The section "The paper's claims", or "" when the campaign did not ask for it."""
    import pandas as pd

    path = root / "stats" / "claims.csv"
    if not path.exists():
        return ""
    table = pd.read_csv(path, keep_default_na=False)
    by_profile = "profile" in table.columns
    rows = "".join(
        "<tr>"
        + (f"<td>{esc(r.profile)}</td>" if by_profile else "")
        + f"<td>{esc(r.claim)}</td><td>{esc(r.measurement)}</td>"
        f'<td class="verdict {esc(r.verdict.split(" (")[0].replace(" ", "-"))}">'
        f"<b>{esc(r.verdict)}</b></td>"
        f"<td>{esc(r.needs)}</td></tr>"
        for r in table.itertuples(index=False)
    )
    note = _CLAIMS_NOTE + (_BY_PROFILE_NOTE if by_profile else "")
    return (
        note
        + '<div class="scroll"><table class="claims"><thead><tr>'
        + ("<th>profile</th>" if by_profile else "")
        + "<th>claim</th><th>our measurement</th><th>verdict</th>"
        "<th>what an untested claim needs</th></tr></thead>"
        f"<tbody>{rows}</tbody></table></div>"
    )
