"""Four changes suggested by the instruction-level profile, side by side with the committed kernel.

kernel_ip_profile.py (kernel_profile.md, thirteenth session) showed where ``_simulate_program``'s
samples fall. Each variant below keeps every operation and its order, so the records are
identical (kernel_ab.py checks it), and targets one finding:

- *no views in _note_pose*: the exact-repeat check is passed ``ring[j]`` and ``match[j]``, two
  array views a step, whose reference counts numba keeps (NRT_incref/decref are 6.9% of the
  JIT samples); this variant passes the whole arrays and ``j``;
- *single-exit collision*: ``_collides`` returns from inside its loops; this variant has one
  exit, with ``break``. Neither of these two removed the counts. What did is in
  refcount_ab.py: the check written in the step loop, and ``while`` loops in ``_collides``;
- *min chain*: in ``_cast`` the nearest hit is carried through four selects per segment; this
  variant first builds the segment's candidate (its distance or ``cap``) from what does not
  depend on the running best, then keeps the smaller, so one select per segment depends on the
  one before;
- *multiply by 1/half*: the hottest single instruction is the division of a ray's distance by
  half the sensor range; when that is a power of two (0.25 m by default), multiplying by its
  inverse gives the same bits.

    python docs/reproduction/bench/step_variants_ab.py [REPEATS]   (from the checkout, in its venv)

Measured 2026-12-22 (thirteenth session), 16 interleaved repeats, identical records: on 8
arenas 0.997x, 0.996x, 1.004x and 1.009x (243-246 ns per step), on one arena 0.970x, 0.989x,
1.004x and 1.010x (276-288 ns). A first call, before the transforms were rewritten as the edits
below, gave 0.99-1.01x too. None was kept: the samples sit where the core waits, and removing
that work does not shorten the wait.
"""

import sys

from kernel_ab import compare, edit, load

# The kernel these variants were written against and measured on (the kernel has changed since).
REV = "f82f1a7"


def function(text, name):
    """The source of the top-level function ``name`` in a module's text."""
    start = text.index(f"def {name}(")
    end = text.find("\n\n\n", start)
    return text[start : end if end >= 0 else len(text)]


def no_views(t):
    call = "_note_pose(ring[j], match[j], k + 1,"
    t = edit(t, call, "_note_pose(ring, match, j, k + 1,")
    if "def _note_pose(" not in t:
        return t
    old = function(t, "_note_pose")
    new = (
        old.replace("(ring, match, m,", "(ring, match, j, m,")
        .replace("match[:] = 0", "match[j, :] = 0")
        .replace("ring[", "ring[j, ")
        .replace("match[q]", "match[j, q]")
    )
    return t.replace(old, new)


def single_exit(t):
    """``_collides`` with one return: a hit sets a flag and ends both loops."""
    if "def _collides(" not in t:
        return t
    old = function(t, "_collides")
    new = old.replace("return True", "hit = True").replace("return False", "return hit")
    new = new.replace(
        '"""\n    for s in range(h0, h1):', '"""\n    hit = False\n    for s in range(h0, h1):'
    )
    for loop in ("for s in range(h0, h1):", "for s in range(v0, v1):"):
        new = new.replace(loop, f"{loop}\n        if hit:\n            break")
    assert new.count("hit = True") == 4 and "hit = False" in new
    return t.replace(old, new)


def min_chain(t):
    """In ``_cast``: a segment's candidate first, then one select against the running best."""
    where = "def _cast("
    t = edit(t, "hit = (t >= 0.0) & (t < best) & (", "ok = (t >= 0.0) & (", where)
    return edit(
        t,
        "best = t if hit else best",
        "cand = t if ok else cap\n            best = cand if cand < best else best",
        where,
    )


def mul_half(t):
    """``d / half`` as ``d * (1 / half)`` when half is a power of two (the same bits)."""
    t = edit(
        t,
        "obs[r] = d / half - 1.0",
        "obs[r] = (d * inv_half if half_pow2 else d / half) - 1.0",
    )
    return edit(
        t,
        "    half = cap / 2.0\n",
        "    half = cap / 2.0\n    inv_half = 1.0 / half\n"
        "    half_pow2 = math.frexp(half)[0] == 0.5\n",
    )


variants = {
    "at " + REV: load("sv_main", lambda t: t, REV),
    "no views in _note_pose": load("sv_views", no_views, REV),
    "single-exit collision": load("sv_coll", single_exit, REV),
    "min chain": load("sv_min", min_chain, REV),
    "min chain, multiply by 1/half": load("sv_half", lambda t: mul_half(min_chain(t)), REV),
}
compare(variants, int(sys.argv[1]) if len(sys.argv) > 1 else 12, "at " + REV)
