"""Unsigned row indices in the kernel's hot loops, side by side with signed ones.

numba indexes arrays with signed integers by default and adds, on every access, the code that
maps a negative index to one counted from the end (three instructions). In the ray cast's
segment loops the indices are never negative; with unsigned ones numba leaves it out. Two
variants (kernel_ab.py), at REV (the commit before the change; default ``f288baf``):

- *unsigned in _cast*: the segment loops run over ``np.uint64`` ranges (kept, thirteenth session);
- *unsigned in run_code*: the interpreter's rows and columns too (not kept: 1.01x alone).

    python docs/reproduction/bench/unsigned_index_ab.py [REPEATS] [REV]   (from the checkout)

Measured 2026-12-22 (thirteenth session), 16 interleaved repeats, identical records. On 8
arenas: unsigned in _cast 1.026x (227 against 232 ns per step), in run_code 1.005x, both
1.035x. On one arena: 1.020x, 0.999x and 1.019x. An earlier call with 12 repeats gave 1.023x
and 1.008x.
"""

import sys

from kernel_ab import compare, edit, load

REPEATS = int(sys.argv[1]) if len(sys.argv) > 1 else 12
REV = sys.argv[2] if len(sys.argv) > 2 else "f288baf"


def unsigned_cast(t):
    for side, seg in (("h", "hseg"), ("v", "vseg")):
        loop = f"for s in range({side}0, {side}1):\n            t = ({seg}"
        new = f"for s in range(np.uint64({side}0), np.uint64({side}1)):\n            t = ({seg}"
        t = edit(t, loop, new, where="def _cast(")
    return t


def unsigned_interpreter(t):
    if "def run_code(" not in t:
        return t
    start, end = t.index("def run_code("), t.index("def run_code_scalar(")
    body = t[start:end]
    for name, col in (("d", 1), ("a", 2), ("b", 3)):
        old = f"        {name} = code[i, {col}]\n"
        new = old.replace(f"code[i, {col}]", f"np.uint64(code[i, {col}])")
        body = edit(body, old, new, where="def run_code(")
    first = "        op = code[i, 0]\n"
    body = edit(body, first, first + "        nn = np.uint64(n)\n", where="def run_code(")
    body = edit(body, "for j in range(n):", "for j in range(nn):", where="def run_code(")
    body = edit(body, "c = code[i, 4]", "c = np.uint64(code[i, 4])", where="def run_code(")
    return t[:start] + body + t[end:]


variants = {
    "at " + REV: load("ui_main", lambda t: t, REV),
    "unsigned in _cast": load("ui_cast", unsigned_cast, REV),
    "unsigned in run_code": load("ui_interp", unsigned_interpreter, REV),
    "unsigned in both": load("ui_both", lambda t: unsigned_cast(unsigned_interpreter(t)), REV),
}
compare(variants, REPEATS, "at " + REV)
