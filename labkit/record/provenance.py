"""What is producing a study's data: the labkit source's git commit and the package versions.

:meth:`labkit.record.ledger.Ledger.record_provenance` stores these with the seeds, so every
session can be traced to the code that ran it. Finding the commit runs ``git`` (a subprocess
with a timeout); a labkit installed from a wheel, or a machine without git, gives ``None``.
"""

from __future__ import annotations

import importlib.metadata
import subprocess
from pathlib import Path

import labkit

__all__ = ["PACKAGES", "git_commit", "package_versions"]

#: The packages whose versions are recorded: those that shape what is computed or written.
PACKAGES = (
    "numpy",
    "pandas",
    "scipy",
    "pingouin",
    "mcap",
    "zstandard",
    "lz4",
    "orjson",
    "sqlalchemy",
    "alembic",
    "jsonschema",
    "pyyaml",
    "pybullet",
    "pygame",
)


def git_commit() -> str | None:
    """The commit of the labkit source tree, when it is a git checkout; else ``None``."""
    source = Path(labkit.__file__).resolve().parents[1]
    try:
        result = subprocess.run(
            ["git", "-C", str(source), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=5,
            check=False,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    commit = result.stdout.strip()
    return commit if result.returncode == 0 and len(commit) == 40 else None


def package_versions() -> dict[str, str]:
    """The installed version of each of :data:`PACKAGES` (those not installed are left out)."""
    versions = {}
    for name in PACKAGES:
        try:
            versions[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            continue
    return versions
