"""The ``example-local`` provider: an OpenAI-compatible server on this machine.

The provider class owns its facts: its name, the environment variable of its key, whether it
needs one, and its options. This one needs no key and always has a ``base_url``.
"""

from currigen.llm import OpenAIProvider


class LocalServerProvider(OpenAIProvider):
    """A local OpenAI-compatible server (llama.cpp, vLLM, Ollama, LM Studio, ...)."""

    name = "example-local"
    default_key_env = "EXAMPLE_LOCAL_KEY"
    supports_images = False

    @classmethod
    def needs_key(cls, settings) -> bool:
        return False

    @classmethod
    def check_settings(cls, settings) -> None:
        super().check_settings(settings)
        if settings.base_url is None:
            raise ValueError("provider 'example-local' needs base_url, the server's /v1 address")
