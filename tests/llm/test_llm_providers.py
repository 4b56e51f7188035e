"""Both providers, through the real SDKs, against the fake server on loopback.

Contract tests run over the whole ``PROVIDERS`` registry; wire-format checks decode the JSON the
SDK actually sent. Fault tests use a 0.5 s client timeout and a recording sleep, so none waits.
"""

from __future__ import annotations

import base64
import logging
import socket
import sys
import time
from typing import Any

import pytest
from llm_helpers import KEY_ENV, SleepRecorder, tiny_png

from currigen.llm import (
    PROVIDERS,
    AuthenticationFailed,
    ChatProvider,
    ImagePart,
    InvalidResponse,
    LLMUnavailable,
    Message,
    MissingSDK,
    Prices,
    ProviderSettings,
    RequestRejected,
    ResponseTooLarge,
    Usage,
    make_provider,
)
from fake_llm import (
    FakeLLMServer,
    Fault,
    Reply,
    huge_reply,
    invalid_json,
    rate_limited,
    server_error,
    slow_reply,
    unavailable,
)

NAMES = sorted(PROVIDERS)
HELLO = [Message("user", "Propose the first case.")]


def base_url(server: FakeLLMServer, name: str) -> str:
    return server.anthropic_base_url if name == "anthropic" else server.openai_base_url


def provider_for(
    server: FakeLLMServer, name: str, sleeps: SleepRecorder | None = None, **overrides: Any
) -> ChatProvider:
    fields: dict[str, Any] = {
        "provider": name,
        "model": "fake-model",
        "base_url": base_url(server, name),
        "api_key_env": KEY_ENV,
        "timeout_s": 0.5,
        "max_retries": 3,
        "backoff_base_s": 0.01,
        "backoff_max_s": 5.0,
    }
    fields.update(overrides)
    return make_provider(ProviderSettings(**fields), rng=0, sleep=sleeps)


def wire_images(name: str, turn: dict[str, Any]) -> list[bytes]:
    """PNG bytes of the image parts of one recorded user turn, in order."""
    parts = turn["content"] if isinstance(turn["content"], list) else []
    if name == "anthropic":
        return [
            base64.b64decode(p["source"]["data"])
            for p in parts
            if p["type"] == "image" and p["source"]["media_type"] == "image/png"
        ]
    prefix = "data:image/png;base64,"
    urls = [p["image_url"]["url"] for p in parts if p["type"] == "image_url"]
    assert all(u.startswith(prefix) for u in urls)
    return [base64.b64decode(u[len(prefix) :]) for u in urls]


def user_turns(name: str, body: dict[str, Any]) -> list[dict[str, Any]]:
    return [m for m in body["messages"] if m["role"] == "user"]


# -- happy path -------------------------------------------------------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_every_provider_satisfies_the_chat_provider_protocol(
    fake_llm: FakeLLMServer, secret_key: str, name: str
) -> None:
    provider = provider_for(fake_llm, name)
    assert isinstance(provider, ChatProvider)
    assert provider.name == name and provider.supports_images
    assert provider.key_env_var == KEY_ENV
    assert secret_key not in repr(provider)


@pytest.mark.parametrize("name", NAMES)
def test_a_text_reply_comes_back_with_usage_and_finish_reason(
    fake_llm: FakeLLMServer, secret_key: str, name: str
) -> None:
    fake_llm.script(Reply('{"grid": "eee"}', input_tokens=120, output_tokens=30))
    done = provider_for(fake_llm, name).complete("You design curricula.", HELLO)
    assert done.text == '{"grid": "eee"}'
    assert done.usage == Usage(input_tokens=120, output_tokens=30)
    assert done.attempts == 1 and done.model == "fake-model"
    assert done.finish_reason == {"anthropic": "end_turn", "openai": "stop"}[name]
    assert done.latency_s > 0


def test_openai_reasoning_models_get_the_limit_as_max_completion_tokens(
    fake_llm: FakeLLMServer, secret_key: str
) -> None:
    fake_llm.script(Reply("ok"))
    provider = provider_for(
        fake_llm, "openai", max_tokens=555, token_limit_field="max_completion_tokens"
    )
    provider.complete("SYSTEM TEXT", HELLO)
    (req,) = fake_llm.requests
    assert req.body["max_completion_tokens"] == 555 and "max_tokens" not in req.body


