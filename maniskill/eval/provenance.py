"""What produced a results database: the code's commit, the skill library, the artifacts,
the robot and scene files, the suites file with its seeds, and the MuJoCo version.

A rerun into a database made by anything else is refused, not mixed (`ResultsDatabase`).
Files are hashed by content, so that the same checkout anywhere gives the same values.
"""

import subprocess
from pathlib import Path

from maniskill.artifacts.hashing import files_hash
from maniskill.resources import data_dir


def code_commit() -> str:
    """The checkout's commit, `+dirty` when its tracked files differ from it ("unknown"
    outside a git checkout)."""
    root = Path(__file__).resolve().parents[2]
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], check=True,
                                capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain",
                                "--untracked-files=no", "--", "maniskill"], check=True,
                               capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return commit + ("+dirty" if dirty else "")


def provenance(artifacts: Path, suites_file: Path, library_hash: str,
               first_seed: int) -> dict[str, str]:
    """The values a results database records (see the module docstring)."""
    import mujoco

    return {
        "commit": code_commit(),
        "library": library_hash,
        "artifacts": files_hash([artifacts]),
        "robot": files_hash([data_dir("robots")]),
        "scenes": files_hash([data_dir("examples") / "scenes"]),
        "suites": files_hash([suites_file]),
        "first_seed": str(first_seed),
        "mujoco": mujoco.__version__,
    }
