"""The base types of bad case input, light enough for any module to import.

They belong to the loop's contract (re-exported by :mod:`currigen.curriculum`); a domain's own
error types derive from them, so that the CLI reports them as usage errors without knowing the
domain. They live here because the modules that raise them (an arena parser) must not load the
loop to do so.
"""

from __future__ import annotations


class CaseInputError(ValueError):
    """Bad input in a domain's own terms: a case text, a file of cases, the name of a case set.

    Whatever a user typed or wrote is at fault, so the CLI reports it as a usage error (exit 2)
    with its message; a domain's own error types derive from it.
    """


class CaseSetError(CaseInputError):
    """A set of cases cannot be loaded (:meth:`Domain.load_cases`): a file with bad lines, an
    unknown built-in name. The message names the problem and the fix."""