@pytest.mark.parametrize("name", NAMES)
def test_the_system_prompt_and_max_tokens_are_sent_in_the_wire_format(
    fake_llm: FakeLLMServer, secret_key: str, name: str
) -> None:
    fake_llm.script(Reply("ok"))
    provider_for(fake_llm, name, max_tokens=777).complete("SYSTEM TEXT", HELLO)
    (req,) = fake_llm.requests
    assert req.body["max_tokens"] == 777 and req.body["model"] == "fake-model"
    if name == "anthropic":
        assert req.path == "/v1/messages" and req.body["system"] == "SYSTEM TEXT"
    else:
        assert req.path == "/v1/chat/completions"
        assert req.body["messages"][0] == {"role": "system", "content": "SYSTEM TEXT"}


@pytest.mark.parametrize("name", NAMES)
def test_history_is_resent_so_the_second_request_holds_the_first_exchange(
    fake_llm: FakeLLMServer, secret_key: str, name: str
) -> None:
    fake_llm.script(Reply("case one"), Reply("case two"))
    provider = provider_for(fake_llm, name)
    history = [Message("user", "first feedback")]
    first = provider.complete("sys", history)
    history += [Message("assistant", first.text), Message("user", "second feedback")]
    assert provider.complete("sys", history).text == "case two"
    turns = [m for m in fake_llm.requests[1].body["messages"] if m["role"] != "system"]
    assert [(m["role"], m["content"]) for m in turns] == [
        ("user", "first feedback"),
        ("assistant", "case one"),
        ("user", "second feedback"),
    ]


@pytest.mark.parametrize("name", NAMES)
def test_images_are_sent_as_real_png_parts_before_the_text(
    fake_llm: FakeLLMServer, secret_key: str, name: str
) -> None:
    pngs = [tiny_png(shade=10), tiny_png(3, 3, shade=200)]
    fake_llm.script(Reply("seen"))
    message = Message("user", "Here are the plots.", tuple(ImagePart(p) for p in pngs))
    provider_for(fake_llm, name).complete("sys", [message])
    (turn,) = user_turns(name, fake_llm.requests[0].body)
    assert wire_images(name, turn) == pngs
    assert turn["content"][-1] == {"type": "text", "text": "Here are the plots."}


def test_anthropic_sends_the_thinking_budget_and_returns_thinking_apart(
    fake_llm: FakeLLMServer, secret_key: str
) -> None:
    fake_llm.script(Reply("answer", thinking="let me flood-fill first"))
    provider = provider_for(fake_llm, "anthropic", thinking_budget=2048, max_tokens=8192)
    done = provider.complete("sys", HELLO)
    assert fake_llm.requests[0].body["thinking"] == {"type": "enabled", "budget_tokens": 2048}
    assert done.text == "answer" and done.thinking == "let me flood-fill first"


def test_no_thinking_parameter_is_sent_unless_configured(
    fake_llm: FakeLLMServer, secret_key: str
) -> None:
    fake_llm.script(Reply("answer"))
    assert provider_for(fake_llm, "anthropic").complete("sys", HELLO).thinking is None
    assert "thinking" not in fake_llm.requests[0].body


@pytest.mark.parametrize("name", NAMES)
def test_temperature_reaches_the_request_body_when_set(
    fake_llm: FakeLLMServer, secret_key: str, name: str
) -> None:
    fake_llm.script(Reply("a"), Reply("b"))
    provider_for(fake_llm, name, temperature=0.3).complete("sys", HELLO)
    provider_for(fake_llm, name).complete("sys", HELLO)
    assert fake_llm.requests[0].body["temperature"] == 0.3
    assert "temperature" not in fake_llm.requests[1].body


@pytest.mark.parametrize("name", NAMES)
def test_the_key_travels_only_in_a_header(
    fake_llm: FakeLLMServer, secret_key: str, name: str
) -> None:
    fake_llm.script(Reply("ok"))
    provider_for(fake_llm, name).complete("sys", HELLO)
    (req,) = fake_llm.requests
    assert any(secret_key in value for value in req.headers.values())
    assert secret_key.encode() not in req.raw
    assert secret_key not in req.path


@pytest.mark.parametrize("name", NAMES)
def test_cache_tokens_are_counted_within_the_input_and_priced_at_their_rate(
    fake_llm: FakeLLMServer, secret_key: str, name: str
) -> None:
    fake_llm.script(Reply("ok", input_tokens=1000, output_tokens=200, cache_read_tokens=5000))
    prices = Prices(input=3.0, output=15.0, cache_read=0.3)
    done = provider_for(fake_llm, name, prices=prices).complete("sys", HELLO)
    assert done.usage == Usage(input_tokens=6000, output_tokens=200, cache_read_tokens=5000)
    assert done.usage.cost(prices) == pytest.approx((1000 * 3 + 200 * 15 + 5000 * 0.3) / 1e6)


