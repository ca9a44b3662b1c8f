"""Writes that never leave a half file: write beside the target, then rename."""

import os
import tempfile
from collections.abc import Mapping
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


#: New files get the usual permissions (0666 less the umask), not mkstemp's 0600.
_FILE_MODE = 0o666 & ~_umask()


def write_atomic_bytes(path: Path, data: bytes) -> None:
    """Writes `data` to `path` so that readers see the old or the new file, never a part.

    Raises:
        OSError: the folder cannot be created or written; it names `path` (or the folder
            that could not be made), never the temporary file beside it.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp: str | None = None
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp, _FILE_MODE)
        os.replace(tmp, path)
    except BaseException as error:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
        if isinstance(error, OSError) and error.errno is not None:
            # The same error (by errno, so of the same subclass), of the file asked for.
            raise OSError(error.errno, error.strerror, str(path)) from None
        raise


def write_atomic(path: Path, text: str) -> None:
    """Writes `text` to `path` (UTF-8, `\\n` line ends) atomically (see `write_atomic_bytes`).

    Raises:
        OSError: the folder cannot be created or written.
    """
    write_atomic_bytes(path, text.encode("utf-8"))


def write_files_atomic(root: Path, files: Mapping[str, str]) -> list[Path]:
    """Writes several files under `root`, each atomically; returns their paths.

    All contents are in memory before the first write, so a bad input never
    leaves some of them written.

    Raises:
        OSError: a folder cannot be created or written.
    """
    written: list[Path] = []
    for relative, text in files.items():
        target = root / relative
        write_atomic(target, text)
        written.append(target)
    return written
