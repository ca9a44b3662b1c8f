"""Where the project's data folders are: inside an installed wheel or in the checkout.

A wheel carries `grammar/`, `skills/` and `contracts/` under `maniskill/_data/`
(see pyproject.toml); a source checkout (an editable install) has them beside
the package. This module is the one place that knows both.
"""

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def data_dir(name: str) -> Path:
    """The folder `name` (e.g. "grammar") of the shipped project data.

    Raises:
        FileNotFoundError: neither the wheel's copy nor the checkout's exists.
    """
    for candidate in (_PACKAGE / "_data" / name, _PACKAGE.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"maniskill data folder {name!r} not found next to {_PACKAGE}")
