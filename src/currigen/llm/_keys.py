"""API key resolution and redaction.

Keys live only in the environment and in the SDK client built from them. Settings store the
*name* of the variable, never its value, so a settings object can be logged, saved with a run
and shared without leaking anything.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import TYPE_CHECKING

from currigen.llm._errors import MissingAPIKey

if TYPE_CHECKING:
    from currigen.llm._settings import ProviderSettings

__all__ = ["LOCAL_PLACEHOLDER_KEY", "redact", "resolve_api_key"]

# OpenAI-compatible local servers (Ollama, llama.cpp, vLLM, LM Studio) ignore the key, but the
# SDK insists on a non-empty one.
LOCAL_PLACEHOLDER_KEY = "not-needed"


def resolve_api_key(settings: ProviderSettings, environ: Mapping[str, str] | None = None) -> str:
    """Read the API key for ``settings`` from the environment.

    Resolution order: the variable named by ``settings.api_key_env`` (which defaults to the
    provider's own, ``ANTHROPIC_API_KEY``, ``OPENAI_API_KEY``, ...). If it is unset or empty and
    the provider needs no key for these settings (``openai`` with an explicit ``base_url``, a
    local server), a placeholder key is used.

    Args:
        settings: The provider settings.
        environ: Mapping to read instead of ``os.environ`` (for tests).

    Returns:
        The key. Callers must hand it straight to the SDK client and never store it elsewhere.

    Raises:
        MissingAPIKey: If no key is available.
    """
    env = os.environ if environ is None else environ
    var = settings.key_env_var
    key = env.get(var, "").strip()
    if key:
        return key
    from currigen.llm._registry import provider_class

    if not provider_class(settings.provider).needs_key(settings.model_dump()):
        return LOCAL_PLACEHOLDER_KEY
    raise MissingAPIKey(
        f"No API key for provider {settings.provider!r}: the environment variable {var} is "
        f"unset or empty. Set it (e.g. `export {var}=...`), or use --api-key-env to name "
        "another variable that holds the key."
    )


def redact(text: str, secret: str | None) -> str:
    """Return ``text`` with every occurrence of ``secret`` replaced by ``***``.

    Servers sometimes echo (part of) a rejected key in their error message; this keeps such
    text safe to put in exceptions and logs. The placeholder key is not a secret.
    """
    if not secret or secret == LOCAL_PLACEHOLDER_KEY:
        return text
    return text.replace(secret, "***")
