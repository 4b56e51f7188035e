"""currigen: interactive LLM-assisted curriculum learning for multi-task evolutionary policy search.

A teacher (usually a language model) designs a curriculum of training cases stage by stage,
reading feedback from a MAP-Elites optimizer of genetic-programming policies. The case study is
2D differential-drive robot navigation in 15x15 arenas, one domain plug-in among possible others.

Subpackages (the method, then its one built-in domain):
    curriculum: the domain-agnostic stage loop, its contracts and run directories.
    teachers: curriculum designers selectable by name (LLM teachers and the generic offline ones).
    llm: chat providers over the official SDKs.
    qd: MAP-Elites on a bag of cases.
    gp: genetic-programming trees as flat prefix opcode arrays.
    experiments: campaigns, statistics and figures.
    estimate: what a run or campaign will cost, before it starts.
    report: the self-contained HTML report.
    cli: the ``currigen`` command, one module per command group.
    domains: plug-ins by name; ``domains.navigation`` holds the robot's arenas, simulator,
        bench and Gymnasium environment.
"""

__version__ = "0.1.0"
