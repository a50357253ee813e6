"""The one error type the command line turns into a one-line message and exit status 2."""

from __future__ import annotations


class DataError(ValueError):
    """A data file (session, level, character, config) that cannot be used.

    str(error) is one line: "<file>: <what is wrong>".
    """

    def __init__(self, path: str, problem: str) -> None:
        super().__init__(f"{path}: {problem}")
        self.path = path
        self.problem = problem
