"""What is producing a study's data: the labkit source's git commit, the package versions and
the installed plugins.

:meth:`labkit.record.ledger.Ledger.record_provenance` stores these with the seeds, so every
session can be traced to the code that ran it. Finding the commit runs ``git`` (a subprocess
with a timeout); a labkit installed from a wheel, or a machine without git, gives ``None``.

The plugins (:mod:`labkit.plugins`) are stored beside the packages, one entry each,
``"labkit.channels:audio": "labkit-plugin-audio 0.1.0"`` (group and name → the distribution
that provides it and its version); a colon never occurs in a package name, so
:func:`recorded_plugins` reads them back apart. ``labkit audit`` compares them with what is
installed now (:func:`plugin_changes`).
"""

from __future__ import annotations

import importlib.metadata
import subprocess
from pathlib import Path

import labkit
from labkit import plugins

__all__ = [
    "PACKAGES",
    "git_commit",
    "package_versions",
    "plugin_changes",
    "plugin_versions",
    "recorded_plugins",
]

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


def plugin_versions() -> dict[str, str]:
    """Every installed plugin: ``"group:name"`` → ``"package version"`` (nothing imported)."""
    return plugins.provenance_entries()


def recorded_plugins(packages: dict[str, str]) -> dict[str, str]:
    """The plugin entries of a provenance record's ``packages`` (see the module docstring)."""
    return {key: value for key, value in packages.items() if ":" in key}


def plugin_changes(
    recorded: dict[str, str], installed: dict[str, str], *, gone: str = "not installed"
) -> list[str]:
    """How the installed plugins differ from those a study recorded, one sentence each.

    Only plugins of other packages than labkit count (labkit's own change with its version,
    which the provenance records apart). ``gone`` says where a recorded plugin is missing
    (comparing two records: ``"not in the later record"``).

    >>> plugin_changes({"labkit.channels:audio": "labkit-plugin-audio 0.1.0"}, {})
    ['plugin labkit.channels:audio (labkit-plugin-audio 0.1.0) is recorded but not installed']
    >>> plugin_changes({"labkit.channels:audio": "labkit-plugin-audio 0.1.0"},
    ...                {"labkit.channels:audio": "labkit-plugin-audio 0.2.0"})
    ['plugin labkit.channels:audio was labkit-plugin-audio 0.1.0, is labkit-plugin-audio 0.2.0']
    """
    changes = []
    for key, then in sorted(recorded.items()):
        if then.split(" ", 1)[0] == "labkit":
            continue
        now = installed.get(key)
        if now is None:
            changes.append(f"plugin {key} ({then}) is recorded but {gone}")
        elif now != then:
            changes.append(f"plugin {key} was {then}, is {now}")
    return changes
