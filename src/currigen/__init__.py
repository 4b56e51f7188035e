"""currigen: interactive LLM-assisted curriculum learning for multi-task evolutionary policy search.

A teacher (usually a language model) designs a curriculum of training cases stage by stage,
reading feedback from a MAP-Elites optimizer of genetic-programming policies. The case study is
2D differential-drive robot navigation in 15x15 arenas.

Subpackages:
    arena: grid strings, geometry, arena files, rendering, built-in arena sets.
    gp: genetic-programming trees as flat prefix opcode arrays.
    sim: numba simulation kernels, the NumPy reference and the Gymnasium environment.
    qd: MAP-Elites on a bag of cases.
    curriculum: the domain-agnostic stage loop and run directories.
    teachers: curriculum designers selectable by name.
    llm: chat providers over the official SDKs.
    experiments: campaigns, statistics and figures.
    report: the self-contained HTML report.
"""

__version__ = "0.1.0"