# -- faults -----------------------------------------------------------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_a_429_is_retried_after_exactly_the_retry_after_delay(
    fake_llm: FakeLLMServer, secret_key: str, sleeps: SleepRecorder, name: str
) -> None:
    fake_llm.script(rate_limited(retry_after=3), Reply("ok"))
    done = provider_for(fake_llm, name, sleeps).complete("sys", HELLO)
    assert done.text == "ok" and done.attempts == 2
    assert sleeps.delays == [3.0]


def test_retry_after_ms_takes_precedence_over_retry_after(
    fake_llm: FakeLLMServer, secret_key: str, sleeps: SleepRecorder
) -> None:
    fake_llm.script(rate_limited(retry_after=3, retry_after_ms=1500), Reply("ok"))
    provider_for(fake_llm, "openai", sleeps).complete("sys", HELLO)
    assert sleeps.delays == [1.5]


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("fault", [server_error(500), unavailable(), invalid_json()])
def test_a_transient_failure_then_success_returns_the_reply(
    fake_llm: FakeLLMServer, secret_key: str, sleeps: SleepRecorder, name: str, fault: Fault
) -> None:
    fake_llm.script(fault, Reply("recovered"))
    done = provider_for(fake_llm, name, sleeps).complete("sys", HELLO)
    assert done.text == "recovered" and done.attempts == 2
    assert len(sleeps.delays) == 1 and 0.005 <= sleeps.delays[0] <= 0.01


@pytest.mark.parametrize("name", NAMES)
def test_a_reply_slower_than_the_timeout_is_retried(
    fake_llm: FakeLLMServer, secret_key: str, sleeps: SleepRecorder, name: str
) -> None:
    fake_llm.script(slow_reply(2.0), Reply("in time"))
    start = time.perf_counter()
    done = provider_for(fake_llm, name, sleeps, timeout_s=0.3).complete("sys", HELLO)
    assert done.text == "in time" and done.attempts == 2
    assert time.perf_counter() - start < 1.5


@pytest.mark.parametrize("name", NAMES)
def test_persistent_server_errors_raise_llm_unavailable_with_the_last_status(
    fake_llm: FakeLLMServer, secret_key: str, sleeps: SleepRecorder, name: str
) -> None:
    fake_llm.script(server_error(500), server_error(502), unavailable())
    with pytest.raises(LLMUnavailable, match="HTTP 503") as info:
        provider_for(fake_llm, name, sleeps, max_retries=2).complete("sys", HELLO)
    assert info.value.attempts == 3 and info.value.last_status == 503
    assert len(fake_llm.requests) == 3 and len(sleeps.delays) == 2


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("status", [401, 403])
def test_an_auth_failure_fails_at_once_naming_the_variable_but_never_the_key(
    fake_llm: FakeLLMServer, secret_key: str, sleeps: SleepRecorder, name: str, status: int
) -> None:
    # Real servers sometimes echo the rejected key; it must be scrubbed.
    fake_llm.script(Fault(status, f"Incorrect API key provided: {secret_key}"), Reply("unused"))
    with pytest.raises(AuthenticationFailed) as info:
        provider_for(fake_llm, name, sleeps).complete("sys", HELLO)
    assert KEY_ENV in str(info.value) and f"HTTP {status}" in str(info.value)
    assert secret_key not in str(info.value)
    assert info.value.__cause__ is None and info.value.__suppress_context__
    assert len(fake_llm.requests) == 1 and sleeps.delays == []


@pytest.mark.parametrize("name", NAMES)
def test_json_of_the_wrong_shape_raises_invalid_response_naming_the_missing_field(
    fake_llm: FakeLLMServer, secret_key: str, sleeps: SleepRecorder, name: str
) -> None:
    fake_llm.script(Fault(200, raw_body=b'{"detail": "not a chat API"}'))
    missing = "'content'" if name == "anthropic" else "'choices'"
    with pytest.raises(InvalidResponse, match=missing):
        provider_for(fake_llm, name, sleeps).complete("sys", HELLO)
    assert sleeps.delays == []


def test_a_long_error_page_is_cut_short_in_the_message(
    fake_llm: FakeLLMServer, secret_key: str, sleeps: SleepRecorder
) -> None:
    fake_llm.script(Fault(404, "<html>" + "no such page " * 2000))
    with pytest.raises(RequestRejected) as info:
        provider_for(fake_llm, "openai", sleeps).complete("sys", HELLO)
    assert len(str(info.value)) < 800 and "[...]" in str(info.value)


