"""Built-in PDDL domains (a registry of name -> file shipped in this package).

Parsing the household domain is a sixth of a second, a fifth of what ``scaleplan plan`` costs from a cold
start, so a built-in domain, once parsed, is kept as a pickle in ``~/.cache/scaleplan/domains/`` (or
``$SCALEPLAN_CACHE_DIR``), keyed by the file's hash and the scaleplan and Python versions. Only files that ship
in this package are kept there; a cache that cannot be read or written is ignored.

>>> sorted(DOMAINS)
['ai2thor', 'household']
>>> load_domain("household").name
'household'
"""

from __future__ import annotations

import hashlib
import os
import pickle
import sys
from functools import cache
from pathlib import Path

from scaleplan import __version__
from scaleplan.errors import PDDLError
from scaleplan.files import exists
from scaleplan.pddl.model import Domain
from scaleplan.printable import printable

_HERE = Path(__file__).resolve().parent

DOMAINS: dict[str, Path] = {
    "household": _HERE / "household.pddl",
    "ai2thor": _HERE / "household.pddl",
}


CACHE_DIR_VAR = "SCALEPLAN_CACHE_DIR"


def _cache_file(path: Path) -> Path:
    key = hashlib.sha256(path.read_bytes() + f"{__version__} {sys.version}".encode()).hexdigest()[:20]
    root = os.environ.get(CACHE_DIR_VAR)
    base = Path(root).expanduser() if root else Path.home() / ".cache" / "scaleplan"
    return base / "domains" / f"{path.stem}-{key}.pickle"


@cache
def _read_builtin(path: Path) -> Domain:
    from scaleplan.pddl.parse import read_domain

    kept = _cache_file(path)
    try:
        domain = pickle.loads(kept.read_bytes())
        if isinstance(domain, Domain):
            return domain
    except (OSError, EOFError, pickle.UnpicklingError, AttributeError, ImportError, TypeError, ValueError):
        pass  # no cache yet, or one from another build: parse
    domain = read_domain(path)
    try:
        kept.parent.mkdir(parents=True, exist_ok=True)
        partial = kept.with_suffix(f".{os.getpid()}.tmp")
        partial.write_bytes(pickle.dumps(domain, protocol=pickle.HIGHEST_PROTOCOL))
        os.replace(partial, kept)  # atomic: a concurrent reader sees the old file or the whole new one
    except OSError:
        pass
    return domain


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
