"""Provider settings validation, key resolution and prices."""

from __future__ import annotations

import subprocess
import sys

import pytest
from llm_helpers import KEY_ENV, SECRET
from pydantic import ValidationError

from currigen.llm import (
    MissingAPIKey,
    Prices,
    ProviderSettings,
    Usage,
    price_for,
    resolve_api_key,
)


def test_settings_reject_unknown_fields_without_echoing_their_value() -> None:
    with pytest.raises(ValidationError) as info:
        ProviderSettings(provider="anthropic", model="m", api_key=SECRET)  # type: ignore[call-arg]
    assert "api_key" in str(info.value)
    assert SECRET not in str(info.value)


def test_a_key_pasted_into_api_key_env_is_rejected_without_being_echoed() -> None:
    with pytest.raises(ValidationError) as info:
        ProviderSettings(provider="openai", model="m", api_key_env=SECRET)
    assert "NAME of an environment variable" in str(info.value)
    assert SECRET not in str(info.value)


@pytest.mark.parametrize(
    ("extra", "match"),
    [
        ({"thinking_budget": 4096, "max_tokens": 4096}, "< max_tokens"),
        ({"thinking_budget": 512}, ">= 1024"),
        ({"thinking_budget": 2000, "temperature": 0.2}, "temperature 1"),
        ({"base_url": "localhost:11434"}, "http://"),
        ({"timeout_s": 0}, "timeout_s"),
        ({"backoff_base_s": 5, "backoff_max_s": 1}, "backoff_max_s"),
    ],
)
def test_invalid_anthropic_settings_fail_with_a_message_naming_the_field(
    extra: dict, match: str
) -> None:
    with pytest.raises(ValidationError, match=match):
        ProviderSettings(provider="anthropic", model="m", **extra)


def test_thinking_budget_is_refused_for_openai() -> None:
    with pytest.raises(ValidationError, match="only supported by provider 'anthropic'"):
        ProviderSettings(provider="openai", model="m", thinking_budget=2000)


def test_key_env_var_defaults_per_provider() -> None:
    assert ProviderSettings(provider="anthropic", model="m").key_env_var == "ANTHROPIC_API_KEY"
    assert ProviderSettings(provider="openai", model="m").key_env_var == "OPENAI_API_KEY"
    assert (
        ProviderSettings(provider="openai", model="m", api_key_env=KEY_ENV).key_env_var == KEY_ENV
    )


def test_settings_never_contain_the_key(secret_key: str) -> None:
    settings = ProviderSettings(provider="anthropic", model="m", api_key_env=KEY_ENV)
    assert resolve_api_key(settings) == secret_key
    assert secret_key not in repr(settings)
    assert secret_key not in settings.model_dump_json()


def test_missing_key_names_the_variable_and_the_cli_option() -> None:
    settings = ProviderSettings(provider="anthropic", model="m", api_key_env=KEY_ENV)
    with pytest.raises(MissingAPIKey, match=KEY_ENV) as info:
        resolve_api_key(settings, environ={})
    assert "--api-key-env" in str(info.value)


def test_local_openai_servers_get_a_placeholder_key_but_anthropic_does_not() -> None:
    local = ProviderSettings(provider="openai", model="m", base_url="http://localhost:11434/v1")
    assert resolve_api_key(local, environ={}) == "not-needed"
    proxy = ProviderSettings(provider="anthropic", model="m", base_url="http://localhost:8080")
    with pytest.raises(MissingAPIKey):
        resolve_api_key(proxy, environ={})


def test_cost_uses_per_million_prices_and_cache_rates() -> None:
    prices = Prices(input=3.0, output=15.0, cache_read=0.3)
    # 2 M input tokens of which 1 M came from the cache: 1 M at the input rate, 1 M cached.
    usage = Usage(input_tokens=2_000_000, output_tokens=100_000, cache_read_tokens=1_000_000)
    assert usage.cost(prices) == pytest.approx(3.0 + 1.5 + 0.3)
    assert Usage(2_000_000, 0, 0, 1_000_000).cost({"input": 2, "output": 8}) == pytest.approx(4)
    assert usage.priced(prices).cost_usd == usage.cost(prices) and usage.cost_usd is None


def test_one_usage_class_serves_providers_teachers_and_the_loop() -> None:
    from currigen.curriculum import Usage as LoopUsage

    assert LoopUsage is Usage
    total = Usage(10, 2, 4, 0, 0.5) + Usage(5, 1, 0, 1, None)
    assert total == Usage(15, 3, 4, 1, 0.5)


def test_unknown_models_have_no_price_and_no_cost() -> None:
    settings = ProviderSettings(provider="openai", model="llama3.2-vision")
    assert settings.effective_prices is None
    assert Usage(10, 10).cost(settings.effective_prices) is None


def test_dated_snapshots_get_the_price_of_their_family() -> None:
    assert price_for("claude-sonnet-4-5-20250929") == price_for("claude-sonnet-4-5")
    assert price_for("gpt-4o-mini-2024-07-18") == price_for("gpt-4o-mini")
    assert price_for("gpt-4o-mini") != price_for("gpt-4o")


def test_explicit_prices_override_the_built_in_table() -> None:
    settings = ProviderSettings(
        provider="anthropic", model="claude-sonnet-4-5", prices={"input": 1, "output": 2}
    )
    assert settings.effective_prices == Prices(input=1, output=2)


def test_importing_currigen_llm_does_not_import_the_sdks() -> None:
    code = "import sys, currigen.llm; print('anthropic' in sys.modules, 'openai' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]
