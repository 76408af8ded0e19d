"""The data files labkit ships, each kept once: where a person looks for it at the top level.

Four kinds of data are read by labkit at run time, and each has exactly one source in the
repository, in the folder of the project's layout:

* the bundled study protocols, ``protocols/*.yaml`` (:func:`protocols_dir`);
* the JSON Schemas of the MCAP channels and of the protocol, ``data_schema/NAME.json``
  (:func:`schema_file`);
* the wristband's pattern table, ``firmware/patterns.json``, from which the firmware's build
  also generates its C tables (:func:`pattern_table_file`);
* the committed fits of the simulated participant, ``docs/design/NAME-fit/params.yaml``
  beside their report (:func:`fitted_params_file`): ``labkit demo`` and ``labkit simulate``
  draw a bundled protocol's participants from its fit.

Where they are found depends only on how labkit was installed, and this module is the one place
that knows it (:func:`data_root`):

* **a wheel** (``pip install .``, a wheel from ``pip wheel``): the build (``setup.py``'s
  ``build_py``) copies every file that :data:`SOURCES` names into the wheel under
  ``labkit/_data/``, at the same relative path (``labkit/_data/protocols/mullen2021.yaml``);
* **an editable install or a source checkout** (``pip install -e .``): nothing is copied; the
  files are read from the checkout's top level, so an edit of ``protocols/demo-quick.yaml`` is
  what the next run reads. (A *strict* editable install, ``--config-settings
  editable_mode=strict``, gets ``labkit/_data/`` as links to the same top-level files.)

Why this mechanism, and not another:

* **Not copies in the package kept equal by tests** (what labkit had): the copies drifted until
  someone ran ``cp``, and the tests only said so.
* **Not git symlinks** (``labkit/protocols/x.yaml -> ../../protocols/x.yaml``): git on Windows
  checks symlinks out as small text files holding the target's path unless
  ``core.symlinks`` is on (it is off by default, and needs a privilege there), so a lab PC's
  checkout would read a path as its protocol, a schema or the pattern table.
* **Not a package-dir mapping** (``labkit._data.protocols = "protocols"`` in
  ``[tool.setuptools]``): it needs the package list spelt out instead of found, and in an
  editable install it finds the data only through setuptools' private import finder treating
  ``protocols/`` as a namespace package; the build step keeps the run-time rule to two roots
  with one relative layout, in plain paths.

The files are read as bytes, unchanged: a schema's bytes are embedded in every MCAP file (and
in the goldens), a protocol's sha256 is recorded with each study, and the firmware reports the
pattern table's CRC-16; ``.gitattributes`` keeps them LF on every checkout.

This module names files only; reading and checking them stays with their users
(:mod:`labkit.protocol.model`, :mod:`labkit.channels`,
:mod:`labkit.devices.wristband_patterns`). ``setup.py`` reads :data:`SOURCES` and
:data:`INSTALLED_DIR` from this file's text, so they stay plain literals.

Examples
--------
>>> schema_file("labkit.Belief").name
'labkit.Belief.json'
>>> sorted(p.name for p in protocols_dir().glob("*.yaml"))[:2]
['demo-quick.yaml', 'gui-haptic-mixed.yaml']
>>> pattern_table_file().relative_to(data_root()).as_posix()
'firmware/patterns.json'
"""

from __future__ import annotations

import functools
from pathlib import Path

from labkit.errors import LabkitError

__all__ = [
    "FITS",
    "INSTALLED_DIR",
    "SOURCES",
    "BundledDataError",
    "bundled_files",
    "data_root",
    "fitted_params_file",
    "pattern_table_file",
    "protocols_dir",
    "schema_file",
]

#: Every bundled file, as globs relative to the checkout's top level (and to :func:`data_root`).
SOURCES: tuple[str, ...] = (
    "protocols/*.yaml",
    "data_schema/*.json",
    "firmware/patterns.json",
    "docs/design/*-fit/params.yaml",
)
#: The committed fits of the simulated participant (``labkit fit-model``'s parameters files,
#: beside their report), by the id of the bundled protocol each was fitted on.
FITS: dict[str, str] = {"mullen2021-original": "docs/design/mullen2021-fit/params.yaml"}
#: The folder inside the installed package that holds the wheel's copies, in the same layout.
INSTALLED_DIR = "_data"

_PROTOCOLS = "protocols"
_SCHEMAS = "data_schema"
_PATTERN_TABLE = "firmware/patterns.json"


class BundledDataError(LabkitError, FileNotFoundError):
    """labkit's bundled data files are not where the installation should have put them."""


@functools.cache
def data_root() -> Path:
    """The folder holding ``protocols/``, ``data_schema/`` and ``firmware/patterns.json``.

    ``labkit/_data/`` inside an installed wheel; otherwise the checkout's top level, the folder
    above the ``labkit`` package (an editable install, or running from the source tree).

    Raises
    ------
    BundledDataError
        When neither holds the data (an installation that lost its package data).
    """
    package = Path(__file__).resolve().parent
    installed = package / INSTALLED_DIR
    if installed.is_dir():
        return installed
    checkout = package.parent
    if (checkout / _PROTOCOLS).is_dir() and (checkout / _SCHEMAS).is_dir():
        return checkout
    raise BundledDataError(
        f"labkit's data files (protocols, schemas, the wristband's pattern table) are neither in "
        f"{installed} (an installed wheel) nor in {checkout} (a source checkout); reinstall "
        f"labkit (pip install labkit, or pip install -e . in a checkout)"
    )


def protocols_dir() -> Path:
    """The folder of the bundled protocols (``protocols/`` of the checkout)."""
    return data_root() / _PROTOCOLS


def schema_file(name: str) -> Path:
    """The JSON Schema ``name`` (``labkit.Belief``, ``protocol.schema``): ``data_schema/NAME.json``.

    The path may not exist; its reader says which schema is missing.
    """
    return data_root() / _SCHEMAS / f"{name}.json"


def pattern_table_file() -> Path:
    """The wristband's pattern table, the firmware's ``patterns.json``."""
    return data_root() / _PATTERN_TABLE


def fitted_params_file(protocol_id: str) -> Path | None:
    """The committed fit for the bundled protocol ``protocol_id`` (:data:`FITS`), or None when
    it has none. Whether the fit is of *this* protocol's text is the caller's check
    (:func:`labkit.sim.params_file.committed_fit`)."""
    relative = FITS.get(protocol_id)
    return data_root() / relative if relative is not None else None


def bundled_files(root: Path | None = None) -> list[Path]:
    """Every bundled file under ``root`` (default :func:`data_root`), as :data:`SOURCES` names
    them, sorted by relative path."""
    base = data_root() if root is None else root
    return sorted(
        {path for pattern in SOURCES for path in base.glob(pattern) if path.is_file()},
        key=lambda p: p.relative_to(base).as_posix(),
    )
