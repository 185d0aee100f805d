"""Where the subcommands print: rich on a terminal, plain unwrapped text when piped or redirected.

>>> import io
>>> console = stdout_console(io.StringIO())
>>> console.is_terminal, console.no_color, console.soft_wrap
(False, True, True)
"""

from __future__ import annotations

from typing import TextIO

from rich.console import Console

PIPED_WIDTH = 1000
"""Columns given to tables when stdout is not a terminal: wide enough that no row wraps."""


def stdout_console(file: TextIO | None = None) -> Console:
    """A console for results: on a terminal as rich draws it; otherwise no colour, no wrapping, wide tables."""
    console = Console(file=file, highlight=False)
    if console.is_terminal:
        return console
    return Console(file=file, width=PIPED_WIDTH, soft_wrap=True, no_color=True, highlight=False)
