"""Entry point of the ``currigen`` command.

Each command group lives in its own module and is registered here lazily, so ``currigen --help``
stays fast and a command's heavy imports (numba, matplotlib, SDKs) load only when it runs. The
core's commands are listed here; a built-in domain plug-in adds its own (navigation: ``arena``,
``bench``, ``train``, ``evaluate``, ``policy``) through the domain registry
(:func:`currigen.domains.domain_commands`). A core command's name wins over a plug-in's.
"""

from __future__ import annotations

import importlib

import click

# command name -> (module, attribute). Modules are imported only when the command is used.
_CORE: dict[str, tuple[str, str]] = {
    "run": ("currigen.cli.run", "run"),
    "resume": ("currigen.cli.run", "resume"),
    "campaign": ("currigen.cli.campaign", "campaign"),
    "report": ("currigen.cli.report", "report"),
    "prompt": ("currigen.cli.prompt", "prompt"),
    "selftest": ("currigen.cli.selftest", "selftest"),
}

_CORE_HELP: dict[str, str] = {
    "run": "Run a curriculum with a teacher.",
    "resume": "Continue an interrupted curriculum run.",
    "campaign": "Run an experiment campaign from a TOML file.",
    "report": "Write the HTML report of a run or campaign.",
    "prompt": "Show or copy the prompt presets of the LLM teachers.",
    "selftest": "Run the quick fuzz, fault and crash suites; print a table.",
}


def _commands() -> dict[str, tuple[str, str, str]]:
    """Every command: name -> (module, attribute, one-line help), the plug-ins' then the core's."""
    from currigen.domains import domain_commands

    found = {}
    for name, (target, short) in domain_commands().items():
        module, _, attr = target.partition(":")
        found[name] = (module, attr, short)
    found.update({name: (*where, _CORE_HELP[name]) for name, where in _CORE.items()})
    return found


class _LazyGroup(click.Group):
    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted(_commands())

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        found = _commands().get(cmd_name)
        if found is None:
            return None
        module_name, attr, _ = found
        module = importlib.import_module(module_name)
        return getattr(module, attr)

    def invoke(self, ctx: click.Context):
        from currigen.cli._errors import invoke_translating

        return invoke_translating(lambda: super(_LazyGroup, self).invoke(ctx))

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        commands = _commands()
        rows = [(name, commands[name][2]) for name in sorted(commands)]
        with formatter.section("Commands"):
            formatter.write_dl(rows)


@click.group(cls=_LazyGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="currigen")
def cli() -> None:
    """currigen: LLM-designed curricula for MAP-Elites navigation policies.

    Start with `currigen run --out runs/demo` (offline procedural teacher), then
    `currigen report runs/demo`.
    """


def main() -> None:
    from currigen.cli._errors import run_main

    run_main(cli)


if __name__ == "__main__":
    main()