@pytest.mark.parametrize("name", NAMES)
def test_other_4xx_are_rejected_without_retry(
    fake_llm: FakeLLMServer, secret_key: str, sleeps: SleepRecorder, name: str
) -> None:
    fake_llm.script(Fault(400, "model not found: fake-model"))
    with pytest.raises(RequestRejected, match="model not found") as info:
        provider_for(fake_llm, name, sleeps).complete("sys", HELLO)
    assert info.value.status == 400 and sleeps.delays == []


@pytest.mark.parametrize("name", NAMES)
def test_a_closed_port_raises_llm_unavailable_after_every_attempt(
    secret_key: str, sleeps: SleepRecorder, name: str
) -> None:
    with socket.socket() as sock:  # bind then release: nothing listens there any more
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    url = f"http://127.0.0.1:{port}" + ("/v1" if name == "openai" else "")
    settings = ProviderSettings(
        provider=name, model="m", base_url=url, api_key_env=KEY_ENV, timeout_s=0.5, max_retries=2
    )
    with pytest.raises(LLMUnavailable, match="connection error") as info:
        make_provider(settings, rng=0, sleep=sleeps).complete("sys", HELLO)
    assert info.value.attempts == 3 and info.value.last_status is None
    assert len(sleeps.delays) == 2


@pytest.mark.parametrize("name", NAMES)
def test_a_huge_body_raises_response_too_large_without_retry(
    fake_llm: FakeLLMServer, secret_key: str, sleeps: SleepRecorder, name: str
) -> None:
    fake_llm.script(huge_reply(1_000_000), Reply("unused"))
    with pytest.raises(ResponseTooLarge, match="max_response_chars=200000"):
        provider_for(fake_llm, name, sleeps).complete("sys", HELLO)
    assert len(fake_llm.requests) == 1


def test_a_body_over_the_character_limit_is_refused_and_the_next_call_still_works(
    fake_llm: FakeLLMServer, secret_key: str
) -> None:
    fake_llm.script(Reply("y" * 600), Reply("y" * 10))
    provider = provider_for(fake_llm, "anthropic", max_response_chars=500)
    with pytest.raises(ResponseTooLarge, match="characters"):
        provider.complete("sys", HELLO)
    assert provider.complete("sys", HELLO).text == "y" * 10


@pytest.mark.parametrize("name", NAMES)
def test_the_key_never_reaches_the_logs(
    fake_llm: FakeLLMServer,
    secret_key: str,
    sleeps: SleepRecorder,
    caplog: pytest.LogCaptureFixture,
    name: str,
) -> None:
    caplog.set_level(logging.DEBUG)
    fake_llm.script(rate_limited(1), Reply("ok"), Fault(401, f"bad key {secret_key}"))
    provider = provider_for(fake_llm, name, sleeps)
    provider.complete("sys", HELLO)
    with pytest.raises(AuthenticationFailed):
        provider.complete("sys", HELLO)
    assert "retry 1/3" in caplog.text and "attempt(s)" in caplog.text
    assert secret_key not in caplog.text
    assert all(secret_key not in r.getMessage() for r in caplog.records)


# -- construction -------------------------------------------------------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_a_missing_sdk_gives_the_install_hint(
    monkeypatch: pytest.MonkeyPatch, secret_key: str, name: str
) -> None:
    monkeypatch.setitem(sys.modules, name, None)  # makes `import <name>` fail
    settings = ProviderSettings(provider=name, model="m", api_key_env=KEY_ENV)
    with pytest.raises(MissingSDK, match=r'pip install "currigen\[llm\]"'):
        make_provider(settings)


def test_provider_classes_refuse_settings_for_another_provider(secret_key: str) -> None:
    settings = ProviderSettings(provider="openai", model="m", api_key_env=KEY_ENV)
    with pytest.raises(ValueError, match="make_provider"):
        PROVIDERS["anthropic"](settings)


def test_an_openai_compatible_local_server_works_without_any_key(
    fake_llm: FakeLLMServer, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    fake_llm.script(Reply("local"))
    settings = ProviderSettings(
        provider="openai", model="llama3", base_url=fake_llm.openai_base_url
    )
    assert make_provider(settings).complete("", HELLO).text == "local"
    assert fake_llm.requests[0].body["messages"][0]["role"] == "user"  # no empty system turn
