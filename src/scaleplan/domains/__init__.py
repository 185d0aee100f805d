"""Built-in PDDL domains (a registry of name -> file shipped in this package).

>>> sorted(DOMAINS)
['ai2thor', 'household']
>>> load_domain("household").name
'household'
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from scaleplan.errors import PDDLError
from scaleplan.files import exists
from scaleplan.pddl.model import Domain
from scaleplan.printable import printable

_HERE = Path(__file__).resolve().parent

DOMAINS: dict[str, Path] = {
    "household": _HERE / "household.pddl",
    "ai2thor": _HERE / "household.pddl",
}


@cache
def _read_builtin(path: Path) -> Domain:
    from scaleplan.pddl.parse import read_domain

    return read_domain(path)


def load_domain(name_or_path: str | Path) -> Domain:
    """A built-in domain by name (case-insensitive), or a PDDL domain file by path.

    Built-in domains are parsed once and cached (a Domain is immutable).
    """
    from scaleplan.pddl.parse import read_domain

    key = str(name_or_path).strip().lower()
    if key in DOMAINS:
        return _read_builtin(DOMAINS[key])
    path = Path(name_or_path)
    if not exists(path):
        known = ", ".join(sorted(DOMAINS))
        raise PDDLError(printable(name_or_path, 200),
                        f"no such domain file and not a built-in domain (built-in: {known})")
    if path.is_dir():
        raise PDDLError(str(name_or_path), "is a directory: give a PDDL domain file or a built-in domain name")
    if not path.is_file():
        known = ", ".join(sorted(DOMAINS))
        raise PDDLError(str(name_or_path), f"no such domain file and not a built-in domain (built-in: {known})")
    return read_domain(path)
