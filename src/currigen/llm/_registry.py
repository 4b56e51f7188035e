"""Providers by short name, in one place: the built-ins and those installed packages add.

:data:`PROVIDERS` is a read-only mapping from name to provider class. It holds the built-in
classes and, looked up when asked, every class a package registers under the
``currigen.providers`` entry point (see :mod:`currigen._plugins`). Everything about a provider
(key variable, options, validation, capabilities) is on its class, so this table is the only
list of providers: settings validation, key resolution, the campaign runner and the command
line all read it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping

import numpy as np

from currigen._plugins import PROVIDERS as _GROUP
from currigen._plugins import PluginError, installed, load
from currigen.llm._anthropic import AnthropicProvider
from currigen.llm._base import BaseProvider, ChatProvider
from currigen.llm._openai import OpenAIProvider
from currigen.llm._settings import ProviderSettings

__all__ = [
    "DEFAULT_PROVIDER",
    "PROVIDERS",
    "available_providers",
    "make_provider",
    "provider_class",
]

#: The provider an LLM method of a campaign uses when it names none.
DEFAULT_PROVIDER = AnthropicProvider.name

_BUILTINS: dict[str, type[BaseProvider]] = {
    AnthropicProvider.name: AnthropicProvider,
    OpenAIProvider.name: OpenAIProvider,
}


class _Providers(Mapping[str, type[BaseProvider]]):
    """Built-in provider classes first, then installed ones (loaded on first use)."""

    def __getitem__(self, name: str) -> type[BaseProvider]:
        if name in _BUILTINS:
            return _BUILTINS[name]
        point = installed(_GROUP).get(name)
        if point is None:
            raise KeyError(name)
        cls = load(point, "provider")
        if not (isinstance(cls, type) and issubclass(cls, BaseProvider)) or cls.name != name:
            raise PluginError(
                f"the provider entry point {name!r} must name a currigen.llm.BaseProvider "
                f"subclass whose name is {name!r}; it names {cls!r}"
            )
        return cls

    def __iter__(self) -> Iterator[str]:
        yield from _BUILTINS
        yield from (n for n in installed(_GROUP) if n not in _BUILTINS)

    def __len__(self) -> int:
        return sum(1 for _ in self)


PROVIDERS: Mapping[str, type[BaseProvider]] = _Providers()


def available_providers() -> list[str]:
    """Every provider name: built-ins, then installed ones."""
    return list(PROVIDERS)


def provider_class(name: str) -> type[BaseProvider]:
    """The class of provider ``name``.

    Raises:
        ValueError: no provider has that name (the message lists the registered ones).
    """
    try:
        return PROVIDERS[name]
    except KeyError:
        known = ", ".join(available_providers())
        raise ValueError(
            f"unknown provider {name!r}; choose one of: {known} (openai covers any "
            "OpenAI-compatible endpoint with base_url)"
        ) from None


def make_provider(
    settings: ProviderSettings,
    *,
    rng: np.random.Generator | int | None = None,
    sleep: Callable[[float], object] | None = None,
    environ: Mapping[str, str] | None = None,
) -> ChatProvider:
    """Build the provider named by ``settings.provider``.

    The SDK is imported and the API key read from the environment here, not earlier.

    Args:
        settings: Validated provider settings.
        rng: Generator or seed for retry jitter.
        sleep: Replacement for ``time.sleep`` between retries (tests).
        environ: Mapping to read the key from instead of ``os.environ``.

    Raises:
        ValueError: For an unknown provider name.
        MissingSDK: If the SDK is not installed (``pip install "currigen[llm]"``).
        MissingAPIKey: If the key's environment variable is unset.
    """
    return provider_class(settings.provider)(settings, rng=rng, sleep=sleep, environ=environ)
