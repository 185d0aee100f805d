"""Text from users, files and models, made safe to print on a terminal.

Instructions, robot names, task ids, model answers and error messages may hold Rich markup
(``[/]`` crashes the renderer, ``[link=file:///etc/passwd]`` makes a live link), terminal
escape sequences (``ESC]0;`` retitles the window, ``ESC[2J`` clears it) and any length. Every
such string is passed through :func:`printable` (plain output) or :func:`markup_safe` (output
that Rich reads as markup) before it is shown.

>>> printable("Switch off the light\\x1b[2J\\x07")
'Switch off the light[2J'
>>> markup_safe("robot [/] one")
'robot \\\\[/] one'
>>> printable("x" * 50, limit=30)
'xxxxxxxxxxxxx… (50 characters)'
"""

from __future__ import annotations

import re

from rich.markup import escape

MAX_CHARS = 400
"""Longest text shown for one value; error messages get :data:`MAX_MESSAGE_CHARS`."""
MAX_MESSAGE_CHARS = 1000

# C0 and C1 control characters, DEL, and the bidirectional overrides that reorder what is shown.
_CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u200e\u200f\u202a-\u202e\u2066-\u2069]")
_BREAKS = re.compile(r"[\t\n]+")


def printable(text: object, limit: int = MAX_CHARS) -> str:
    """``text`` on one line, without control characters, at most ``limit`` characters (longer: cut, length said)."""
    clean = _CONTROL.sub("", _BREAKS.sub(" ", str(text)))
    if len(clean) <= limit:
        return clean
    note = f"… ({len(clean)} characters)"
    return clean[: max(limit - len(note), 0)] + note


def markup_safe(text: object, limit: int = MAX_CHARS) -> str:
    """:func:`printable`, with Rich markup escaped: for f-strings given to ``console.print`` or table cells."""
    return escape(printable(text, limit))
