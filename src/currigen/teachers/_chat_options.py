"""The options of the teachers that send prompts: the preset, and the model they talk to.

:class:`ChatOptions` (``prompt``) belongs to every teacher whose messages come from a prompt
preset (``llm``, ``llm-static``, ``hybrid``, ``manual``); :class:`LLMOptions` adds ``provider``,
the settings of the chat model, for those that call one. The provider settings are the
provider's own validated options (:class:`currigen.llm.ProviderSettings`: the fields every
provider has, plus the provider class's ``Options``); they are kept as given, never with a key.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import Field, field_validator

from currigen.teachers._options import OptionsModel
from currigen.teachers._presets import DEFAULT_PRESET, builtin_presets


class ChatOptions(OptionsModel):
    """Options of a teacher whose messages come from a prompt preset."""

    prompt: str = Field(
        DEFAULT_PRESET,
        description="paper (the paper's prompts), guided (a richer text) or a folder of "
        "templates (see docs/prompts.md)",
    )

    @field_validator("prompt")
    @classmethod
    def _preset_or_folder(cls, value: str) -> str:
        value, presets = value.strip(), builtin_presets()
        if value in presets:
            return value
        folder = Path(value).expanduser()
        if not folder.is_dir():
            raise ValueError(
                f"{value!r} is neither a preset ({', '.join(presets)}) nor a folder of templates"
            )
        # Absolute, so that `currigen resume` and campaign workers find it from anywhere.
        return str(folder.resolve())

    def cases_per_answer(self) -> int:
        """Cases the teacher asks for in one answer (the cost estimate counts them)."""
        return 1


class LLMOptions(ChatOptions):
    """Options of a teacher that calls a chat model."""

    provider: dict[str, Any] | None = Field(
        None,
        description="provider settings: provider, model, base_url, api_key_env and the "
        "provider's own options (thinking_budget, max_tokens, ...)",
    )

    @field_validator("provider")
    @classmethod
    def _provider_settings(cls, value: dict[str, Any] | None) -> dict[str, Any] | None:
        if value is None:
            return None
        from currigen.llm import ProviderSettings

        # The provider's own checks, messages and all; kept as given, with typed values.
        settings = ProviderSettings.model_validate(value)
        typed = settings.model_dump(mode="json", exclude_unset=True)
        if settings.options is not None:
            typed.update(settings.options.model_dump(mode="json", exclude_unset=True))
        return {k: typed.get(k, v) for k, v in value.items()}
