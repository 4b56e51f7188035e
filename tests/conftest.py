"""Shared fixtures for every test folder: the fake LLM server (``fake_llm``).

pytest puts this folder (``tests/``) on ``sys.path`` because this conftest lives here, so
``tests/fake_llm`` imports as ``fake_llm`` from any test module.
"""

from fake_llm import fake_llm  # noqa: F401  (fixture re-export)
