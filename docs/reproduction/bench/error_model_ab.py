"""numba's NumPy error model against its default Python model, side by side in one process.

The kernel modules are loaded twice (kernel_ab.py): as committed (``error_model="numpy"``), and
with that option removed (numba's default, which tests every divisor for zero before dividing).

    python docs/reproduction/bench/error_model_ab.py [REPEATS]   (from the checkout, in its venv)
"""
import sys

from kernel_ab import compare, load

variants = {
    "numpy model (committed)": load("em_numpy", lambda t: t),
    "python model (default)": load("em_python", lambda t: t.replace(', error_model="numpy"', "")),
}
compare(variants, int(sys.argv[1]) if len(sys.argv) > 1 else 30, "python model (default)")
