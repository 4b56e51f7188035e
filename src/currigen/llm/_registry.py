"""Provider lookup by short name."""

from __future__ import annotations

from collections.abc import Callable, Mapping

import numpy as np

from currigen.llm._anthropic import AnthropicProvider
from currigen.llm._base import BaseProvider, ChatProvider
from currigen.llm._openai import OpenAIProvider
from currigen.llm._settings import ProviderSettings

__all__ = ["PROVIDERS", "make_provider"]

PROVIDERS: dict[str, type[BaseProvider]] = {
    AnthropicProvider.name: AnthropicProvider,
    OpenAIProvider.name: OpenAIProvider,
}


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
    try:
        cls = PROVIDERS[settings.provider]
    except KeyError:
        known = ", ".join(sorted(PROVIDERS))
        raise ValueError(
            f"Unknown provider {settings.provider!r}; choose one of: {known}."
        ) from None
    return cls(settings, rng=rng, sleep=sleep, environ=environ)
