"""Reading the user's files with bounds, and writing sets of output files all or nothing.

:func:`read_text` is ``Path.read_text`` that refuses what is not a regular file (``/dev/zero``,
a FIFO, a directory) and files over a size limit, before reading them; it raises ``OSError``
(with a ``strerror`` that says why) and ``UnicodeDecodeError`` like ``read_text`` does, so
every caller keeps its own error message. :func:`write_files` writes each file next to its
target first and renames them into place only when all were written.

>>> import tempfile, pathlib
>>> with tempfile.TemporaryDirectory() as d:
...     write_files(pathlib.Path(d) / "out", {"a.txt": "one", "b.txt": "two"})
...     read_text(pathlib.Path(d) / "out" / "b.txt", limit=10)
'two'
>>> try:
...     read_text(pathlib.Path("/dev/zero"), limit=10)
... except OSError as error:
...     error.strerror
'not a regular file (a device, pipe or socket)'
"""

from __future__ import annotations

import errno
import os
import stat
from collections.abc import Mapping
from pathlib import Path

KB = 1024
MB = 1024 * KB


def _size(limit: int) -> str:
    return f"{limit // MB} MB" if limit >= MB else f"{limit // KB} KB"


def exists(path: Path) -> bool:
    """``path.exists()``, False for a name the system cannot even look up (too long, a NUL byte)."""
    try:
        return path.exists()
    except (OSError, ValueError):
        return False


def read_bytes(path: Path, *, limit: int) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes; ``OSError`` otherwise."""
    # O_NONBLOCK: opening a FIFO with no writer must not wait for one (it is refused just below).
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    with os.fdopen(fd, "rb") as handle:
        mode = os.fstat(fd).st_mode
        if stat.S_ISDIR(mode):
            raise IsADirectoryError(errno.EISDIR, "is a directory, not a file", str(path))
        if not stat.S_ISREG(mode):
            raise OSError(errno.EINVAL, "not a regular file (a device, pipe or socket)", str(path))
        data = handle.read(limit + 1)
    if len(data) > limit:
        raise OSError(errno.EFBIG, f"larger than the {_size(limit)} this option reads", str(path))
    return data


def read_text(path: Path, *, limit: int) -> str:
    """The UTF-8 text of a regular file of at most ``limit`` bytes (see :func:`read_bytes`)."""
    return read_bytes(path, limit=limit).decode("utf-8")


def write_files(directory: Path, files: Mapping[str, str]) -> None:
    """Write every file of ``files`` (name -> text) into ``directory``, or none of them.

    Each file is written to a temporary name beside its target, then all are renamed into
    place; a target that exists and is not a regular file is refused before anything is
    written. ``OSError`` says what failed; no temporary file is left behind.
    """
    directory.mkdir(parents=True, exist_ok=True)
    for name in files:
        target = directory / name
        if target.exists() and not target.is_file():
            raise IsADirectoryError(errno.EISDIR, "exists and is not a regular file", str(target))
    written: list[tuple[Path, Path]] = []
    try:
        for name, text in sorted(files.items()):
            target = directory / name
            temporary = target.with_name(f".{target.name}.{os.getpid()}.partial")
            written.append((temporary, target))
            temporary.write_text(text, encoding="utf-8")
        for temporary, target in written:
            os.replace(temporary, target)
    finally:
        for temporary, _ in written:
            temporary.unlink(missing_ok=True)
