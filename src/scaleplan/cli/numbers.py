"""Argument types for whole-number flags: errors that never echo a 5000-digit value.

>>> whole_number("12")
12
>>> whole_number("9" * 5000)
Traceback (most recent call last):
...
argparse.ArgumentTypeError: expected a whole number like 4, got '99999999999999999999…' (5000 characters)
"""

from __future__ import annotations

import argparse
import re

_WHOLE = re.compile(r"-?[0-9]{1,12}")


def whole_number(text: str) -> int:
    """``int(text)`` for ASCII digits of a sane length; an argparse error otherwise."""
    if not _WHOLE.fullmatch(text.strip()):
        shown = repr(text) if len(text) <= 20 else f"'{text[:20]}…' ({len(text)} characters)"
        raise argparse.ArgumentTypeError(f"expected a whole number like 4, got {shown}")
    return int(text)
