"""Benchmarks of the simulator and the optimizer (``currigen bench``).

Everything is measured in one process, side by side, so ratios are meaningful on a noisy
shared machine: the numba kernels against the NumPy reference on the same trees and arenas,
and whole MAP-Elites stages on 1 and 8 arenas.
"""

from currigen.domains.navigation.bench._measure import BenchConfig, run_benchmarks

__all__ = ["BenchConfig", "run_benchmarks"]
